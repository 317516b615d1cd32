"""Pictures a person can read: the scene rendered in PyBullet with the sensed clouds over it; voxel grids.

Drawn with matplotlib's object API (``Figure`` + Agg), never pyplot's global state, so it is safe in worker
processes and tests. Colours: ``Z_O`` (the pick object's cloud) orange, ``Z_E`` (everything else) cyan; the
pick object is outlined, the task target is a star with its heading, the placement region a dashed outline.
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.collections import PathCollection
from matplotlib.figure import Figure

from jointpnp_cli.config import RenderConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.sim.camera import Camera, DepthFrame, capture

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from jointpnp_cli.perception.sense import Observation
    from jointpnp_cli.perception.voxels import VoxelGrid
    from jointpnp_cli.scene.spec import SceneSpec

Z_O_COLOUR = "#ff7f0e"
Z_E_COLOUR = "#17becf"
TARGET_COLOUR = "#d62728"
REGION_COLOUR = "#2ca02c"
DPI = 100
RENDER_NEAR, RENDER_FAR = 0.05, 10.0  # m
OCCLUSION_TOL = 0.01  # m (+1 % of depth): a cloud point deeper than the render's depth by more is hidden


def render_camera(render: RenderConfig) -> Camera:
    """The camera of ``pnp render`` pictures (``sim.render``: eye, target, fov, size)."""
    return Camera(
        eye=(render.eye[0], render.eye[1], render.eye[2]),
        target=(render.target[0], render.target[1], render.target[2]),
        fov_deg=render.fov_deg,
        width=render.width,
        height=render.height,
        near=RENDER_NEAR,
        far=RENDER_FAR,
    )


def render_scene(world: Any, cfg: Config, out: Path, clouds: Observation | None = None) -> Path:
    """Render ``world`` (robot visible) from ``cfg.sim.render`` into the PNG ``out``, with a title (scene,
    suite, task), the task's target and region, and — with ``clouds`` — the sensed points over the image."""
    frame = capture(world.client, render_camera(cfg.sim.render), renderer=cfg.sim.camera.renderer)
    scene: SceneSpec = world.scene
    fig, ax = _image_figure(frame.rgb, title=_title(scene))
    pick_id = world.body_ids.get(clouds.pick if clouds else scene.pick.name)
    if pick_id is not None and np.any(frame.seg == pick_id):
        ax.contour(frame.seg == pick_id, levels=[0.5], colors=[Z_O_COLOUR], linewidths=1.0)
    _draw_task(ax, frame, scene)
    if clouds is not None:
        size = cfg.sim.render.point_size
        z_o, z_e = clouds.Z_O, clouds.Z_E
        _draw_points(ax, frame, z_e.points, Z_E_COLOUR, size, f"Z_E ({len(z_e)} pts)")
        _draw_points(ax, frame, z_o.points, Z_O_COLOUR, size, f"Z_O: {clouds.pick} ({len(z_o)} pts)")
    _label_objects(ax, frame, world)
    _legend(ax)
    return _save(fig, out)


def _label_objects(ax: Axes, frame: DepthFrame, world: Any) -> None:
    """Each object's name just above the top of its bounding box (if that is in the picture)."""
    h, w = frame.depth_m.shape
    for name, body in world.body_ids.items():
        lo, hi = world.client.getAABB(body)
        top = np.array([[(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.01]])
        uv, depth = frame.pixel_coords(top)
        u, v = uv[0]
        if depth[0] > 0 and 0 <= u < w and 0 <= v < h:
            box = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7}
            ax.text(u, v, name, fontsize=7, ha="center", va="bottom", bbox=box)


def _legend(ax: Axes) -> None:
    if not ax.get_legend_handles_labels()[0]:
        return
    legend = ax.legend(loc="lower left", fontsize=8, framealpha=0.8)
    for handle in legend.legend_handles:
        if isinstance(handle, PathCollection):  # scatter handles: bigger dots than the tiny cloud points
            handle.set_sizes([30.0])


def _title(scene: SceneSpec) -> str:
    task = scene.task
    line = f"{scene.name}   suite: {scene.suite}   task: {task.cost} on {task.region} (α = {task.alpha:g})"
    if task.target is not None:
        line += f", target ({task.target.xy[0]:.2f}, {task.target.xy[1]:.2f})"
    return line


def _image_figure(rgb: np.ndarray, title: str) -> tuple[Figure, Axes]:
    h, w = rgb.shape[:2]
    fig = Figure(figsize=(w / DPI, h / DPI + 0.4), dpi=DPI)
    ax = fig.add_axes((0.0, 0.0, 1.0, h / (h + 0.4 * DPI)))
    ax.imshow(rgb, interpolation="nearest")
    ax.set_axis_off()
    ax.set_xlim(-0.5, w - 0.5)
    ax.set_ylim(h - 0.5, -0.5)
    fig.suptitle(title, fontsize=10, y=0.995, va="top")
    return fig, ax


def _draw_points(ax: Axes, frame: DepthFrame, points: np.ndarray, colour: str, size: float, label: str) -> None:
    """Scatter the world points (N, 3) that the render's camera sees (depth-tested against the render)."""
    uv, vis = visible_pixels(frame, points)
    ax.scatter(uv[vis, 0], uv[vis, 1], s=size, c=colour, marker=".", linewidths=0, alpha=0.8, label=label)


def visible_pixels(frame: DepthFrame, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Image coordinates (N, 2) of world points (N, 3) in ``frame`` and a mask (N,) of those in the image and
    not hidden behind rendered geometry (depth test with ``OCCLUSION_TOL``)."""
    uv, depth = frame.pixel_coords(points)
    h, w = frame.depth_m.shape
    pix = np.round(uv).astype(np.int64)
    inside = (depth > 0) & (pix[:, 0] >= 0) & (pix[:, 0] < w) & (pix[:, 1] >= 0) & (pix[:, 1] < h)
    vis = np.zeros(len(uv), dtype=bool)
    seen = frame.depth_m[pix[inside, 1], pix[inside, 0]]
    vis[inside] = depth[inside] <= seen + OCCLUSION_TOL + 0.01 * depth[inside]
    return uv, vis


def _draw_task(ax: Axes, frame: DepthFrame, scene: SceneSpec) -> None:
    """The placement region (dashed outline on its table top) and the target (star + heading)."""
    task = scene.task
    if not task.region:
        return
    z = scene.table(task.region).top_z + 0.002
    x0, x1, y0, y1 = task.bounds or scene.table(task.region).bounds()
    corners = np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z], [x0, y0, z]])
    outline = _polyline(corners, 20)
    uv, depth = frame.pixel_coords(outline)
    uv[depth <= 0] = np.nan
    ax.plot(uv[:, 0], uv[:, 1], "--", color=REGION_COLOUR, linewidth=1.2, label=f"region {task.region}")
    if task.target is not None:
        tx, ty = task.target.xy
        yaw = task.target.yaw
        pts = np.array([[tx, ty, z], [tx + 0.08 * np.cos(yaw), ty + 0.08 * np.sin(yaw), z]])
        uv, _ = frame.pixel_coords(pts)
        ax.plot(uv[:, 0], uv[:, 1], "-", color=TARGET_COLOUR, linewidth=1.5)
        ax.plot(*uv[0], "*", color=TARGET_COLOUR, markersize=11, markeredgecolor="k", label="target")


def _polyline(corners: np.ndarray, per_edge: int) -> np.ndarray:
    """Points (K, 3) along the polyline through ``corners`` (densely, so edges bend right in perspective)."""
    t = np.linspace(0.0, 1.0, per_edge, endpoint=False)[:, None]
    segs = [a + t * (b - a) for a, b in itertools.pairwise(corners)]
    return np.concatenate([*segs, corners[-1:]])


def _save(fig: Figure, out: Path) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=DPI)
    return out


# ----------------------------------------------------------------------------- debugging pictures


def save_voxels_png(voxels: VoxelGrid, out: Path) -> Path:
    """Three max-projections of the occupancy (along object x, y, z) with the fill block outlined."""
    occ = voxels.occupancy.astype(np.uint8)
    dim, fill = occ.shape[0], voxels.fill
    lo = (dim - fill) // 2
    fig = Figure(figsize=(10.5, 3.9), dpi=DPI)
    views = ((0, "y", "z"), (1, "x", "z"), (2, "x", "y"))
    for i, (axis, hor, ver) in enumerate(views):
        ax = fig.add_subplot(1, 3, i + 1)
        ax.imshow(occ.max(axis=axis).T, origin="lower", cmap="Greys", vmin=0, vmax=1, interpolation="nearest")
        ax.add_patch(_block_outline(lo - 0.5, fill))
        ax.set_title(f"max along {'xyz'[axis]}", fontsize=9)
        ax.set_xlabel(f"i{hor}")
        ax.set_ylabel(f"i{ver}")
    dx, dy, dz = voxels.dims
    fig.suptitle(
        f"{int(occ.sum())} occupied   voxel {voxels.voxel_size * 1e3:.1f} mm   "
        f"dims {dx * 1e3:.0f} × {dy * 1e3:.0f} × {dz * 1e3:.0f} mm",
        fontsize=10,
    )
    fig.tight_layout()
    return _save(fig, out)


def _block_outline(lo: float, fill: int) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle((lo, lo), fill, fill, fill=False, edgecolor="tab:red", linestyle=":", linewidth=1.0)


def save_frames_png(frames: list[DepthFrame] | tuple[DepthFrame, ...], out: Path) -> Path:
    """Contact sheet of sensing views: per camera its RGB, metric depth and segmentation (body ids)."""
    n = max(len(frames), 1)
    fig = Figure(figsize=(9.0, 2.4 * n), dpi=DPI)
    for row, frame in enumerate(frames):
        depth = np.where(np.isfinite(frame.depth_m), frame.depth_m, np.nan)
        images = ((frame.rgb, None), (depth, "viridis"), (frame.seg, "tab20"))
        for col, (img, cmap) in enumerate(images):
            ax = fig.add_subplot(n, 3, 3 * row + col + 1)
            ax.imshow(img, cmap=cmap, interpolation="nearest")
            ax.set_axis_off()
        eye = ", ".join(f"{v:.2f}" for v in frame.camera.eye)
        fig.axes[3 * row].set_title(f"camera {row}: eye ({eye})", fontsize=8, loc="left")
    fig.tight_layout()
    return _save(fig, out)
