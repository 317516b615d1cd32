"""Geometry of simulated bodies as the judge measures it: from the collision shapes and the contacts, not
``getAABB``.

PyBullet's AABB of a body includes the collision margin and, for a rotated compound, the boxes of its rotated
parts: a convex-hull mesh resting on a table has an AABB ≈ 3 cm below the table top (pybullet_data's
``random_urdfs``, ``teddy_vhacd``), a yawed cup one ≈ 1 cm wider than the cup. So:

* :func:`body_points`: points on the body's collision geometry in the world — a mesh's hull vertices
  (``getMeshData``), a box's corners, rims of cylinders and capsules, points on spheres;
* :func:`extents`: their bounding box (the body's true axis-aligned extents), :func:`footprint` the convex hull
  of their x-y projection, :func:`overlap_depth` how far two footprints overlap (separating axes);
* :func:`surface_gap`: the signed distance (m) between the body and a table's top, from Bullet's closest points
  (the contact distance: ≈ 0 resting, < 0 penetrating), counting only points whose contact normal points up;
* :func:`rests_on_top`: whether a body touches another from above (an upward contact normal within ``tol``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

UP_NORMAL = 0.7  # a contact normal with z ≥ this (≈ 45°) is a top contact
RIM_POINTS = 32  # points per circle of a cylinder or capsule
SPHERE_POINTS = 64
REACH = 0.5  # m: closest points are searched this far

GEOM_SPHERE, GEOM_BOX, GEOM_CYLINDER, GEOM_MESH, GEOM_CAPSULE = 2, 3, 4, 5, 7  # pybullet.GEOM_*


def body_points(client: Any, body: int) -> np.ndarray:
    """Points (N, 3) on ``body``'s collision shapes (every link), world frame (m)."""
    out = []
    for link in range(-1, client.getNumJoints(body)):
        shapes = client.getCollisionShapeData(body, link)
        if not shapes:
            continue
        pos, quat = _link_pose(client, body, link)
        R = np.array(client.getMatrixFromQuaternion(quat)).reshape(3, 3)
        if any(s[2] == GEOM_MESH for s in shapes):
            _, verts = client.getMeshData(body, link)
            out.append(np.asarray(verts, dtype=np.float64).reshape(-1, 3) @ R.T + pos)
        for s in shapes:
            local = _primitive_points(s[2], s[3])
            if local is not None:
                Rs = np.array(client.getMatrixFromQuaternion(s[6])).reshape(3, 3)
                out.append((local @ Rs.T + np.asarray(s[5])) @ R.T + pos)
    return np.concatenate(out) if out else np.zeros((0, 3))


def extents(client: Any, body: int) -> tuple[np.ndarray, np.ndarray]:
    """The true axis-aligned box (low (3,), high (3,)) of ``body``'s collision geometry (world, m)."""
    pts = body_points(client, body)
    if len(pts) == 0:
        low, high = client.getAABB(body)
        return np.asarray(low), np.asarray(high)
    return pts.min(0), pts.max(0)


def centre_xy(client: Any, body: int) -> np.ndarray:
    """The centre (2,) of ``body``'s true x-y extents (world, m)."""
    low, high = extents(client, body)
    return 0.5 * (low[:2] + high[:2])


def footprint(client: Any, body: int) -> np.ndarray:
    """The convex hull (M, 2), counter-clockwise, of ``body``'s geometry projected on the table plane."""
    return convex_hull(body_points(client, body)[:, :2])


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (M, 2) of 2-D ``points`` (N, 2) (Andrew's monotone chain)."""
    pts = np.unique(np.round(np.asarray(points, dtype=np.float64), 6), axis=0)
    if len(pts) < 3:
        return pts

    def half(seq: np.ndarray) -> list[np.ndarray]:
        chain: list[np.ndarray] = []
        for p in seq:
            while len(chain) >= 2 and _cross(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def overlap_depth(a: np.ndarray, b: np.ndarray) -> float:
    """How far (m) two convex polygons (M, 2) overlap: the smallest overlap of their projections over the edge
    normals of both (> 0: they overlap by that much; ≤ 0: separated by that gap)."""
    depth = math.inf
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.column_stack([edges[:, 1], -edges[:, 0]])
        norms = np.linalg.norm(normals, axis=1)
        for n in normals[norms > 1e-12] / norms[norms > 1e-12, None]:
            pa, pb = a @ n, b @ n
            depth = min(depth, float(min(pa.max(), pb.max()) - max(pa.min(), pb.min())))
    return depth


def surface_gap(client: Any, body: int, table: int) -> float:
    """Signed distance (m) from ``body`` to the top of the table body ``table``: the smallest Bullet closest-point
    distance among the points whose normal (from the table to the body) points up; NaN when the body is nowhere
    above the table's top within ``REACH``."""
    pts = client.getClosestPoints(body, table, REACH)
    up = [p[8] for p in pts if p[7][2] >= UP_NORMAL]
    return float(min(up)) if up else math.nan


def rests_on_top(client: Any, body: int, support: int, tol: float) -> bool:
    """Whether ``body`` touches ``support`` from above: a closest point within ``tol`` whose normal (from the
    support to the body) points up."""
    pts = client.getClosestPoints(body, support, tol)
    return any(p[8] <= tol and p[7][2] >= UP_NORMAL for p in pts)


# ----------------------------------------------------------------------------- helpers


def _link_pose(client: Any, body: int, link: int) -> tuple[np.ndarray, Any]:
    """The pose of ``link``'s inertial frame (the frame of its collision shapes' local frames)."""
    if link == -1:
        pos, quat = client.getBasePositionAndOrientation(body)
    else:
        state = client.getLinkState(body, link)
        pos, quat = state[0], state[1]
    return np.asarray(pos, dtype=np.float64), quat


def _primitive_points(geom: int, dims: Any) -> np.ndarray | None:
    """Points (N, 3) on a primitive in its own frame (None for a mesh)."""
    if geom == GEOM_BOX:
        half = np.asarray(dims[:3], dtype=np.float64) / 2
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    if geom == GEOM_SPHERE:
        return _sphere(float(dims[0]))
    if geom in (GEOM_CYLINDER, GEOM_CAPSULE):
        length, radius = float(dims[0]), float(dims[1])
        a = np.linspace(0, 2 * math.pi, RIM_POINTS, endpoint=False)
        ring = np.column_stack([radius * np.cos(a), radius * np.sin(a)])
        if geom == GEOM_CYLINDER:
            return np.vstack([np.column_stack([ring, np.full(len(a), z)]) for z in (-length / 2, length / 2)])
        return np.vstack([_sphere(radius) + [0.0, 0.0, z] for z in (-length / 2, length / 2)])
    return None


def _sphere(radius: float) -> np.ndarray:
    """Fibonacci points on a sphere."""
    k = np.arange(SPHERE_POINTS) + 0.5
    z = 1 - 2 * k / SPHERE_POINTS
    r, phi = np.sqrt(1 - z * z), math.pi * (1 + 5**0.5) * k
    poles = np.vstack([np.eye(3), -np.eye(3)])  # the extremes along each axis exactly
    return radius * np.vstack([np.column_stack([r * np.cos(phi), r * np.sin(phi), z]), poles])


def _cross(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
