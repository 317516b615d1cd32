"""The object frame (DESIGN §3) and dimensions from a segmented cloud: its bounding box's centre, z up, the yaw
of the footprint's minimum-area rectangle (``min_area``) or the world's (``world``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from jointpnp_cli.geometry import Pose, invert_transform, transform_points, yaw_quat
from jointpnp_cli.perception.cloud import PointCloud, SensingError


@dataclass(frozen=True)
class ObjectFrame:
    """The object frame: ``pose`` of the frame in the world (upright, yaw only) and ``dims`` (3,) =
    (dx, dy, dz) m, the extents of the cloud's bounding box along the frame's x, y, z axes (the frame origin
    is the box centre)."""

    pose: Pose
    dims: np.ndarray

    @property
    def yaw(self) -> float:
        """Heading (rad) of the frame's x axis about world z."""
        q = self.pose.quat
        return float(2.0 * np.arctan2(q[2], q[3]))

    def matrix(self) -> np.ndarray:
        """(4, 4) object → world transform."""
        return self.pose.matrix()

    def to_object(self, points: np.ndarray) -> np.ndarray:
        """World points (N, 3) → object-frame points (N, 3)."""
        return transform_points(invert_transform(self.matrix()), np.asarray(points, dtype=float))

    def to_world(self, points: np.ndarray) -> np.ndarray:
        """Object-frame points (N, 3) → world points (N, 3)."""
        return transform_points(self.matrix(), np.asarray(points, dtype=float))


def object_frame(cloud: PointCloud | np.ndarray, yaw_mode: str = "min_area") -> ObjectFrame:
    """The object frame and dims of a cloud (world, m): bounding-box centre, z up (see the module docstring).

    ``yaw_mode``: ``"min_area"`` (minimum-area footprint rectangle, yaw in [−π/4, π/4)) or ``"world"``
    (yaw 0).
    """
    pts = cloud.points if isinstance(cloud, PointCloud) else np.asarray(cloud, dtype=float)
    if len(pts) == 0:
        raise SensingError("no points to compute an object frame from")
    if yaw_mode == "min_area":
        yaw = footprint_yaw(pts[:, :2])
    elif yaw_mode == "world":
        yaw = 0.0
    else:
        raise ValueError(f"perception.frame_yaw must be 'min_area' or 'world', got {yaw_mode!r}")
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s], [s, c]])
    local = pts[:, :2] @ rot  # footprint in the yawed axes
    lo = np.concatenate([local.min(axis=0), [pts[:, 2].min()]])
    hi = np.concatenate([local.max(axis=0), [pts[:, 2].max()]])
    mid = (lo + hi) / 2.0
    centre = np.concatenate([rot @ mid[:2], [mid[2]]])
    return ObjectFrame(Pose(centre, yaw_quat(yaw)), hi - lo)


def footprint_yaw(xy: np.ndarray) -> float:
    """Yaw (rad, in [−π/4, π/4)) of the minimum-area rectangle around points (N, 2); 0 when degenerate.

    Rotating calipers: the best rectangle has a side on a convex-hull edge, so only hull edge directions are
    tried (modulo π/2, which also labels the rectangle's axes by the nearest world axes).
    """
    try:
        hull = xy[ConvexHull(xy).vertices]
    except (QhullError, ValueError):
        return 0.0
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.mod(np.arctan2(edges[:, 1], edges[:, 0]) + np.pi / 4, np.pi / 2) - np.pi / 4
    c, s = np.cos(angles), np.sin(angles)
    u = hull[None, :, 0] * c[:, None] + hull[None, :, 1] * s[:, None]  # (E, H) along each candidate x
    v = -hull[None, :, 0] * s[:, None] + hull[None, :, 1] * c[:, None]
    area = np.ptp(u, axis=1) * np.ptp(v, axis=1)
    best = float(angles[int(np.argmin(area))])
    return best if best < np.pi / 4 else best - np.pi / 2
