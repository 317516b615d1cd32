"""A picture of the scene SDF: a horizontal slice as a heat map, its zero level, and the hand points over it.

Drawn with matplotlib's object API (``Figure`` + Agg), never pyplot's global state. Colours: blue free,
red inside, white at the surface; the zero level is a black line, the clearance levels (15 and 25 mm,
DESIGN §6) thin dashed lines. Hand points (world) are dots coloured by their own scene SDF: green clear of
``clearance``, orange closer, red inside; dots within ``SLICE_BAND`` of the slice height are drawn larger.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from matplotlib.colors import TwoSlopeNorm
from matplotlib.figure import Figure

from jointpnp_cli.mapping.scene_sdf import SceneSDF

LEVELS = (0.015, 0.025)  # m, object–scene and hand–scene clearances
SLICE_BAND = 0.01  # m
DPI = 100


def scene_extent(scene: SceneSDF, margin: float = 0.05) -> tuple[float, float, float, float]:
    """World ``(x_min, x_max, y_min, y_max)`` covering every grid box and table top, plus ``margin``."""
    xs: list[float] = []
    ys: list[float] = []
    for grid in scene.grids.values():
        corners = grid.corners_world().cpu()
        xs += corners[:, 0].tolist()
        ys += corners[:, 1].tolist()
    for t in scene.tables:
        xs += [t.center[0] - t.size[0] / 2, t.center[0] + t.size[0] / 2]
        ys += [t.center[1] - t.size[1] / 2, t.center[1] + t.size[1] / 2]
    if not xs:
        return (-0.5, 0.5, -0.5, 0.5)
    return (min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin)


def slice_values(
    scene: SceneSDF, z: float, extent: tuple[float, float, float, float], step: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Scene SDF on the horizontal plane at height ``z``: ``(xs (W,), ys (H,), values (H, W))`` in m."""
    xs = np.arange(extent[0], extent[1] + 1e-9, step)
    ys = np.arange(extent[2], extent[3] + 1e-9, step)
    gx, gy = np.meshgrid(xs, ys)
    pts = torch.tensor(np.stack([gx, gy, np.full_like(gx, z)], -1).reshape(-1, 3), dtype=torch.float32)
    with torch.no_grad():
        value, _ = scene.query(pts)
    return xs, ys, value.cpu().numpy().reshape(gx.shape)


def _draw_hand(ax: object, scene: SceneSDF, pts: np.ndarray, z: float, clearance: float) -> None:
    with torch.no_grad():
        value = scene.query(torch.tensor(pts, dtype=torch.float32))[0].cpu().numpy()
    colours = np.where(value < 0, "#d62728", np.where(value < clearance, "#ff7f0e", "#2ca02c"))
    sizes = np.where(np.abs(pts[:, 2] - z) < SLICE_BAND, 14.0, 4.0)
    ax.scatter(pts[:, 0], pts[:, 1], s=sizes, c=colours, edgecolors="black", linewidths=0.2, zorder=3)  # type: ignore[attr-defined]


def save_sdf_slice_png(
    scene: SceneSDF,
    out: Path | str,
    z: float = 0.05,
    hand_points_world: np.ndarray | torch.Tensor | None = None,
    extent: tuple[float, float, float, float] | None = None,
    step: float = 0.002,
    clearance: float = 0.025,
    title: str | None = None,
) -> Path:
    """Write the slice at height ``z`` (m) of ``scene`` as a PNG ``out``; returns the path.

    ``hand_points_world`` ``(N, 3)`` (world, m) are drawn over it; ``extent`` defaults to
    :func:`scene_extent`; ``step`` is the pixel size (m).
    """
    extent = extent or scene_extent(scene)
    xs, ys, values = slice_values(scene, z, extent, step)
    width = 7.0
    height = width * (extent[3] - extent[2]) / (extent[1] - extent[0]) + 0.8
    fig = Figure(figsize=(width + 1.2, max(height, 3.0)), dpi=DPI)
    ax = fig.add_subplot()
    trunc = scene.truncation
    norm = TwoSlopeNorm(vmin=-min(trunc, 0.05), vcenter=0.0, vmax=trunc)
    image = ax.imshow(values, origin="lower", extent=extent, cmap="RdBu", norm=norm, interpolation="nearest")
    if values.min() < 0 < values.max():
        ax.contour(xs, ys, values, levels=[0.0], colors="black", linewidths=1.2)
    ax.contour(xs, ys, values, levels=list(LEVELS), colors="black", linewidths=0.5, linestyles="dashed")
    if hand_points_world is not None:
        pts = torch.as_tensor(hand_points_world).detach().cpu().reshape(-1, 3).numpy()
        _draw_hand(ax, scene, pts, z, clearance)
    fig.colorbar(image, ax=ax, label="signed distance (m)")
    ax.set_xlabel("world x (m)")
    ax.set_ylabel("world y (m)")
    ax.set_title(title or f"scene SDF at z = {z:.3f} m ({len(scene.grids)} objects, {len(scene.tables)} tables)")
    ax.set_aspect("equal")
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    return path
