"""Scene YAML validation: every problem reported with file, field and expectation; round trip."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from jointpnp_cli.errors import InputError
from jointpnp_cli.geometry import quat_to_matrix
from jointpnp_cli.scene.spec import load_scene, parse_scene, read_yaml, save_scene

GOOD: dict[str, Any] = {
    "name": "t",
    "suite": "custom",
    "seed": 3,
    "tables": [
        {"name": "pick_table", "center": [0.55, -0.45], "size": [0.6, 0.5], "top_z": 0.0},
        {"name": "place_table", "center": [0.7, 0.45], "size": [0.8, 0.6]},
    ],
    "objects": [
        {"name": "pick", "model": "ycb/sugar_box", "on": "pick_table", "xy": [0.5, -0.4], "yaw": 0.3, "role": "pick"},
        {"name": "c1", "model": "ycb/soup_can", "on": "place_table", "xy": [0.9, 0.6]},
    ],
    "task": {"cost": "target", "alpha": 1.0, "target": {"xy": [1.1, 0.75], "yaw": 0.0}, "region": "place_table"},
    "cameras": "default",
}


def _with(path: str, value: Any) -> dict[str, Any]:
    """GOOD with one field replaced (``path`` like ``objects.0.xy``); value None deletes the field."""
    data = copy.deepcopy(GOOD)
    *parents, last = path.split(".")
    node: Any = data
    for key in parents:
        node = node[int(key)] if key.isdigit() else node[key]
    if value is None:
        del node[int(last) if last.isdigit() else last]
    else:
        node[int(last) if last.isdigit() else last] = value
    return data


def test_good_scene_parses() -> None:
    scene = parse_scene(GOOD, "good.yaml")
    assert scene.pick.name == "pick" and scene.table("place_table").size == (0.8, 0.6)
    assert scene.cameras is None and scene.task.target is not None


@pytest.mark.parametrize(
    ("path", "value", "field"),
    [
        ("name", None, "name"),
        ("objects.0.model", "ycb/unicorn", "objects[0].model"),
        ("objects.0.xy", [0.5], "objects[0].xy"),
        ("objects.0.xy", [3.0, 3.0], "objects[0].xy"),
        ("objects.0.on", "kitchen", "objects[0].on"),
        ("objects.0.role", "thief", "objects[0].role"),
        ("objects.1.yaw", "north", "objects[1].yaw"),
        ("objects.1.rpy", [0.1, 0.2], "objects[1].rpy"),
        ("objects.1.rpy", [0.1, 0.2, 0.3, 0.4], "objects[1].rpy"),
        ("objects.1.rpy", [0.1, math.nan, 0.3], "objects[1].rpy"),
        ("objects.1.rpy", [math.inf, 0.0, 0.0], "objects[1].rpy"),
        ("objects.1.rpy", "flat", "objects[1].rpy"),
        ("objects.1.settle", "yes", "objects[1].settle"),
        ("objects.1.settle", 1, "objects[1].settle"),
        ("objects.1.colour", "red", "objects[1].colour"),
        ("tables.1.size", [0.8, -1.0], "tables[1].size"),
        ("tables", [], "tables"),
        ("task.cost", "teleport", "task.cost"),
        ("task.target", None, "task.target"),
        ("task.region", "nowhere", "task.region"),
        ("task.alpha", 0, "task.alpha"),
        ("cameras", [{"eye": [1, 2], "target": [0, 0, 0]}], "cameras[0].eye"),
        ("cameras", "many", "cameras"),
    ],
)
def test_each_problem_names_its_field(path: str, value: Any, field: str) -> None:
    with pytest.raises(InputError) as info:
        parse_scene(_with(path, value), "bad.yaml")
    fields = [p.field for p in info.value.problems]
    assert field in fields, fields
    assert all(p.source == "bad.yaml" for p in info.value.problems)


def test_all_problems_reported_at_once() -> None:
    data = _with("objects.0.xy", "here")
    data["objects"][1]["model"] = "nope/nope"
    data["task"]["cost"] = "x"
    with pytest.raises(InputError) as info:
        parse_scene(data, "bad.yaml")
    assert {"objects[0].xy", "objects[1].model", "task.cost"} <= {p.field for p in info.value.problems}


def test_unknown_model_reported_together_with_malformed_fields() -> None:
    """The issue's case: one object with both an unknown model and a malformed xy names both; the reference
    checks (tables, regions, models) run on whatever parsed, next to the fields that did not."""
    data = _with("objects.0.xy", [0.1, "x"])
    data["objects"][0]["model"] = "ycb/no_such_thing"
    data["objects"][1]["on"] = "no_table"
    data["objects"][1]["yaw"] = "sideways"
    data["task"]["region"] = "elsewhere"
    data["tables"][1]["size"] = [0.8]
    with pytest.raises(InputError) as info:
        parse_scene(data, "bad.yaml")
    fields = [p.field for p in info.value.problems]
    expected = ["objects[0].xy", "objects[0].model", "objects[1].on", "objects[1].yaw", "task.region",
                "tables[1].size"]  # fmt: skip
    assert set(expected) <= set(fields), fields
    assert len(fields) == len(set(fields)), "no field reported twice"


def test_a_field_that_failed_to_parse_is_not_checked_again() -> None:
    data = _with("objects.0.on", 7)  # not a string: reported once, not also as an unknown table
    with pytest.raises(InputError) as info:
        parse_scene(data, "bad.yaml")
    assert [p.field for p in info.value.problems] == ["objects[0].on"]
    data = _with("tables", "none")  # no tables at all: the objects' tables are not reported one by one
    with pytest.raises(InputError) as info:
        parse_scene(data, "bad.yaml")
    assert [p.field for p in info.value.problems] == ["tables"]


def test_duplicate_names_and_second_pick_need_sequence() -> None:
    data = _with("objects.1.name", "pick")
    with pytest.raises(InputError, match=r"objects\[1\]\.name"):
        parse_scene(data, "dup.yaml")
    data = _with("objects.1.role", "pick")
    with pytest.raises(InputError, match=r"task\.sequence"):
        parse_scene(data, "two.yaml")
    data["task"]["sequence"] = ["c1", "pick"]
    assert [o.name for o in parse_scene(data, "seq.yaml").pick_objects] == ["c1", "pick"]


def test_malformed_yaml_and_missing_file(tmp_path: Path) -> None:
    bad = tmp_path / "broken.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(InputError, match=r"broken\.yaml"):
        load_scene(bad)
    with pytest.raises(InputError, match="no such file"):
        load_scene(tmp_path / "absent.yaml")
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00name: x")
    with pytest.raises(InputError, match="UTF-8"):
        load_scene(binary)


def test_save_load_round_trip(tmp_path: Path) -> None:
    scene = parse_scene(GOOD, "good.yaml")
    save_scene(scene, tmp_path / "s.yaml")
    again = load_scene(tmp_path / "s.yaml")
    assert again.objects == scene.objects and again.tables == scene.tables and again.task == scene.task
    assert yaml.safe_load((tmp_path / "s.yaml").read_text())["objects"][0]["model"] == "ycb/sugar_box"


def test_on_is_a_key_not_a_boolean(tmp_path: Path) -> None:
    """YAML 1.1 reads a bare `on:` as the boolean True; scene files use YAML 1.2 booleans."""
    text = (
        "name: s\ntables: [{name: t, center: [0.5, 0.0], size: [0.5, 0.5]}]\n"
        "objects: [{name: p, model: ycb/sugar_box, on: t, xy: [0.5, 0.0], role: pick, yaw: 0.1}]\n"
        "task: {cost: pack, region: t}\n"
    )
    (tmp_path / "on.yaml").write_text(text)
    scene = load_scene(tmp_path / "on.yaml")
    assert scene.pick.on == "t"
    save_scene(scene, tmp_path / "again.yaml")
    assert "\n  on: t\n" in (tmp_path / "again.yaml").read_text()


def test_rpy_gives_any_orientation_and_yaw_its_third_angle() -> None:
    scene = parse_scene(_with("objects.1.rpy", [math.pi / 2, 0.0, 0.4]), "rpy.yaml")
    obj = scene.object("c1")
    assert obj.rpy == (math.pi / 2, 0.0, 0.4) and obj.yaw == 0.4 and not obj.settle
    rot = quat_to_matrix(obj.quat)
    assert np.allclose(rot[:, 2], [math.sin(0.4), -math.cos(0.4), 0.0], atol=1e-12)  # rolled onto its side
    upright = scene.object("pick")
    assert upright.rpy is None and np.allclose(quat_to_matrix(upright.quat)[:, 2], [0.0, 0.0, 1.0])


def test_rpy_and_yaw_together_is_an_error_naming_file_and_field() -> None:
    data = _with("objects.0.rpy", [0.0, 0.0, 0.3])  # objects[0] has yaw: 0.3 too
    with pytest.raises(InputError) as info:
        parse_scene(data, "both.yaml")
    [problem] = info.value.problems
    assert (problem.source, problem.field) == ("both.yaml", "objects[0].rpy")
    assert "not both" in problem.expected and "yaw" in problem.expected


def test_rpy_and_settle_round_trip(tmp_path: Path) -> None:
    data = _with("objects.1.rpy", [0.5, -0.25, 1.0])
    data["objects"][0]["settle"] = True
    scene = parse_scene(data, "s.yaml")
    save_scene(scene, tmp_path / "s.yaml")
    written = read_yaml((tmp_path / "s.yaml").read_text())["objects"]
    assert written[0]["settle"] is True and "rpy" not in written[0] and written[0]["yaw"] == 0.3
    assert written[1]["rpy"] == [0.5, -0.25, 1.0] and "yaw" not in written[1] and "settle" not in written[1]
    assert list(written[1])[:5] == ["name", "model", "on", "xy", "rpy"]  # rpy where yaw would be
    assert load_scene(tmp_path / "s.yaml").objects == scene.objects
