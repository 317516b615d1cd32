"""Execution of a pick and place by physics (execution/execute.py, execution/timing.py) and its judgement
(execution/outcome.py), on the scripted motions of ``execution_scripted``: the carry, the drop, the miss, the sweep
through clutter. Physics decides every outcome: nothing is mocked.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from execution_scripted import (
    BOX_TOP,
    GAP,
    LIFT,
    OFFSET,
    PHASES,
    PICK_XY,
    PLACE_XY,
    executed,
    ik_path,
    near_target,
    palm_down,
    raised,
    scripted_motion,
    straight,
    with_can,
)
from scipy.spatial.transform import Rotation

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import StepInfo
from jointpnp_cli.execution.outcome import judge, outside_distance, tilt_from
from jointpnp_cli.execution.timing import sample_segment, segment_duration
from jointpnp_cli.geometry import Pose
from jointpnp_cli.motion.trajectory import PickPlaceMotion, Segment
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.robot.spec import load_robot
from jointpnp_cli.sim.hand import HandState

# ----------------------------------------------------------------------------- no physics


def test_segment_timing_free_and_straight(cfg: Config) -> None:
    ex, dt, limits = cfg.execution, 1 / 240, load_robot().velocity
    q = np.zeros((3, 7))
    q[1, 0], q[2, 0], q[2, 3] = 0.4, 0.8, 0.2
    free = Segment("free", q)
    assert segment_duration(free, ex) == pytest.approx(1.875 * 0.8 / ex.joint_speed)  # min-jerk peak at the limit
    targets, vel = sample_segment(free, ex, dt, limits)
    assert len(targets) == int(np.ceil(segment_duration(free, ex) / dt))
    np.testing.assert_allclose(targets[-1], q[-1], atol=1e-12)
    assert np.abs(vel).max() <= ex.joint_speed * 1.01 and np.all(vel[-1] == 0.0)
    assert segment_duration(Segment("line", q, straight=True, length_m=0.1), ex) == pytest.approx(0.1 / 0.05)
    assert sample_segment(Segment("still", q[:1]), ex, dt, limits)[0].shape == (0, 7)
    fast = Segment("fast", q, straight=True, length_m=0.001)  # 0.8 rad in 0.05 s: slowed to the URDF limits
    assert np.abs(sample_segment(fast, ex, dt, limits)[1]).max(axis=0)[0] <= np.radians(98) * 1.001


def test_tilt_and_region_distance() -> None:
    upright, lying = np.array([0.0, 0.0, 0.0, 1.0]), Rotation.from_euler("x", np.pi / 2).as_quat()
    assert tilt_from(Pose(np.zeros(3), upright), Pose(np.zeros(3), lying)) == pytest.approx(90.0)
    assert tilt_from(Pose(np.zeros(3), lying), Pose(np.ones(3), lying)) == pytest.approx(0.0, abs=1e-6)
    spun = Rotation.from_euler("z", 2.0).as_quat()  # a yaw is no tilt
    assert tilt_from(Pose(np.zeros(3), upright), Pose(np.zeros(3), spun)) == pytest.approx(0.0, abs=1e-6)
    bounds = (0.0, 1.0, 0.0, 0.5)
    assert outside_distance(np.array([0.5, 0.25]), bounds) == pytest.approx(-0.25)
    assert outside_distance(np.array([1.3, 0.9]), bounds) == pytest.approx(0.5)


# ----------------------------------------------------------------------------- physics


@pytest.mark.sim
def test_pick_and_place_of_a_box_succeeds(quickstart: PickPlaceMotion, cfg: Config) -> None:
    held: dict[str, list[bool]] = {}
    iterations: dict[str, set[int]] = {}
    speed_at_start: dict[str, float] = {}

    def holds(info: StepInfo) -> None:  # the hook sees every 8th step
        pick = info.world.body_ids["pick"]
        held.setdefault(info.phase, []).append(info.hand.holds(pick))
        speed_at_start.setdefault(info.phase, max(map(abs, sum(info.world.client.getBaseVelocity(pick), ()))))
        solver = info.world.client.getPhysicsEngineParameters()["numSolverIterations"]
        iterations.setdefault(info.phase, set()).add(solver)

    with executed(quickstart, cfg, hook=holds) as r:
        ex, out = r.execution, r.outcome
        assert ex.completed and [p.name for p in ex.phases] == PHASES and not ex.exploded
        assert out.grasp_success and out.place_success, out
        assert (out.failure_stage, out.failure_reason, out.knocked_over) == ("", "", ())
        assert out.lifted_m > 0.10 and out.tilt_deg < 5.0 and abs(out.surface_gap_m) < 0.005
        # the box shifts in the hand while the fingers close and open (friction only): a few cm, not more
        assert np.linalg.norm(out.object_pose[:2, 3] - PLACE_XY) < 0.05
        assert (
            out.placement_likelihood == pytest.approx(near_target(out.object_pose)) and out.placement_likelihood > 0.9
        )
        transfer = ex.phase("transfer")
        assert transfer is not None and len(transfer.finger_contacts) >= 2  # held by friction at the pre-place
        settle = ex.phase("settle")
        assert settle is not None and settle.finger_contacts == ()  # released
        assert ex.tracking_max < 0.02 and max(p.palm_error_m for p in ex.phases) < 0.002
        assert ex.sim_s == pytest.approx(sum(p.sim_s for p in ex.phases)) and ex.wall_s > 0
        assert all(held["transfer"]) and not any(held["to_pregrasp"]) and not any(held["settle"])
        # the box is asleep when the hand comes (sim.physics.sleeping: exactly still), and the hand wakes it
        assert cfg.sim.physics.sleeping and speed_at_start["approach"] == 0.0 < speed_at_start["lift"]
        assert len(held["transfer"]) == pytest.approx(transfer.sim_s * 240 / 8, abs=2)
        # the empty hand's way to the pre-grasp: faster and with fewer solver iterations, the rest as configured
        free, physics = cfg.execution.free_joint_speed, cfg.sim.physics
        to_pregrasp = ex.phase("to_pregrasp")
        assert to_pregrasp is not None and free > cfg.execution.joint_speed
        assert to_pregrasp.sim_s == pytest.approx(
            segment_duration(quickstart.to_pregrasp, cfg.execution, free), abs=0.01
        )
        assert iterations.pop("to_pregrasp") == {physics.free_solver_iterations} != {physics.solver_iterations}
        assert set().union(*iterations.values()) == {physics.solver_iterations}
        # the same physical result judged against a region that excludes it
        far = replace(r.world.scene.task, bounds=(0.9, 1.1, 0.5, 0.75))
        outside = judge(r.world, r.world.scene, "pick", None, ex, cfg.outcome, near_target, task=far)
        assert outside.grasp_success and not outside.place_success
        assert (outside.failure_stage, outside.failure_reason) == ("place", "outside_region")
        assert outside.placement_likelihood == 0.0 and outside.region_distance_m > 0.2


@pytest.mark.sim
def test_opening_the_hand_in_transfer_is_a_drop(quickstart: PickPlaceMotion, cfg: Config) -> None:
    opened: list[HandState] = []

    def open_in_transfer(info: StepInfo) -> None:
        if info.phase == "transfer" and info.hand.state().closed:
            info.hand.open()
            opened.append(info.hand.state())

    with executed(quickstart, cfg, hook=open_in_transfer) as r:
        ex, out = r.execution, r.outcome
        assert len(opened) == 1
        assert (ex.stopped_in, ex.stop_reason) == ("transfer", "object_lost")
        assert [p.name for p in ex.phases] == [*PHASES[:6], "settle"]
        assert not out.grasp_success and not out.place_success and out.placement_likelihood == 0.0
        assert (out.failure_stage, out.failure_reason) == ("transfer", "dropped_in_transfer")


@pytest.mark.sim
def test_a_grasp_that_misses_stops_in_the_lift(kin: ArmKinematics, cfg: Config) -> None:
    """The whole motion raised 0.15 m: the closing fingers pass over the box."""
    with executed(scripted_motion_raised(kin, cfg, 0.15), cfg) as r:
        ex, out = r.execution, r.outcome
        assert (ex.stopped_in, ex.stop_reason) == ("lift", "object_lost")
        assert (out.failure_stage, out.failure_reason) == ("close", "grasp_failed")
        assert not out.grasp_success and out.knocked_over == () and out.lifted_m < 0.01


def scripted_motion_raised(kin: ArmKinematics, cfg: Config, dz: float) -> PickPlaceMotion:
    """Pre-grasp, approach and lift of the scripted top grasp, all ``dz`` higher (the rest unused)."""
    home = np.asarray(cfg.robot.home, dtype=float)
    grasp = palm_down(PICK_XY, BOX_TOP + GAP + dz)
    q_pre = ik_path(kin, raised(grasp, OFFSET)[None], home, max_jump=np.pi)[0]
    to_pre = Segment("to_pregrasp", home + np.linspace(0, 1, 30)[:, None] * (q_pre - home))
    approach = straight("approach", kin, q_pre, raised(grasp, OFFSET), grasp)
    lift = straight("lift", kin, approach.end, grasp, raised(grasp, LIFT))
    still = Segment("still", lift.end[None])
    return PickPlaceMotion(0.0, to_pre, approach, lift, still, still, still)


@pytest.mark.parametrize(
    ("on", "xy", "via", "grasp_ok", "stage"),
    [
        ("place_table", (0.57, 0.30), None, True, "place"),
        ("pick_table", (0.56, -0.32), (0.62, -0.32), False, "transfer"),
    ],
    ids=["place_table", "pick_table_clutter"],
)
@pytest.mark.parametrize("sleeping", [False, True], ids=["awake", "sleeping"])
@pytest.mark.sim
def test_sweeping_the_box_through_a_can_knocks_it_over(
    kin: ArmKinematics, cfg: Config, on: str, xy: tuple[float, float], via: tuple[float, float] | None,
    grasp_ok: bool, stage: str, sleeping: bool,
) -> None:  # fmt: skip
    """A chips can in the transfer path is hit by the carried box; on the pick table (picking from clutter) that
    fails the grasp, on the place table the placement — also when resting objects may sleep (the can has rested
    for seconds when it is hit: it is asleep then, and the contact wakes it)."""
    cfg = replace(cfg, sim=replace(cfg.sim, physics=replace(cfg.sim.physics, sleeping=sleeping)))
    motion = scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + GAP + 0.004), via)
    with executed(motion, cfg, with_can(on, xy)) as r:
        out = r.outcome
        assert r.execution.completed and "can" in out.knocked_over
        assert out.grasp_success == grasp_ok and not out.place_success
        assert (out.failure_stage, out.failure_reason) == (stage, "knocked_over_clutter")
