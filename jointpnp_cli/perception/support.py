"""Which table a sensed object stands on, from its segmented cloud and the known tables (furniture).

:func:`table_under`: among the tables whose footprint contains the centre of the cloud's bounding box (x, y), the
highest whose top lies at most ``below_tol`` above the cloud's lowest point — the table just below the object.
The object's bottom is rarely seen (occlusion), so there is no bound on how far above the top the lowest point may
be; a table more than ``below_tol`` *above* it cannot be under the object.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, TypeVar

from jointpnp_cli.perception.cloud import PointCloud, SensingError

BELOW_TOL = 0.01  # m: a table top may lie this far above the cloud's lowest point (depth noise, down-sampling)


class TableLike(Protocol):
    """A box table: footprint ``center ± size/2`` (world xy, m), top at ``top_z``."""

    @property
    def center(self) -> tuple[float, float]: ...
    @property
    def size(self) -> tuple[float, float]: ...
    @property
    def top_z(self) -> float: ...


T = TypeVar("T", bound=TableLike)


def table_under(cloud: PointCloud, tables: Sequence[T], below_tol: float = BELOW_TOL) -> T:
    """The table ``cloud`` stands on (see the module docstring); raises :class:`SensingError` when there is none."""
    if len(cloud) == 0:
        raise SensingError(f"{cloud.source or 'cloud'}: no points, so no table under it")
    pts = cloud.points
    x, y = 0.5 * (pts[:, :2].min(0) + pts[:, :2].max(0))
    low = float(pts[:, 2].min())
    under = [t for t in tables if _covers(t, float(x), float(y)) and t.top_z <= low + below_tol]
    if not under:
        raise SensingError(f"{cloud.source or 'cloud'}: no table under its centre ({x:.3f}, {y:.3f}) below z {low:.3f}")
    return max(under, key=lambda t: t.top_z)


def _covers(t: TableLike, x: float, y: float) -> bool:
    return abs(x - t.center[0]) <= t.size[0] / 2 and abs(y - t.center[1]) <= t.size[1] / 2
