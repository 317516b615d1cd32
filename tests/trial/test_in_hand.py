"""Where the planned release puts an object whose grasp turned or slipped in the hand, and which of a box's
equivalent poses is its pose (trial/in_hand.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jointpnp_cli.geometry import invert_transform, tilt_from_level
from jointpnp_cli.trial.in_hand import InHandCheck, landing_error, landing_tilt, nearest_equivalent
from jointpnp_cli.trial.report import in_hand_line


def pose(rotvec: tuple[float, float, float], shift: tuple[float, float, float]) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = Rotation.from_rotvec(rotvec).as_matrix()
    out[:3, 3] = shift
    return out


def test_landing_error_is_the_turn_and_shift_of_the_object_at_the_planned_palm() -> None:
    planned = pose((0.3, -1.2, 0.5), (0.02, -0.01, 0.09))  # the palm in the object frame, as planned
    assert landing_error(planned, planned) == pytest.approx((0.0, 0.0), abs=1e-6)
    # the object turned 12° about some axis and moved 7 mm in the palm frame
    slip = pose(tuple(math.radians(12.0) * np.array([0.6, 0.0, 0.8])), (0.0, 0.007, 0.0))
    now = planned @ slip
    deg, m = landing_error(planned, now)
    assert deg == pytest.approx(12.0, abs=1e-6)
    # check against the definition: the palm at the planned place holds the object at place · planned · now⁻¹
    place = pose((0.0, 0.0, 0.4), (0.6, 0.4, 0.1))
    landed = place @ planned @ invert_transform(now)
    assert m == pytest.approx(float(np.linalg.norm(landed[:3, 3] - place[:3, 3])), abs=1e-9)


def test_landing_tilt_is_how_far_from_level_the_release_puts_the_object() -> None:
    planned = pose((0.3, -1.2, 0.5), (0.02, -0.01, 0.09))
    level = pose((0.0, 0.0, 0.4), (0.6, 0.4, 0.1))  # a level landing: its z is world z
    tilted = level @ pose((math.radians(2.0), 0.0, 0.0), (0.0, 0.0, 0.0))  # a plan's landing 2° from level
    for rotvec in ((0.0, 0.0, 0.3), (0.05, 0.0, 0.0), (0.0, -0.2, 0.0), (0.1, 0.1, 0.4)):
        turn = pose(rotvec, (0.0, 0.0, 0.0))  # the object, at the planned palm, lands turned by this in its frame
        now = invert_transform(turn) @ planned  # so that landing · planned · now⁻¹ = landing · turn
        for landing in (level, tilted):
            landed = landing @ planned @ invert_transform(now)
            assert landing_tilt(landing, planned, now) == pytest.approx(tilt_from_level(landed[:3, :3]), abs=1e-9)
        # turned about its own z only, a level landing stays level and a tilted one as tilted
        if rotvec[:2] == (0.0, 0.0):
            assert landing_tilt(level, planned, now) == pytest.approx(0.0, abs=1e-6)
            assert landing_tilt(tilted, planned, now) == pytest.approx(2.0, abs=1e-6)
        else:
            z = turn[:3, 2]
            assert landing_tilt(level, planned, now) == pytest.approx(math.degrees(math.acos(z[2])), abs=1e-6)


def test_an_in_hand_check_writes_json_without_nans_and_reads_in_words() -> None:
    check = InHandCheck(120, 0.8, math.nan, math.nan, False, "not_registered", 0.4)
    assert check.to_json() == {"n_points": 120, "fitness": 0.8, "landing_deg": None, "landing_m": None,
                               "adjusted": False, "reason": "not_registered", "time_s": 0.4,
                               "shift_m": 0.0, "landing_tilt_deg": None, "replaced_place": ()}  # fmt: skip
    assert in_hand_line(check) == "not_registered (120 points, fitness 0.80): the planned release"
    adjusted = InHandCheck(900, 0.95, 15.72, 0.0144, True, "", 2.0)
    assert in_hand_line(adjusted) == "would land 15.7° / 14 mm off: release re-planned (900 points, fitness 0.95)"
    moved = InHandCheck(900, 0.95, 15.72, 0.0144, True, "", 2.0, 0.01)
    assert "release re-planned, landing 10 mm nearer the base" in in_hand_line(moved)
    again = InHandCheck(900, 0.95, 22.0, 0.02, True, "", 5.0, 0.0, 21.0, tuple(np.eye(4).ravel()))
    assert "release re-planned to a placement planned again for the grasp as sensed" in in_hand_line(again)
    kept = InHandCheck(900, 0.95, 48.4, 0.028, False, "no_ik_preplace", 2.0)
    assert in_hand_line(kept).startswith("would land 48.4° / 28 mm off: no_ik_preplace, the planned release")


def test_of_a_box_pose_and_its_half_turns_the_one_nearest_the_guess_is_taken() -> None:
    guess = pose((0.1, 0.2, 0.9), (0.5, 0.3, 0.2))
    near = guess @ pose((0.0, math.radians(20.0), 0.0), (0.0, 0.0, 0.0))  # turned 20° in the hand
    flipped = near @ pose((0.0, 0.0, math.pi), (0.0, 0.0, 0.0))  # what ICP may find for a box: a half turn away
    np.testing.assert_allclose(nearest_equivalent(flipped, guess), near, atol=1e-12)
    np.testing.assert_allclose(nearest_equivalent(near, guess), near, atol=1e-12)
    for axis in np.eye(3):  # about any of its axes; the centre stays
        other = near @ pose(tuple(math.pi * axis), (0.0, 0.0, 0.0))
        np.testing.assert_allclose(nearest_equivalent(other, guess), near, atol=1e-12)
