"""Torch FK / Jacobian / IK of the arm against PyBullet, finite differences and round trips."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pybullet
import pytest
import torch
from pybullet_utils.bullet_client import BulletClient
from scipy.spatial.transform import Rotation

from jointpnp_cli.robot import iiwa7_reflex as robot
from jointpnp_cli.robot.kinematics import ArmKinematics, pose_error, rotation_log

F64 = torch.float64


@pytest.fixture(scope="module")
def sim() -> Iterator[tuple[BulletClient, int, dict[str, int]]]:
    """Own DIRECT client with the arm loaded; link name → PyBullet link index."""
    c = BulletClient(connection_mode=pybullet.DIRECT)
    body = c.loadURDF(str(robot.ARM_URDF), useFixedBase=True, flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
    links = {c.getJointInfo(body, j)[12].decode(): j for j in range(c.getNumJoints(body))}
    yield c, body, links
    c.disconnect()


def _set_arm(c: BulletClient, body: int, q: np.ndarray) -> None:
    for j, name in enumerate(robot.ARM_JOINTS):
        assert c.getJointInfo(body, j)[1].decode() == name
        c.resetJointState(body, j, float(q[j]))


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(Rotation.from_matrix(a.T @ b).as_rotvec()))


def test_zero_pose(kin: ArmKinematics) -> None:
    q = torch.zeros(1, 7, dtype=F64)
    flange, palm = kin.fk_flange(q)[0], kin.fk(q)[0]
    assert flange[:3, 3].tolist() == pytest.approx([0, 0, 1.266], abs=1e-7)
    assert flange[:3, :3] == pytest.approx(torch.eye(3, dtype=F64), abs=1e-7)
    assert palm[:3, 3].tolist() == pytest.approx([0.015, 0, 1.266 + 0.140], abs=1e-7)
    assert palm[:3, 0].tolist() == pytest.approx([0, 0, 1], abs=1e-6)  # approach points up
    assert palm[:3, 2].tolist() == pytest.approx([1, 0, 0], abs=1e-6)  # thumb → fingers along flange x
    assert palm[:3, 1].tolist() == pytest.approx([0, -1, 0], abs=1e-6)


def test_home_points_palm_down(kin: ArmKinematics) -> None:
    palm = kin.fk(torch.tensor(kin.spec.home, dtype=F64))
    assert palm[2, 0] < -0.9 and 0.3 < palm[0, 3] < 0.8 and palm[2, 3] > 0.05


@pytest.mark.sim
def test_fk_matches_pybullet(kin: ArmKinematics, sim: tuple[BulletClient, int, dict[str, int]]) -> None:
    c, body, links = sim
    q = kin.random_q(24, torch.Generator().manual_seed(3))
    frames = kin.fk_links(q)
    names = [*robot.ARM_LINKS[1:], robot.FLANGE_LINK, "hand_adapter", "shell", robot.PALM_LINK]
    worst_pos, worst_rot = 0.0, 0.0
    for b in range(q.shape[0]):
        _set_arm(c, body, q[b].numpy())
        for name in names:
            pos, quat = c.getLinkState(body, links[name], computeForwardKinematics=True)[4:6]
            T = frames[name][b].numpy()
            worst_pos = max(worst_pos, float(np.linalg.norm(T[:3, 3] - pos)))
            worst_rot = max(worst_rot, _angle(T[:3, :3], Rotation.from_quat(quat).as_matrix()))
    assert worst_pos < 1e-5 and worst_rot < 1e-5
    # fk is the fused palm-only product (other rounding than the per-frame chain): equal to 1e-12
    assert torch.allclose(kin.fk(q), frames[robot.PALM_LINK], rtol=0, atol=1e-12)
    assert torch.equal(kin.fk_flange(q), frames["flange"])


def test_batch_shapes_and_autograd(kin: ArmKinematics) -> None:
    q = kin.random_q(6, torch.Generator().manual_seed(0)).reshape(2, 3, 7).requires_grad_(True)
    assert kin.fk(q).shape == (2, 3, 4, 4) and kin.jacobian(q).shape == (2, 3, 6, 7)
    kin.fk(q)[..., 0, 3].sum().backward()  # d(palm x)/dq = row 0 of the Jacobian
    assert q.grad is not None
    assert q.grad == pytest.approx(kin.jacobian(q.detach())[..., 0, :], abs=1e-10)


def test_jacobian_matches_finite_differences(kin: ArmKinematics) -> None:
    q = kin.random_q(8, torch.Generator().manual_seed(1))
    jac, h = kin.jacobian(q), 1e-6
    for k in range(7):
        dq = torch.zeros(7, dtype=F64)
        dq[k] = h
        plus, minus = kin.fk(q + dq), kin.fk(q - dq)
        lin = (plus[:, :3, 3] - minus[:, :3, 3]) / (2 * h)
        ang = rotation_log(plus[:, :3, :3] @ minus[:, :3, :3].transpose(-1, -2)) / (2 * h)
        assert jac[:, :3, k] == pytest.approx(lin, abs=1e-6)
        assert jac[:, 3:, k] == pytest.approx(ang, abs=1e-6)


@pytest.mark.sim
def test_jacobian_matches_pybullet(kin: ArmKinematics, sim: tuple[BulletClient, int, dict[str, int]]) -> None:
    c, body, links = sim
    q = kin.random_q(6, torch.Generator().manual_seed(2))
    jac = kin.jacobian(q).numpy()
    n_dof = sum(c.getJointInfo(body, j)[2] != pybullet.JOINT_FIXED for j in range(c.getNumJoints(body)))
    for b in range(q.shape[0]):
        _set_arm(c, body, q[b].numpy())
        full = [*q[b].tolist(), *([0.0] * (n_dof - 7))]
        lin, ang = c.calculateJacobian(body, links[robot.PALM_LINK], [0, 0, 0], full, [0.0] * n_dof, [0.0] * n_dof)
        assert np.asarray(lin)[:, :7] == pytest.approx(jac[b, :3], abs=1e-6)
        assert np.asarray(ang)[:, :7] == pytest.approx(jac[b, 3:], abs=1e-6)


def test_rotation_log_matches_scipy_also_near_pi() -> None:
    rots = Rotation.random(200, random_state=0)
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    extra = Rotation.from_rotvec(np.outer([0.0, 1e-9, 1.0, math.pi - 1e-7, math.pi], axis))
    for r in (rots, extra):
        got = rotation_log(torch.tensor(r.as_matrix()))
        assert got.numpy() == pytest.approx(r.as_rotvec(), abs=1e-6)


def test_ik_round_trip(kin: ArmKinematics) -> None:
    q_true = kin.random_q(64, torch.Generator().manual_seed(7))
    target = kin.fk(q_true)
    res = kin.ik(target, n_seeds=8, generator=torch.Generator().manual_seed(0))
    assert res.success.float().mean() >= 0.95
    assert bool((res.q >= kin.lower).all() and (res.q <= kin.upper).all())
    err = pose_error(target, kin.fk(res.q))
    ok = res.success
    assert bool((err[ok, :3].norm(dim=-1) <= 1e-3).all() and (err[ok, 3:].norm(dim=-1) <= math.radians(1)).all())
    assert res.pos_err == pytest.approx(err[:, :3].norm(dim=-1), abs=1e-12)


def test_ik_unreachable_and_deterministic(kin: ArmKinematics) -> None:
    far = torch.eye(4, dtype=F64).repeat(3, 1, 1)
    far[:, 0, 3] = 2.0
    res = kin.ik(far, n_seeds=4, max_iters=30, generator=torch.Generator().manual_seed(0))
    assert not bool(res.success.any()) and bool((res.pos_err > 0.5).all())
    target = kin.fk(kin.random_q(5, torch.Generator().manual_seed(4)))
    a = kin.ik(target, generator=torch.Generator().manual_seed(9))
    b = kin.ik(target, generator=torch.Generator().manual_seed(9))
    assert torch.equal(a.q, b.q) and torch.equal(a.success, b.success)


def test_ik_prefers_seed(kin: ArmKinematics) -> None:
    """With the previous solution as ``q_seed``, IK stays on that branch (redundant arm)."""
    q_true = kin.random_q(16, torch.Generator().manual_seed(5), margin=0.3)
    target = kin.fk(q_true)
    near = q_true + 0.05 * torch.randn(q_true.shape, generator=torch.Generator().manual_seed(6), dtype=F64)
    res = kin.ik(target, q_seed=near, generator=torch.Generator().manual_seed(0))
    assert bool(res.success.all())
    assert float((res.q - q_true).norm(dim=-1).max()) < 0.2


def test_turned_about_base_is_the_same_posture_facing_the_other_point(kin: ArmKinematics) -> None:
    """The iiwa's first joint turns the arm about the base's vertical: the palm of the turned q is the palm of q
    turned by the azimuth change, taken the other way round when that stays within the limits, else clipped."""
    assert kin.base_turns
    q = kin.random_q(32, torch.Generator().manual_seed(3), margin=0.1)
    palm = kin.fk(q)
    turn = torch.linspace(-3.0, 3.0, 32, dtype=F64)
    c, s = torch.cos(turn), torch.sin(turn)
    to_xy = torch.stack([c * palm[:, 0, 3] - s * palm[:, 1, 3], s * palm[:, 0, 3] + c * palm[:, 1, 3]], -1)
    turned = kin.turned_about_base(q, palm[:, :2, 3], to_xy)
    assert bool((turned >= kin.lower).all() and (turned <= kin.upper).all())
    assert torch.equal(turned[:, 1:], q[:, 1:])
    rz = torch.zeros(32, 4, 4, dtype=F64)
    rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1], rz[:, 2, 2], rz[:, 3, 3] = c, -s, s, c, 1.0, 1.0
    exact = torch.remainder(turned[:, 0] - q[:, 0] - turn + math.pi, 2 * math.pi) - math.pi  # 0: the same pose
    same = exact.abs() < 1e-12
    assert bool(same.sum() >= 28 and ((turned[~same, 0] == kin.lower[0]) | (turned[~same, 0] == kin.upper[0])).all())
    assert bool((turned[:, 0] - q[:, 0]).abs().max() > math.pi)  # some turned the other way round, within limits
    assert torch.allclose(kin.fk(turned[same]), (rz @ palm)[same], atol=1e-9)


def test_float32_instance() -> None:
    kin32 = ArmKinematics(dtype=torch.float32)
    q = torch.zeros(2, 7, dtype=torch.float32)
    assert kin32.fk(q).dtype == torch.float32
    assert float(kin32.fk_flange(q)[0, 2, 3]) == pytest.approx(1.266, abs=1e-6)
