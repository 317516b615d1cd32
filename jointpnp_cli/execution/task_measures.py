"""What a placement achieved for its task, measured in the simulation after settling (true geometry,
:mod:`jointpnp_cli.execution.footprint`):

* inline: ``line_distance_m`` — the object's centre (the centre of its true x-y extents) from the task's line, and
  ``overlaps`` — the objects placed before it whose footprints (convex hulls of their geometry's projection on the
  table) overlap its own by more than ``OVERLAP_TOL``; a step succeeds only within ``LINE_TOL`` of the line and
  overlapping none;
* stack: ``support_offset_m`` — the x-y distance of its centre from the centre of the block it rests on (reported;
  success is resting on that block's top);
* pack: ``pack_area_m2`` — the area of the x-y box around the cluster's objects and the placed object (Eq. 8's
  L_E·W_E, achieved), next to ``cluster_area_m2`` (the cluster's alone, the floor) and ``planned_pack_area_m2``
  (the same box the planner computed from its sensed cluster and the planned object box, set by the trial);
  success is the common one (resting upright inside the region), the areas say how tight the packing was.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from jointpnp_cli.execution.footprint import centre_xy, extents, footprint, overlap_depth
from jointpnp_cli.scene.spec import TaskSpec

LINE_TOL = 0.02  # m: an inline step's object centre must lie within this of the line (config: outcome.line_tol)
OVERLAP_TOL = 0.002  # m: footprints may overlap this much (contact, solver penetration) without counting


@dataclass(frozen=True)
class TaskMeasures:
    """See the module docstring; NaN (or ``()``) where the task has no such measure. m and m²."""

    line_distance_m: float = math.nan
    overlaps: tuple[str, ...] = ()
    support_offset_m: float = math.nan
    pack_area_m2: float = math.nan
    cluster_area_m2: float = math.nan
    planned_pack_area_m2: float = math.nan

    def to_json(self) -> dict[str, Any]:
        out = dataclasses.asdict(self)
        out["overlaps"] = list(self.overlaps)
        return out


def measure(
    client: Any, bodies: dict[str, int], task: TaskSpec, pick: str, placed: Sequence[str] = (),
    support: str | None = None,
) -> TaskMeasures:  # fmt: skip
    """The :class:`TaskMeasures` of ``pick`` (body ids by name in ``bodies``) for ``task`` now; ``placed``: the
    objects placed before it (a sequence); ``support``: the object it should rest on (a stack)."""
    body = bodies[pick]
    if task.cost == "inline" and "line" in task.extra:
        line = task.extra["line"]
        dist = line_distance(centre_xy(client, body), line["point"], float(line["angle"]))
        mine = footprint(client, body)
        depth = {n: overlap_depth(mine, footprint(client, bodies[n])) for n in placed if n in bodies}
        over = tuple(n for n, d in depth.items() if d > OVERLAP_TOL)
        return TaskMeasures(line_distance_m=dist, overlaps=over)
    if task.cost == "stack" and support is not None and support in bodies:
        offset = float(np.linalg.norm(centre_xy(client, body) - centre_xy(client, bodies[support])))
        return TaskMeasures(support_offset_m=offset)
    if task.cost == "pack":
        cluster = [bodies[n] for n in task.extra.get("cluster", ()) if n in bodies]
        return TaskMeasures(pack_area_m2=box_area(client, [*cluster, body]), cluster_area_m2=box_area(client, cluster))
    return TaskMeasures()


def line_distance(xy: np.ndarray, point: Sequence[float], angle: float) -> float:
    """Distance (m) of ``xy`` from the line through ``point`` with direction ``angle`` (rad from world +x)."""
    d = np.asarray(xy, dtype=np.float64) - np.asarray(point, dtype=np.float64)
    return float(abs(-math.sin(angle) * d[0] + math.cos(angle) * d[1]))


def box_area(client: Any, bodies: Sequence[int]) -> float:
    """Area (m²) of the x-y box around the true extents of ``bodies`` (NaN: none)."""
    if not bodies:
        return math.nan
    boxes = [extents(client, b) for b in bodies]
    low = np.min([lo[:2] for lo, _ in boxes], axis=0)
    high = np.max([hi[:2] for _, hi in boxes], axis=0)
    return float(np.prod(high - low))
