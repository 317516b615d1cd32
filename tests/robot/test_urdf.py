"""Robot description: constants, the generated URDFs (committed = generated), and how PyBullet loads them."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pybullet
import pytest
from pybullet_utils.bullet_client import BulletClient

from jointpnp_cli.config.robots import robot_config
from jointpnp_cli.robot import iiwa7_reflex as robot
from jointpnp_cli.robot import urdf

FLAGS = pybullet.URDF_USE_INERTIA_FROM_FILE


@pytest.fixture(scope="module")
def client() -> Iterator[BulletClient]:
    c = BulletClient(connection_mode=pybullet.DIRECT)
    yield c
    c.disconnect()


def _load(c: BulletClient, arm: bool) -> tuple[int, dict[str, int], dict[str, int]]:
    """Body id, joint name → index and link name → index (index -1: the base link)."""
    path, fixed = (robot.ARM_URDF, True) if arm else (robot.HAND_URDF, False)
    body = c.loadURDF(str(path), useFixedBase=fixed, flags=FLAGS)
    joints, links = {}, {c.getBodyInfo(body)[0].decode(): -1}
    for j in range(c.getNumJoints(body)):
        info = c.getJointInfo(body, j)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    return body, joints, links


def _rot(c: BulletClient, body: int, link: int) -> np.ndarray:
    quat = c.getLinkState(body, link, computeForwardKinematics=True)[5]
    return np.asarray(c.getMatrixFromQuaternion(quat)).reshape(3, 3)


def test_committed_urdfs_equal_generated() -> None:
    assert robot.ARM_URDF.read_text() == urdf.arm_urdf(), "run `python -m jointpnp_cli.robot.urdf`"
    assert robot.HAND_URDF.read_text() == urdf.hand_urdf(), "run `python -m jointpnp_cli.robot.urdf`"


def test_arm_constants() -> None:
    assert len(robot.ARM_JOINTS) == 7 and robot.ARM_JOINTS[0] == "iiwa_joint_1"
    assert robot.ARM_UPPER[3] == pytest.approx(math.radians(120)) and robot.ARM_LOWER[6] == -robot.ARM_UPPER[6]
    assert robot.ARM_VELOCITY_LIMITS[0] == pytest.approx(math.radians(98))
    z = (*robot.ARM_JOINT_Z, robot.FLANGE_Z)
    assert (z[1], z[3] - z[1], z[5] - z[3], z[7] - z[5]) == pytest.approx((0.34, 0.40, 0.40, 0.126))
    assert all(lo <= h <= hi for lo, h, hi in zip(robot.ARM_LOWER, robot_config().home, robot.ARM_UPPER, strict=True))


def test_hand_constants() -> None:
    assert math.isclose(robot.SHELL_IN_FLANGE_Z, 0.065)
    assert math.isclose(robot.SHELL_IN_FLANGE_Z + robot.PALM_SURFACE_Z, 0.140)
    assert urdf.box_inertia(12.0, (1, 2, 3)) == pytest.approx((13.0, 10.0, 5.0))
    assert urdf.cylinder_inertia(12.0, 1.0, 2.0) == pytest.approx((7.0, 7.0, 6.0))


@pytest.mark.sim
def test_arm_loads_with_names_limits_and_masses(client: BulletClient) -> None:
    body, joints, links = _load(client, arm=True)
    for name, lo, hi in zip(robot.ARM_JOINTS, robot.ARM_LOWER, robot.ARM_UPPER, strict=True):
        info = client.getJointInfo(body, joints[name])
        assert info[2] == pybullet.JOINT_REVOLUTE and info[8:10] == pytest.approx((lo, hi), abs=1e-9)
    for name in robot.PRESHAPE_JOINTS:
        assert client.getJointInfo(body, joints[name])[8:10] == pytest.approx((0.0, math.pi / 2), abs=1e-9)
    for name in robot.PROXIMAL_JOINTS + robot.DISTAL_JOINTS:
        hi = math.pi if name.startswith("proximal") else math.pi / 3
        assert client.getJointInfo(body, joints[name])[8:10] == pytest.approx((0.0, hi), abs=1e-9)
    masses = [client.getDynamicsInfo(body, links[n])[0] for n in robot.ARM_LINKS[1:]]
    assert masses == pytest.approx(robot.ARM_LINK_MASSES)
    hand_mass = sum(client.getDynamicsInfo(body, links[n])[0] for n in robot.HAND_LINKS)
    assert hand_mass == pytest.approx(0.9, abs=0.01)
    assert client.getDynamicsInfo(body, links["shell"])[2] == pytest.approx(urdf.box_inertia(0.6, robot.SHELL_SIZE))


@pytest.mark.sim
def test_floating_hand_loads(client: BulletClient) -> None:
    body, joints, links = _load(client, arm=False)
    assert links[robot.ADAPTER_LINK] == -1, "the hand's root link is the adapter"
    assert set(joints) >= set(robot.PRESHAPE_JOINTS + robot.PROXIMAL_JOINTS + robot.DISTAL_JOINTS)
    mass = sum(client.getDynamicsInfo(body, links[n])[0] for n in robot.HAND_LINKS)
    assert mass == pytest.approx(0.9, abs=0.01)
    # PyBullet's base frame is the adapter's inertial frame (the pitfall the grasp sim must handle)
    assert client.getDynamicsInfo(body, -1)[3] == pytest.approx(robot.ADAPTER_COM)


def test_finger_links_carry_friction_pads(client: BulletClient) -> None:
    body, _, links = _load(client, arm=False)
    for name in robot.PROXIMAL_LINKS + robot.DISTAL_LINKS:
        info = client.getDynamicsInfo(body, links[name])
        assert info[1] == pytest.approx(robot.PAD_CONTACT["lateral_friction"]), name
        assert info[7] == pytest.approx(robot.PAD_CONTACT["spinning_friction"]), name
    assert client.getDynamicsInfo(body, links["shell"])[1] == pytest.approx(0.5), "the shell has default friction"


@pytest.mark.sim
def test_hand_geometry_at_zero(client: BulletClient) -> None:
    """At q = 0 the shell's top (the palm surface) is 0.140 m beyond the flange; fingers as specified."""
    body, _, links = _load(client, arm=True)
    lo, hi = client.getAABB(body, links["shell"])
    assert hi[2] == pytest.approx(robot.FLANGE_Z + 0.140, abs=2e-3)  # AABBs carry a small margin
    assert lo[2] == pytest.approx(robot.FLANGE_Z + 0.050, abs=2e-3)
    x_of = {n: _rot(client, body, links[n])[:, 0] for n in robot.PROXIMAL_LINKS}
    assert x_of["proximal_link_1"] == pytest.approx([1, 0, 0], abs=1e-6)  # power: parallel, away from thumb
    assert x_of["proximal_link_2"] == pytest.approx([1, 0, 0], abs=1e-6)
    assert x_of["proximal_link_3"] == pytest.approx([-1, 0, 0], abs=1e-6)  # the thumb points -x


@pytest.mark.sim
def test_preshape_and_curl_directions(client: BulletClient) -> None:
    """Preshape π/2 turns fingers 1, 2 outward along ±y (facing each other); proximal curls toward +z."""
    body, joints, links = _load(client, arm=True)
    for name in robot.PRESHAPE_JOINTS:
        client.resetJointState(body, joints[name], math.pi / 2)
    f1, f2 = (_rot(client, body, links[n])[:, 0] for n in robot.PROXIMAL_LINKS[:2])
    assert f1 == pytest.approx([0, 1, 0], abs=1e-6) and f2 == pytest.approx([0, -1, 0], abs=1e-6)
    assert client.getLinkState(body, links["proximal_link_1"])[4][1] > 0  # finger 1 sits on +y
    for name in robot.PROXIMAL_JOINTS:
        client.resetJointState(body, joints[name], math.pi / 2)
    for name in robot.PROXIMAL_LINKS:
        assert _rot(client, body, links[name])[:, 0] == pytest.approx([0, 0, 1], abs=1e-6)
