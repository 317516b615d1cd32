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
from contextlib import nullcontext
from dataclasses import dataclass
from typing import Any

import numpy as np

from jointpnp_cli.config import PerceptionConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.perception.cloud import PointCloud, SensingError, clean_points
from jointpnp_cli.perception.object_frame import ObjectFrame, object_frame
from jointpnp_cli.perception.voxels import VoxelGrid, voxelize
from jointpnp_cli.sim.camera import DepthFrame, capture, frame_points, hidden, scene_cameras

# ----------------------------------------------------------------------------- data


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


def render_views(world: Any, cfg: Config, rng: np.random.Generator, stow: bool = True) -> list[DepthFrame]:
    """One :class:`DepthFrame` per scene camera, rendered with the robot moved out of view (``stow``), or where it
    is (it then hides what is behind it; its own pixels are never an object's)."""
    cam_cfg = cfg.sim.camera
    cams = scene_cameras(world.scene, cam_cfg)
    with world.robot_stowed() if stow else nullcontext(), hidden(world.client, background_bodies(world)):
        return [capture(world.client, cam, cam_cfg.renderer, rng, cam_cfg.depth_noise_std) for cam in cams]


def sense_held(world: Any, cfg: Config, rng: np.random.Generator, name: str) -> PointCloud:
    """The cloud of object ``name`` seen by every scene camera now, the robot left where it is: the object in the
    hand (the fingers hide part of it)."""
    return segment(render_views(world, cfg, rng, stow=False), {name: world.body_ids[name]}, cfg.perception)[name]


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


# ----------------------------------------------------------------------------- object frame


# ----------------------------------------------------------------------------- voxels
