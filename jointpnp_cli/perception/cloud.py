"""Point clouds (world frame, m) and their cleaning: down-sampling and the statistical outlier filter."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jointpnp_cli.config import PerceptionConfig

OUTLIER_NEIGHBOURS = 16  # neighbours in the statistical outlier filter (perception.outlier_std_ratio > 0)


@dataclass(frozen=True)
class PointCloud:
    """Points (N, 3) float64 in the world frame (m); ``source``: whose they are (an object name, "Z_E")."""

    points: np.ndarray
    source: str | None = None

    def __len__(self) -> int:
        return int(self.points.shape[0])

    @staticmethod
    def merge(clouds: list[PointCloud], source: str | None = None) -> PointCloud:
        pts = [c.points for c in clouds if len(c)]
        return PointCloud(np.concatenate(pts) if pts else np.zeros((0, 3)), source)


def clean_points(points: np.ndarray, per: PerceptionConfig) -> np.ndarray:
    """Optional statistical outlier removal (open3d), then voxel down-sampling; (N, 3) → (M, 3)."""
    if per.outlier_std_ratio > 0 and len(points) > OUTLIER_NEIGHBOURS:
        points = remove_outliers(points, per.outlier_std_ratio)
    return voxel_downsample(points, per.downsample)


def voxel_downsample(points: np.ndarray, size: float) -> np.ndarray:
    """Mean of the points in each occupied cell of a world-anchored lattice of edge ``size`` m (0: no-op)."""
    if size <= 0 or len(points) == 0:
        return points
    keys = np.floor(points / size).astype(np.int64)
    keys -= keys.min(axis=0)
    flat = np.ravel_multi_index(tuple(keys.T), tuple(keys.max(axis=0) + 1))
    _, inverse, counts = np.unique(flat, return_inverse=True, return_counts=True)
    out = np.stack([np.bincount(inverse, weights=points[:, a], minlength=counts.size) for a in range(3)], 1)
    return np.asarray(out / counts[:, None])


def remove_outliers(points: np.ndarray, std_ratio: float) -> np.ndarray:
    """Statistical outlier removal by open3d (``OUTLIER_NEIGHBOURS``, ``std_ratio``): (N, 3) → (M, 3)."""
    import open3d as o3d  # imported here: ~0.6–1.2 s, only paid when the filter is on

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    _, keep = cloud.remove_statistical_outlier(nb_neighbors=OUTLIER_NEIGHBOURS, std_ratio=std_ratio)
    return points[np.asarray(keep, dtype=np.int64)]


class SensingError(RuntimeError):
    """Sensing did not give a usable cloud of the pick object (e.g. it is occluded from every camera)."""
