"""Perception: segmented partial point clouds, the object frame and dimensions, the 32³ voxel grid.

``sense(world, cfg, rng)`` renders every scene camera with the robot stowed, splits the depth images by
segmentation (PyBullet body ids) into one partial cloud per object, merges each over the cameras and
down-samples it. The pick object's cloud is ``Z_O``; every other object's (on any table) together is ``Z_E``;
tables, the floor and the robot are never part of a cloud (the table top is an analytic plane downstream).

Object frame (DESIGN §3): the centre of the segmented cloud's bounding box, z up. Its yaw is chosen by
``PerceptionConfig.frame_yaw``: ``"min_area"`` (default) takes the minimum-area rectangle of the cloud's
footprint (x, y) and then labels its axes by the nearest world axes, as the paper's code aligns its
segmenter's box, so the yaw lies in [−π/4, π/4); ``"world"`` uses the world axes (yaw 0, the world-aligned
bounding box). Dimensions ``(dx, dy, dz)`` are the box extents along the frame's axes.

Voxel grid (DESIGN §6): ``voxel_dim``³ cells (32), edge = max(dims) / ``voxel_fill`` (26); the cloud, in the
object frame, fills the central ``voxel_fill``³ block; see :class:`VoxelGrid` for index ↔ coordinates.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from jointpnp_cli.config import PerceptionConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose, invert_transform, transform_points, yaw_quat
from jointpnp_cli.sim.camera import DepthFrame, capture, frame_points, hidden, scene_cameras

OUTLIER_NEIGHBOURS = 16  # neighbours in the statistical outlier filter (perception.outlier_std_ratio > 0)


class SensingError(RuntimeError):
    """Sensing did not give a usable cloud of the pick object (e.g. it is occluded from every camera)."""


# ----------------------------------------------------------------------------- data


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


@dataclass(frozen=True)
class Observation:
    """What sensing gives the planner (all clouds in the world frame, m).

    ``objects``: every object's segmented partial cloud, merged over the cameras (possibly empty);
    ``pick``: the pick object's name; ``Z_O``: its cloud; ``Z_E``: all other objects' clouds together (on any
    table; tables excluded); ``object_frame`` and ``voxels`` of ``Z_O``; ``frames``: the rendered views;
    ``time_s``: wall time of :func:`sense`.
    """

    objects: dict[str, PointCloud]
    pick: str
    Z_O: PointCloud
    Z_E: PointCloud
    object_frame: ObjectFrame
    voxels: VoxelGrid
    frames: tuple[DepthFrame, ...] = ()
    time_s: float = 0.0


# ----------------------------------------------------------------------------- sensing


def sense(world: Any, cfg: Config, rng: np.random.Generator, pick: str | None = None) -> Observation:
    """Render every camera of ``world.scene`` with the robot stowed and build the :class:`Observation`.

    ``pick`` defaults to the scene's first pick object. Raises :class:`SensingError` when the pick object has
    fewer than ``perception.min_points`` points.
    """
    start = time.perf_counter()
    pick = pick or world.scene.pick.name
    frames = render_views(world, cfg, rng)
    objects = segment(frames, world.body_ids, cfg.perception)
    z_o = objects[pick]
    if len(z_o) < cfg.perception.min_points:
        raise SensingError(f"pick object {pick!r}: {len(z_o)} points seen (< {cfg.perception.min_points})")
    frame = object_frame(z_o, cfg.perception.frame_yaw)
    others = [cloud for name, cloud in objects.items() if name != pick]
    return Observation(
        objects=objects,
        pick=pick,
        Z_O=z_o,
        Z_E=PointCloud.merge(others, "Z_E"),
        object_frame=frame,
        voxels=voxelize(z_o, frame, cfg.perception),
        frames=tuple(frames),
        time_s=time.perf_counter() - start,
    )


def render_views(world: Any, cfg: Config, rng: np.random.Generator) -> list[DepthFrame]:
    """One :class:`DepthFrame` per scene camera, rendered with the robot moved out of view."""
    cam_cfg = cfg.sim.camera
    cams = scene_cameras(world.scene, cam_cfg)
    with world.robot_stowed(), hidden(world.client, background_bodies(world)):
        return [capture(world.client, cam, cam_cfg.renderer, rng, cam_cfg.depth_noise_std) for cam in cams]


def background_bodies(world: Any) -> list[int]:
    """Bodies that are neither objects, tables nor the robot (the floor): hidden while sensing."""
    c = world.client
    known = {*world.body_ids.values(), *world.table_ids.values(), getattr(world, "robot_id", None)}
    return [b for b in (c.getBodyUniqueId(i) for i in range(c.getNumBodies())) if b not in known]


def segment(frames: list[DepthFrame], body_ids: dict[str, int], per: PerceptionConfig) -> dict[str, PointCloud]:
    """Per-object clouds (world, m) from segmented frames: merged over frames, filtered, down-sampled."""
    names = list(body_ids)
    ids = np.array([body_ids[n] for n in names])
    parts: dict[str, list[np.ndarray]] = {n: [] for n in names}
    for frame in frames:
        mask = np.isin(frame.seg, ids)
        pts = frame_points(frame, mask)
        seg = frame.seg[mask & np.isfinite(frame.depth_m)]
        for name, body in zip(names, ids, strict=True):
            parts[name].append(pts[seg == body])
    merged = {n: np.concatenate(parts[n]) if parts[n] else np.zeros((0, 3)) for n in names}
    return {n: PointCloud(clean_points(merged[n], per), n) for n in names}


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


# ----------------------------------------------------------------------------- object frame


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


# ----------------------------------------------------------------------------- voxels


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
