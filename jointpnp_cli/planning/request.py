"""What the planner is asked, as opposed to what it sees: :class:`PlanRequest`.

A request holds the known furniture (the tables), the task (its cost kind, α, region and the task's own geometry —
target, line, stack spot — and the *names* of the objects it is about) and the pick object's name. It has no field
that could hold an object's pose, model, size or table: everything about the objects comes from the sensed
:class:`~jointpnp_cli.perception.sense.Observation` next to it. A :class:`~jointpnp_cli.scene.spec.SceneSpec` stops
at the world builder and the judge; :meth:`PlanRequest.from_scene` is the one place a scene file becomes a request,
and it copies only those fields.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from jointpnp_cli.scene.spec import SceneSpec, TableSpec, TargetSpec, TaskSpec

XY = tuple[float, float]


@dataclass(frozen=True)
class LineSpec:
    """An inline task's line: through ``point`` (world xy, m) with direction ``angle`` (rad from world +x)."""

    point: XY
    angle: float


@dataclass(frozen=True)
class TaskRequest:
    """The task without any object pose. ``cost``: target | pack | stack | inline; ``alpha`` of G = exp(−α·H);
    ``region``: the table whose top is the placement set, narrowed by ``bounds`` (x_min, x_max, y_min, y_max);
    ``sequence``: the pick order (names); ``target`` (target), ``cluster`` (pack: names of the cluster's objects,
    whose footprints come from sensing), ``line`` (inline), ``stack_xy`` (stack: where the stack stands)."""

    cost: str
    region: str
    alpha: float = 1.0
    bounds: tuple[float, float, float, float] | None = None
    sequence: tuple[str, ...] = ()
    target: TargetSpec | None = None
    cluster: tuple[str, ...] = ()
    line: LineSpec | None = None
    stack_xy: XY | None = None

    @staticmethod
    def from_spec(task: TaskSpec, scene_name: str = "") -> TaskRequest:
        """The request's task of a scene file's ``task``; raises ValueError when its cost's geometry is missing."""
        extra: dict[str, Any] = task.extra
        try:
            line = extra.get("line")
            stack = extra.get("stack")
            out = TaskRequest(
                cost=task.cost, region=task.region, alpha=float(task.alpha), bounds=task.bounds,
                sequence=tuple(task.sequence), target=task.target,
                cluster=tuple(str(n) for n in extra.get("cluster", ())),
                line=None if line is None else LineSpec(_xy(line["point"]), float(line["angle"])),
                stack_xy=None if stack is None else _xy(stack["xy"]),
            )  # fmt: skip
        except (KeyError, TypeError, IndexError, ValueError) as exc:
            raise ValueError(f"scene {scene_name}: a {task.cost} task has a malformed {exc}") from None
        missing = {"target": out.target, "inline": out.line, "stack": out.stack_xy}.get(task.cost, True)
        if missing is None or (task.cost == "pack" and not out.cluster):
            field = {"target": "task.target", "inline": "task.line", "stack": "task.stack.xy"}.get(task.cost)
            raise ValueError(f"scene {scene_name}: a {task.cost} task lacks {field or 'task.cluster'}")
        return out


@dataclass(frozen=True)
class PlanRequest:
    """The planner's question: ``tables`` (known furniture), ``task``, ``pick`` (the name of the object to pick;
    the sensed clouds are keyed by name) and ``scene_name`` (for the plan's record)."""

    scene_name: str
    tables: tuple[TableSpec, ...]
    task: TaskRequest
    pick: str

    @staticmethod
    def from_scene(scene: SceneSpec, pick: str | None = None) -> PlanRequest:
        """The request of a scene file: its tables, its task (no object poses) and the pick object's name
        (``pick``, default the scene's first pick object)."""
        tables = tuple(TableSpec(t.name, t.center, t.size, t.top_z) for t in scene.tables)
        task = TaskRequest.from_spec(scene.task, scene.name)
        return PlanRequest(scene.name, tables, task, pick if pick is not None else scene.pick.name)

    def for_pick(self, pick: str) -> PlanRequest:
        """The same request for another pick object (a sequence's next step)."""
        return replace(self, pick=pick)

    def table(self, name: str) -> TableSpec:
        return next(t for t in self.tables if t.name == name)

    @property
    def region_table(self) -> TableSpec:
        return self.table(self.task.region)

    @property
    def region(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the placement set: ``task.bounds`` or the region table's footprint."""
        return self.task.bounds if self.task.bounds is not None else self.region_table.bounds()


def _xy(p: Any) -> XY:
    return (float(p[0]), float(p[1]))
