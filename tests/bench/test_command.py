"""`pnp benchmark` end to end with the REAL trial pipeline (shipped checkpoint, OMPL, physics) through a Dask
LocalCluster of 2 processes: every file of DESIGN §7 is written, a resume adds no row twice and a replay reproduces
a row. (Paired seeds across methods and generated scenes are tested with a fake trial in test_runner.)"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.trial.record import COLUMNS

runner = CliRunner()
SMALL = ["sim.render.width=320", "sim.render.height=240"]
RUN_FILES = ("config.yaml", "manifest.json", "trials.csv", "summary.csv", "summary.md")
PLOTS = ("success.png", "likelihood.png", "runtime.png", "executions.png")
QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"

pytestmark = [pytest.mark.sim, pytest.mark.slow]


def _rows(run: Path) -> list[dict[str, str]]:
    with (run / "trials.csv").open() as f:
        return list(csv.DictReader(f))


def test_a_folder_of_scene_files_through_dask_writes_every_file_resumes_and_replays(tmp_path: Path) -> None:
    """`--scenes FOLDER`: two scene files of suite "mine" (the quickstart, and the quickstart with its box turned),
    the real pipeline, one method: 2 rows in suite "mine" and every file of the run; a resume adds nothing; one
    trial re-run from the run's own files reproduces its row (every non-time column)."""
    folder = tmp_path / "scenes"
    folder.mkdir()
    text = QUICKSTART.read_text().replace("suite: examples", "suite: mine")
    (folder / "a.yaml").write_text(text.replace("name: quickstart", "name: mine_a"))
    (folder / "b.yaml").write_text(text.replace("name: quickstart", "name: mine_b").replace("yaw: 0.0", "yaw: 0.3", 1))
    run = tmp_path / "run"
    args = ["benchmark", "--scenes", str(folder), "--method", "joint", "--workers", "2", "--video", "none",
            "--out", str(run), *SMALL]  # fmt: skip
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    rows = _rows(run)
    assert sorted((r["suite"], r["scene"]) for r in rows) == [("mine", "mine_a"), ("mine", "mine_b")]
    assert set(COLUMNS) <= set(rows[0]) and {r["robot"] for r in rows} == {"iiwa7_reflex"}
    assert all(r["status"] in ("ok", "plan_failed", "motion_failed", "exec_failed") for r in rows)
    assert (run / "scenes" / "mine" / "mine_a.yaml").exists()
    for name in (*RUN_FILES, "report.html"):
        assert (run / name).stat().st_size > 0, name
    for name in PLOTS:
        assert (run / "plots" / name).stat().st_size > 0, name
    for r in rows:
        trial = run / "trials" / f"{r['scene']}__{r['method']}__{r['repeat']}"
        outcome = json.loads((trial / "outcome.json").read_text())
        assert outcome["status"] == r["status"] and (trial / "plan.json").exists()
        assert (trial / "final.png").exists() and not (trial / "grasp.png").exists()  # --pictures final (default)
    manifest = json.loads((run / "manifest.json").read_text())
    assert "git_commit" in json.dumps(manifest) and manifest["robot"] == "iiwa7_reflex"

    again = runner.invoke(app, ["benchmark", "--resume", str(run), "--workers", "2"])
    assert again.exit_code == 0, again.output
    assert _rows(run) == rows

    replayed = runner.invoke(app, ["replay", str(run), "mine_a", "joint"])
    assert replayed.exit_code == 0 and "reproduced" in replayed.output, replayed.output
