"""Hand collision geometry: shapes, frames, preshape motion (against the URDF) and derivatives."""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb
import pytest
import torch

from jointpnp_cli.robot import iiwa7_reflex as robot
from jointpnp_cli.robot.hand_geometry import (
    FINGER_LENGTH,
    OBJECT,
    PALM,
    SPHERE,
    THUMB,
    default_hand_geometry,
    finger_points,
    finger_points_and_derivative,
    grasp_cloud,
    grasp_points,
    hand_labels,
    hand_points,
    make_hand_geometry,
)

F64 = torch.float64


def _rz(yaw: float) -> torch.Tensor:
    c, s = math.cos(yaw), math.sin(yaw)
    return torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], dtype=F64)


def test_palm_points_lie_on_the_shell_box_behind_the_palm_surface() -> None:
    geom = default_hand_geometry(dtype=F64)
    lo, hi = geom.palm.min(0).values, geom.palm.max(0).values
    # shell 0.138 (shell x = palm z) × 0.106 (y) × 0.09 (shell z = palm x), palm surface at palm x = 0
    assert torch.allclose(hi - lo, torch.tensor([0.09, 0.106, 0.138], dtype=F64), atol=1e-9)
    assert float(hi[0]) == pytest.approx(0.0, abs=1e-9)
    assert 40 <= geom.n_palm <= 200
    front = geom.palm[geom.palm[:, 0].abs() < 1e-9]
    assert len(front) >= 30  # the palm face is sampled densely (≤ 2 cm)


def test_wrist_spheres_sit_on_the_flange_axis_behind_the_palm() -> None:
    geom = default_hand_geometry(dtype=F64)
    c, r = geom.sphere_centres, geom.sphere_radii
    flange_back = robot.SHELL_IN_FLANGE_Z + robot.PALM_SURFACE_Z  # 0.14 m from the palm surface
    assert float(c[0, 0]) == pytest.approx(-flange_back)
    assert torch.all(c[1:, 0] < c[:-1, 0])  # ordered backwards along −palm x
    assert torch.allclose(c[:, 1], torch.zeros(3, dtype=F64), atol=1e-12)
    assert torch.all((r >= 0.06) & (r <= 0.10))


def test_fingers_open_with_preshape_and_the_thumb_stays() -> None:
    geom = default_hand_geometry(dtype=F64)
    p0 = finger_points(0.0, geom).view(3, -1, 3)
    p1 = finger_points(math.pi / 2, geom).view(3, -1, 3)
    # power (0): fingers 1, 2 parallel, their fans in planes y = ∓0.026 reaching toward +z (finger pair side)
    assert torch.allclose(p0[0, :, 1], torch.full_like(p0[0, :, 1], -0.026), atol=1e-9)
    assert torch.allclose(p0[1, :, 1], torch.full_like(p0[1, :, 1], 0.026), atol=1e-9)
    assert float(p0[0, :, 2].max()) > 0.15 and float(p0[2, :, 2].min()) < -0.15
    # pinch (π/2): the pair turned to point along ∓y (facing each other when curled), z constant
    assert float(p1[0, :, 1].min()) < -0.14 and float(p1[1, :, 1].max()) > 0.14
    assert float(p1[0, :, 2].std()) < 1e-9
    assert torch.equal(p0[2], p1[2])
    # mirror symmetry of the pair
    mirror = torch.tensor([1.0, -1.0, 1.0], dtype=F64)
    assert torch.allclose(p1[0] * mirror, p1[1], atol=1e-12)
    # all finger points in front of (or at) the axles, never behind the palm
    assert float(p0[..., 0].min()) >= 0.0 and float(p0[..., 0].max()) <= FINGER_LENGTH + 0.01


def test_preshape_rotates_fingers_rigidly_about_the_swivel() -> None:
    geom = default_hand_geometry(dtype=F64)
    for phi in (0.3, 1.1):
        rel0 = finger_points(0.0, geom).view(3, -1, 3)[:2] - geom.pivots[:2, None]
        rel = finger_points(phi, geom).view(3, -1, 3)[:2] - geom.pivots[:2, None]
        # swivel axes are palm ±x; finger 1 turns by +φ about its axis, finger 2 by −φ about palm x
        for k in range(2):
            axis_sign = float(geom.axes[k, 0])
            rotation = torch.eye(3, dtype=F64)
            rotation[1:, 1:] = _rz(axis_sign * phi)[:2, :2]  # a rotation about palm x acts on (y, z)
            assert torch.allclose(rel0[k] @ rotation.T, rel[k], atol=1e-12)


def test_batched_preshape_matches_one_at_a_time() -> None:
    geom = default_hand_geometry(dtype=F64)
    phis = torch.tensor([0.0, 0.4, 1.5], dtype=F64)
    batch = hand_points(phis, geom)
    assert batch.shape == (3, geom.n_points, 3)
    for i, phi in enumerate(phis):
        assert torch.allclose(batch[i], hand_points(phi, geom))


def test_preshape_derivative_analytic_autograd_and_finite_differences_agree() -> None:
    geom = default_hand_geometry(dtype=F64)
    phi = torch.tensor(0.6, dtype=F64, requires_grad=True)
    pts, deriv = finger_points_and_derivative(phi, geom)
    deriv = deriv.detach()
    eps = 1e-6
    fd = (finger_points(0.6 + eps, geom) - finger_points(0.6 - eps, geom)) / (2 * eps)
    assert torch.allclose(deriv, fd, atol=1e-8)
    weights = torch.randn(pts.shape, dtype=F64, generator=torch.Generator().manual_seed(0))
    (grad,) = torch.autograd.grad((pts * weights).sum(), phi)
    assert float(grad) == pytest.approx(float((deriv * weights).sum()), abs=1e-10)
    assert float(deriv.view(3, -1, 3)[2].abs().max()) == 0.0  # the thumb does not move


def _urdf_finger_point(preshape: float, flexion: float, r: float) -> np.ndarray:
    """Palm-frame point at distance ``r`` along each straight finger, from PyBullet's FK of the hand URDF."""
    cid = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(robot.HAND_URDF), useFixedBase=True, physicsClientId=cid)
        infos = [
            pb.getJointInfo(body, j, physicsClientId=cid) for j in range(pb.getNumJoints(body, physicsClientId=cid))
        ]
        joints = {info[1].decode(): info[0] for info in infos}
        links = {info[12].decode(): info[0] for info in infos}
        for name, value in [
            *((n, preshape) for n in robot.PRESHAPE_JOINTS),
            *((n, flexion) for n in robot.PROXIMAL_JOINTS),
        ]:
            pb.resetJointState(body, joints[name], value, physicsClientId=cid)

        def frame(link: str) -> tuple[np.ndarray, np.ndarray]:
            state = pb.getLinkState(body, links[link], computeForwardKinematics=1, physicsClientId=cid)
            return np.array(state[4]), np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)

        t_palm, r_palm = frame(robot.PALM_LINK)
        out = []
        for link in robot.PROXIMAL_LINKS:
            origin, rot = frame(link)
            out.append(r_palm.T @ (origin + rot @ np.array([r, 0.0, 0.0]) - t_palm))
        return np.asarray(out)
    finally:
        pb.disconnect(cid)


@pytest.mark.sim
def test_finger_points_follow_the_urdf_kinematics() -> None:
    preshape, flexion = 0.7, 0.5
    geom = make_hand_geometry(sweep=(flexion, flexion), finger_spacing=FINGER_LENGTH / 2, dtype=F64)
    pts = finger_points(preshape, geom).view(3, -1, 3).numpy()  # rings r = L/2 and L at one flexion
    for i, r in enumerate((FINGER_LENGTH / 2, FINGER_LENGTH)):
        expected = _urdf_finger_point(preshape, flexion, r)
        got = pts[:, 2 * i]  # two (identical) points per ring
        np.testing.assert_allclose(got, expected, atol=2e-6)


def test_grasp_points_carry_the_hand_into_the_object_frame() -> None:
    geom = default_hand_geometry(dtype=F64)
    obj = torch.rand(50, 3, dtype=F64, generator=torch.Generator().manual_seed(1)) * 0.1
    palm_in_obj = torch.eye(4, dtype=F64)
    palm_in_obj[:3, :3] = _rz(0.8)
    palm_in_obj[:3, 3] = torch.tensor([0.02, -0.1, 0.05], dtype=F64)
    pts = grasp_points(obj, palm_in_obj, 0.3, geom)
    assert pts.shape == (50 + geom.n_points, 3)
    assert torch.equal(pts[:50], obj)
    hand = hand_points(0.3, geom)
    assert torch.allclose(pts[50:], hand @ palm_in_obj[:3, :3].T + palm_in_obj[:3, 3])

    # distances between hand points are preserved (rigid)
    def pairwise(x: torch.Tensor) -> torch.Tensor:
        return (x[:, None] - x[None]).norm(dim=-1)

    assert torch.allclose(pairwise(pts[50:]), pairwise(hand), atol=1e-12)


def test_grasp_cloud_batches_and_labels_spheres() -> None:
    geom = default_hand_geometry(dtype=F64)
    obj = torch.zeros(10, 3, dtype=F64)
    poses = torch.eye(4, dtype=F64).repeat(4, 1, 1)
    poses[:, 0, 3] = torch.arange(4, dtype=F64)
    cloud = grasp_cloud(obj, poses, torch.linspace(0, 1.5, 4, dtype=F64), geom)
    n = 10 + geom.n_points + len(geom.sphere_radii)
    assert cloud.points.shape == (4, n, 3) and cloud.radii.shape == (n,) and cloud.labels.shape == (n,)
    assert int((cloud.labels == OBJECT).sum()) == 10 and int((cloud.labels == SPHERE).sum()) == 3
    assert torch.allclose(cloud.radii[cloud.labels == SPHERE], geom.sphere_radii)
    assert torch.allclose(cloud.points[2, -3:], geom.sphere_centres + torch.tensor([2.0, 0, 0], dtype=F64))
    labels = hand_labels(geom)
    assert int((labels == PALM).sum()) == geom.n_palm and int((labels == THUMB).sum()) == geom.n_finger
