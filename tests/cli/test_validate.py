"""The validation pass before any work: the issue's four cases and the environment's problems each exit 2 with
one line per problem (naming the field, the value and what was expected) and no traceback; nothing is started
or written first."""

from __future__ import annotations

import socket
import time
from pathlib import Path
from typing import Any

import pytest
import torch
from typer.testing import CliRunner, Result

from jointpnp_cli.cli.main import app
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.scene.spec import dump_yaml, read_yaml

runner = CliRunner()
QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"
FAKE = "bench_fake_trial:run_trial"


def assert_exit_2(result: Result, *expect: str, only_errors: bool = True) -> list[str]:
    """Exit 2, no traceback, one ``error:`` line per problem (and, ``only_errors``, nothing else), each of
    ``expect`` in the output; returns the error lines."""
    assert result.exit_code == 2, result.output
    assert isinstance(result.exception, SystemExit) and "Traceback" not in result.output
    lines = [ln for ln in result.output.splitlines() if ln.strip()]
    errors = [ln for ln in lines if ln.startswith("error: ")]
    assert errors and (errors == lines or not only_errors), result.output
    for text in expect:
        assert text in result.output, f"{text!r} not in {result.output}"
    return errors


@pytest.fixture
def no_work(monkeypatch: pytest.MonkeyPatch) -> None:
    """Any verb that gets past validation fails loudly (the tests must stop before any work)."""

    def started(*args: Any, **kwargs: Any) -> None:
        raise AssertionError("work started despite bad input")

    monkeypatch.setattr("jointpnp_cli.cli.plan._plan_only", started)
    monkeypatch.setattr("jointpnp_cli.cli.plan._plan_and_execute", started)
    monkeypatch.setattr("jointpnp_cli.grasp.command.train_grasp", started)
    monkeypatch.setattr("jointpnp_cli.grasp.command.generate_data", started)
    monkeypatch.setattr("jointpnp_cli.bench.command.run_grid", started)


def broken_quickstart(tmp_path: Path) -> Path:
    data = read_yaml(QUICKSTART.read_text())
    data["objects"][0]["model"] = "ycb/no_such_thing"
    data["objects"][0]["xy"] = [0.5, "x"]
    path = tmp_path / "broken.yaml"
    path.write_text(dump_yaml(data))
    return path


# ----------------------------------------------------------------------------- the four cases


@pytest.mark.usefixtures("no_work")
def test_plan_on_cuda_without_cuda(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    for execute in ("--execute", "--no-execute"):
        result = runner.invoke(app, ["plan", str(QUICKSTART), execute, "--out", str(tmp_path / "p"), "device=cuda"])
        assert_exit_2(result, "device", "(got cuda)", "auto or cpu")
    assert not (tmp_path / "p").exists()


def _refused_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])  # closed again: nothing listens there


@pytest.mark.usefixtures("no_work")
def test_benchmark_with_no_scheduler_there(tmp_path: Path) -> None:
    address = f"tcp://127.0.0.1:{_refused_port()}"
    args = ["benchmark", "--scheduler", address, "--suite", "unreachable_target", "--method", "joint",
            "--n-scenes", "1", "--out", str(tmp_path / "run"), "--trial-fn", FAKE]  # fmt: skip
    start = time.perf_counter()
    assert_exit_2(runner.invoke(app, args), "--scheduler", address, "connection refused")
    assert time.perf_counter() - start < 20
    assert not (tmp_path / "run").exists(), "nothing written for a run that cannot start"
    assert_exit_2(runner.invoke(app, [*args[:2], "nowhere", *args[3:]]), "--scheduler", "tcp://HOST:PORT")


@pytest.mark.usefixtures("no_work")
def test_train_grasp_with_negative_epochs_stops_before_the_data(tmp_path: Path) -> None:
    result = runner.invoke(app, ["train-grasp", "--out", str(tmp_path), "grasp.train.epochs=-1", "grasp.data.poses=0"])
    lines = assert_exit_2(result, "grasp.train.epochs: expected a whole number ≥ 1 (got -1)", "grasp.data.poses")
    assert len(lines) == 2
    quick = runner.invoke(app, ["train-grasp", "--quick", "--out", str(tmp_path), "grasp.train.quick.epochs=0"])
    assert_exit_2(quick, "grasp.train.quick.epochs")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.usefixtures("no_work")
@pytest.mark.parametrize("verb", [["plan", "--no-execute"], ["scenes", "check"]])
def test_unknown_model_and_malformed_xy_reported_together(tmp_path: Path, verb: list[str]) -> None:
    path = broken_quickstart(tmp_path)
    result = runner.invoke(app, [*verb, str(path)])
    lines = assert_exit_2(result, "broken.yaml: objects[0].xy", "broken.yaml: objects[0].model", "ycb/no_such_thing",
                          only_errors=verb[0] == "plan")  # `scenes check` prints its table first  # fmt: skip
    assert len(lines) == 2


# ----------------------------------------------------------------------------- all at once, and the environment


@pytest.mark.usefixtures("no_work")
def test_config_scene_method_and_folder_problems_at_once(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    args = ["plan", str(broken_quickstart(tmp_path)), "--method", "nope", "--out", str(blocker / "out"),
            "sim.camera.width=0", "motion.planner=NoSuchPlanner", "device=tpu"]  # fmt: skip
    lines = assert_exit_2(runner.invoke(app, args), "sim.camera.width", "objects[0].model", "objects[0].xy",
                          "--method", "--out", "motion.planner", "device")  # fmt: skip
    assert len(lines) == 7


@pytest.mark.usefixtures("no_work")
def test_output_folder_that_cannot_be_written(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    out = str(blocker / "sub")
    assert_exit_2(runner.invoke(app, ["plan", str(QUICKSTART), "--out", out]), "--out", "is a file")
    assert_exit_2(runner.invoke(app, ["render", str(QUICKSTART), "--out", out + "/x.png"]), "--out")
    assert_exit_2(runner.invoke(app, ["train-grasp", "--out", out]), "--out")
    assert_exit_2(runner.invoke(app, ["scenes", "generate", "--suite", "stack", "--out", out]), "--out")
    bench = ["benchmark", "--suite", "stack", "--method", "joint", "--out", out, "--trial-fn", FAKE]
    assert_exit_2(runner.invoke(app, bench), "--out", "is a file")


@pytest.mark.usefixtures("no_work")
def test_checkpoint_missing_corrupt_or_for_another_model(tmp_path: Path) -> None:
    def plan(*overrides: str) -> Result:
        return runner.invoke(app, ["plan", str(QUICKSTART), "--no-execute", "--out", str(tmp_path / "p"), *overrides])

    assert_exit_2(plan(f"grasp.model.checkpoint={tmp_path}/none.pt"), "none.pt", "file not found", "pnp train-grasp")
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(b"PK\x03\x04 not really a zip")
    assert_exit_2(plan(f"grasp.model.checkpoint={corrupt}"), "corrupt.pt", "not a readable torch checkpoint")
    other = tmp_path / "other.pt"
    torch.save({"format": "someone.else", "version": 1}, other)
    assert_exit_2(plan(f"grasp.model.checkpoint={other}"), "not a jointpnp grasp model checkpoint")
    lines = assert_exit_2(plan("grasp.model.channels=[4,8,8]", "perception.voxel_dim=16"),
                          "grasp.model.channels: expected [16, 32, 32], as the checkpoint",
                          "perception.voxel_dim: expected 32", "perception.voxel_fill")  # fmt: skip
    assert len(lines) == 3


@pytest.mark.usefixtures("no_work")
def test_benchmark_reports_every_bad_option_at_once(tmp_path: Path) -> None:
    args = ["benchmark", "--suite", "nowhere", "--method", "joint,bogus", "--repeats", "0", "--timeout", "-1",
            "--trial-fn", "no_such_module:run", "--out", str(tmp_path / "run"), "planning.n_inits=0"]  # fmt: skip
    lines = assert_exit_2(runner.invoke(app, args), "--suite", "--method", "--repeats", "--timeout",
                          "--trial-fn", "planning.n_inits")  # fmt: skip
    assert len(lines) == 6
