"""SE(3) helpers in numpy and torch, one convention for the whole project.

Quaternions are ``(x, y, z, w)`` (PyBullet's order). Euler angles are fixed-axis XYZ:
``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``. Homogeneous transforms are ``(..., 4, 4)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypeVar

import numpy as np
import torch
from scipy.spatial.transform import Rotation

ArrayT = TypeVar("ArrayT", np.ndarray, torch.Tensor)

ArrayLike = np.ndarray | list[float] | tuple[float, ...]


def quat_from_euler(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Quaternion (x, y, z, w) of R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return Rotation.from_euler("xyz", [roll, pitch, yaw]).as_quat()


def euler_from_quat(quat: ArrayLike) -> np.ndarray:
    """(roll, pitch, yaw) of a quaternion (x, y, z, w); inverse of :func:`quat_from_euler`."""
    return Rotation.from_quat(np.asarray(quat, dtype=float)).as_euler("xyz")


def quat_to_matrix(quat: ArrayLike) -> np.ndarray:
    """3×3 rotation matrix of a quaternion (x, y, z, w)."""
    return Rotation.from_quat(np.asarray(quat, dtype=float)).as_matrix()


def matrix_to_quat(rot: np.ndarray) -> np.ndarray:
    """Quaternion (x, y, z, w) of a 3×3 rotation matrix."""
    return Rotation.from_matrix(np.asarray(rot, dtype=float)).as_quat()


def yaw_quat(yaw: float) -> np.ndarray:
    """Quaternion of a rotation by ``yaw`` about world z."""
    return quat_from_euler(0.0, 0.0, yaw)


def make_transform(position: ArrayLike, quat: ArrayLike = (0.0, 0.0, 0.0, 1.0)) -> np.ndarray:
    """4×4 homogeneous transform from a position and a quaternion (x, y, z, w)."""
    T = np.eye(4)
    T[:3, :3] = quat_to_matrix(quat)
    T[:3, 3] = np.asarray(position, dtype=float)
    return T


def invert_transform(T: ArrayT) -> ArrayT:
    """Inverse of rigid transforms (…, 4, 4), numpy arrays or torch tensors, without a general matrix inverse
    (assembled by concatenation: no in-place writes, so a torch inverse has no CopySlices autograd nodes)."""
    rot_t = T[..., :3, :3].swapaxes(-1, -2)
    top = [rot_t, -(rot_t @ T[..., :3, 3:4])]
    if isinstance(T, torch.Tensor):
        bottom = T.new_tensor([0.0, 0.0, 0.0, 1.0]).expand(*T.shape[:-2], 1, 4)
        return torch.cat([torch.cat(top, -1), bottom], -2)
    row = np.broadcast_to(np.array([0.0, 0.0, 0.0, 1.0], dtype=T.dtype), (*T.shape[:-2], 1, 4))
    return np.concatenate([np.concatenate(top, -1), row], -2)


def transform_points(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4×4 transform to points of shape (N, 3)."""
    return points @ T[:3, :3].T + T[:3, 3]


def tilt_angle(quat: ArrayLike) -> float:
    """Angle (rad) between a body's z axis and world z: 0 for upright."""
    z_axis = quat_to_matrix(quat)[:, 2]
    return float(np.arccos(np.clip(z_axis[2], -1.0, 1.0)))


def tilt_from_level(rot: np.ndarray) -> float:
    """Degrees between world z and the axis of the frame ``rot`` (3, 3, world ← body) nearest it: 0 when the body
    stands level on one of its box's faces."""
    return float(np.degrees(np.arccos(np.clip(np.abs(rot[2, :]).max(), 0.0, 1.0))))


def levelled(pose: np.ndarray) -> np.ndarray:
    """``pose`` (4, 4, world ← body) turned about its origin by the least rotation that makes its axis nearest world
    z vertical (see :func:`tilt_from_level`): a body placed tilted, stood level on that face."""
    rot = pose[:3, :3]
    k = int(np.argmax(np.abs(rot[2, :])))
    axis = rot[:, k] * np.sign(rot[2, k])
    cross = np.cross(axis, [0.0, 0.0, 1.0])
    angle = np.arctan2(np.linalg.norm(cross), axis[2])
    out = pose.copy()
    if np.linalg.norm(cross) > 0.0:
        out[:3, :3] = Rotation.from_rotvec(cross / np.linalg.norm(cross) * angle).as_matrix() @ rot
    return out


@dataclass(frozen=True)
class Pose:
    """A rigid pose: ``position`` (3,) in m and ``quat`` (4,) as (x, y, z, w)."""

    position: np.ndarray
    quat: np.ndarray

    @staticmethod
    def identity() -> Pose:
        return Pose(np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]))

    @staticmethod
    def from_matrix(T: np.ndarray) -> Pose:
        return Pose(np.asarray(T[:3, 3], dtype=float).copy(), matrix_to_quat(T[:3, :3]))

    def matrix(self) -> np.ndarray:
        return make_transform(self.position, self.quat)

    def inverse(self) -> Pose:
        return Pose.from_matrix(invert_transform(self.matrix()))

    def __matmul__(self, other: Pose) -> Pose:
        return Pose.from_matrix(self.matrix() @ other.matrix())


# ----------------------------------------------------------------------------- torch


def matrix_to_euler_t(rot: torch.Tensor) -> torch.Tensor:
    """Fixed-axis XYZ angles ``(..., 3)`` of rotations ``(..., 3, 3)`` (R = Rz(yaw)·Ry(pitch)·Rx(roll)), the branch
    pitch ∈ [−π/2, π/2] (scipy's ``as_euler("xyz")``); differentiable except exactly at pitch = ±π/2 (straight
    down or up), where roll and yaw are not separately defined. atan2 of the pitch keeps full precision near it."""
    row0, row1, row2 = rot.unbind(-2)
    r00, r10 = row0[..., 0], row1[..., 0]
    r20, r21, r22 = row2.unbind(-1)
    roll = torch.atan2(r21, r22)
    pitch = torch.atan2(-r20, torch.hypot(r00, r10))
    yaw = torch.atan2(r10, r00)
    return torch.stack([roll, pitch, yaw], dim=-1)


def euler_to_matrix_t(rpy: torch.Tensor) -> torch.Tensor:
    """Rotation matrices (…, 3, 3) of fixed-axis XYZ angles (…, 3); differentiable."""
    r, p, y = rpy.unbind(-1)
    cr, sr, cp, sp, cy, sy = r.cos(), r.sin(), p.cos(), p.sin(), y.cos(), y.sin()
    row0 = [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr]
    row1 = [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr]
    row2 = [-sp, cp * sr, cp * cr]
    return torch.stack([*row0, *row1, *row2], -1).unflatten(-1, (3, 3))


def rotation_angle_t(rot_a: torch.Tensor, rot_b: torch.Tensor) -> torch.Tensor:
    """Geodesic angle (…,) in rad between rotation matrices (…, 3, 3)."""
    rel = rot_a.transpose(-1, -2) @ rot_b
    cos = (rel.diagonal(dim1=-2, dim2=-1).sum(-1) - 1.0) / 2.0
    return torch.arccos(cos.clamp(-1.0 + 1e-12, 1.0 - 1e-12))


def transform_points_t(T: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Apply transforms (…, 4, 4) to points (…, N, 3) (a batch ``(B, 4, 4)`` with one set ``(B, N, 3)`` each: one
    plain ``bmm``, which is what the broadcasting matmul computes, without its expand and reshape steps)."""
    rot, trans = T[..., :3, :].split([3, 1], dim=-1)
    if T.dim() == 3 and points.shape[:-2] == T.shape[:1]:
        return torch.bmm(points, rot.transpose(-1, -2)) + trans.transpose(-1, -2)
    return points @ rot.transpose(-1, -2) + trans.transpose(-1, -2)
