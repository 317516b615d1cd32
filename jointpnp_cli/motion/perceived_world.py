"""The perceived world as convex collision hulls, for the motion checker (DESIGN §6 "Motion").

This module owns the hull construction: every sensed object becomes the convex hull of its cloud together with
that cloud projected straight down onto its supporting table top (which fills the unseen back and bottom), in a
frame of its own (the pick object's is the sensed object frame of the plan, so that ``palm_in_object`` carries
it); every table becomes the hull of its box from the floor up to ``top_z`` (so that it is inflated like the
objects). :class:`~jointpnp_cli.motion.checker.MotionChecker` turns the hulls into PyBullet bodies.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from jointpnp_cli.geometry import make_transform
from jointpnp_cli.scene.spec import TableSpec
from jointpnp_cli.sim.world import FLOOR_Z


@dataclass(frozen=True)
class Hull:
    """A collision hull: ``vertices`` (M, 3) m in its body frame, whose world pose is ``pose`` (4, 4)."""

    name: str
    pose: np.ndarray
    vertices: np.ndarray


def supporting_top(points: np.ndarray, tables: Sequence[TableSpec]) -> float:
    """Top z (m) of the highest table whose footprint holds the cloud's (N, 3) mean xy; the cloud's lowest z if
    none does."""
    x, y = points[:, :2].mean(0)
    tops = [t.top_z for t in tables if t.contains((float(x), float(y)))]
    return max(tops) if tops else float(points[:, 2].min())


def object_hull(name: str, points: np.ndarray, tables: Sequence[TableSpec], frame: np.ndarray | None = None) -> Hull:
    """The hull of a world cloud (N ≥ 1, 3) and its projection onto the supporting table top, expressed in
    ``frame`` (4, 4, world; default: axis-aligned at the cloud's mean). Degenerate clouds are jittered by Qhull."""
    pts = np.asarray(points, dtype=float)
    floor = np.column_stack([pts[:, :2], np.full(len(pts), min(supporting_top(pts, tables), pts[:, 2].min()))])
    both = np.concatenate([pts, floor])
    if frame is None:
        frame = make_transform(both.mean(0))
    local = (both - frame[:3, 3]) @ frame[:3, :3]
    try:
        verts = local[ConvexHull(local).vertices]
    except QhullError:
        verts = local[ConvexHull(local, qhull_options="QJ").vertices]
    return Hull(name, np.asarray(frame, dtype=float), verts)


def table_hull(name: str, table: TableSpec) -> Hull:
    """Table ``table`` as the hull ``name`` of a box from the floor (``FLOOR_Z``) up to its top."""
    size = np.array([table.size[0], table.size[1], table.top_z - FLOOR_Z])
    pose = make_transform([table.center[0], table.center[1], (table.top_z + FLOOR_Z) / 2])
    corners = np.array(list(itertools.product((-0.5, 0.5), repeat=3))) * size
    return Hull(name, pose, corners)
