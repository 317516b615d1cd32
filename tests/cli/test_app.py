"""The `pnp` CLI: help, config show, clear exit-2 errors without tracebacks."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.scene.spec import dump_yaml, read_yaml

runner = CliRunner()
QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"


def test_help_lists_commands() -> None:
    result = runner.invoke(app, ["--help"])
    assert result.exit_code == 0
    for command in ("render", "scenes", "config"):
        assert command in result.output


def test_config_show_applies_overrides() -> None:
    result = runner.invoke(app, ["config", "show", "sim.camera.width=640"])
    assert result.exit_code == 0, result.output
    assert yaml.safe_load(result.output)["sim"]["camera"]["width"] == 640


def test_bad_override_exits_2_naming_the_field() -> None:
    result = runner.invoke(app, ["config", "show", "sim.camera.width=wide"])
    assert result.exit_code == 2
    assert "sim.camera.width" in result.output and "Traceback" not in result.output


def _broken_scene(tmp_path: Path, field: str, value: object) -> Path:
    data = read_yaml(QUICKSTART.read_text())
    if field == "model":
        data["objects"][0]["model"] = value
    elif field == "name":
        del data["name"]
    elif field == "xy":
        data["objects"][0]["xy"] = value
    path = tmp_path / f"broken_{field}.yaml"
    path.write_text(dump_yaml(data))
    return path


@pytest.mark.parametrize(
    ("field", "value", "expect"),
    [("model", "ycb/no_such_thing", "objects[0].model"), ("name", None, "name"), ("xy", [0.1, "x"], "objects[0].xy")],
)
def test_scenes_check_bad_scene_exits_2(tmp_path: Path, field: str, value: object, expect: str) -> None:
    path = _broken_scene(tmp_path, field, value)
    result = runner.invoke(app, ["scenes", "check", str(path), "--no-physics"])
    assert result.exit_code == 2, result.output
    assert path.name in result.output and expect in result.output
    assert "Traceback" not in result.output


def test_render_missing_scene_exits_2(tmp_path: Path) -> None:
    result = runner.invoke(app, ["render", str(tmp_path / "nope.yaml")])
    assert result.exit_code == 2 and "nope.yaml" in result.output


def test_scenes_generate_rejects_unknown_suite(tmp_path: Path) -> None:
    result = runner.invoke(app, ["scenes", "generate", "--suite", "bogus", "--out", str(tmp_path)])
    assert result.exit_code == 2 and "--suite" in result.output


@pytest.mark.sim
def test_render_with_clouds_and_sdf_writes_both_pictures(tmp_path: Path) -> None:
    out = tmp_path / "quick.png"
    result = runner.invoke(app, ["render", str(QUICKSTART), "--clouds", "--sdf", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert out.stat().st_size > 20_000 and (tmp_path / "quick_sdf.png").stat().st_size > 20_000


@pytest.mark.parametrize("robot", ["iiwa7_reflex", "panda"])
def test_the_sdf_picture_draws_the_configured_robots_hand(robot: str) -> None:
    from jointpnp_cli.cli.render import side_grasp_hand_points
    from jointpnp_cli.config import compose
    from jointpnp_cli.robot.hand_model import robot_hand_geometry
    from jointpnp_cli.robot.spec import load_robot

    center, dims = np.array([0.5, -0.3, 0.09]), np.array([0.09, 0.04, 0.18])
    points = side_grasp_hand_points(compose([f"robot={robot}"]), center, dims)
    assert points.shape == (robot_hand_geometry(load_robot(robot)).n_points, 3)
    assert np.linalg.norm(points.mean(0) - center) < 0.25
