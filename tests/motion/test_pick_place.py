"""The whole pick-and-place motion (``plan_pick_place``) for a real plan of the quickstart scene with the shipped
grasp model: segments join up and repeat with the seed; a home in collision and a plan without a solution are
typed failures."""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import invert_transform, levelled, tilt_from_level
from jointpnp_cli.motion.checker import MotionChecker
from jointpnp_cli.motion.pick_place import MotionFailure, plan_pick_place, plan_release, release_landings
from jointpnp_cli.motion.straight import palm_ik
from jointpnp_cli.motion.trajectory import PickPlaceMotion, ReleaseMotion
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.robot.kinematics import arm_kinematics
from jointpnp_cli.robot.spec import robot_spec
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.trial.plan_only import plan_scene

pytestmark = pytest.mark.sim
QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"


@pytest.fixture(scope="module")
def quickstart():
    """The quickstart scene planned by the joint method (shipped grasp model), and its observation."""
    cfg = compose([])
    scene = load_scene(QUICKSTART)
    plan, world = plan_scene(scene, "joint", cfg)
    try:
        obs = sense(world, cfg, np.random.default_rng(cfg.seed))  # the same views the planner saw
    finally:
        world.close()
    assert plan.feasible, f"the quickstart plan is not feasible ({plan.status}: {plan.reason})"
    return scene, cfg, plan, obs


@pytest.fixture(scope="module")
def tried(quickstart):
    """Every candidate of the quickstart plan with its motion (or failure), best first."""
    scene, cfg, best, obs = quickstart
    return [(c, plan_pick_place(c, scene, obs, cfg.robot.home, cfg, seed=0)) for c in best.candidates()]


def first_motion(tried):
    first = next((k for k, (_, m) in enumerate(tried) if isinstance(m, PickPlaceMotion)), None)
    assert first is not None, [m for _, m in tried]
    return first, *tried[first]


def test_plan_pick_place_on_quickstart_joins_up(quickstart, tried) -> None:
    """The first of the plan's feasible candidates (best first, as a trial tries them) with a whole motion: its
    segments join up, end at the planned configurations, and the same query plans the same motion again."""
    scene, cfg, _, obs = quickstart
    first, plan, motion = first_motion(tried)
    assert isinstance(motion, PickPlaceMotion)
    assert all(isinstance(m, MotionFailure) and m.reason for _, m in tried[:first])  # typed, named failures before
    segments = motion.segments()
    assert [s.name for s in segments] == ["to_pregrasp", "approach", "lift", "transfer", "descend", "retract"]
    np.testing.assert_array_equal(segments[0].start, cfg.robot.home)
    for a, b in itertools.pairwise(segments):
        np.testing.assert_array_equal(a.end, b.start, err_msg=f"{a.name} → {b.name}")
    np.testing.assert_array_equal(motion.approach.end, plan.q_grasp)
    np.testing.assert_array_equal(motion.descend.end, plan.q_place)
    assert [s.straight for s in segments] == [False, True, True, False, True, True]
    assert set(motion.times) >= {"checker", "to_pregrasp", "approach", "lift", "transfer", "descend", "total"}
    again = plan_pick_place(plan, scene, obs, cfg.robot.home, cfg, seed=0)
    assert isinstance(again, PickPlaceMotion)
    assert all(np.array_equal(a.q, b.q) for a, b in zip(segments, again.segments(), strict=True))


def test_plan_pick_place_names_a_home_in_collision(quickstart) -> None:
    scene, cfg, plan, obs = quickstart
    q_home = np.array([-0.69, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0])  # the arm swung toward the pick table and down into it
    failure = plan_pick_place(plan, scene, obs, q_home, cfg, seed=0)
    assert isinstance(failure, MotionFailure)
    assert (failure.stage, failure.reason) == ("to_pregrasp", "start_in_collision")


def test_plan_pick_place_without_a_solution_is_a_typed_failure(quickstart) -> None:
    scene, cfg, plan, obs = quickstart
    failure = plan_pick_place(replace(plan, q_place=None, status="infeasible"), scene, obs, cfg.robot.home, cfg)
    assert isinstance(failure, MotionFailure) and failure.reason == "no_plan"


def test_plan_release_puts_an_object_turned_in_the_hand_where_the_plan_put_it(quickstart, tried) -> None:
    """The release re-planned for the box sensed turned 8° about the palm's x axis and 4 mm lower in the hand: the
    palm at the end of the new descent holds it at the plan's ``object_place``; ``adjust`` starts where the transfer
    ended and joins the descent, the retract starts at the new place; with ``motion.release_level`` the box lands
    level (the plan's placement tilts it within the solver's tolerance). For the grasp as planned, without
    levelling (the default), the place configuration is the plan's own."""
    scene, cfg, _, obs = quickstart
    _, plan, motion = first_motion(tried)
    kin = arm_kinematics(robot_spec(cfg.robot))
    c, s = np.cos(np.radians(8.0)), np.sin(np.radians(8.0))
    slip = np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])  # about the palm's x, in its frame
    slip[:3, 3] = [0.0, 0.0, -0.004]
    turned = np.asarray(plan.palm_in_object) @ slip  # the palm's pose in the object frame, as sensed
    level = replace(cfg, motion=replace(cfg.motion, release_level=True))
    release = plan_release(plan, scene, obs, motion.transfer.end, turned, level, seed=0)
    assert isinstance(release, ReleaseMotion), release
    palm = kin.fk(torch.as_tensor(release.descend.end)).numpy()
    landed = palm @ invert_transform(turned)
    assert tilt_from_level(plan.object_place[:3, :3]) > 0.1  # the plan's placement is tilted, the release's level
    np.testing.assert_allclose(release.landing, levelled(plan.object_place), atol=1e-12)
    np.testing.assert_allclose(landed[:3, 3], plan.object_place[:3, 3], atol=2e-4)
    np.testing.assert_allclose(landed[:3, :3], release.landing[:3, :3], atol=2e-3)
    assert tilt_from_level(landed[:3, :3]) < 0.1
    np.testing.assert_array_equal(release.adjust.start, motion.transfer.end)
    np.testing.assert_array_equal(release.adjust.end, release.descend.start)
    np.testing.assert_array_equal(release.retract.start, release.descend.end)
    assert [release.descend.straight, release.retract.straight, release.adjust.straight] == [True, True, False]
    same = plan_release(plan, scene, obs, motion.transfer.end, np.asarray(plan.palm_in_object), cfg, seed=0)
    assert isinstance(same, ReleaseMotion)
    np.testing.assert_array_equal(same.descend.end, plan.q_place)


def test_plan_release_at_the_reach_edge_lands_the_object_nearer_the_base(quickstart, tried) -> None:
    """The quickstart's placement moved outward until the plan's own palm there is just out of reach (IK from the
    last reachable configuration, 1 mm steps): the release lands the object ``shift`` nearer the robot's base,
    upright as planned, within ``motion.release_reach``; with no reach allowed it is a ``no_ik_preplace`` failure."""
    scene, cfg, _, obs = quickstart
    _, plan, motion = first_motion(tried)
    held, place = np.asarray(plan.palm_in_object), np.asarray(plan.object_place)
    outward = place[:3, 3] * np.array([1.0, 1.0, 0.0]) / np.linalg.norm(place[:2, 3])
    objects = {name: cloud.points for name, cloud in obs.objects.items()}
    with MotionChecker.from_observation(scene.tables, objects, obs.pick, plan.object_pick, float(plan.preshape),
                                        cfg.motion.margin, robot_spec(cfg.robot)) as ch:  # fmt: skip
        q, d = np.asarray(plan.q_place, dtype=float), 0.0
        while d < 0.5:
            palm = moved(place, (d + 0.001) * outward) @ held
            nxt = palm_ik(ch, q, palm[:3, 3], palm[:3, :3])
            if nxt is None:
                break
            q, d = nxt, d + 0.001
    assert d < 0.5, "the quickstart's placement moved 0.5 m outward is still in reach"
    edge = replace(plan, object_place=moved(place, (d + 0.001) * outward), q_place=q)
    release = plan_release(edge, scene, obs, motion.transfer.end, held, cfg, seed=0)
    assert isinstance(release, ReleaseMotion), release
    assert 0.0 < release.shift <= cfg.motion.release_reach
    landed = robot_fk(cfg, release.descend.end) @ invert_transform(held)
    np.testing.assert_allclose(landed, moved(edge.object_place, -release.shift * outward), atol=2e-4)
    strict = replace(cfg, motion=replace(cfg.motion, release_reach=0.0))
    failure = plan_release(edge, scene, obs, motion.transfer.end, held, strict, seed=0)
    assert isinstance(failure, MotionFailure) and failure.reason == "no_ik_preplace"


def moved(pose: np.ndarray, by: np.ndarray) -> np.ndarray:
    out = pose.copy()
    out[:3, 3] += by
    return out


def robot_fk(cfg, q: np.ndarray) -> np.ndarray:
    return arm_kinematics(robot_spec(cfg.robot)).fk(torch.as_tensor(q)).numpy()


def test_release_landings_keep_the_plans_palm_heading_then_move_toward_the_base() -> None:
    """A grasp turned 20° in the hand about the upright object's vertical: the landings are the plan's place, then
    the place turned so that the palm there has the plan's orientation exactly, then both moved toward the base
    (the world origin) in ``RELEASE_REACH_STEP``s up to the reach."""
    place = pose_z(0.3, (0.6, 0.4, 0.75))
    planned = pose_z(0.0, (0.0, 0.0, 0.1)) @ np.array([[0.0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]])
    sensed = pose_z(np.radians(20.0), (0.0, 0.0, 0.0)) @ planned
    plan = SimpleNamespace(object_place=place, palm_in_object=planned)
    landings = list(release_landings(plan, sensed, 0.01))
    assert [s for s, _ in landings] == pytest.approx([0.0, 0.0, 0.005, 0.005, 0.01, 0.01])
    np.testing.assert_array_equal(landings[0][1], place)
    np.testing.assert_allclose((landings[1][1] @ sensed)[:3, :3], (place @ planned)[:3, :3], atol=1e-12)
    np.testing.assert_allclose(landings[1][1][:3, 3], place[:3, 3], atol=1e-12)
    inward = -place[:3, 3] * np.array([1.0, 1.0, 0.0]) / np.linalg.norm(place[:2, 3])
    for shift, landing in landings[2:]:
        np.testing.assert_allclose(landing[:3, 3], place[:3, 3] + shift * inward, atol=1e-12)
    assert len(list(release_landings(plan, planned, 0.01))) == 3  # no turn in the hand: no turned landings


def test_release_landings_stand_a_tilted_placement_level_first() -> None:
    """A placement tilted 2°: the landings are tried stood level first (the same origin, its z vertical, the least
    turn) at every shift toward the base, then as planned; with ``level`` off, as planned only; a level placement
    has no extra landings."""
    tilted = pose_z(0.3, (0.6, 0.4, 0.75)) @ axis_turn((1.0, 0.0, 0.0), 2.0)
    planned = np.array([[0.0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0.1], [0, 0, 0, 1]])
    plan = SimpleNamespace(object_place=tilted, palm_in_object=planned)
    landings = list(release_landings(plan, planned, 0.005))
    assert [s for s, _ in landings] == pytest.approx([0.0, 0.005, 0.0, 0.005])
    level, as_planned = landings[0][1], landings[2][1]
    np.testing.assert_array_equal(as_planned, tilted)
    assert tilt_from_level(level[:3, :3]) == pytest.approx(0.0, abs=1e-5)
    np.testing.assert_allclose(level[:3, 3], tilted[:3, 3], atol=1e-12)
    np.testing.assert_allclose(level[:3, :3], pose_z(0.3, (0.0, 0.0, 0.0))[:3, :3], atol=1e-12)  # the 2° undone
    assert tilt_from_level(landings[1][1][:3, :3]) == pytest.approx(0.0, abs=1e-5)
    assert tilt_from_level(landings[3][1][:3, :3]) == pytest.approx(2.0, abs=1e-9)
    assert [s for s, _ in release_landings(plan, planned, 0.005, level=False)] == pytest.approx([0.0, 0.005])
    upright = SimpleNamespace(object_place=pose_z(0.3, (0.6, 0.4, 0.75)), palm_in_object=planned)
    assert len(list(release_landings(upright, planned, 0.005))) == 2


def test_levelled_stands_a_body_on_the_face_nearest_down_by_the_least_turn() -> None:
    """On its side and tilted 3° about a horizontal axis: its x axis, nearest the vertical, becomes vertical; the
    turn that does it is 3° (the least), about a horizontal axis; the origin stays."""
    side = pose_z(0.7, (0.1, -0.2, 0.3)) @ axis_turn((0.0, 1.0, 0.0), 90.0)
    tipped = axis_turn((np.cos(0.2), np.sin(0.2), 0.0), 3.0) @ side
    assert tilt_from_level(tipped[:3, :3]) == pytest.approx(3.0, abs=1e-9)
    out = levelled(tipped)
    assert tilt_from_level(out[:3, :3]) == pytest.approx(0.0, abs=1e-5)
    assert abs(out[2, 0]) == pytest.approx(1.0, abs=1e-12)
    turn = Rotation.from_matrix(out[:3, :3] @ tipped[:3, :3].T).as_rotvec()
    assert np.degrees(np.linalg.norm(turn)) == pytest.approx(3.0, abs=1e-9)
    assert turn[2] == pytest.approx(0.0, abs=1e-12)  # about a horizontal axis
    np.testing.assert_array_equal(out[:3, 3], tipped[:3, 3])
    np.testing.assert_allclose(levelled(side), side, atol=1e-12)


def axis_turn(axis: tuple[float, float, float], deg: float) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = Rotation.from_rotvec(np.radians(deg) * np.asarray(axis) / np.linalg.norm(axis)).as_matrix()
    return out


def pose_z(yaw: float, xyz: tuple[float, float, float]) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    out = np.eye(4)
    out[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    out[:3, 3] = xyz
    return out
