"""Judging an executed pick and place from the simulation state (DESIGN §6 "Outcome").

:func:`judge` reads the world after :func:`~jointpnp_cli.execution.execute.execute` (release and settling done) and
the object poses and finger contacts recorded at the end of each phase:

* **grasp success**: at least 2 finger links on the object after the close, the object raised ≥ ``lift_min``
  after the lift, still touched by ≥ 2 finger links at the pre-place point (end of the transfer), and, when
  picking from clutter, no other object on the pick table knocked over by then;
* **place success**: grasp success, the object not lost on the way down, and after release and settling it
  rests on the placement surface (its contact distance to the region table's top within ``height_tol``, from
  Bullet's closest points with an upward normal — not from ``getAABB``, which for convex-hull meshes reaches
  ≈ 3 cm below the mesh; on a stack: touching the support block's top within ``height_tol`` and its lowest point
  within ``height_tol`` of the support's top, both from the true geometry), its centre (the centre of its true
  x-y extents) inside the region (``task.bounds`` or the region table's footprint) ± ``region_margin``, upright
  (tilt < ``tilt_max_deg`` from how it stood at the start — or, on a stack, from the planned orientation, which
  may lay it on a side), every other object still upright and within ``knocked_shift`` m of where it was, and
  for inline its centre within ``LINE_TOL`` of the line, its footprint overlapping none of the objects placed
  before it (:mod:`jointpnp_cli.execution.task_measures`, which also measures a stack's centre offset and a
  pack's achieved bounding-box area);
* **placement likelihood**: ``likelihood(pose)`` of the achieved 4×4 body pose when the placement succeeded, else
  0 (the callable comes from the caller, so this module does not import the planner).

Another object counts as knocked over when it tilted more than ``knocked_tilt_deg`` or moved more than
``knocked_shift`` m. Tilts are measured from each object's start orientation (the world-up direction at the
start, carried by the body's rotation), so bodies whose frame is not z-up are judged the same way.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.motion import OutcomeConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.footprint import centre_xy, extents, rests_on_top, surface_gap
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.execution.task_measures import LINE_TOL, TaskMeasures, measure
from jointpnp_cli.geometry import Pose, quat_to_matrix
from jointpnp_cli.scene.spec import SceneSpec, TaskSpec
from jointpnp_cli.sim.world import World

Likelihood = Callable[[np.ndarray], float]
MIN_FINGER_LINKS = 2  # finger links that must touch the object for it to count as held


class OutcomeReason(StrEnum):
    """Why an executed grasp or placement failed, as judged from the simulation."""

    ARM_BLOCKED = "arm_blocked"
    PICK_OBJECT_KNOCKED = "pick_object_knocked"
    GRASP_FAILED = "grasp_failed"
    NOT_LIFTED = "not_lifted"
    DROPPED_IN_TRANSFER = "dropped_in_transfer"
    KNOCKED_OVER_CLUTTER = "knocked_over_clutter"
    DROPPED_IN_DESCENT = "dropped_in_descent"
    NOT_ON_SURFACE = "not_on_surface"
    NOT_ON_STACK = "not_on_stack"
    OUTSIDE_REGION = "outside_region"
    FELL_OVER = "fell_over"
    EXPLODED = "exploded"  # the physics blew up (an object faster than execution.explosion_speed, or NaN)
    OFF_LINE = "off_line"
    OVERLAPS_PREVIOUS = "overlaps_previous"


@dataclass(frozen=True)
class Outcome:
    """The judgement of one execution. ``failure_stage`` is the phase where it failed (``approach``, ``close``,
    ``lift``, ``transfer``, ``descend``, ``place``, …) and ``failure_reason`` an :class:`OutcomeReason`, both "" on
    success. ``object_pose`` (4, 4): the pick object's final world pose (body frame); ``lifted_m``: its rise after
    the lift (m); ``tilt_deg``: its final tilt from its start orientation;
    ``surface_gap_m``: its contact distance to the region table's top (m; NaN: not above it);
    ``region_distance_m``: how far (m) its centre lies outside the region (≤ 0 inside); ``knocked_over``: the
    other objects knocked over, sorted; ``measures``: the task's own measures (:class:`TaskMeasures`)."""

    grasp_success: bool
    place_success: bool
    placement_likelihood: float
    knocked_over: tuple[str, ...]
    failure_stage: str
    failure_reason: str
    object_pose: np.ndarray
    lifted_m: float
    tilt_deg: float
    surface_gap_m: float
    region_distance_m: float
    measures: TaskMeasures = field(default_factory=TaskMeasures)

    def to_json(self) -> dict[str, Any]:
        return {
            "grasp_success": self.grasp_success, "place_success": self.place_success,
            "placement_likelihood": self.placement_likelihood, "knocked_over": list(self.knocked_over),
            "failure_stage": self.failure_stage, "failure_reason": self.failure_reason,
            "object_pose": self.object_pose.tolist(), "lifted_m": self.lifted_m, "tilt_deg": self.tilt_deg,
            "surface_gap_m": self.surface_gap_m, "region_distance_m": self.region_distance_m,
        } | self.measures.to_json()  # fmt: skip


# ----------------------------------------------------------------------------- measurements


def tilt_from(start: Pose, now: Pose) -> float:
    """Tilt (deg) of a body at ``now`` relative to how it stood at ``start``: the angle between world up and the
    body-fixed direction that was world up at the start."""
    up_in_body = quat_to_matrix(start.quat).T @ np.array([0.0, 0.0, 1.0])
    up_now = quat_to_matrix(now.quat) @ up_in_body
    return float(np.degrees(np.arccos(np.clip(up_now[2], -1.0, 1.0))))


def knocked(start: Pose, now: Pose, cfg: OutcomeConfig) -> bool:
    """Whether a body tilted more than ``knocked_tilt_deg`` or moved more than ``knocked_shift`` m."""
    shift = float(np.linalg.norm(now.position - start.position))
    return shift > cfg.knocked_shift or tilt_from(start, now) > cfg.knocked_tilt_deg


def knocked_objects(
    start: Mapping[str, Pose], now: Mapping[str, Pose], cfg: OutcomeConfig, among: set[str] | None = None
) -> tuple[str, ...]:
    """Names (sorted) of the objects of ``start`` (or of ``among``) knocked between ``start`` and ``now``."""
    names = set(start) if among is None else among & set(start)
    return tuple(sorted(n for n in names if n in now and knocked(start[n], now[n], cfg)))


def region_bounds(scene: SceneSpec, task: TaskSpec) -> tuple[float, float, float, float]:
    """(x_min, x_max, y_min, y_max) of the placement region: ``task.bounds`` or the region table's footprint."""
    return task.bounds if task.bounds is not None else scene.table(task.region).bounds()


def outside_distance(xy: np.ndarray, bounds: tuple[float, float, float, float]) -> float:
    """Signed distance (m) of ``xy`` outside the box ``bounds``: > 0 outside, ≤ 0 inside (minus the depth)."""
    x0, x1, y0, y1 = bounds
    dx, dy = max(x0 - xy[0], xy[0] - x1), max(y0 - xy[1], xy[1] - y1)
    if dx <= 0 and dy <= 0:
        return float(max(dx, dy))
    return float(np.hypot(max(dx, 0.0), max(dy, 0.0)))


def _rests_on(world: World, name: str, support: str, tol: float) -> bool:
    """Whether ``name`` rests on the object ``support``: touching its top (an upward contact within ``tol``) and
    its lowest point within ``tol`` of the support's highest (true geometry, not the margin-padded AABB)."""
    body, under = world.body_ids[name], world.body_ids[support]
    low, top = extents(world.client, body)[0][2], extents(world.client, under)[1][2]
    return rests_on_top(world.client, body, under, tol) and abs(top - low) <= tol


# ----------------------------------------------------------------------------- judgement


@dataclass(frozen=True)
class _Judged:
    stage: str
    reason: OutcomeReason


def _grasp_failure(ex: Execution, world: World, scene: SceneSpec, cfg: OutcomeConfig, lifted: float) -> _Judged | None:
    """Why the grasp failed (None when it succeeded), in execution order."""
    pick, start = ex.pick, ex.start_poses
    approach, close, lift, transfer = (ex.phase(n) for n in ("approach", "close", "lift", "transfer"))
    if ex.stop_reason == "exploded":
        return _Judged(ex.stopped_in, OutcomeReason.EXPLODED)
    if ex.stop_reason == "arm_blocked" and ex.stopped_in in ("to_pregrasp", "approach", "lift", "transfer", "adjust"):
        return _Judged(ex.stopped_in, OutcomeReason.ARM_BLOCKED)
    if approach is not None and knocked(start[pick], approach.poses[pick], cfg):
        return _Judged("approach", OutcomeReason.PICK_OBJECT_KNOCKED)
    if close is None or len(close.finger_contacts) < MIN_FINGER_LINKS:
        return _Judged("close", OutcomeReason.GRASP_FAILED)
    if lift is None or lifted < cfg.lift_min:
        return _Judged("lift", OutcomeReason.NOT_LIFTED)
    if ex.stop_reason == "object_lost" and ex.stopped_in in ("hold", "transfer", "adjust"):
        return _Judged(ex.stopped_in, OutcomeReason.DROPPED_IN_TRANSFER)
    if transfer is None or len(transfer.finger_contacts) < MIN_FINGER_LINKS:
        return _Judged("transfer", OutcomeReason.DROPPED_IN_TRANSFER)
    neighbours = {o.name for o in scene.objects if o.on == scene.object(pick).on and o.name != pick}
    if knocked_objects(start, transfer.poses, cfg, neighbours):
        return _Judged("transfer", OutcomeReason.KNOCKED_OVER_CLUTTER)
    return None


def _place_failure(ex: Execution, world: World, scene: SceneSpec, task: TaskSpec, cfg: OutcomeConfig,
                   support: str | None, upright: Pose, measures: TaskMeasures) -> _Judged | None:  # fmt: skip
    """Why the placement failed after a successful grasp (None when it succeeded), from the final state."""
    if ex.stopped_in == "descend":  # a stop after the release (retract) leaves a placement to judge
        return _Judged(
            "descend",
            OutcomeReason.DROPPED_IN_DESCENT if ex.stop_reason == "object_lost" else OutcomeReason(ex.stop_reason),
        )
    now = world.object_poses()
    others = set(ex.start_poses) - {ex.pick}
    if knocked_objects(ex.start_poses, now, cfg, others):  # the root cause when the object fell too
        return _Judged("place", OutcomeReason.KNOCKED_OVER_CLUTTER)
    if support is not None:
        if not _rests_on(world, ex.pick, support, cfg.height_tol):
            return _Judged("place", OutcomeReason.NOT_ON_STACK)
    elif not abs(_surface_gap(world, ex.pick, task)) <= cfg.height_tol:  # NaN (not above the table) fails too
        return _Judged("place", OutcomeReason.NOT_ON_SURFACE)
    if _region_distance(world, ex.pick, scene, task) > cfg.region_margin:
        return _Judged("place", OutcomeReason.OUTSIDE_REGION)
    if tilt_from(upright, now[ex.pick]) >= cfg.tilt_max_deg:
        return _Judged("place", OutcomeReason.FELL_OVER)
    if task.cost == "inline" and not measures.line_distance_m <= LINE_TOL:
        return _Judged("place", OutcomeReason.OFF_LINE)
    if measures.overlaps:
        return _Judged("place", OutcomeReason.OVERLAPS_PREVIOUS)
    return None


def _surface_gap(world: World, name: str, task: TaskSpec) -> float:
    """Contact distance (m) of the object to the region table's top (NaN: not above it)."""
    return surface_gap(world.client, world.body_ids[name], world.table_ids[task.region])


def _region_distance(world: World, name: str, scene: SceneSpec, task: TaskSpec) -> float:
    return outside_distance(centre_xy(world.client, world.body_ids[name]), region_bounds(scene, task))


def judge(
    world: World,
    scene: SceneSpec,
    pick: str,
    before: Mapping[str, Pose] | None,
    execution: Execution,
    cfg: Config | OutcomeConfig,
    likelihood: Likelihood | None = None,
    task: TaskSpec | None = None,
    support: str | None = None,
    upright: Pose | None = None,
    placed: tuple[str, ...] = (),
) -> Outcome:
    """Judge ``execution`` of ``pick`` in ``world`` (its state now: after the release and settling).

    ``before``: every object's world pose before the execution (None: the execution's ``start_poses``);
    ``cfg``: the whole config or its ``outcome`` group; ``likelihood``: G(4×4 achieved body pose, world) → [0, 1]
    (None: NaN for a success, unknown); ``task``: the task to judge against (default ``scene.task``);
    ``support``: the object the placement must rest on (a stack; None: the region table); ``upright``: the body
    pose whose world-up must stay up (default: the start pose; a stack's plan may lay a block on its side);
    ``placed``: the objects placed before this one (a sequence: an inline step must not overlap them).
    """
    ocfg = cfg.outcome if isinstance(cfg, Config) else cfg
    task = task or scene.task
    if before is not None:
        execution = _with_start(execution, before)
    start, final = execution.start_poses[pick], world.object_pose(pick)
    lift = execution.phase("lift")
    lifted = float(lift.poses[pick].position[2] - start.position[2]) if lift is not None else 0.0
    failure = _grasp_failure(execution, world, scene, ocfg, lifted)
    grasp_ok = failure is None
    measures = measure(world.client, world.body_ids, task, pick, placed, support)
    if failure is None:
        failure = _place_failure(execution, world, scene, task, ocfg, support, upright or start, measures)
    place_ok = failure is None
    pose = final.matrix()
    value = (math.nan if likelihood is None else float(likelihood(pose))) if place_ok else 0.0
    others = set(execution.start_poses) - {pick}
    return Outcome(
        grasp_ok, place_ok, value, knocked_objects(execution.start_poses, world.object_poses(), ocfg, others),
        failure.stage if failure else "", failure.reason if failure else "", pose, lifted,
        tilt_from(upright or start, final),
        _surface_gap(world, pick, task), _region_distance(world, pick, scene, task), measures,
    )  # fmt: skip


def _with_start(execution: Execution, before: Mapping[str, Pose]) -> Execution:
    return replace(execution, start_poses=dict(before))
