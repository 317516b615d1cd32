"""The grasp model's input: the cloud in the object frame as a ``voxel_dim``³ occupancy grid (DESIGN §6)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jointpnp_cli.config import PerceptionConfig
from jointpnp_cli.perception.cloud import PointCloud, SensingError
from jointpnp_cli.perception.object_frame import ObjectFrame


@dataclass(frozen=True)
class VoxelGrid:
    """Binary occupancy of the pick object's partial cloud in its object frame.

    ``occupancy`` (D, D, D) bool, indexed ``[ix, iy, iz]`` along the object frame's x, y, z (D = 32).
    ``voxel_size`` e (m) = max(dims) / ``fill``. Voxel ``i`` (per axis) covers object-frame coordinates
    ``[origin + i·e, origin + (i+1)·e)`` with ``origin`` = −(D/2)·e (for even D − fill), so the grid is
    centred on the frame origin and the cloud's bounding box fills the central ``fill``³ block (indices
    (D−fill)/2 … (D+fill)/2 − 1 along the largest dimension). ``frame`` is the object frame (its ``dims``
    are the networks' second input).
    """

    occupancy: np.ndarray
    voxel_size: float
    frame: ObjectFrame
    fill: int = 26

    @property
    def dims(self) -> np.ndarray:
        """(dx, dy, dz) m of the object box."""
        return self.frame.dims

    @property
    def origin(self) -> np.ndarray:
        """(3,) object-frame coordinates (m) of the grid's minimum corner."""
        dim = self.occupancy.shape[0]
        return np.full(3, -(self.fill / 2.0 + (dim - self.fill) // 2) * self.voxel_size)

    def voxel_centers(self, occupied: bool = True, world: bool = False) -> np.ndarray:
        """Centres (M, 3) m of the occupied voxels (or all, in C order), in the object frame or the world."""
        idx = np.argwhere(self.occupancy) if occupied else np.indices(self.occupancy.shape).reshape(3, -1).T
        pts = self.origin + (idx + 0.5) * self.voxel_size
        return self.frame.to_world(pts) if world else pts


def voxelize(cloud: PointCloud | np.ndarray, frame: ObjectFrame, per: PerceptionConfig) -> VoxelGrid:
    """The (D, D, D) occupancy of ``cloud`` in ``frame`` (see :class:`VoxelGrid`); points outside the central
    ``fill``³ block (beyond rounding) are dropped."""
    pts = cloud.points if isinstance(cloud, PointCloud) else np.asarray(cloud, dtype=float)
    dim, fill = per.voxel_dim, per.voxel_fill
    size = float(np.max(frame.dims)) / fill
    if size <= 0:
        raise SensingError("object has zero extent; cannot voxelize")
    rel = frame.to_object(pts) / size + fill / 2.0  # block coordinates: the box spans [0, fill]
    inside = np.all((rel >= -1e-6) & (rel <= fill + 1e-6), axis=1)
    idx = np.clip(np.floor(rel[inside]).astype(np.int64), 0, fill - 1) + (dim - fill) // 2
    occ = np.zeros((dim, dim, dim), dtype=bool)
    occ[idx[:, 0], idx[:, 1], idx[:, 2]] = True
    return VoxelGrid(occupancy=occ, voxel_size=size, frame=frame, fill=fill)
