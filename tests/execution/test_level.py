"""Levelling at touchdown (execution/level.py): the turn's axis from the support's contacts, and in physics a box
that touches down on an edge turned flat before it is let go."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch
from execution_scripted import BOX_HALF, BOX_TOP, PLACE_XY, executed, ik_path, palm_down, scripted_motion
from scipy.spatial.transform import Rotation

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.level import FLAT_SPREAD, LEVEL_MAX_DEG, backed_off, sensed_centre, tilt_axis
from jointpnp_cli.robot.kinematics import ArmKinematics

CENTRE = np.array([0.0, 0.0, 0.09])  # the object's centre as sensed, above its footprint's centre


def lowered(pivot: np.ndarray, axis: np.ndarray, point: np.ndarray) -> float:
    """Vertical velocity of ``point`` turned positively (1 rad/s) about ``axis`` through ``pivot``."""
    return float(np.cross(axis, point - pivot)[2])


def test_the_sensed_centre_is_the_object_frames_origin_from_the_palm() -> None:
    """A palm 0.1 m above the object's frame (the grasp), the palm now moved and turned: the centre moves with it."""
    palm_in_object = np.eye(4)
    palm_in_object[2, 3] = 0.1
    palm = np.eye(4)
    palm[:3, :3] = Rotation.from_euler("x", 90.0, degrees=True).as_matrix()
    palm[:3, 3] = [0.5, 0.2, 0.3]
    np.testing.assert_allclose(sensed_centre(palm, palm_in_object), [0.5, 0.3, 0.3], atol=1e-12)


def test_an_edge_is_turned_about_itself_lowering_the_centres_side() -> None:
    """Two contacts along an edge (x) at y = ±0.02 (the object leans on it): the axis is the edge's direction, the
    pivot the centre of pressure, and turning positively lowers the centre and the far edge; the sign follows the
    side the centre is on, wherever along the edge it is."""
    for y in (0.02, -0.02):
        points = np.array([[-0.045, y, 0.0], [0.045, y, 0.0]])
        turn = tilt_axis(points, np.array([3.0, 5.0]), CENTRE + [0.04, 0.0, 0.0])
        assert turn is not None
        pivot, axis = turn
        np.testing.assert_allclose(np.abs(axis), [1.0, 0.0, 0.0], atol=1e-12)
        np.testing.assert_allclose(pivot, [(-0.045 * 3 + 0.045 * 5) / 8, y, 0.0])
        assert lowered(pivot, axis, CENTRE) < 0 and lowered(pivot, axis, np.array([0.0, -y, 0.0])) < 0


def test_a_corner_is_turned_at_right_angles_to_the_centre() -> None:
    """One contact at a corner: the axis is horizontal, at right angles to the corner-to-centre direction, and
    lowers the centre; a centre right above the corner gives no side to turn to."""
    corner = np.array([[0.03, 0.04, 0.0]])
    turn = tilt_axis(corner, np.array([4.0]), CENTRE)
    assert turn is not None
    pivot, axis = turn
    assert abs(axis[2]) < 1e-12 and abs(axis[:2] @ corner[0, :2]) < 1e-12
    assert lowered(pivot, axis, CENTRE) < 0
    assert tilt_axis(corner, np.array([4.0]), corner[0] + [0.001, 0.0, 0.09]) is None


def test_a_footprint_resting_flat_is_not_turned() -> None:
    """Contacts spread across both directions of the footprint (more than ``FLAT_SPREAD``): flat, no turn; a far
    corner that carries almost nothing (< 2 % of the load) does not make it flat; nothing carried: no turn."""
    square = np.array([[-0.03, -0.02, 0.0], [0.03, -0.02, 0.0], [0.03, 0.02, 0.0], [-0.03, 0.02, 0.0]])
    assert FLAT_SPREAD < 0.02 and tilt_axis(square, np.full(4, 2.0), CENTRE) is None
    assert tilt_axis(square, np.array([4.0, 4.0, 0.01, 0.01]), CENTRE) is not None
    assert tilt_axis(np.zeros((0, 3)), np.zeros(0), CENTRE) is None


def test_backing_off_moves_the_palm_straight_back_along_its_approach(kin: ArmKinematics) -> None:
    """3 cm back along palm −x from a palm-down pose over the place table: straight up by 3 cm (± 0.5 mm), the
    palm's orientation kept within 0.1°."""
    q0 = ik_path(kin, palm_down(PLACE_XY, 0.2)[None], np.asarray(Config().robot.home, dtype=float), np.pi)[0]
    before = kin.fk(torch.as_tensor(q0)).numpy()
    after = kin.fk(torch.as_tensor(backed_off(kin, q0, 0.03))).numpy()
    np.testing.assert_allclose(after[:3, 3] - before[:3, 3], -0.03 * before[:3, 0], atol=5e-4)
    turn = np.degrees(np.arccos(np.clip((np.trace(before[:3, :3].T @ after[:3, :3]) - 1) / 2, -1, 1)))
    assert turn < 0.1 and after[2, 3] > before[2, 3] + 0.029


@pytest.mark.sim
def test_a_box_touching_down_on_an_edge_is_turned_flat_and_released_quietly(kin: ArmKinematics, cfg: Config) -> None:
    """The sugar box held with the palm on its top, set down tilted 6° about world x (it lands on a long edge):
    with ``execution.level_rate_deg_s`` the palm turns it flat about that edge before the squeeze goes, the retract
    backs straight up first, and the release stays under 5 cm/s. Without, the box rocks flat and is dragged by the
    retract (measured: 0.157 m/s)."""
    theta = np.radians(6.0)
    place = palm_down(PLACE_XY, BOX_TOP + 0.004 + BOX_HALF[1] * np.sin(theta), theta)
    motion = scripted_motion(kin, cfg, place, gap=0.0)
    for rate, quiet in ((6.0, True), (0.0, False)):
        levelled = replace(cfg, execution=replace(cfg.execution, level_rate_deg_s=rate))
        with executed(motion, levelled) as r:
            ex, out = r.execution, r.outcome
            assert out.place_success and out.tilt_deg < 2.0, out
            assert (ex.release_peak_speed <= 0.05) == quiet, [(p.name, p.pick_peak_speed) for p in ex.phases]
            level = ex.phase("level")
            assert (level is not None and level.sim_s > 0.5) == quiet  # it turned (≈ 6° at 6°/s)


@pytest.mark.sim
def test_a_turn_that_does_not_bring_the_box_flat_is_turned_back(kin: ArmKinematics, cfg: Config) -> None:
    """The box of the test above, its centre sensed 4 cm to the wrong side of the edge it lands on (a grasp that
    turned in the hand): the turn lowers that side and lifts the box further onto its edge, runs to
    ``LEVEL_MAX_DEG`` without the contacts spreading flat, and turns back to where it began, as slowly; the box is
    then let go from its touchdown and still placed. With the centre sensed where it is, the palm stays turned."""
    theta = np.radians(6.0)
    place = palm_down(PLACE_XY, BOX_TOP + 0.004 + BOX_HALF[1] * np.sin(theta), theta)
    motion = scripted_motion(kin, cfg, place, gap=0.0)
    assert motion.palm_in_object is not None
    palm = kin.fk(torch.as_tensor(motion.descend.q[-1], dtype=torch.float64)).numpy()
    for shift, back in ((-0.04, True), (0.0, False)):
        held = motion.palm_in_object.copy()
        held[:3, 3] -= held[:3, :3] @ palm[:3, :3].T @ np.array([0.0, shift, 0.0])  # the sensed centre moved by shift
        with executed(replace(motion, palm_in_object=held), cfg) as r:
            ex = r.execution
            touchdown, level = ex.phase("touchdown"), ex.phase("level")
            assert touchdown is not None and level is not None and touchdown.palm and level.palm
            turned = Rotation.from_quat(touchdown.palm.quat).inv() * Rotation.from_quat(level.palm.quat)
            assert r.outcome.place_success, r.outcome
            if back:  # 10° out at 6°/s, and back
                assert level.sim_s >= 2 * LEVEL_MAX_DEG / 6.0 and np.degrees(turned.magnitude()) < 0.5
            else:
                assert level.sim_s < LEVEL_MAX_DEG / 6.0 and np.degrees(turned.magnitude()) > 4.0
