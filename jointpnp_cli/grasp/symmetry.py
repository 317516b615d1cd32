"""The 8 symmetries of an upright object box about the vertical axis, for data augmentation.

Element ``k`` ∈ 0…7: an optional mirror x → −x (``k ≥ 4``) followed by a rotation by (k mod 4)·90° about the
object frame's +z. Gravity and the table stay put, so an object and a grasp transformed together are as
good (or as bad) as before. The voxel grid is centred on the frame origin with equal edges, so rotations by
90° and the mirror map voxels onto voxels exactly; dims swap (dx ↔ dy) for odd rotations.

A mirrored grasp mirrors the palm too: the hand is mirror-symmetric about its palm x–z plane (fingers 1 and
2 at ±y, the thumb at y = 0), so the palm rotation becomes M·R·M_palm with M = diag(−1, 1, 1) in the object
frame and M_palm = diag(1, −1, 1) in the palm frame (a proper rotation again).
"""

from __future__ import annotations

import math

import torch
from torch import Tensor

from jointpnp_cli.geometry import euler_to_matrix_t, matrix_to_euler_t

N_SYMMETRIES = 8


def symmetry_matrix(k: int, dtype: torch.dtype = torch.float32) -> Tensor:
    """(3, 3) object-frame map S of element ``k`` (a rotation, times the x mirror for k ≥ 4)."""
    angle = (k % 4) * math.pi / 2
    c, s = round(math.cos(angle)), round(math.sin(angle))
    rz = torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], dtype=dtype)
    mirror = torch.diag(torch.tensor([-1.0 if k >= 4 else 1.0, 1.0, 1.0], dtype=dtype))
    return rz @ mirror


def transform_voxels(voxels: Tensor, k: int) -> Tensor:
    """Occupancy (D, D, D) indexed [x, y, z] → the grid of the transformed object."""
    out = torch.flip(voxels, dims=(0,)) if k >= 4 else voxels
    return torch.rot90(out, k % 4, dims=(0, 1))


def transform_dims(dims: Tensor, k: int) -> Tensor:
    """Box dims (…, 3) m → dims along the transformed frame's axes."""
    return dims[..., [1, 0, 2]] if k % 2 else dims


def transform_grasps(grasps: Tensor, k: int) -> Tensor:
    """Grasps (N, 6 or 7) [x, y, z, roll, pitch, yaw(, preshape)] → the same grasps on the transformed object."""
    if k == 0:
        return grasps
    s = symmetry_matrix(k, grasps.dtype).to(grasps.device)
    rot = s @ euler_to_matrix_t(grasps[:, 3:6])
    if k >= 4:
        rot = rot * torch.tensor([1.0, -1.0, 1.0], dtype=grasps.dtype, device=grasps.device)  # R · M_palm
    pos = grasps[:, :3] @ s.T
    return torch.cat([pos, matrix_to_euler_t(rot), grasps[:, 6:]], dim=-1)
