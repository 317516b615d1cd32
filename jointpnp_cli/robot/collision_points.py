"""Points on a URDF link's collision shapes, in the link frame (m): what PyBullet collides with, sampled.

Boxes, cylinders and spheres by their surfaces; a mesh by the surface of its vertices' convex hull (PyBullet
collides a moving body's mesh as that hull). The points are the hull's corners (thinned to ``spacing / 4`` apart:
a plane such as a table top is nearest a convex shape at a corner, so a clearance from a plane is exact up to the
thinning) and a uniform sampling of its faces at about one point per ``spacing²``, with a fixed seed, so the
points are the same in every process.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull

from jointpnp_cli.geometry import make_transform, quat_from_euler


def link_collision_points(urdf: Path, link: str, spacing: float) -> np.ndarray:
    """``(N, 3)`` points on every collision shape of ``link`` (its frame); ``(0, 3)`` without any."""
    node = next((n for n in ET.parse(urdf).getroot().iter("link") if n.get("name") == link), None)
    if node is None:
        raise KeyError(f"{urdf}: no link {link!r}")
    parts = [_shape_points(c, urdf.parent, spacing) for c in node.findall("collision")]
    return np.concatenate(parts) if parts else np.zeros((0, 3))


def _shape_points(collision: ET.Element, folder: Path, spacing: float) -> np.ndarray:
    origin = collision.find("origin")
    xyz, rpy = ([float(v) for v in (origin.get(k, "0 0 0") if origin is not None else "0 0 0").split()]
                for k in ("xyz", "rpy"))  # fmt: skip
    pose = make_transform(xyz, quat_from_euler(*rpy))
    geometry = collision.find("geometry")
    shape = geometry[0] if geometry is not None and len(geometry) else None
    if shape is None:
        return np.zeros((0, 3))
    local = _hull_points(_vertices(shape, folder), spacing)
    return local @ pose[:3, :3].T + pose[:3, 3]


def _vertices(shape: ET.Element, folder: Path) -> np.ndarray:
    """Points whose convex hull is the shape (primitives: their corners, or rings for round ones)."""
    if shape.tag == "box":
        half = np.array([float(v) for v in shape.get("size", "0 0 0").split()]) / 2
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    if shape.tag in ("cylinder", "sphere"):
        r = float(shape.get("radius", "0"))
        t = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        if shape.tag == "cylinder":
            h = float(shape.get("length", "0")) / 2
            rings = [np.column_stack([r * np.cos(t), r * np.sin(t), np.full_like(t, z)]) for z in (-h, h)]
            return np.concatenate(rings)
        u = np.linspace(-1, 1, 13)
        return np.array([[r * math.sqrt(1 - z * z) * math.cos(a), r * math.sqrt(1 - z * z) * math.sin(a), r * z]
                         for z in u for a in t])  # fmt: skip
    if shape.tag == "mesh":
        name = str(shape.get("filename", "")).removeprefix("package://")
        path = Path(name) if Path(name).is_absolute() else folder / name
        scale = np.array([float(v) for v in shape.get("scale", "1 1 1").split()])
        return _obj_vertices(path) * scale
    raise ValueError(f"unsupported collision geometry <{shape.tag}>")


def _obj_vertices(path: Path) -> np.ndarray:
    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.asarray(rows, dtype=float)


def _thinned(points: np.ndarray, spacing: float) -> np.ndarray:
    """A greedy subset of ``points`` (in order) no two of which are closer than ``spacing``."""
    kept: list[np.ndarray] = []
    for p in points:
        if all(np.linalg.norm(p - q) >= spacing for q in kept):
            kept.append(p)
    return np.array(kept).reshape(-1, 3)


def _hull_points(vertices: np.ndarray, spacing: float) -> np.ndarray:
    """The corners of the convex hull of ``vertices`` (thinned to ``spacing / 4``) and uniform points on its faces
    (fixed seed)."""
    hull = ConvexHull(vertices)
    corners = _thinned(vertices[np.sort(hull.vertices)], spacing / 4)
    tri = vertices[hull.simplices]  # (F, 3, 3)
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    n = max(1, math.ceil(area.sum() / spacing**2))
    rng = np.random.default_rng(0)
    face = rng.choice(len(tri), size=n, p=area / area.sum())
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tri[face]
    samples = t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])
    return np.concatenate([corners, samples])
