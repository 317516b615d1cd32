"""`pnp replay RUN_DIR SCENE METHOD [REPEAT]` re-runs a trial of a benchmark from the run's own files and says
whether it reproduced the row; a tampered row is not reproduced; a trial the run does not have is exit 2."""

from __future__ import annotations

import csv
import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from jointpnp_cli.bench.replay import replay
from jointpnp_cli.cli.main import app

runner = CliRunner()
FAKE = "bench_fake_trial:run_trial"


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("bench") / "run"
    args = ["benchmark", "--suite", "clutter_pack", "--method", "joint,sequential", "--n-scenes", "2",
            "--workers", "1", "--trial-fn", FAKE, "--video", "none", "--out", str(folder)]  # fmt: skip
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    return folder


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def test_replay_reproduces_a_row_of_the_run(run: Path) -> None:
    row = _rows(run / "trials.csv")[1]
    result = runner.invoke(app, ["replay", str(run), row["scene"], row["method"], row["repeat"]])
    assert result.exit_code == 0, result.output
    assert "reproduced" in result.output
    folder = run / "replays" / f"{row['scene']}__{row['method']}__{row['repeat']}"
    assert (folder / "outcome.json").read_text() == f'{{"seed": {row["seed"]}}}\n'  # the row's seed


def test_a_row_that_the_trial_does_not_give_is_not_reproduced(run: Path, tmp_path: Path) -> None:
    rows = _rows(run / "trials.csv")
    row = rows[0]
    replayed = replay(run, row["scene"], row["method"], int(row["repeat"]))
    assert replayed.reproduced and replayed.original.seed == int(row["seed"])
    tampered = tmp_path / "run"
    tampered.mkdir()
    for name in ("config.yaml", "manifest.json"):
        (tampered / name).write_bytes((run / name).read_bytes())
    (tampered / "scenes").symlink_to(run / "scenes")
    rows[0]["place_success"] = str(not replayed.replayed.place_success)
    with (tampered / "trials.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    result = runner.invoke(app, ["replay", str(tampered), row["scene"], row["method"]])
    assert result.exit_code == 1 and "place_success" in result.output


@pytest.mark.parametrize(("args", "field"), [(["nope", "joint"], "SCENE"), (["clutter_pack_000", "nope"], "METHOD"),
                                             (["clutter_pack_000", "joint", "3"], "REPEAT")])  # fmt: skip
def test_a_trial_the_run_does_not_have_is_exit_2(run: Path, args: list[str], field: str) -> None:
    result = runner.invoke(app, ["replay", str(run), *args])
    assert result.exit_code == 2 and field in result.output and "Traceback" not in result.output


def test_every_rerun_command_of_summary_md_reproduces_a_failed_row(run: Path) -> None:
    """The failure table of ``summary.md`` prints one `pnp replay` command per (method, reason); each names a
    failed row of the run, and running it reproduces that row."""
    commands = re.findall(r"`pnp (replay [^`]+)`", (run / "summary.md").read_text())
    failed = {(r["scene"], r["method"], r["repeat"]) for r in _rows(run / "trials.csv") if r["place_success"] != "True"}
    assert commands and len(commands) <= len(failed)
    for command in commands:
        args = shlex.split(command)
        assert args[1] == str(run) and tuple(args[2:]) in failed, command
        result = runner.invoke(app, args)
        assert result.exit_code == 0 and "reproduced" in result.output, result.output
