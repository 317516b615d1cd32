"""Execution of a pick and place by physics (sim/execute.py, sim/timing.py) and its judgement (sim/outcome.py).

The motions are scripted here, without the planner: a top grasp of the quickstart scene's sugar box
(0.09 × 0.04 × 0.175 m at (0.45, −0.32)), IK by ``ArmKinematics.ik``, joint interpolation from home to the
pre-grasp, IK waypoints every 5 mm for the straight segments and every 2 cm along the transfer, and a placement
at the task's target (0.62, 0.42) on the other table. Physics decides every outcome: nothing is mocked.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation, Slerp

from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import PHASES as EXECUTION_PHASES
from jointpnp_cli.execution.execute import Adjust, StepHook, StepInfo, execute
from jointpnp_cli.execution.outcome import Outcome, judge, outside_distance, tilt_from
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.execution.timing import sample_segment, segment_duration
from jointpnp_cli.geometry import Pose
from jointpnp_cli.motion.trajectory import PickPlaceMotion, ReleaseMotion, Segment
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.robot.spec import load_robot
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, load_scene
from jointpnp_cli.sim.hand import HandState
from jointpnp_cli.sim.world import World

QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"
PICK_XY, BOX_TOP, BOX_HALF = (0.45, -0.32), 0.175, (0.045, 0.02, 0.0875)  # the sugar box, m
PLACE_XY = (0.62, 0.42)  # the quickstart task's target
GAP = 0.03  # m of palm above the box's top at the grasp
LIFT, OFFSET = 0.12, 0.10  # m: lift height; pre-grasp above the grasp and pre-place above the place
PHASES = [p for p in EXECUTION_PHASES if p not in ("to_home", "adjust")]  # no way back home, no adjusted release


@pytest.fixture(scope="module")
def cfg() -> Config:
    return Config()


# ----------------------------------------------------------------------------- scripted motions


def palm_down(xy: tuple[float, float], z: float, tilt_x: float = 0.0) -> np.ndarray:
    """(4, 4) palm pose straight down over ``xy`` at height ``z`` closing along world y, tilted ``tilt_x`` rad
    about world x."""
    rot = np.column_stack([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # x_p down, z_p along world y
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("x", tilt_x).as_matrix() @ rot
    pose[:3, 3] = [xy[0], xy[1], z]
    return pose


def raised(pose: np.ndarray, dz: float) -> np.ndarray:
    out = pose.copy()
    out[2, 3] += dz
    return out


def line(a: np.ndarray, b: np.ndarray, step: float) -> np.ndarray:
    """Palm poses (M, 4, 4) from ``a`` (excluded) to ``b`` about ``step`` m apart: linear and slerped."""
    n = max(1, int(np.ceil(np.linalg.norm(b[:3, 3] - a[:3, 3]) / step)))
    s = np.arange(1, n + 1) / n
    out = np.tile(np.eye(4), (n, 1, 1))
    out[:, :3, :3] = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([a[:3, :3], b[:3, :3]])))(s).as_matrix()
    out[:, :3, 3] = a[:3, 3] + s[:, None] * (b[:3, 3] - a[:3, 3])
    return out


def ik_path(kin: ArmKinematics, poses: np.ndarray, q0: np.ndarray, max_jump: float = 0.3) -> np.ndarray:
    """Joint waypoints (M, 7) for palm poses (M, 4, 4), each IK seeded by the previous solution."""
    out, q = [], torch.as_tensor(q0, dtype=torch.float64)
    for pose in poses:
        res = kin.ik(torch.as_tensor(pose[None]), q_seed=q[None], n_seeds=4)
        assert bool(res.success[0]), f"IK failed at {pose[:3, 3]}"
        q = res.q[0]
        out.append(q.numpy().copy())
    path = np.array(out)
    assert np.abs(np.diff(np.vstack([q0, path]), axis=0)).max() < max_jump, "IK jumped between waypoints"
    return path


def straight(name: str, kin: ArmKinematics, q0: np.ndarray, a: np.ndarray, b: np.ndarray) -> Segment:
    path = ik_path(kin, line(a, b, 0.005), q0)
    return Segment(name, np.vstack([q0, path]), True, float(np.linalg.norm(b[:3, 3] - a[:3, 3])))


def scripted_motion(
    kin: ArmKinematics, cfg: Config, place: np.ndarray, via: tuple[float, float] | None = None, gap: float = GAP
) -> PickPlaceMotion:
    """Top grasp of the box (the palm ``gap`` above its top), lift, transfer (through ``via`` at the lift height if
    given), place with the palm at ``place`` (4, 4), release, retract 0.10 m along palm −x."""
    home = np.asarray(cfg.robot.home, dtype=float)
    grasp = palm_down(PICK_XY, BOX_TOP + gap)
    q_pre = ik_path(kin, raised(grasp, OFFSET)[None], home, max_jump=np.pi)[0]
    to_pre = Segment("to_pregrasp", home + np.linspace(0, 1, 30)[:, None] * (q_pre - home))
    approach = straight("approach", kin, q_pre, raised(grasp, OFFSET), grasp)
    lift = straight("lift", kin, approach.end, grasp, raised(grasp, LIFT))
    stops = [raised(grasp, LIFT)]
    if via is not None:
        stops.append(raised(grasp, LIFT))
        stops[-1][:2, 3] = via
    stops.append(raised(place, OFFSET))
    poses = np.concatenate([line(a, b, 0.02) for a, b in itertools.pairwise(stops)])
    transfer = Segment("transfer", np.vstack([lift.end, ik_path(kin, poses, lift.end)]))
    descend = straight("descend", kin, transfer.end, raised(place, OFFSET), place)
    back = place.copy()
    back[:3, 3] -= OFFSET * place[:3, 0]
    retract = straight("retract", kin, descend.end, place, back)
    return PickPlaceMotion(0.0, to_pre, approach, lift, transfer, descend, retract)


@pytest.fixture(scope="module")
def quickstart(kin: ArmKinematics, cfg: Config) -> PickPlaceMotion:
    """The box placed at the target, upright, its bottom about 4 mm above the table when released."""
    return scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + GAP + 0.004))


@dataclass
class Run:
    world: World
    execution: Execution
    outcome: Outcome


def near_target(pose: np.ndarray) -> float:
    """A simple placement likelihood: exp(−distance to the target) of the object's x-y."""
    return float(np.exp(-np.linalg.norm(pose[:2, 3] - np.asarray(PLACE_XY))))


@contextmanager
def executed(
    motion: PickPlaceMotion, cfg: Config, scene: SceneSpec | None = None, hook: StepHook | None = None,
    adjust: Adjust | None = None,
) -> Iterator[Run]:  # fmt: skip
    """Build the scene (default: quickstart), execute ``motion`` on its pick object and judge it."""
    scene = scene or load_scene(QUICKSTART)
    world = World.build(scene, cfg)
    try:
        ex = execute(world, motion, cfg, "pick", hook=hook, adjust=adjust)
        yield Run(world, ex, judge(world, scene, "pick", None, ex, cfg, near_target))
    finally:
        world.close()


def with_can(on: str, xy: tuple[float, float]) -> SceneSpec:
    """Quickstart with a chips can (⌀0.075 × 0.25 m, 0.2 kg) standing on table ``on`` at ``xy``."""
    scene = load_scene(QUICKSTART)
    return replace(scene, objects=(*scene.objects, ObjectSpec("can", "ycb/chips_can", on, xy, 0.0, "clutter")))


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
        assert ex.phase("settle").finger_contacts == ()  # type: ignore[union-attr]  # released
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


@pytest.mark.sim
def test_a_box_put_down_tilted_falls_over(kin: ArmKinematics, cfg: Config) -> None:
    """Tilted 35° about world x (its 0.04 m axis is y: it tips past 13°), lowest edge 5 mm above the table."""
    theta = np.radians(35.0)
    box = np.eye(4)
    box[:3, :3] = Rotation.from_euler("x", theta).as_matrix()
    box[:3, 3] = [*PLACE_XY, BOX_HALF[1] * np.sin(theta) + BOX_HALF[2] * np.cos(theta) + 0.005]
    palm_in_box = palm_down((0.0, 0.0), BOX_HALF[2] + GAP)
    with executed(scripted_motion(kin, cfg, box @ palm_in_box), cfg) as r:
        out = r.outcome
        assert r.execution.completed and out.grasp_success and not out.place_success
        assert (out.failure_stage, out.failure_reason) == ("place", "fell_over")
        assert out.tilt_deg > 60.0 and out.placement_likelihood == 0.0


@pytest.mark.sim
def test_a_tall_box_between_two_neighbours_is_released_without_disturbing_it(kin: ArmKinematics, cfg: Config) -> None:
    """The sugar box (0.175 m tall, 0.04 m thin) held with the palm on its top (it does not turn in the hand) and set
    down between two chips cans 1.75 cm from its sides: the release (touchdown → relax → unload → ease → open →
    retract → settle) leaves it standing where it was put, never faster than 5 cm/s."""
    motion = scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + 0.004), gap=0.0)
    scene = load_scene(QUICKSTART)
    cans = tuple(
        ObjectSpec(f"can{k}", "ycb/chips_can", "place_table", (PLACE_XY[0] + dx, PLACE_XY[1]), 0.0, "clutter")
        for k, dx in enumerate((-0.10, 0.10))
    )
    scene = replace(scene, objects=(*(o for o in scene.objects if o.role == "pick"), *cans))
    with executed(motion, cfg, scene) as r:
        ex, out = r.execution, r.outcome
        assert out.place_success and out.knocked_over == (), out
        assert ex.release_peak_speed <= 0.05, [(p.name, p.pick_peak_speed) for p in ex.phases]
        assert ex.release_shift < 0.01 and out.tilt_deg < 5.0


@pytest.mark.sim
def test_the_squeeze_is_let_go_once_the_table_carries_the_box(kin: ArmKinematics, cfg: Config) -> None:
    """The sugar box held with the palm on its top, set down, its squeeze let go over 0.3 s
    (``execution.relax_ramp_s``): the touchdown goes on until the table carries the box's weight
    (``execution.touchdown_load`` 1) and the release is quiet. Let go at first contact (load 0, the default) the box
    still hangs in the fingers when the squeeze goes, and it is not (measured: 0.087 m/s, in the retract)."""
    motion = scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + 0.004), gap=0.0)
    for load, quiet in ((1.0, True), (0.0, False)):
        support: list[float] = []

        def hook(info: StepInfo, support: list[float] = support) -> None:
            if info.phase == "relax" and not support:
                body = info.world.body_ids["pick"]
                contacts = info.world.client.getContactPoints(bodyA=body)
                support.append(sum(c[9] for c in contacts if c[2] != info.world.robot_id))

        loaded = replace(cfg, execution=replace(cfg.execution, touchdown_load=load, relax_ramp_s=0.3, relax_s=0.0))
        with executed(motion, loaded, hook=hook) as r:
            weight = 9.81 * r.world.client.getDynamicsInfo(r.world.body_ids["pick"], -1)[0]
            assert r.outcome.place_success, r.outcome
            assert support[0] >= 0.8 * weight or not quiet, (load, support, weight)  # as the relax begins
            assert (r.execution.release_peak_speed <= 0.05) == quiet, [(p.name, p.pick_peak_speed) for p in
                                                                      r.execution.phases]  # fmt: skip


@pytest.mark.sim
def test_an_adjusted_release_replaces_the_descent_and_the_retract(
    quickstart: PickPlaceMotion, kin: ArmKinematics, cfg: Config
) -> None:
    """After the transfer the execution asks ``adjust`` (with the commanded q and the palm's poses at the close and
    now) for a new release; the one returned here moves the box 4 cm back along y before the descent: it runs as
    phase ``adjust``. Asked again at its end, a second one moves it 2 cm further; asked a third time and given None,
    the second release runs and the box is placed where it put it. Given None at once, the motion's own runs."""
    asked: list[tuple[np.ndarray, Pose, Pose]] = []
    start = quickstart.transfer.end
    first = release_to(kin, start, quickstart_place(kin, quickstart), -0.04)
    second = release_to(kin, first.adjust.end, kin.fk(torch.as_tensor(first.descend.end)).numpy(), -0.06)

    def ask(q: np.ndarray, palm_close: Pose, palm_now: Pose) -> ReleaseMotion | None:
        asked.append((q, palm_close, palm_now))
        return (first, second, None)[len(asked) - 1]

    with executed(quickstart, cfg, adjust=ask) as r:
        ex, out = r.execution, r.outcome
        names = [p.name for p in ex.phases]
        assert names[names.index("transfer") + 1 :][:3] == ["adjust", "adjust", "descend"], names
        assert ex.completed and out.place_success, out
        assert abs(out.object_pose[1, 3] - (PLACE_XY[1] - 0.06)) < 0.02  # where the last release put it
        (q, palm_close, palm_now), close = asked[0], ex.phase("close")
        assert len(asked) == 3 and np.array_equal(q, start) and close is not None and close.palm is not None
        np.testing.assert_array_equal(asked[1][0], first.adjust.end)
        np.testing.assert_allclose(palm_close.position, close.palm.position)
        np.testing.assert_allclose(palm_now.position, kin.fk(torch.as_tensor(start)).numpy()[:3, 3], atol=0.003)
    with executed(quickstart, cfg, adjust=lambda *_: None) as r:
        assert [p.name for p in r.execution.phases] == PHASES and r.outcome.place_success


def release_to(kin: ArmKinematics, start: np.ndarray, palm_from: np.ndarray, dy: float) -> ReleaseMotion:
    """A release from ``start`` (the palm at ``palm_from``'s pre-place) to the box placed ``dy`` m along y from
    the quickstart's place: an adjust at the pre-place height, the straight descent, the retract."""
    place = palm_down((PLACE_XY[0], PLACE_XY[1] + dy), BOX_TOP + GAP + 0.004)
    moved = ik_path(kin, line(raised(palm_from, OFFSET), raised(place, OFFSET), 0.01), start)
    adjust = Segment("adjust", np.vstack([start, moved]))
    descend = straight("descend", kin, adjust.end, raised(place, OFFSET), place)
    back = place.copy()
    back[:3, 3] -= OFFSET * place[:3, 0]
    return ReleaseMotion(adjust, descend, straight("retract", kin, descend.end, place, back))


def quickstart_place(kin: ArmKinematics, motion: PickPlaceMotion) -> np.ndarray:
    """The palm pose (4, 4) at the end of ``motion``'s descent."""
    return kin.fk(torch.as_tensor(motion.descend.end)).numpy()
