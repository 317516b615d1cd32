"""Scene files (DESIGN §5): typed dataclasses (objects: object_spec), loading, validation naming file and field.

``load_scene(path)`` returns a :class:`SceneSpec` or raises :class:`InputError` listing *every*
problem found (file, dotted field, what was expected). Fields beyond the schema are kept in
``extra`` so that suites may carry their own information.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from jointpnp_cli.errors import InputError
from jointpnp_cli.scene.fields import FieldReader, dump_yaml, read_yaml
from jointpnp_cli.scene.object_spec import ROLES as ROLES
from jointpnp_cli.scene.object_spec import ObjectSpec, parse_object

COSTS = ("target", "pack", "stack", "inline")


@dataclass(frozen=True)
class TableSpec:
    """A box table; its top surface is at ``top_z``; ``center``/``size`` are its (x, y) footprint in m."""

    name: str
    center: tuple[float, float]
    size: tuple[float, float]
    top_z: float = 0.0

    def contains(self, xy: tuple[float, float] | list[float], margin: float = 0.0) -> bool:
        return all(abs(xy[i] - self.center[i]) <= self.size[i] / 2 - margin for i in range(2))

    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the top surface."""
        cx, cy = self.center
        hx, hy = self.size[0] / 2, self.size[1] / 2
        return (cx - hx, cx + hx, cy - hy, cy + hy)


@dataclass(frozen=True)
class TargetSpec:
    xy: tuple[float, float]
    yaw: float = 0.0


@dataclass(frozen=True)
class TaskSpec:
    """The placement task. ``region`` names a table; ``bounds`` (x_min, x_max, y_min, y_max) narrows it."""

    cost: str
    region: str
    alpha: float = 1.0
    target: TargetSpec | None = None
    bounds: tuple[float, float, float, float] | None = None
    sequence: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole depth camera looking from ``eye`` at ``target`` (world, m); ``fov`` vertical, degrees."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    fov: float = 55.0
    width: int = 320
    height: int = 240
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class SceneSpec:
    """One scene file, validated. ``cameras`` is None for ``cameras: default``."""

    name: str
    suite: str
    seed: int
    tables: tuple[TableSpec, ...]
    objects: tuple[ObjectSpec, ...]
    task: TaskSpec
    cameras: tuple[CameraSpec, ...] | None = None
    level: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    path: Path | None = None

    def table(self, name: str) -> TableSpec:
        return next(t for t in self.tables if t.name == name)

    def object(self, name: str) -> ObjectSpec:
        return next(o for o in self.objects if o.name == name)

    @property
    def pick_objects(self) -> tuple[ObjectSpec, ...]:
        """Objects to pick, in task order (``task.sequence`` when given)."""
        if self.task.sequence:
            return tuple(self.object(n) for n in self.task.sequence)
        return tuple(o for o in self.objects if o.role == "pick")

    @property
    def pick(self) -> ObjectSpec:
        return self.pick_objects[0]

    @property
    def base_dir(self) -> Path:
        return self.path.parent if self.path else Path.cwd()

    def to_dict(self) -> dict[str, Any]:
        """The YAML form (inverse of :func:`parse_scene`)."""
        return scene_to_dict(self)


# ----------------------------------------------------------------------------- loading


def load_scene(path: str | Path) -> SceneSpec:
    """Read and validate a scene YAML file."""
    path = Path(path)
    src = str(path)
    if not path.is_file():
        raise InputError.single(src, "file", "an existing scene YAML file", "no such file")
    try:
        data = read_yaml(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, OSError) as exc:
        raise InputError.single(src, "file", "a readable UTF-8 text file", type(exc).__name__) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else "file"
        raise InputError.single(src, where, "valid YAML", str(getattr(exc, "problem", exc))) from None
    return parse_scene(data, src, path)


def save_scene(scene: SceneSpec, path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dump_yaml(scene.to_dict()))


def parse_scene(data: Any, src: str = "<scene>", path: Path | None = None) -> SceneSpec:
    """Validate a parsed YAML mapping; raise :class:`InputError` with every problem found."""
    v = FieldReader(src)
    if not isinstance(data, dict):
        raise InputError.single(src, "(top level)", "a mapping with name, tables, objects, task", type(data).__name__)
    name = v.string(data, "name", "name")
    tables = v.items(data, "tables", _parse_table)
    objects = v.items(data, "objects", parse_object)
    task = v.sub(data, "task", _parse_task)
    cameras = _parse_cameras(v, data.get("cameras", "default"))
    scene = SceneSpec(
        name=name or "",
        suite=str(data.get("suite", "custom")),
        seed=v.integer(data, "seed", "seed", default=0),
        tables=tuple(tables),
        objects=tuple(objects),
        task=task or TaskSpec(cost="target", region=""),
        cameras=cameras,
        level=v.integer(data, "level", "level", default=None),
        extra={k: val for k, val in data.items() if k not in _TOP_KEYS},
        path=path,
    )
    _check_references(v, scene)
    if v.problems:
        raise InputError(v.problems)
    return scene


_TOP_KEYS = {"name", "suite", "seed", "tables", "objects", "task", "cameras", "level"}


def _parse_table(v: FieldReader, d: dict, fld: str) -> TableSpec:
    v.unknown(d, {"name", "center", "size", "top_z"}, fld)
    size = v.vector(d, "size", f"{fld}.size", 2)
    if any(s <= 0 for s in size):
        v.fail(f"{fld}.size", "two positive lengths (m)", list(size))
    return TableSpec(
        name=v.string(d, "name", f"{fld}.name") or "",
        center=v.vector(d, "center", f"{fld}.center", 2),
        size=size,
        top_z=v.number(d, "top_z", f"{fld}.top_z", default=0.0),
    )


def _parse_task(v: FieldReader, d: dict, fld: str) -> TaskSpec:
    known = {"cost", "alpha", "target", "region", "bounds", "sequence"}
    cost = v.string(d, "cost", f"{fld}.cost") or ""
    if cost and cost not in COSTS:
        v.fail(f"{fld}.cost", "one of " + ", ".join(COSTS), cost)
    target = None
    if "target" in d:
        target = v.sub(d, "target", lambda vv, t, _: _parse_target(vv, t, f"{fld}.target"))
    elif cost == "target":
        v.fail(f"{fld}.target", "{xy: [x, y], yaw: θ} (required when cost is target)", "missing")
    bounds = v.vector(d, "bounds", f"{fld}.bounds", 4) if "bounds" in d else None
    if bounds and not (bounds[0] < bounds[1] and bounds[2] < bounds[3]):
        v.fail(f"{fld}.bounds", "[x_min, x_max, y_min, y_max] with min < max", list(bounds))
    sequence = d.get("sequence", [])
    if not isinstance(sequence, list) or not all(isinstance(s, str) for s in sequence):
        v.fail(f"{fld}.sequence", "a list of object names", sequence)
        sequence = []
    return TaskSpec(
        cost=cost,
        region=v.string(d, "region", f"{fld}.region") or "",
        alpha=v.number(d, "alpha", f"{fld}.alpha", default=1.0, positive=True),
        target=target,
        bounds=bounds,
        sequence=tuple(sequence),
        extra={k: val for k, val in d.items() if k not in known},
    )


def _parse_target(v: FieldReader, d: dict, fld: str) -> TargetSpec:
    v.unknown(d, {"xy", "yaw"}, fld)
    return TargetSpec(xy=v.vector(d, "xy", f"{fld}.xy", 2), yaw=v.number(d, "yaw", f"{fld}.yaw", default=0.0))


def _parse_cameras(v: FieldReader, val: Any) -> tuple[CameraSpec, ...] | None:
    if val == "default":
        return None
    if not isinstance(val, list):
        v.fail("cameras", "'default' or a non-empty list of {eye, target, fov, width, height}", val)
        return None
    return tuple(v.items({"cameras": val}, "cameras", _parse_camera))


def _parse_camera(v: FieldReader, d: dict, fld: str) -> CameraSpec:
    v.unknown(d, {"eye", "target", "fov", "width", "height", "up"}, fld)
    return CameraSpec(
        eye=v.vector(d, "eye", f"{fld}.eye", 3),
        target=v.vector(d, "target", f"{fld}.target", 3),
        fov=v.number(d, "fov", f"{fld}.fov", default=55.0, positive=True),
        width=_pixels(v, d, "width", f"{fld}.width", 320),
        height=_pixels(v, d, "height", f"{fld}.height", 240),
        up=v.vector(d, "up", f"{fld}.up", 3, default=(0.0, 0.0, 1.0)),
    )


def _pixels(v: FieldReader, d: dict, key: str, fld: str, default: int) -> int:
    val = v.integer(d, key, fld, default)
    if val is not None and val <= 0:
        v.fail(fld, "a positive number of pixels", val)
    return int(val)


def _check_references(v: FieldReader, scene: SceneSpec) -> None:
    """Cross-field checks: unique names, known tables and models, objects on their tables. They run on what
    parsed even when other fields did not (a field that failed to parse is not checked again), so a file's
    problems are all reported at once."""
    from jointpnp_cli.scene.objects import check_model

    tables = {t.name: t for t in scene.tables if t.name}
    _unique(v, [t.name for t in scene.tables], "tables")
    _unique(v, [o.name for o in scene.objects], "objects")
    for i, obj in enumerate(scene.objects):
        fld = f"objects[{i}]"
        if obj.on and obj.on not in tables and scene.tables:
            v.fail(f"{fld}.on", "the name of a table: " + ", ".join(tables), obj.on)
        elif obj.on in tables and _finite(obj.xy) and _usable(tables[obj.on]) and not tables[obj.on].contains(obj.xy):
            v.fail(f"{fld}.xy", f"a point on table {obj.on} (x, y within {_fmt(tables[obj.on].bounds())})", obj.xy)
        expected = check_model(obj.model, scene.base_dir) if obj.model else None
        if expected:
            v.fail(f"{fld}.model", expected, obj.model)
    _check_task(v, scene, tables)


def _finite(values: tuple[float, ...]) -> bool:
    return all(math.isfinite(x) for x in values)


def _usable(table: TableSpec) -> bool:
    """A table whose footprint parsed (finite centre, positive size)."""
    return _finite(table.center) and _finite(table.size) and min(table.size) > 0


def _check_task(v: FieldReader, scene: SceneSpec, tables: dict[str, TableSpec]) -> None:
    task = scene.task
    if task.region and task.region not in tables and scene.tables:
        v.fail("task.region", "the name of a table: " + ", ".join(tables), task.region)
    names = {o.name for o in scene.objects}
    for i, name in enumerate(task.sequence):
        if name not in names and scene.objects:
            v.fail(f"task.sequence[{i}]", "the name of an object in objects", name)
    if not scene.objects:
        return  # objects itself is the problem (reported where it was read)
    picks = [o.name for o in scene.objects if o.role == "pick"]
    if not picks and not task.sequence:
        v.fail("objects", "one object with role: pick", "none")
    elif len(picks) > 1 and not task.sequence:
        v.fail("task.sequence", "the order of the pick objects (several objects have role: pick)", "missing")


def _unique(v: FieldReader, names: list[str], fld: str) -> None:
    seen: set[str] = set()
    for i, name in enumerate(names):
        if name and name in seen:
            v.fail(f"{fld}[{i}].name", "a name not used by another entry", name)
        seen.add(name)


def _fmt(b: tuple[float, ...]) -> str:
    return "[" + ", ".join(f"{x:.3f}" for x in b) + "]"


# ----------------------------------------------------------------------------- writing


def scene_to_dict(scene: SceneSpec) -> dict[str, Any]:
    out: dict[str, Any] = {"name": scene.name, "suite": scene.suite, "seed": scene.seed}
    if scene.level is not None:
        out["level"] = scene.level
    out["tables"] = [_clean(asdict(t)) for t in scene.tables]
    out["objects"] = [_object_dict(o) for o in scene.objects]
    out["task"] = _task_dict(scene.task)
    out["cameras"] = "default" if scene.cameras is None else [_clean(asdict(c)) for c in scene.cameras]
    out.update(scene.extra)
    return out


def _object_dict(obj: ObjectSpec) -> dict[str, Any]:
    d = _clean(asdict(obj))
    if obj.mass is None:
        d.pop("mass")
    if obj.scale == 1.0:
        d.pop("scale")
    rpy, settle = d.pop("rpy"), d.pop("settle")
    if rpy is not None:  # in yaw's place
        d = {("rpy" if k == "yaw" else k): (rpy if k == "yaw" else val) for k, val in d.items()}
    if settle:
        d["settle"] = True
    return d


def _task_dict(task: TaskSpec) -> dict[str, Any]:
    d: dict[str, Any] = {"cost": task.cost, "alpha": task.alpha}
    if task.target is not None:
        d["target"] = _clean(asdict(task.target))
    d["region"] = task.region
    if task.bounds is not None:
        d["bounds"] = [round(x, 4) for x in task.bounds]
    if task.sequence:
        d["sequence"] = list(task.sequence)
    d.update(task.extra)
    return d


def _clean(d: dict[str, Any]) -> dict[str, Any]:
    """Tuples to lists and floats rounded to 0.1 mm / 1e-4 rad (never -0.0), so files stay readable."""
    out: dict[str, Any] = {}
    for k, val in d.items():
        if isinstance(val, tuple | list):
            val = [round(x, 4) + 0.0 if isinstance(x, float) else x for x in val]
        elif isinstance(val, float):
            val = round(val, 4) + 0.0
        out[k] = val
    return out
