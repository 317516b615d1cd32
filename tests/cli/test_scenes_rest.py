"""`pnp scenes check --settle --write` and objects at rest in any orientation through the CLI: bad rpy exits 2
before any world is built, a rested file checks clean, the soccer ball is accepted, and the quickstart with a
dropped duck as its pick object plans, executes and is judged."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.scene.spec import dump_yaml, load_scene, read_yaml

QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"
SMALL = ["sim.render.width=320", "sim.render.height=240"]
runner = CliRunner()


def _quickstart_with(path: Path, **pick: Any) -> Path:
    """The quickstart, its pick object's fields replaced (None removes one), written to ``path``."""
    data = read_yaml(QUICKSTART.read_text())
    for key, value in pick.items():
        data["objects"][0].pop(key, None)
        if value is not None:
            data["objects"][0][key] = value
    path.write_text(dump_yaml(data))
    return path


def test_rpy_with_yaw_exits_2_naming_file_and_field(tmp_path: Path) -> None:
    path = _quickstart_with(tmp_path / "both.yaml", rpy=[0.0, 0.0, 0.1])  # yaw: 0.0 stays
    result = runner.invoke(app, ["scenes", "check", str(path)])
    assert result.exit_code == 2, result.output
    assert "both.yaml" in result.output and "objects[0].rpy" in result.output and "not both" in result.output
    assert "Traceback" not in result.output and "dropped and left to rest" not in result.output  # nothing built


def test_write_without_physics_exits_2(tmp_path: Path) -> None:
    path = _quickstart_with(tmp_path / "q.yaml")
    result = runner.invoke(app, ["scenes", "check", str(path), "--write", "--no-physics"])
    assert result.exit_code == 2 and "--settle" in result.output and "Traceback" not in result.output
    assert path.read_text() == QUICKSTART.read_text()


@pytest.mark.sim
def test_settle_write_writes_a_file_that_then_checks_clean(tmp_path: Path) -> None:
    path = _quickstart_with(tmp_path / "duck.yaml", model="pybullet/duck_vhacd.urdf")
    before = runner.invoke(app, ["scenes", "check", str(path)])
    assert before.exit_code == 2 and "tilted" in before.output  # upright, the duck does not stay
    result = runner.invoke(app, ["scenes", "check", str(path), "--settle", "--write"])
    assert result.exit_code == 0, result.output
    assert "dropped and left to rest" in result.output and "ok, written" in result.output
    pick = load_scene(path).pick
    assert pick.rpy is not None and not pick.settle and pick.model == "pybullet/duck_vhacd.urdf"
    after = runner.invoke(app, ["scenes", "check", str(path)])
    assert after.exit_code == 0, after.output


@pytest.mark.sim
def test_the_soccer_ball_is_accepted(tmp_path: Path) -> None:
    path = _quickstart_with(tmp_path / "ball.yaml", model="pybullet/soccerball.urdf")
    result = runner.invoke(app, ["scenes", "check", str(path)])
    assert result.exit_code == 0, result.output


@pytest.mark.sim
@pytest.mark.slow
def test_quickstart_with_a_dropped_duck_plans_executes_and_is_judged(tmp_path: Path) -> None:
    """The issue's done-when: the pick object replaced by pybullet_data's duck with settle: true. Judged means an
    outcome with a status — success, or a named failure at a named stage (exit 1), never a crash."""
    path = _quickstart_with(tmp_path / "duck.yaml", model="pybullet/duck_vhacd.urdf", settle=True)
    result = runner.invoke(app, ["plan", str(path), "--out", str(tmp_path / "run"), *SMALL])
    assert result.exit_code in (0, 1), result.output
    outcome = json.loads((tmp_path / "run" / "outcome.json").read_text())
    if outcome["status"] == "ok":  # judged by physics: placed (exit 0), or a named failure at a named stage (exit 1)
        assert result.exit_code == (0 if outcome["place_success"] else 1)
        assert outcome["place_success"] or (outcome["failure_stage"] and outcome["failure_reason"])
    else:
        assert outcome["failure_stage"] and outcome["failure_reason"] and result.exit_code == 1
    assert (tmp_path / "run" / "final.png").stat().st_size > 0
