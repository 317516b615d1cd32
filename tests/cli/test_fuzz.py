"""Property test: broken scene files and bad overrides through `pnp plan FILE --no-execute` and `pnp scenes check
FILE` always exit 2, name every field that was broken, and print no traceback — rejected before any world is
built (a verb that got past validation fails the example at once).

Each example breaks a few distinct fields of the quickstart scene, each in a way that is invalid whatever the
rest of the file holds (so the test's oracle does not lean on the validator), and/or adds overrides that are out
of range, of the wrong type, of unknown keys or malformed. A few examples run in the fast suite, 240 in the slow.
"""

from __future__ import annotations

import math
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.ranges import RANGES, Range
from jointpnp_cli.scene.spec import COSTS, ROLES, dump_yaml, read_yaml

QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"
BASE: dict[str, Any] = read_yaml(QUICKSTART.read_text())
runner = CliRunner()

# ----------------------------------------------------------------------------- values that are always wrong

text = st.text(st.characters(codec="utf-8", exclude_categories=("Cs", "Cc")), min_size=1, max_size=12)
non_string = st.one_of(st.integers(), st.floats(allow_nan=False), st.booleans(), st.none(),
                       st.lists(st.integers(), max_size=2), st.just(""))  # fmt: skip
non_number = st.one_of(text, st.booleans(), st.none(), st.lists(st.floats(), max_size=2),
                       st.sampled_from([math.nan, math.inf, -math.inf]))  # fmt: skip
bad_entry = st.one_of(text, st.none(), st.booleans(), st.sampled_from([math.nan, math.inf]))
finite = st.floats(-10, 10)
bad_vec2 = st.one_of(
    text, st.integers(), st.none(),
    st.lists(finite, max_size=1), st.lists(finite, min_size=3, max_size=4),
    st.tuples(finite, bad_entry).map(list), st.tuples(bad_entry, finite).map(list),
)  # fmt: skip
bad_vec3 = st.one_of(
    text, st.integers(), st.none(),
    st.lists(finite, max_size=2), st.lists(finite, min_size=4, max_size=5),
    st.tuples(finite, bad_entry, finite).map(list), st.tuples(finite, finite, bad_entry).map(list),
)  # fmt: skip
not_bool = st.one_of(text, st.integers(), st.floats(allow_nan=False), st.none())
not_positive = st.floats(-5.0, 0.0)
unknown_model = st.one_of(text.map(lambda t: "ycb/zz_" + t), text.map(lambda t: "nowhere/" + t),
                          text.filter(lambda t: "/" not in t).map(lambda t: f"missing_{t}.obj"))  # fmt: skip


@dataclass(frozen=True)
class Slot:
    """A leaf of the scene file: its path, the field name a problem gives it, and what breaks it."""

    path: tuple[str | int, ...]
    field: str
    breaks: st.SearchStrategy[Any]
    required: bool = False


DELETE = object()  # a required field removed
OFF_TABLE = [5.0, 5.0]  # an object's xy far off its table


def _slots() -> list[Slot]:
    not_int = st.one_of(text, st.floats(0.5, 9.5), st.lists(st.integers(), max_size=2))
    out = [Slot(("name",), "name", non_string, True), Slot(("seed",), "seed", not_int)]
    for i in range(len(BASE["tables"])):
        t = ("tables", i)
        out += [Slot((*t, "name"), f"tables[{i}].name", non_string, True),
                Slot((*t, "center"), f"tables[{i}].center", bad_vec2, True),
                Slot((*t, "size"), f"tables[{i}].size", st.one_of(bad_vec2, st.tuples(not_positive, finite).map(list)),
                     True),
                Slot((*t, "top_z"), f"tables[{i}].top_z", non_number)]  # fmt: skip
    for i in range(len(BASE["objects"])):
        o = ("objects", i)
        out += [Slot((*o, "name"), f"objects[{i}].name", non_string, True),
                Slot((*o, "model"), f"objects[{i}].model", st.one_of(non_string, unknown_model), True),
                Slot((*o, "on"), f"objects[{i}].on", st.one_of(non_string, text.map(lambda t: "no_table_" + t)),
                     True),
                Slot((*o, "xy"), f"objects[{i}].xy", st.one_of(bad_vec2, st.just(OFF_TABLE)), True),
                Slot((*o, "yaw"), f"objects[{i}].yaw", non_number),
                Slot((*o, "rpy"), f"objects[{i}].rpy", bad_vec3),  # (and next to yaw: both given)
                Slot((*o, "settle"), f"objects[{i}].settle", not_bool),
                Slot((*o, "role"), f"objects[{i}].role", st.one_of(non_string, text.filter(lambda t: t not in ROLES))),
                Slot((*o, "scale"), f"objects[{i}].scale", st.one_of(non_number, not_positive)),
                Slot((*o, "mass"), f"objects[{i}].mass", st.one_of(non_number, not_positive))]  # fmt: skip
    return [*out, Slot(("task", "cost"), "task.cost", st.one_of(non_string, text.filter(lambda t: t not in COSTS))),
            Slot(("task", "alpha"), "task.alpha", st.one_of(non_number, not_positive)),
            Slot(("task", "region"), "task.region", st.one_of(non_string, text.map(lambda t: "no_table_" + t)), True),
            Slot(("task", "target", "xy"), "task.target.xy", bad_vec2, True),
            Slot(("task", "target", "yaw"), "task.target.yaw", non_number),
            Slot(("objects", 0, "zz_unknown"), "objects[0].zz_unknown", st.integers()),
            Slot(("tables", 1, "zz_unknown"), "tables[1].zz_unknown", st.integers()),
            Slot(("cameras",), "cameras", st.one_of(st.integers(), text.filter(lambda t: t != "default")))]  # fmt: skip


SLOTS = _slots()


@st.composite
def broken_fields(draw: st.DrawFn) -> tuple[dict[str, Any], list[str]]:
    """The quickstart with 1 to 4 distinct fields broken; the fields that must be named."""
    chosen = draw(st.lists(st.sampled_from(SLOTS), min_size=1, max_size=4, unique_by=lambda s: s.field))
    data = read_yaml(QUICKSTART.read_text())
    named = [s.field for s in chosen]
    for slot in chosen:
        value = DELETE if slot.required and draw(st.integers(0, 4)) == 0 else draw(slot.breaks)
        if value == OFF_TABLE and _table_broken(chosen, slot.path[1]):
            named.remove(slot.field)  # off a table that is itself broken: it cannot be said to be off it
        node: Any = data
        for key in slot.path[:-1]:
            node = node[key]
        if value is DELETE:
            del node[slot.path[-1]]
        else:
            node[slot.path[-1]] = value
    return data, named


def _table_broken(chosen: list[Slot], obj: Any) -> bool:
    """Object ``obj``'s table (or its ``on``) is among the ``chosen`` broken fields."""
    table = next(i for i, t in enumerate(BASE["tables"]) if t["name"] == BASE["objects"][obj]["on"])
    fields = {f"objects[{obj}].on", f"tables[{table}].name", f"tables[{table}].center", f"tables[{table}].size"}
    return any(s.field in fields for s in chosen)


# Whole-file breakage: (file text, fields of which one must be named).
junk_files = st.one_of(
    st.just(("name: [unclosed\n", ("line",))),
    st.lists(st.integers(), max_size=3).map(lambda v: (dump_yaml(v), ("(top level)",))),
    st.sampled_from([("", ("(top level)",)), ("tables: 3\n", ("tables",)), ("objects: []\n", ("objects",))]),
    st.binary(min_size=1, max_size=40).map(lambda b: (b.decode("latin-1"), ("file", "line", "(top level)", "name"))),
)

# ----------------------------------------------------------------------------- bad overrides


def _outside(rng: Range) -> list[str]:
    values = ["nan"]
    if rng.lo is not None:
        values.append(str(rng.lo if rng.lo_open else rng.lo - 1))
    if rng.hi is not None:
        values.append(str(rng.hi if rng.hi_open else rng.hi + 1))
    return values


@st.composite
def bad_override(draw: st.DrawFn) -> tuple[str, str]:
    """(override, the field a problem must name)."""
    kind = draw(st.sampled_from(["range", "type", "unknown", "choice", "malformed"]))
    key = draw(st.sampled_from(sorted(RANGES)))
    if kind == "range":
        return f"{key}={draw(st.sampled_from(_outside(RANGES[key])))}", key
    if kind == "type":
        return f"{key}=not_a_number", key
    if kind == "unknown":
        section = key.rpartition(".")[0] or "sim"
        return f"{section}.zz_no_such_key=1", f"{section}.zz_no_such_key"
    if kind == "choice":
        return draw(st.sampled_from(["sdf.method=chamfer", "sim.camera.renderer=ray", "perception.frame_yaw=up",
                                     "device=tpu", "grasp.train.class_weight=some"])), ""  # fmt: skip
    return draw(st.sampled_from(["no_equals_sign", "=3", "sim.camera.width"])), "overrides"


def _expected_field(verb: str, override: str, field: str) -> str:
    """The field a problem of ``override`` names: `scenes check` takes an argument without ``=`` for a path."""
    if verb == "check" and "=" not in override:
        return "path"
    return field or override.partition("=")[0]


# ----------------------------------------------------------------------------- the property


@pytest.fixture(autouse=True)
def no_work(monkeypatch: pytest.MonkeyPatch) -> None:
    """Past validation nothing may run: planning or building a world fails the example."""

    def started(*args: Any, **kwargs: Any) -> None:
        raise AssertionError("validation let a broken input through")

    monkeypatch.setattr("jointpnp_cli.cli.plan._plan_only", started)
    monkeypatch.setattr("jointpnp_cli.cli.scenes.check_scene_physics", started)


def run(verb: str, scene_text: str, overrides: list[str]) -> str:
    """Write the scene, run the verb on it; assert exit 2 without a traceback; return the output."""
    with tempfile.TemporaryDirectory(prefix="pnp-fuzz-") as tmp:
        path = Path(tmp) / "broken.yaml"
        path.write_text(scene_text, encoding="utf-8", errors="surrogatepass")
        args = ["plan", str(path), "--no-execute", "--out", str(Path(tmp) / "out")] if verb == "plan" else \
            ["scenes", "check", str(path)]  # fmt: skip
        result = runner.invoke(app, [*args, *overrides])
    assert result.exit_code == 2, result.output
    assert isinstance(result.exception, SystemExit), result.exception
    assert "Traceback" not in result.output
    assert re.search(r"^error: \S.*?: \S.*?: expected ", result.output, re.M), result.output
    return result.output


def named(output: str, field: str) -> bool:
    """Whether a problem line names ``field`` (``source: field: expected``)."""
    return f": {field}: expected" in output or (field == "line" and bool(re.search(r": line \d+: expected", output)))


def check_example(verb: str, scene: tuple[dict[str, Any], list[str]] | None, overrides: list[tuple[str, str]]) -> None:
    data, fields = scene if scene is not None else (read_yaml(QUICKSTART.read_text()), [])
    output = run(verb, dump_yaml(data), [o for o, _ in overrides])
    must = fields + [_expected_field(verb, o, f) for o, f in overrides]
    missing = [f for f in must if not named(output, f)]
    assert not missing, f"not named: {missing}\n{output}"


examples = st.tuples(
    st.sampled_from(["plan", "check"]),
    st.one_of(st.none(), broken_fields()),
    st.lists(bad_override(), max_size=3, unique_by=lambda o: o[0].partition("=")[0]),
).filter(lambda e: e[1] is not None or e[2])


def _settings(n: int) -> Any:
    # no shrinking: each example costs a composition (~0.3 s), and the failing example is printed as drawn
    return settings(max_examples=n, deadline=None, database=None, phases=(Phase.explicit, Phase.generate),
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])  # fmt: skip


@_settings(8)
@given(examples)
def test_broken_inputs_exit_2_naming_every_field_fast(example: tuple[str, Any, list[tuple[str, str]]]) -> None:
    check_example(*example)


@pytest.mark.slow
@_settings(40)
@given(examples)
def test_broken_inputs_exit_2_naming_every_field(example: tuple[str, Any, list[tuple[str, str]]]) -> None:
    check_example(*example)


@pytest.mark.slow
@_settings(40)
@given(st.sampled_from(["plan", "check"]), junk_files)
def test_junk_files_exit_2_naming_a_field(verb: str, junk: tuple[str, tuple[str, ...]]) -> None:
    scene_text, fields = junk
    output = run(verb, scene_text, [])
    assert any(named(output, f) for f in fields), output


def test_junk_files_fast() -> None:
    for scene_text, fields in [("name: [unclosed\n", ("line",)), ("- 1\n- 2\n", ("(top level)",)),
                               ("\udcff\udcfe", ("file",))]:  # fmt: skip
        assert any(named(run("check", scene_text, []), f) for f in fields)
