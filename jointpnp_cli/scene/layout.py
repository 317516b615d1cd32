"""2-D layout by rejection sampling of object footprints on table tops (world xy, m; yaw rad).

A footprint is a convex polygon: the oriented bounding rectangle of an upright object, or a circumscribed
16-gon for round bodies. Gaps are exact Euclidean distances between footprints. Every random choice comes
from the ``numpy.random.Generator`` passed in.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jointpnp_cli.scene.objects import ObjectModel
from jointpnp_cli.scene.spec import TableSpec

CIRCLE_SIDES = 16
EDGE_MARGIN = 0.02  # m: footprints keep this far inside their table's edges
Proposal = Callable[[np.random.Generator], tuple[np.ndarray, float]]


@dataclass(frozen=True)
class Placed:
    """An object laid out at ``xy`` (its body origin) with heading ``yaw``; ``poly`` (N, 2) its footprint."""

    name: str
    model: ObjectModel
    xy: tuple[float, float]
    yaw: float
    poly: np.ndarray

    @property
    def reach(self) -> float:
        """Radius (m) of the circle about ``xy`` that holds the footprint."""
        return float(np.linalg.norm(self.poly - np.asarray(self.xy), axis=1).max())

    def gap_to(self, other: Placed) -> float:
        """Exact gap (m) between the two footprints."""
        return gap(self.poly, other.poly)

    def gap_lower_bound(self, other: Placed) -> float:
        """A cheap lower bound of :meth:`gap_to` from the holding circles."""
        return float(np.hypot(self.xy[0] - other.xy[0], self.xy[1] - other.xy[1])) - self.reach - other.reach


def footprint(model: ObjectModel, xy: np.ndarray | tuple[float, float], yaw: float) -> np.ndarray:
    """Counter-clockwise footprint polygon (N, 2) of ``model`` standing upright at ``xy`` with ``yaw``."""
    if model.footprint == "circle":
        r = max(model.extents[0], model.extents[1]) / 2 / math.cos(math.pi / CIRCLE_SIDES)
        ang = np.arange(CIRCLE_SIDES) * 2 * math.pi / CIRCLE_SIDES
        local = r * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    else:
        hx, hy = model.extents[0] / 2, model.extents[1] / 2
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = math.cos(yaw), math.sin(yaw)
    return local @ np.array([[c, s], [-s, c]]) + np.asarray(xy, dtype=float)


def _separated(a: np.ndarray, b: np.ndarray) -> bool:
    """True when an edge normal of ``a`` or ``b`` separates the two convex polygons (SAT)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
        pa, pb = a @ normals.T, b @ normals.T
        if np.any((pa.max(axis=0) < pb.min(axis=0)) | (pb.max(axis=0) < pa.min(axis=0))):
            return True
    return False


def _point_edge_distance(points: np.ndarray, poly: np.ndarray) -> float:
    """Smallest distance from any of ``points`` (N, 2) to any edge of ``poly`` (M, 2)."""
    start = poly
    edge = np.roll(poly, -1, axis=0) - poly
    rel = points[:, None, :] - start[None, :, :]
    t = np.clip(np.einsum("nmk,mk->nm", rel, edge) / np.einsum("mk,mk->m", edge, edge), 0.0, 1.0)
    closest = start[None] + t[..., None] * edge[None]
    return float(np.linalg.norm(points[:, None, :] - closest, axis=-1).min())


def gap(a: np.ndarray, b: np.ndarray) -> float:
    """Distance (m) between two convex polygons; 0 if they touch or overlap."""
    if not _separated(a, b):
        return 0.0
    return min(_point_edge_distance(a, b), _point_edge_distance(b, a))


def inside(poly: np.ndarray, table: TableSpec, margin: float = EDGE_MARGIN) -> bool:
    """True when the whole footprint lies on ``table`` at least ``margin`` m inside its edges."""
    x0, x1, y0, y1 = table.bounds()
    return bool(
        poly[:, 0].min() >= x0 + margin
        and poly[:, 0].max() <= x1 - margin
        and poly[:, 1].min() >= y0 + margin
        and poly[:, 1].max() <= y1 - margin
    )


def support(poly: np.ndarray, centre: np.ndarray, direction: np.ndarray) -> float:
    """How far (m) ``poly`` reaches from ``centre`` along the unit ``direction``."""
    return float(((poly - centre) @ direction).max())


# ----------------------------------------------------------------------------- proposals


def in_band(
    table: TableSpec, r_range: tuple[float, float], bearing: float | None = None, half_width: float = math.pi
) -> Proposal:
    """Proposals uniform over the table, kept at a distance in ``r_range`` from the robot base (origin)
    and within ``half_width`` rad of the direction ``bearing`` (None: any direction)."""
    x0, x1, y0, y1 = table.bounds()
    ok = within(r_range, bearing, half_width)

    def propose(rng: np.random.Generator) -> tuple[np.ndarray, float]:
        for _ in range(10_000):
            xy = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
            yaw = float(rng.uniform(-math.pi, math.pi))
            if ok(xy):
                return xy, yaw
        raise ValueError(f"table {table.name} has (almost) no point {r_range} m from the robot base")

    return propose


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def next_to(anchors: list[Placed], model: ObjectModel, gap_range: tuple[float, float]) -> Proposal:
    """Proposals beside a random anchor, a gap drawn from ``gap_range`` away along a random direction
    (the gap measured along that direction; the exact gap is checked by :func:`place`)."""

    def propose(rng: np.random.Generator) -> tuple[np.ndarray, float]:
        anchor = anchors[int(rng.integers(len(anchors)))]
        yaw = float(rng.uniform(-math.pi, math.pi))
        phi = float(rng.uniform(-math.pi, math.pi))
        u = np.array([math.cos(phi), math.sin(phi)])
        centre = np.asarray(anchor.xy)
        own = footprint(model, np.zeros(2), yaw)
        dist = support(anchor.poly, centre, u) + support(own, np.zeros(2), -u) + rng.uniform(*gap_range)
        return centre + dist * u, yaw

    return propose


def place(
    rng: np.random.Generator,
    name: str,
    model: ObjectModel,
    table: TableSpec,
    propose: Proposal,
    placed: list[Placed],
    clearance: float,
    near: tuple[list[Placed], float, float] | None = None,
    where: Callable[[np.ndarray], bool] | None = None,
    tries: int = 400,
) -> Placed | None:
    """Draw up to ``tries`` proposals; return the first whose footprint lies on ``table``, at least
    ``clearance`` m from every footprint in ``placed``, with — given ``near = (anchors, lo, hi)`` — its
    smallest gap to the anchors in [lo, hi], and whose xy satisfies ``where``. None if none did."""
    for _ in range(tries):
        xy, yaw = propose(rng)
        xy = np.round(xy, 4)  # what a scene file keeps (0.1 mm, 1e-4 rad)
        yaw = round(yaw, 4)
        cand = Placed(name, model, (float(xy[0]), float(xy[1])), yaw, footprint(model, xy, yaw))
        if not inside(cand.poly, table) or (where is not None and not where(xy)):
            continue
        if any(cand.gap_lower_bound(p) < clearance and cand.gap_to(p) < clearance for p in placed):
            continue
        if near is not None and near[0] and not near[1] <= _nearest(cand, near[0], near[2]) <= near[2]:
            continue
        return cand
    return None


def _nearest(cand: Placed, others: list[Placed], horizon: float) -> float:
    """The smallest gap from ``cand`` to ``others``, or ``inf`` when all are surely beyond ``horizon``."""
    gaps = [cand.gap_to(p) for p in others if cand.gap_lower_bound(p) <= horizon]
    return min(gaps, default=math.inf)


def within(
    r_range: tuple[float, float], bearing: float | None = None, half_width: float = math.pi
) -> Callable[[np.ndarray], bool]:
    """A ``where`` test: xy at a distance in ``r_range`` from the base, within ``half_width`` of ``bearing``."""

    def test(xy: np.ndarray) -> bool:
        r = float(np.hypot(xy[0], xy[1]))
        off = 0.0 if bearing is None else abs(_wrap(math.atan2(xy[1], xy[0]) - bearing))
        return r_range[0] <= r <= r_range[1] and off <= half_width

    return test
