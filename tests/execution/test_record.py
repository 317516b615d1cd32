"""The execution record's in-hand change (the pick object's pose in the palm frame from the close to touchdown) and
its tilt at touchdown."""

from __future__ import annotations

import math

import numpy as np
import pytest

from jointpnp_cli.execution.record import Execution, PhaseRecord
from jointpnp_cli.geometry import Pose, quat_from_euler


def _phase(name: str, palm: Pose, obj: Pose) -> PhaseRecord:
    return PhaseRecord(name, 1.0, 0.1, {"box": obj}, (), 0.0, 0.0, 0.0, 0.0, 0.0, palm=palm)


def test_in_hand_change_is_the_object_motion_in_the_palm_frame() -> None:
    palm_close = Pose(np.array([0.5, 0.0, 0.3]), quat_from_euler(0.0, math.pi / 2, 0.0))
    box_close = Pose(np.array([0.5, 0.0, 0.2]), quat_from_euler(0.0, 0.0, 0.0))
    # transfer: palm and box move together by 0.3 m and 90° about z, then the box slips 2 cm down and tilts 10°
    turn = Pose(np.zeros(3), quat_from_euler(0.0, 0.0, math.pi / 2)).matrix()
    palm_down = Pose.from_matrix(turn @ palm_close.matrix())
    box_down = Pose(np.array([0.0, 0.5, 0.18]), quat_from_euler(math.radians(10.0), 0.0, math.pi / 2))
    phases = (_phase("close", palm_close, box_close), _phase("touchdown", palm_down, box_down))
    ex = Execution("box", 0.0, {"box": box_close}, phases, {"box": box_down})
    shift, turned = ex.in_hand_change()
    assert shift == pytest.approx(0.02, abs=1e-9) and turned == pytest.approx(10.0, abs=1e-6)
    out = ex.to_json()
    assert out["in_hand_shift_m"] == pytest.approx(0.02, abs=1e-9)
    assert [p["in_hand_shift_m"] for p in out["phases"]] == [0.0, pytest.approx(0.02, abs=1e-9)]  # per phase
    assert ex.tilt() == pytest.approx(10.0, abs=1e-6) and ex.tilt("close") == pytest.approx(0.0, abs=1e-6)
    assert out["touchdown_tilt_deg"] == pytest.approx(10.0, abs=1e-6)  # the 90° about the vertical does not count
    assert [p["tilt_deg"] for p in out["phases"]] == [pytest.approx(0.0, abs=1e-6), pytest.approx(10.0, abs=1e-6)]
    no_touchdown = Execution("box", 0.0, {"box": box_close}, phases[:1], {"box": box_close})
    assert all(math.isnan(v) for v in (*no_touchdown.in_hand_change(), no_touchdown.tilt()))


def test_a_phase_that_runs_twice_reports_each_run_s_own_tilt_and_in_hand_turn() -> None:
    """Two ``adjust`` phases (a release re-planned twice): the per-phase values in the JSON are those at the end of
    each run, not the first run's twice."""
    palm = Pose(np.array([0.5, 0.0, 0.3]), quat_from_euler(0.0, math.pi / 2, 0.0))
    upright = Pose(np.array([0.5, 0.0, 0.2]), quat_from_euler(0.0, 0.0, 0.0))
    tilted = [Pose(np.array([0.5, 0.0, 0.2]), quat_from_euler(math.radians(a), 0.0, 0.0)) for a in (20.0, 6.0)]
    phases = (_phase("close", palm, upright), _phase("adjust", palm, tilted[0]), _phase("adjust", palm, tilted[1]))
    out = Execution("box", 0.0, {"box": upright}, phases, {"box": tilted[1]}).to_json()["phases"]
    assert [p["tilt_deg"] for p in out] == [pytest.approx(a, abs=1e-6) for a in (0.0, 20.0, 6.0)]
    assert [p["in_hand_turn_deg"] for p in out] == [pytest.approx(a, abs=1e-6) for a in (0.0, 20.0, 6.0)]
