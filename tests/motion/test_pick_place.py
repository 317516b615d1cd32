"""The whole pick-and-place motion (``plan_pick_place``) for a real plan of the quickstart scene with the shipped
grasp model: segments join up and repeat with the seed; a home in collision and a plan without a solution are
typed failures."""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import invert_transform
from jointpnp_cli.motion.pick_place import MotionFailure, plan_pick_place, plan_release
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
    ended and joins the descent, the retract starts at the new place. For the grasp as planned, the place
    configuration is the plan's own."""
    scene, cfg, _, obs = quickstart
    _, plan, motion = first_motion(tried)
    kin = arm_kinematics(robot_spec(cfg.robot))
    c, s = np.cos(np.radians(8.0)), np.sin(np.radians(8.0))
    slip = np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])  # about the palm's x, in its frame
    slip[:3, 3] = [0.0, 0.0, -0.004]
    turned = np.asarray(plan.palm_in_object) @ slip  # the palm's pose in the object frame, as sensed
    release = plan_release(plan, scene, obs, motion.transfer.end, turned, cfg, seed=0)
    assert isinstance(release, ReleaseMotion), release
    palm = kin.fk(torch.as_tensor(release.descend.end)).numpy()
    landed = palm @ invert_transform(turned)
    np.testing.assert_allclose(landed[:3, 3], plan.object_place[:3, 3], atol=2e-4)
    np.testing.assert_allclose(landed[:3, :3], plan.object_place[:3, :3], atol=2e-3)
    np.testing.assert_array_equal(release.adjust.start, motion.transfer.end)
    np.testing.assert_array_equal(release.adjust.end, release.descend.start)
    np.testing.assert_array_equal(release.retract.start, release.descend.end)
    assert [release.descend.straight, release.retract.straight, release.adjust.straight] == [True, True, False]
    same = plan_release(plan, scene, obs, motion.transfer.end, np.asarray(plan.palm_in_object), cfg, seed=0)
    assert isinstance(same, ReleaseMotion)
    np.testing.assert_array_equal(same.descend.end, plan.q_place)
