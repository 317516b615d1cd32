"""Hand actuation in PyBullet (sim/hand.py): the floating hand holds by friction, drops when opened, slips
when it should, and reports its finger contacts."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose
from jointpnp_cli.robot.iiwa7_reflex import DISTAL_LINKS, PROXIMAL_LINKS
from jointpnp_cli.robot.spec import load_robot
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TargetSpec, TaskSpec
from jointpnp_cli.sim.hand import FloatingHand, min_jerk, straight_line
from jointpnp_cli.sim.world import World

pytestmark = pytest.mark.sim
TABLE = TableSpec("pick_table", (0.55, -0.45), (0.6, 0.5))
XY = (0.55, -0.45)


def one_object_world(model: str, physics: PhysicsConfig | None = None) -> World:
    cfg = Config()
    if physics is not None:
        cfg = replace(cfg, sim=replace(cfg.sim, physics=physics))
    spec = ObjectSpec("object", model, TABLE.name, XY, 0.0, "pick")
    task = TaskSpec("target", TABLE.name, target=TargetSpec((0.0, 0.0)))
    return World.build(SceneSpec("hand_test", "test", 0, (TABLE,), (spec,), task), cfg, robot=False)


def top_palm(top_z: float, gap: float = 0.03, closing_axis: tuple[float, float, float] = (0, 1, 0)) -> Pose:
    """Palm straight down over the table point XY, ``gap`` above ``top_z``, closing along ``closing_axis``."""
    x_p, z_p = np.array([0.0, 0.0, -1.0]), np.asarray(closing_axis, dtype=float)
    rot = np.column_stack([x_p, np.cross(z_p, x_p), z_p])
    return Pose(np.array([XY[0], XY[1], top_z + gap]), Rotation.from_matrix(rot).as_quat())


def grasp_and_lift(world: World, hand: FloatingHand, palm: Pose, preshape: float = 0.0) -> float:
    """Approach 0.10 m, close 1 s, lift 0.15 m; returns the object's rise (m)."""
    body = world.body_ids["object"]
    z0 = world.object_pose("object").position[2]
    hand.reset_palm(Pose(palm.position + [0.0, 0.0, 0.10], palm.quat), preshape)
    hand.move_linear(palm, 0.5)
    hand.controller.close()
    hand.step(hand.seconds(1.0))
    assert len(hand.controller.finger_contacts(body)) >= 2
    hand.move_linear(Pose(palm.position + [0.0, 0.0, 0.15], palm.quat), 0.75)
    return float(world.object_pose("object").position[2] - z0)


def shake(hand: FloatingHand) -> None:
    """±15 mm along world x then z at 2 Hz, then 0.25 s still."""
    start = hand.target_palm()
    n = hand.seconds(0.5)
    wave = 0.015 * np.sin(2 * np.pi * np.arange(1, n + 1) / n)
    for axis in (0, 2):
        offsets = np.zeros((n, 3))
        offsets[:, axis] = wave
        hand.follow(start.position + offsets, np.tile(start.quat, (n, 1)))
    hand.step(hand.seconds(0.25))


@pytest.fixture
def sugar() -> Iterator[tuple[World, FloatingHand]]:
    world = one_object_world("ycb/sugar_box")
    yield world, FloatingHand(world.client, world.cfg.sim.physics)
    world.close()


def test_min_jerk_profile_and_straight_line() -> None:
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(min_jerk(s)[[0, 5, 10]], [0.0, 0.5, 1.0], atol=1e-12)
    assert np.all(np.diff(min_jerk(s)) >= 0)
    a = Pose(np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]))
    b = Pose(np.array([0.1, 0.0, 0.0]), Rotation.from_euler("z", 0.5).as_quat())
    pos, quat = straight_line(a, b, 0.5, 1 / 240)
    assert pos.shape == (120, 3) and quat.shape == (120, 4)
    np.testing.assert_allclose(pos[-1], b.position, atol=1e-12)
    np.testing.assert_allclose(np.abs(quat[-1] @ b.quat), 1.0, atol=1e-9)


def test_palm_goes_where_it_is_sent(sugar: tuple[World, FloatingHand]) -> None:
    """The COM-offset pitfall: teleport and constraint target both place the *palm* frame."""
    _, hand = sugar
    goal = top_palm(0.4, gap=0.0, closing_axis=(1, 0, 0))
    hand.reset_palm(goal, 0.3)
    np.testing.assert_allclose(hand.palm_pose().position, goal.position, atol=1e-6)
    hand.step(hand.seconds(0.5))  # gravity on the hand, held by the constraint
    assert np.linalg.norm(hand.palm_pose().position - goal.position) < 1e-3
    moved = Pose(goal.position + [0.05, -0.03, 0.02], goal.quat)
    hand.move_linear(moved, 0.5)
    hand.step(10)
    assert np.linalg.norm(hand.palm_pose().position - moved.position) < 1e-3
    assert abs(hand.controller.joint_positions()["preshape"] - 0.3).max() < 0.02


def test_top_grasp_of_sugar_box_holds_through_lift_and_shake(sugar: tuple[World, FloatingHand]) -> None:
    world, hand = sugar
    top = world.client.getAABB(world.body_ids["object"])[1][2]
    assert grasp_and_lift(world, hand, top_palm(top)) > 0.12
    shake(hand)
    contacts = hand.controller.finger_contacts(world.body_ids["object"])
    assert world.object_pose("object").position[2] - 0.0875 > 0.12
    assert len(contacts) >= 2 and set(contacts) <= set(PROXIMAL_LINKS + DISTAL_LINKS)


def test_finger_contacts_reported_for_all_three_fingers(sugar: tuple[World, FloatingHand]) -> None:
    world, hand = sugar
    body = world.body_ids["object"]
    top = world.client.getAABB(body)[1][2]
    hand.reset_palm(top_palm(top), 0.0)
    hand.step(2)
    assert hand.controller.finger_contacts(body) == ()
    hand.controller.close()
    hand.step(hand.seconds(1.0))
    touching = {name[-1] for name in hand.controller.finger_contacts(body)}  # finger numbers 1, 2, 3
    assert touching == {"1", "2", "3"}
    assert hand.controller.joint_positions()["proximal"].max() < 1.95  # stopped by the box, not the target


def test_opening_mid_air_drops_the_object(sugar: tuple[World, FloatingHand]) -> None:
    world, hand = sugar
    top = world.client.getAABB(world.body_ids["object"])[1][2]
    assert grasp_and_lift(world, hand, top_palm(top)) > 0.12
    hand.controller.open()
    hand.step(hand.seconds(1.0))
    assert world.object_pose("object").position[2] < 0.0875 + 0.01
    assert hand.controller.finger_contacts(world.body_ids["object"]) == ()


@pytest.mark.parametrize(("friction", "holds"), [(1.5, True), (0.3, False)])
def test_coffee_can_holds_with_v4_friction_and_slips_with_mu_0_3(friction: float, holds: bool) -> None:
    """The same tripod top grasp of the 0.4 kg, 0.10 m coffee can: effective μ 2.25 holds, 0.09 slips."""
    physics = replace(PhysicsConfig(), hand_friction=friction, object_friction=friction)
    world = one_object_world("ycb/coffee_can", physics)
    try:
        hand = FloatingHand(world.client, world.cfg.sim.physics)
        top = world.client.getAABB(world.body_ids["object"])[1][2]
        rise = grasp_and_lift(world, hand, top_palm(top), preshape=np.pi / 3)
        assert (rise > 0.12) == holds
    finally:
        world.close()


def test_box_wider_than_the_span_is_not_held() -> None:
    """The cracker box across its 0.16 m side: the fingers cannot wrap it (the hand spans about 0.10 m)."""
    world = one_object_world("ycb/cracker_box")
    try:
        hand = FloatingHand(world.client, world.cfg.sim.physics)
        body = world.body_ids["object"]
        top = world.client.getAABB(body)[1][2]
        palm = top_palm(top, closing_axis=(1, 0, 0))
        hand.reset_palm(Pose(palm.position + [0.0, 0.0, 0.10], palm.quat), 0.0)
        hand.move_linear(palm, 0.5)
        hand.controller.close()
        hand.step(hand.seconds(1.0))
        hand.move_linear(Pose(palm.position + [0.0, 0.0, 0.15], palm.quat), 0.75)
        assert world.object_pose("object").position[2] - 0.105 < 0.05
    finally:
        world.close()


@pytest.mark.parametrize(("stop_force", "held"), [(5.0, True), (0.0, False)])
def test_a_distal_pressed_past_its_stop_is_held_there(stop_force: float, held: bool) -> None:
    """The sugar box's top grasp presses the distals outward: with ``passive_stop_force`` 5 N·m they stay within
    3.5° of their URDF limits [0, π/3] through the close and the lift; with Bullet's joint limit alone (0, the
    default) they fold about 21° past 0 (measured) and stay there."""
    world = one_object_world("ycb/sugar_box")
    try:
        spec = load_robot()
        hand = FloatingHand(world.client, world.cfg.sim.physics,
                            settings=replace(spec.hand.control, passive_stop_force=stop_force))  # fmt: skip
        angles: list[np.ndarray] = []
        pre_step = hand.controller.pre_step

        def recorded() -> None:
            pre_step()
            angles.append(hand.controller.joint_positions()["distal"])

        hand.controller.pre_step = recorded  # type: ignore[method-assign]
        top = world.client.getAABB(world.body_ids["object"])[1][2]
        assert grasp_and_lift(world, hand, top_palm(top)) > 0.12
        distal = np.array(angles)
        assert distal.shape[0] > 400
        within = distal.min() > -0.06 and distal.max() < np.pi / 3 + 0.06
        assert within == held, (distal.min(), distal.max())
    finally:
        world.close()
