"""Discrete SDF of one sensed object, in its own frame: build from a partial cloud, query many points at once.

Paper §IV-C: the segmented cloud becomes an occupancy grid in the object frame, the volume the camera cannot
see is filled (visible surface extruded straight down to the supporting table), and a truncated signed
distance is computed (``sdf_distance``: brushfire in torch, or scipy's exact EDT). Gradients are central
differences stored next to the values, so one trilinear ``F.grid_sample`` call answers value and gradient
for any number of points. A grid carries its pose (world ← object): placing the object elsewhere is
``grid.with_pose(T)`` and recomputes nothing. Scenes of many grids: ``scene_sdf.SceneSDF``.

Frames and units: metres; ``pose`` maps object-frame points to the world; queries take and return world
coordinates. Index order of ``SDFGrid.volume`` is ``(channel, z, y, x)`` = ``(C, D, H, W)``.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch.autograd.function import once_differentiable

from jointpnp_cli.config import SDFConfig
from jointpnp_cli.geometry import Pose
from jointpnp_cli.mapping.distance import Bounds, Plane, occupied_block, signed_distance, volume_with_gradient

PoseLike = torch.Tensor | np.ndarray | Pose
Z_UP_COS = math.cos(math.radians(1.0))  # an object frame whose z is within 1° of world z counts as upright


@dataclass(frozen=True, eq=False)
class SDFGrid:
    """A truncated SDF on a regular grid in an object's frame, posed in the world.

    ``volume``: ``(4, Z, Y, X)`` float32 (stored channels-last: the 4 numbers of a voxel are adjacent, which
    makes the trilinear gather ~1.5× faster on CPU) — channel 0 the signed distance (m, negative inside, clipped to
    ``±truncation``), channels 1–3 its central-difference gradient ``(∂x, ∂y, ∂z)`` in the object frame.
    Voxel ``[:, k, j, i]`` has its centre at ``origin + (i, j, k)·voxel`` in the object frame.
    ``origin``: ``(3,)`` object-frame xyz (m). ``pose``: ``(4, 4)`` world ← object. ``truncation``: m.
    """

    volume: torch.Tensor
    voxel: float
    origin: torch.Tensor
    pose: torch.Tensor
    truncation: float

    @property
    def values(self) -> torch.Tensor:
        """Signed distances ``(Z, Y, X)`` in m."""
        return self.volume[0]

    @property
    def shape_xyz(self) -> tuple[int, int, int]:
        """Voxels along the object's x, y, z axes."""
        return int(self.volume.shape[3]), int(self.volume.shape[2]), int(self.volume.shape[1])

    @property
    def upper(self) -> torch.Tensor:
        """Object-frame xyz (m) of the last voxel centre (the grid spans ``origin`` … ``upper``)."""
        return self.origin + self.voxel * (torch.tensor(self.shape_xyz, device=self.origin.device) - 1)

    @property
    def nbytes(self) -> int:
        return self.volume.element_size() * self.volume.numel()

    def with_pose(self, pose: PoseLike) -> SDFGrid:
        """The same field (shared, nothing recomputed) at a new world ← object pose."""
        return dataclasses.replace(self, pose=as_matrix(pose, self.volume.device))

    def to(self, device: torch.device | str) -> SDFGrid:
        """A copy on ``device``."""
        return dataclasses.replace(
            self, volume=self.volume.to(device), origin=self.origin.to(device), pose=self.pose.to(device)
        )

    @functools.cached_property
    def _normaliser(self) -> tuple[torch.Tensor, torch.Tensor]:
        """``(A (3, 3), b (3,))`` with ``p @ A + b`` = grid_sample coordinates in [-1, 1] of world points."""
        size = torch.tensor(self.shape_xyz, dtype=self.pose.dtype, device=self.pose.device) - 1
        scale = 2.0 / (self.voxel * size)
        rot, trans = self.pose[:3, :3], self.pose[:3, 3]
        return rot * scale, -(trans @ rot + self.origin) * scale - 1.0

    def corners_world(self) -> torch.Tensor:
        """The 8 corners ``(8, 3)`` of the grid box in the world (m)."""
        lo, hi = self.origin, self.upper
        pick = torch.tensor([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)], device=lo.device)
        corners = torch.where(pick.bool(), hi, lo)
        return corners @ self.pose[:3, :3].T + self.pose[:3, 3]


def resolve_device(name: str) -> torch.device:
    """``auto`` → CUDA when present, else CPU; any other name as torch reads it."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


def as_matrix(pose: PoseLike, device: torch.device | str) -> torch.Tensor:
    """A pose as a float32 ``(4, 4)`` tensor on ``device``."""
    if isinstance(pose, Pose):
        pose = pose.matrix()
    return torch.as_tensor(pose, dtype=torch.float32, device=device).reshape(4, 4)


# ----------------------------------------------------------------------------- building


@dataclass(frozen=True)
class _Layout:
    """Where the grid lies in the object frame and where the table is in it."""

    origin: torch.Tensor  # (3,) xyz of voxel 0's centre
    shape: tuple[int, int, int]  # (Z, Y, X)
    table_k: int | None  # z index of the voxel straddling the table top (object upright), else None


def _layout(local: torch.Tensor, table_local_z: float | None, cfg: SDFConfig, pad: float) -> _Layout:
    """Grid box: the occupied box (down to the table when filling) grown by ``pad``; clipped at the table."""
    h = cfg.resolution
    lo, hi = local.min(0).values - pad, local.max(0).values + pad
    if table_local_z is not None:
        if cfg.fill_unseen:
            lo[2] = min(float(lo[2]), table_local_z - pad)
        if cfg.clip_at_table:
            lo[2] = max(float(lo[2]), table_local_z - 2 * h)
    n = torch.floor((hi - lo) / h).long() + 1
    shape = (int(n[2]), int(n[1]), int(n[0]))
    table_k = None if table_local_z is None else round((table_local_z - float(lo[2])) / h)
    return _Layout(lo, shape, table_k)


def _rasterise(local: torch.Tensor, layout: _Layout, h: float) -> tuple[torch.Tensor, list[Bounds]]:
    """Occupancy ``(Z, Y, X)`` bool (the voxels holding at least one point) and its occupied index ranges.

    Points outside the grid (only ever under the table, where the grid is clipped) are dropped.
    """
    nz, ny, nx = layout.shape
    idx = torch.round((local - layout.origin) / h).long()
    idx = idx[((idx >= 0) & (idx < torch.tensor([nx, ny, nz], device=idx.device))).all(1)]
    if len(idx) == 0:
        raise ValueError("build_object_sdf: no point of the cloud lies above the table")
    occ = torch.zeros(nz * ny * nx, dtype=torch.bool, device=local.device)
    occ[(idx[:, 2] * ny + idx[:, 1]) * nx + idx[:, 0]] = True
    lo, hi = idx.min(0).values.tolist(), idx.max(0).values.tolist()
    return occ.view(nz, ny, nx), [(lo[d], hi[d] + 1) for d in (2, 1, 0)]


def _fill_columns(occ: torch.Tensor, box: list[Bounds], table_k: int) -> list[Bounds]:
    """In place: everything under an occupied voxel, down to the table layer ``table_k``, becomes occupied.

    Returns the new occupied ranges.
    """
    (z0, z1), (y0, y1), (x0, x1) = box
    k0 = min(max(table_k, 0), z0)
    col = occ[k0:z1, y0:y1, x0:x1]
    col |= col.flip(0).to(torch.uint8).cummax(0).values.flip(0).bool()
    return [(k0, z1), (y0, y1), (x0, x1)]


def _extrude_points(points: torch.Tensor, table_z: float, step: float) -> torch.Tensor:
    """World points ``(N, 3)`` plus copies stepped straight down (world −z) to ``table_z``."""
    depth = (points[:, 2] - table_z).clamp(min=0.0)
    k = math.ceil(float(depth.max()) / step) if len(points) else 0
    steps = torch.arange(k + 1, device=points.device, dtype=points.dtype) * step
    z = points[:, 2:3] - torch.minimum(steps[None, :], depth[:, None])
    out = points[:, None, :].expand(-1, k + 1, 3).clone()
    out[..., 2] = z
    return out.reshape(-1, 3)


def _dilate(occ: torch.Tensor, n: int) -> torch.Tensor:
    """Binary dilation by a ``(2n+1)³`` box, one axis at a time (outside the grid counts as free)."""
    out = occ
    for dim in range(3):
        acc = out.clone()
        size = out.shape[dim]
        for d in range(1, min(n, size - 1) + 1):
            acc.narrow(dim, d, size - d).logical_or_(out.narrow(dim, 0, size - d))
            acc.narrow(dim, 0, size - d).logical_or_(out.narrow(dim, d, size - d))
        out = acc
    return out


def close_occupancy(occ: torch.Tensor, n: int) -> torch.Tensor:
    """Morphological closing (dilate ``n``, erode ``n``): fills gaps up to ``2n`` voxels, no net growth."""
    if n <= 0:
        return occ
    return ~_dilate(~_dilate(occ, n), n)


def _occupancy(local: torch.Tensor, layout: _Layout, cfg: SDFConfig, fill: bool) -> tuple[torch.Tensor, list[Bounds]]:
    """Rasterised points, columns filled down to the table (if ``fill``), closed inside the occupied block."""
    occ, box = _rasterise(local, layout, cfg.resolution)
    if fill and layout.table_k is not None:
        box = _fill_columns(occ, box, layout.table_k)
    n = cfg.close_voxels
    if n > 0:
        blk = occupied_block(occ, 2 * n + 1, box)
        occ[blk] = close_occupancy(occ[blk], n)
    return occ, box


def _table_in_index_space(pose: torch.Tensor, origin: torch.Tensor, h: float, table_z: float) -> Plane:
    """The plane "voxel centre lower than half a voxel under the table top" as ``n·(i, j, k) + d < 0``."""
    up = pose[2, :3]
    n = (h * up).tolist()
    d = float(up @ origin + pose[2, 3]) - table_z + h / 2
    return (n[0], n[1], n[2]), d


def build_object_sdf(
    points_world: np.ndarray | torch.Tensor,
    pose_world_obj: PoseLike,
    cfg: SDFConfig,
    table_z: float | None = 0.0,
) -> SDFGrid:
    """The SDF of one object from its segmented cloud ``(N, 3)`` (world, m).

    ``pose_world_obj``: the object frame (world ← object; DESIGN §3: z up). ``table_z``: world height of
    the supporting table top (``None``: no table, no extrusion). With ``cfg.fill_unseen`` the visible surface
    is extruded straight down to the table; with ``cfg.clip_at_table`` (object frame upright) the grid stops
    2 voxels under the table top. Effective truncation: ``min(truncation, max(padding, 2·resolution))``.
    """
    device = resolve_device(cfg.device)
    pose = as_matrix(pose_world_obj, device)
    pts = torch.as_tensor(points_world, dtype=torch.float32, device=device).reshape(-1, 3)
    if len(pts) == 0:
        raise ValueError("build_object_sdf: the cloud is empty")
    upright = float(pose[2, 2]) >= Z_UP_COS
    fill = cfg.fill_unseen and table_z is not None
    if fill and not upright and table_z is not None:
        pts = _extrude_points(pts, float(table_z), cfg.resolution / 2)
    local = (pts - pose[:3, 3]) @ pose[:3, :3]
    table_local = float(table_z) - float(pose[2, 3]) if (table_z is not None and upright) else None
    pad = max(cfg.padding, 2 * cfg.resolution)
    layout = _layout(local, table_local, dataclasses.replace(cfg, fill_unseen=fill), pad)
    occ, box = _occupancy(local, layout, cfg, fill and upright)
    truncation = min(cfg.truncation, pad)
    under = None if table_z is None else _table_in_index_space(pose, layout.origin, cfg.resolution, table_z)
    values = signed_distance(occ, cfg.resolution, truncation, cfg.method, under_table=under, box=box)
    volume = volume_with_gradient(values, cfg.resolution)
    return SDFGrid(volume, cfg.resolution, layout.origin, pose, truncation)


# ----------------------------------------------------------------------------- queries


def _index_coords(grid: SDFGrid, local: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Continuous voxel indices ``(N, 3)`` (x, y, z) of object-frame points and the inside mask ``(N,)``."""
    size = torch.tensor(grid.shape_xyz, dtype=local.dtype, device=local.device) - 1
    u = (local - grid.origin) / grid.voxel
    return u, ((u >= 0) & (u <= size)).all(-1)


def _grid_sample(volume: torch.Tensor, coords: torch.Tensor) -> torch.Tensor:
    """``(C, n)`` trilinear samples of ``volume`` ``(C, Z, Y, X)`` at grid_sample coordinates ``(n, 3)``.

    On CPU the points are split into one batch per torch thread: ``grid_sample`` parallelises over the
    batch only, so a single batch would run on one core.
    """
    n, channels = len(coords), volume.shape[0]
    parts = torch.get_num_threads() if coords.device.type == "cpu" else 1
    parts = max(1, min(parts, n // 4096))
    if parts > 1 and n % parts:
        coords = torch.cat((coords, coords.new_zeros(parts - n % parts, 3)))
    grid = coords.view(parts, -1, 1, 1, 3)
    out = F.grid_sample(
        volume[None].expand(parts, -1, -1, -1, -1), grid, mode="bilinear", padding_mode="border", align_corners=True
    )
    return out.transpose(0, 1).reshape(channels, -1)[:, :n]


def _trilinear(grid: SDFGrid, u: torch.Tensor) -> torch.Tensor:
    """``(4, n)``: value and stored gradient (object axes) at voxel-index points ``u`` ``(n, 3)`` (all inside)."""
    size = torch.tensor(grid.shape_xyz, dtype=u.dtype, device=u.device) - 1
    return _grid_sample(grid.volume, u * (2.0 / size) - 1.0)


def sample_inside(
    grid: SDFGrid, points: torch.Tensor, coords: torch.Tensor | None = None
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The points of ``points`` ``(N, 3)`` (world) inside the grid: ``(idx (n,), value (n,), grad (n, 3))``.

    Gradients are world-frame; no autograd (for callers that assemble their own backward). ``coords``: the
    points' grid_sample coordinates ``points @ A + b`` (:func:`normaliser`) if the caller has them.
    """
    with torch.no_grad():
        if coords is None:
            a, b = normaliser(grid)
            coords = torch.addmm(b, points.to(a.dtype), a)
        idx = (coords.abs() <= 1.0).all(-1).nonzero().squeeze(1)
        out = _grid_sample(grid.volume, coords if len(idx) == len(coords) else coords[idx])
        return idx, out[0].to(points.dtype), (out[1:].T @ grid.pose[:3, :3].T).to(points.dtype)


def sample_coords(grid: SDFGrid, coords: torch.Tensor) -> torch.Tensor:
    """``(4, n)``: value (m) and stored gradient (object axes) at grid_sample coordinates ``(n, 3)`` inside the
    grid (:func:`normaliser`); no autograd."""
    return _grid_sample(grid.volume, coords)


def normaliser(grid: SDFGrid) -> tuple[torch.Tensor, torch.Tensor]:
    """``(A (3, 3), b (3,))``: ``p @ A + b`` are the grid_sample coordinates (inside: all in [-1, 1]) of world
    points ``p`` (float32)."""
    return grid._normaliser


def _dense(grid: SDFGrid, flat: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Value ``(N,)`` and world gradient ``(N, 3)`` of every point (outside: truncation, zero); no autograd."""
    idx, value, grad = sample_inside(grid, flat)
    if len(idx) == len(flat):
        return value, grad
    full_v = flat.new_full((len(flat),), grid.truncation)
    full_g = flat.new_zeros((len(flat), 3))
    full_v[idx], full_g[idx] = value, grad
    return full_v, full_g


class _StoredGradientSDF(torch.autograd.Function):
    """Value whose backward uses the stored (interpolated central-difference) gradient, not d(trilinear)."""

    @staticmethod
    def forward(ctx: Any, flat: torch.Tensor, grid: SDFGrid) -> tuple[torch.Tensor, torch.Tensor]:
        value, grad = _dense(grid, flat.detach())
        ctx.save_for_backward(grad)
        ctx.mark_non_differentiable(grad)
        return value, grad

    @staticmethod
    @once_differentiable
    def backward(ctx: Any, g_value: torch.Tensor, _g_grad: torch.Tensor) -> tuple[torch.Tensor, None]:
        (grad,) = ctx.saved_tensors
        return g_value[:, None] * grad, None


def _exact(grid: SDFGrid, flat: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Value and world gradient with autograd through the transform and ``grid_sample`` (the trilinear slope)."""
    rot, trans = grid.pose[:3, :3].to(flat.dtype), grid.pose[:3, 3].to(flat.dtype)
    u, inside = _index_coords(grid, ((flat - trans) @ rot).to(grid.volume.dtype))
    out = _trilinear(grid, u)
    value = torch.where(inside, out[0], grid.truncation)
    grad = (out[1:] * inside).T.to(flat.dtype) @ rot.T
    return value.to(flat.dtype), grad


def query(grid: SDFGrid, points: torch.Tensor, exact_autograd: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
    """Signed distance ``(...)`` (m) and its gradient ``(..., 3)`` (world frame) at world points ``(..., 3)``.

    Points outside the grid get ``grid.truncation`` and a zero gradient. Autograd flows from the value to
    ``points``: by default through the stored gradient (smooth, first order only, fast); with
    ``exact_autograd`` through the transform and ``grid_sample`` itself (the trilinear derivative, piecewise
    constant per cell; also reaches ``grid.pose`` if it requires grad). Results have ``points``' dtype.
    """
    lead = points.shape[:-1]
    flat = points.reshape(-1, 3)
    if exact_autograd:
        value, grad = _exact(grid, flat)
    else:
        value, grad = _StoredGradientSDF.apply(flat, grid)
    return value.reshape(lead), grad.reshape(*lead, 3)
