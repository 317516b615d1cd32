"""The benchmark runner through a real Dask LocalCluster (2 worker processes), with a fake trial function that
only exercises the runner's bookkeeping: rows, paired seeds, resume, timeouts, dying trials and workers."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import time
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import psutil
import pytest
from bench_fake_trial import fake_successes
from typer.testing import CliRunner

from jointpnp_cli.bench.runner import dask_client, run_grid, trial_grid, trial_seed
from jointpnp_cli.bench.scenes import suite_scenes
from jointpnp_cli.bench.trials_csv import read_trials
from jointpnp_cli.bench.worker import TrialTask, run_task
from jointpnp_cli.cli.main import app
from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.scene.spec import SceneSpec, load_scene

FAKE = "bench_fake_trial:run_trial"
QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"


@pytest.fixture(scope="module")
def client() -> Iterator[Any]:
    with dask_client(2) as c:
        yield c


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose(["seed=11"])


def fake_scenes(*modes: str, **extra: Any) -> list[SceneSpec]:
    base = load_scene(QUICKSTART)
    return [
        dataclasses.replace(base, name=f"fake_{k:03d}_{mode}", extra={"fake": mode, **extra})
        for k, mode in enumerate(modes)
    ]


def grid(cfg: Config, tmp: Path, scenes: list[SceneSpec], repeats: int = 2, timeout: float | None = None) -> list:
    return trial_grid({"fake_suite": scenes}, ("joint", "sequential"), repeats, cfg, tmp, FAKE, timeout)


def test_rows_written_once_with_paired_seeds(client: Any, cfg: Config, tmp_path: Path) -> None:
    tasks = grid(cfg, tmp_path, fake_scenes("ok", "ok", "ok"))
    result = run_grid(tasks, tmp_path / "trials.csv", client)
    rows = read_trials(tmp_path / "trials.csv").records
    assert (result.written, result.already, result.missing) == (12, 0, 0)
    assert len(rows) == 12 and len({r.key for r in rows}) == 12
    seeds: dict[tuple[str, int], set[int]] = {}
    for r in rows:
        seeds.setdefault((r.scene, r.repeat), set()).add(r.seed)
        assert r.seed == trial_seed(11, "fake_suite", r.scene, r.repeat)
        assert (r.grasp_success, r.place_success) == fake_successes(r.seed, r.method)
        assert (tmp_path / "trials" / f"{r.scene}__{r.method}__{r.repeat}" / "outcome.json").is_file()
    assert all(len(s) == 1 for s in seeds.values()), "both methods of a (scene, repeat) share one seed"
    assert len({next(iter(s)) for s in seeds.values()}) == 6, "different scenes and repeats get different seeds"


def test_trials_start_without_the_nannys_malloc_trim(client: Any, cfg: Config, tmp_path: Path) -> None:
    """Dask's nanny gives its workers MALLOC_TRIM_THRESHOLD_=65536, under which a real trial's buffers are mapped
    anew at every use (5× the page faults, 4× the system time); the trial's child (forked from the worker's
    forkserver) starts without it, while the worker keeps it."""
    assert set(client.run(os.environ.get, "MALLOC_TRIM_THRESHOLD_").values()) == {"65536"}
    tasks = grid(cfg, tmp_path, fake_scenes("ok"), repeats=1)
    run_grid(tasks, tmp_path / "trials.csv", client)
    for method in ("joint", "sequential"):
        names = (tmp_path / "trials" / f"fake_000_ok__{method}__0" / "environ.txt").read_text().split()
        assert "PNP_BENCH_WORKER_PID" in names and "MALLOC_TRIM_THRESHOLD_" not in names


def test_resume_completes_an_interrupted_file_without_duplicates(client: Any, cfg: Config, tmp_path: Path) -> None:
    scenes = fake_scenes("ok", "ok", "ok")
    full = tmp_path / "full"
    run_grid(grid(cfg, full, scenes), full / "trials.csv", client)
    lines = (full / "trials.csv").read_text().splitlines(keepends=True)
    part = tmp_path / "part"
    part.mkdir()
    (part / "trials.csv").write_text("".join(lines[:6]) + lines[6][:25])  # header, 5 rows, a torn 6th row
    result = run_grid(grid(cfg, part, scenes), part / "trials.csv", client)
    assert (result.written, result.already, result.missing) == (7, 5, 0)
    resumed = (part / "trials.csv").read_text().splitlines(keepends=True)
    assert resumed[:6] == lines[:6], "rows already written stay as they were"
    assert sorted(resumed) == sorted(lines), "the same set of rows as an uninterrupted run"
    again = run_grid(grid(cfg, part, scenes), part / "trials.csv", client)
    assert (again.written, again.already) == (0, 12)
    assert len((part / "trials.csv").read_text().splitlines()) == 13


def test_timeout_becomes_a_timeout_row_and_the_run_finishes(client: Any, cfg: Config, tmp_path: Path) -> None:
    tasks = grid(cfg, tmp_path, fake_scenes("ok", "hang"), repeats=1, timeout=2.0)
    start = time.perf_counter()
    result = run_grid(tasks, tmp_path / "trials.csv", client)
    assert time.perf_counter() - start < 30
    rows = {(r.scene, r.method): r for r in read_trials(tmp_path / "trials.csv").records}
    assert result.written == 4 and len(rows) == 4
    for method in ("joint", "sequential"):
        hung = rows[("fake_001_hang", method)]
        assert (hung.status, hung.failure_stage, hung.failure_reason) == ("timeout", "runner", "exceeded_2s")
        assert hung.total_time_s >= 2.0 and not hung.place_success
        assert rows[("fake_000_ok", method)].status in ("ok", "exec_failed")


def test_crashing_trials_and_a_dying_worker_become_error_rows(client: Any, cfg: Config, tmp_path: Path) -> None:
    scenes = fake_scenes("ok", "exit", "raise", "kill_worker", "ok")
    tasks = trial_grid({"fake_suite": scenes}, ("joint",), 1, cfg, tmp_path, FAKE, 20.0)
    result = run_grid(tasks, tmp_path / "trials.csv", client)
    rows = {r.scene: r for r in read_trials(tmp_path / "trials.csv").records}
    assert result.written == 5 and len(rows) == 5
    assert (rows["fake_001_exit"].status, rows["fake_001_exit"].failure_reason) == ("error", "exited_3_without_result")
    assert rows["fake_002_raise"].status == "error"
    assert rows["fake_002_raise"].failure_reason == "RuntimeError: fake trial failed on purpose"
    assert "Traceback" in (tmp_path / "trials" / "fake_002_raise__joint__0" / "error.txt").read_text()
    assert (rows["fake_003_kill_worker"].status, rows["fake_003_kill_worker"].failure_reason) == (
        "error",
        "worker_died",
    )
    assert Counter(r.status for r in rows.values())["error"] == 3
    assert rows["fake_000_ok"].status != "error" and rows["fake_004_ok"].status != "error"
    orphan = int((tmp_path / "trials" / "fake_003_kill_worker__joint__0" / "pid.txt").read_text())
    assert _gone(orphan, within_s=10.0), "the trial of a dead worker ends with it"


def _gone(pid: int, within_s: float) -> bool:
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        if not psutil.pid_exists(pid) or psutil.Process(pid).status() == psutil.STATUS_ZOMBIE:
            return True
        time.sleep(0.2)
    return False


def test_spawned_child_for_daemonic_workers(cfg: Config, tmp_path: Path) -> None:
    ok, crash = fake_scenes("ok", "exit")
    record = run_task(TrialTask("s", ok, "joint", 0, 7, cfg, str(tmp_path / "a"), FAKE), mode="spawn")
    assert (record.status, record.seed) == ("ok", 7)
    record = run_task(TrialTask("s", crash, "joint", 0, 7, cfg, str(tmp_path / "b"), FAKE), mode="spawn")
    assert (record.status, record.failure_reason) == ("error", "exited_3_without_result")


def test_a_forked_trial_starts_with_the_heavy_modules_imported(cfg: Config, tmp_path: Path) -> None:
    """open3d (1.9 s to import, needed by every real trial's in-hand check) comes from the forkserver, not the
    trial: the fake trial imports nothing heavy itself."""
    (ok,) = fake_scenes("ok")
    record = run_task(TrialTask("s", ok, "joint", 0, 7, cfg, str(tmp_path / "a"), FAKE), mode="fork")
    assert record.status == "ok"
    assert "open3d" in (tmp_path / "a" / "modules.txt").read_text().split()


def test_numpy_values_are_plain_and_a_foreign_record_is_an_error(cfg: Config, tmp_path: Path) -> None:
    numpy_scene, foreign = fake_scenes("numpy", "other_scene")
    record = run_task(TrialTask("s", numpy_scene, "joint", 0, 7, cfg, str(tmp_path / "a"), FAKE), mode="fork")
    assert record.status != "error" and type(record.grasp_success) is bool
    assert type(record.placement_likelihood) is float
    record = run_task(TrialTask("s", foreign, "joint", 0, 7, cfg, str(tmp_path / "b"), FAKE), mode="fork")
    assert record.status == "error" and "record of another trial" in record.failure_reason


def test_scenes_beyond_the_committed_ones_are_generated_from_the_suite_seed(cfg: Config, tmp_path: Path) -> None:
    suite = "unreachable_target"
    (tmp_path / suite).mkdir()
    shutil.copy(REPO_ROOT / "scenes" / suite / f"{suite}_000.yaml", tmp_path / suite)
    chosen = suite_scenes(suite, 2, cfg, root=tmp_path)
    assert [src for _, src in chosen] == ["committed", "generated"]
    committed = load_scene(REPO_ROOT / "scenes" / suite / f"{suite}_001.yaml")
    assert dataclasses.replace(chosen[1][0], path=None) == dataclasses.replace(committed, path=None)


def test_cli_benchmark_writes_the_run_folder_and_resumes(client: Any, tmp_path: Path) -> None:
    out, address = tmp_path / "run", client.scheduler_info()["address"]
    cli = CliRunner()
    common = ["--scheduler", address, "--trial-fn", FAKE]
    grid_args = ["--suite", "unreachable_target", "--method", "joint,sequential", "--n-scenes", "2", "--timeout", "30"]
    result = cli.invoke(app, ["benchmark", *grid_args, *common, "--out", str(out), "seed=5"])
    assert result.exit_code == 0, result.output
    rows = read_trials(out / "trials.csv").records
    assert len(rows) == 4 and {r.scene for r in rows} == {"unreachable_target_000", "unreachable_target_001"}
    for name in ("config.yaml", "summary.csv", "summary.md", "paired.csv", "plots/success.png", "plots/executions.png"):
        assert (out / name).is_file(), name
    assert len(list((out / "scenes" / "unreachable_target").glob("*.yaml"))) == 2
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["spec"]["methods"] == ["joint", "sequential"] and manifest["expected_trials"] == 4
    assert manifest["seeds"]["trials"]["unreachable_target"]["unreachable_target_001"] == [
        trial_seed(5, "unreachable_target", "unreachable_target_001", 0)
    ]
    assert manifest["git_commit"] and manifest["versions"]["dask"] and manifest["host"]["hostname"]
    assert manifest["finished"] and manifest["sessions"][0]["written"] == 4

    again = cli.invoke(app, ["benchmark", "--resume", str(out), *common])
    assert again.exit_code == 0, again.output
    assert len((out / "trials.csv").read_text().splitlines()) == 5
    sessions = json.loads((out / "manifest.json").read_text())["sessions"]
    assert (sessions[1]["written"], sessions[1]["already"]) == (0, 4)

    changed = cli.invoke(app, ["benchmark", "--resume", str(out), "--repeats", "2", *common])
    assert changed.exit_code == 2 and "repeats" in changed.output
    reused = cli.invoke(app, ["benchmark", *grid_args, *common, "--out", str(out)])
    assert reused.exit_code == 2 and "--resume" in reused.output


@pytest.mark.parametrize(
    ("args", "expect"),
    [
        (["--method", "joint,bogus"], "--method"),
        (["--suite", "nowhere"], "--suite"),
        (["--repeats", "0"], "--repeats"),
        (["--trial-fn", "no_such_module:run"], "--trial-fn"),
    ],
)
def test_cli_benchmark_bad_input_exits_2(tmp_path: Path, args: list[str], expect: str) -> None:
    result = CliRunner().invoke(app, ["benchmark", "--out", str(tmp_path / "run"), "--trial-fn", FAKE, *args])
    assert result.exit_code == 2 and expect in result.output and "Traceback" not in result.output


def test_scheduler_address_is_probed_before_the_run(client: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    import socket

    from jointpnp_cli.bench import runner

    assert runner.scheduler_problems(client.scheduler_info()["address"]) == []
    worker = next(iter(client.scheduler_info()["workers"]))
    (problem,) = runner.scheduler_problems(worker)
    assert problem.got == f"{worker}: a Dask Worker answered, not a scheduler"
    with socket.socket() as listening:  # it listens, but says nothing: the client alone would wait forever
        listening.bind(("127.0.0.1", 0))
        listening.listen()
        port = listening.getsockname()[1]
        start = time.perf_counter()
        (silent,) = runner.scheduler_problems(f"tcp://127.0.0.1:{port}", timeout_s=1.0)
        assert "no Dask scheduler answered within 1 s" in silent.got and time.perf_counter() - start < 5
    (refused,) = runner.scheduler_problems(f"tcp://127.0.0.1:{port}")
    assert refused.field == "scheduler" and refused.got == f"tcp://127.0.0.1:{port}: connection refused"
    for bad in ("nowhere", "tcp://127.0.0.1:99999", "tcp://127.0.0.1:x"):
        (problem,) = runner.scheduler_problems(bad)
        assert "tcp://HOST:PORT" in problem.expected and problem.got == bad
