"""The second robot as data: the Franka Panda of PyBullet's data folder, its derived URDFs and kinematics."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pybullet
import pytest
import torch
from pybullet_utils.bullet_client import BulletClient
from scipy.spatial.transform import Rotation

from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.robot.spec import RobotSpec, link_frames, load_robot, root_inertial_origin

F64 = torch.float64


@pytest.fixture(scope="module")
def panda() -> RobotSpec:
    return load_robot("panda")


@pytest.fixture(scope="module")
def kin(panda: RobotSpec) -> ArmKinematics:
    return ArmKinematics(panda)


@pytest.fixture(scope="module")
def sim(panda: RobotSpec) -> Iterator[tuple[BulletClient, int, dict[str, int]]]:
    c = BulletClient(connection_mode=pybullet.DIRECT)
    body = c.loadURDF(str(panda.urdf), useFixedBase=True, flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
    links = {c.getJointInfo(body, j)[12].decode(): j for j in range(c.getNumJoints(body))}
    yield c, body, links
    c.disconnect()


def test_spec_reads_the_panda_urdf(panda: RobotSpec) -> None:
    assert panda.n_arm == 7 and panda.hand.n_preshape == 0 and panda.n_x == 14
    assert panda.upper[3] == 0.0 and panda.lower[3] == pytest.approx(-3.1416) and panda.effort[6] == 12.0
    assert [(j.lower, j.upper, j.effort) for j in panda.hand.closing] == [(0.0, 0.04, 20.0)] * 2
    assert panda.hand.fingers == (("panda_leftfinger",), ("panda_rightfinger",))
    assert {"panda_hand", "palm"} <= set(panda.hand.links)


def test_palm_frame_follows_the_convention(panda: RobotSpec) -> None:
    """Palm +x is the hand's approach (panda_hand z), +z the fingers' closing axis (panda_hand y), on the palm face."""
    frames = link_frames(panda.urdf)
    hand_to_palm = np.linalg.inv(frames["panda_hand"]) @ frames["palm"]
    assert hand_to_palm[:3, 0] == pytest.approx([0, 0, 1], abs=1e-12)
    assert hand_to_palm[:3, 2] == pytest.approx([0, 1, 0], abs=1e-12)
    assert hand_to_palm[:3, 3] == pytest.approx([0, 0, 0.066], abs=1e-12)


def test_derived_urdfs_are_complete(panda: RobotSpec) -> None:
    for path in (panda.urdf, panda.hand_urdf):
        meshes = [m.get("filename", "") for m in ET.parse(path).getroot().iter("mesh")]
        assert meshes and all(Path(m).is_absolute() and Path(m).is_file() for m in meshes)
    hand = ET.parse(panda.hand_urdf).getroot()
    assert {str(link.get("name")) for link in hand.iter("link")} == {"panda_link8", *panda.hand.links}
    # the massless flange carries the hand's mass (a PyBullet base of mass 0 would be static)
    assert float(hand.find("link/inertial/mass").get("value")) == pytest.approx(0.81)  # type: ignore[union-attr]
    assert root_inertial_origin(panda.hand_urdf)[2] == pytest.approx(0.04)


def test_home_points_the_palm_down(kin: ArmKinematics) -> None:
    palm = kin.fk(torch.tensor(kin.spec.home, dtype=F64))
    assert palm[2, 0] < -0.95 and 0.3 < palm[0, 3] < 0.7 and palm[2, 3] > 0.2


@pytest.mark.sim
def test_fk_and_jacobian_match_pybullet(kin: ArmKinematics, sim: tuple[BulletClient, int, dict[str, int]]) -> None:
    c, body, links = sim
    q = kin.random_q(24, torch.Generator().manual_seed(4))
    frames, jac = kin.fk_links(q), kin.jacobian(q).numpy()
    movable = [j for j in range(c.getNumJoints(body)) if c.getJointInfo(body, j)[2] != pybullet.JOINT_FIXED]
    worst_pos, worst_rot = 0.0, 0.0
    for b in range(q.shape[0]):
        full = [*q[b].tolist(), 0.04, 0.04]
        for j, v in zip(movable, full, strict=True):
            c.resetJointState(body, j, v)
        for name in (*kin.spec.arm_links, kin.spec.flange_link, "panda_hand", "palm"):
            pos, quat = c.getLinkState(body, links[name], computeForwardKinematics=True)[4:6]
            T = frames[name][b].numpy()
            worst_pos = max(worst_pos, float(np.linalg.norm(T[:3, 3] - pos)))
            worst_rot = max(worst_rot, float(np.linalg.norm((Rotation.from_matrix(T[:3, :3]).inv()
                                                              * Rotation.from_quat(quat)).as_rotvec())))  # fmt: skip
        zeros = [0.0] * len(full)
        lin, ang = c.calculateJacobian(body, links["palm"], [0, 0, 0], full, zeros, zeros)
        assert np.asarray(lin)[:, :7] == pytest.approx(jac[b, :3], abs=1e-6)
        assert np.asarray(ang)[:, :7] == pytest.approx(jac[b, 3:], abs=1e-6)
    assert worst_pos < 1e-5 and worst_rot < 1e-5
    assert torch.allclose(kin.fk(q), frames["palm"], rtol=0, atol=1e-12)


@pytest.mark.sim
def test_a_scripted_panda_grasp_holds_through_lift_and_transfer(panda: RobotSpec) -> None:
    """The floating Panda hand closes its prismatic fingers on the sugar box (force-limited, friction only), lifts
    it and swings it 1.5 rad about the base axis in 3 s (a fast transfer); the box stays held and upright."""
    from jointpnp_cli.sim.hand import FloatingHand, min_jerk
    from tests.sim.test_hand import grasp_and_lift, one_object_world, top_palm

    world = one_object_world("ycb/sugar_box")
    try:
        hand = FloatingHand(world.client, world.cfg.sim.physics, robot=panda)
        body, top = world.body_ids["object"], world.client.getAABB(world.body_ids["object"])[1][2]
        palm = top_palm(top, gap=0.015, closing_axis=(0, 1, 0))  # across the box's 4 cm side
        hand.reset_palm(palm)
        assert Rotation.from_quat(hand.palm_pose().quat).as_matrix()[:, 2] == pytest.approx([0, 1, 0], abs=1e-6)
        assert grasp_and_lift(world, hand, palm) > 0.12
        width = hand.controller.joint_positions()["proximal"]
        assert width == pytest.approx([0.02, 0.02], abs=0.002)  # stopped by the box's faces, not the target
        before = Rotation.from_quat(world.object_pose("object").quat)
        start, n = hand.target_palm(), hand.seconds(3.0)
        turns = Rotation.from_euler("z", 1.5 * min_jerk(np.arange(1, n + 1) / n)[:, None])
        hand.follow(turns.apply(start.position), (turns * Rotation.from_quat(start.quat)).as_quat())
        hand.step(hand.seconds(0.5))
        after = Rotation.from_quat(world.object_pose("object").quat)
        in_hand = (turns[-1] * before).inv() * after
        assert hand.controller.holds(body) and world.object_pose("object").position[2] > 0.2
        assert np.degrees(in_hand.magnitude()) < 5.0
    finally:
        world.close()


@pytest.mark.sim
def test_hand_geometry_from_the_collision_shapes(panda: RobotSpec) -> None:
    """The planner's Panda hand: palm points on the hand body's hull, the open fingers, a wrist sphere around
    link 7; every palm point is within a few mm of PyBullet's collision shapes."""
    from jointpnp_cli.robot.hand_model import robot_hand_geometry

    geom = robot_hand_geometry(panda, 0.03, 0.04, 0.02, dtype=F64)
    assert geom.n_fingers == 2 and torch.all(geom.axes == 0)  # parallel gripper: nothing moves with a preshape
    fingers = geom.rest.reshape(-1, 3)
    # the open fingers: pads at ±0.04 m, backs at ±0.066 m along palm z (a sweep to the closed fingers would lie
    # inside every grasped object)
    assert fingers[:, 2].abs().max() == pytest.approx(0.066, abs=0.003)
    assert fingers[:, 2].abs().min() == pytest.approx(0.04, abs=0.003)
    assert geom.palm[:, 0].max() <= 1e-4 and fingers[:, 0].max() == pytest.approx(0.046, abs=0.003)
    c = BulletClient(connection_mode=pybullet.DIRECT)  # not stepped: nothing moves
    try:
        body = c.loadURDF(str(panda.hand_urdf), [0, 0, 1], flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        links = {c.getJointInfo(body, j)[12].decode(): j for j in range(c.getNumJoints(body))}
        pos, quat = c.getLinkState(body, links["palm"], computeForwardKinematics=True)[4:6]
        rot = Rotation.from_quat(quat).as_matrix()
        probe = c.createMultiBody(
            0.1, c.createCollisionShape(pybullet.GEOM_SPHERE, radius=1e-3), basePosition=[0, 0, 3]
        )
        gaps = []
        for p in geom.palm.numpy():
            c.resetBasePositionAndOrientation(probe, (rot @ p + np.asarray(pos)).tolist(), [0, 0, 0, 1])
            gaps.append(min((x[8] for x in c.getClosestPoints(body, probe, 0.05)), default=1.0))
        assert max(abs(g) for g in gaps) < 0.004  # on the hull (the probe's radius and Bullet's margin aside)
    finally:
        c.disconnect()
    assert geom.sphere_radii.min() > 0.05 and geom.wrist_span[1] == pytest.approx(0.85, abs=0.05)


def test_hand_points_reach_the_corners_of_the_hand_body(panda: RobotSpec) -> None:
    """A table or a wall is nearest the hand body at a corner of its hull: in every direction the collision points
    reach within 5 mm of the body's farthest mesh vertex (face samples alone fell 2 cm short at 3.5 cm spacing)."""
    import trimesh

    from jointpnp_cli.robot.collision_points import link_collision_points

    node = next(n for n in ET.parse(panda.urdf).getroot().iter("link") if n.get("name") == "panda_hand")
    mesh = node.find("collision/geometry/mesh")
    assert mesh is not None and node.find("collision/origin") is None
    vertices = np.asarray(trimesh.load(mesh.get("filename"), force="mesh").vertices)
    points = link_collision_points(panda.urdf, "panda_hand", 0.035)
    d = np.random.default_rng(1).normal(size=(500, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    gap = (vertices @ d.T).max(0) - (points @ d.T).max(0)
    assert gap.min() > -1e-9 and gap.max() < 0.005


def test_the_reflex_keeps_its_own_hand_model() -> None:
    from jointpnp_cli.robot.hand_geometry import make_hand_geometry
    from jointpnp_cli.robot.hand_model import robot_hand_geometry

    ours, reflex = robot_hand_geometry(load_robot(), 0.03, 0.04, 0.02), make_hand_geometry(0.03, 0.04, 0.02)
    assert torch.equal(ours.palm, reflex.palm) and torch.equal(ours.rest, reflex.rest)
    assert ours.shoulder == (0.0, 0.0, 0.34) and ours.wrist_span == (0.4, 0.8)


def test_the_planning_problem_of_a_hand_without_preshape(panda: RobotSpec, kin: ArmKinematics) -> None:
    """The Panda's decision vector is [q_place (7) | q_grasp (7)]: bounds are the joint limits alone, the place
    stage takes the grasp without a preshape, and every constraint's gradient matches finite differences."""
    from planning_synthetic import DIMS, make_scene, make_scorer, object_pose, planning_config

    from jointpnp_cli.planning.problem import PickPlaceProblem, Stage
    from jointpnp_cli.robot.hand_model import robot_hand_geometry

    hand = robot_hand_geometry(panda, 0.04, 0.05, 0.03, dtype=F64)
    cfg = planning_config(w_grasp=0.0)  # the grasp model of a 6-D hand is trained separately
    prob = PickPlaceProblem(make_scene(), make_scorer(), kin, hand, cfg)
    lo, hi = prob.bounds
    assert len(lo) == len(hi) == panda.n_x == 14
    top = torch.eye(4, dtype=F64)  # palm straight down onto the object's top, closing across its width
    top[:3, :3] = torch.stack([torch.tensor([0.0, 0.0, -1.0]), torch.tensor([-1.0, 0.0, 0.0]),
                               torch.tensor([0.0, 1.0, 0.0])], dim=1).to(F64)  # fmt: skip
    top[:3, 3] = object_pose()[:3, 3] + torch.tensor([0.0, 0.0, DIMS[2] / 2 + 0.01], dtype=F64)
    ik = kin.ik(top[None], n_seeds=16)
    assert bool(ik.success[0])
    q_grasp = ik.q[0]
    x = torch.stack([torch.cat([torch.tensor([0.75, 0.3, 0.0, -1.8, 0.1, 2.0, 0.5], dtype=F64), q_grasp])])
    st = prob.state(x)
    assert torch.equal(st.preshape, torch.zeros(1, dtype=F64))
    assert st.hand.shape[1] == hand.n_points + len(hand.sphere_radii)
    for name, term in prob.constraint_terms(x.clone()).items():
        xg = x.clone().requires_grad_(True)
        assert torch.autograd.gradcheck(lambda v, n=name: prob.constraint_terms(v.clone())[n], (xg,), eps=1e-6,
                                        atol=1e-6, rtol=1e-4), name  # fmt: skip
        assert term.shape[0] == 1
    place = PickPlaceProblem(make_scene(), make_scorer(), kin, hand, cfg, Stage.PLACE,
                             fixed_grasp=(q_grasp.numpy(), 0.0))  # fmt: skip
    assert place.full(x[0, :7].numpy()).shape == (14,)
    assert place.constraint_terms(x[:, :7].clone())["place_hand"].shape == prob.constraint_terms(x)["place_hand"].shape
