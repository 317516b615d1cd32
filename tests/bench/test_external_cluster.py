"""`pnp benchmark --scheduler` on a real external Dask cluster: a `dask scheduler` and two `dask worker`
processes started here on 127.0.0.1 (stopped again at the end, also when the test fails), one scene × one method
with the fake trial function (``bench_fake_trial``: no planning, so the test takes seconds); the row is written
and the run folder's manifest names the cluster."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from bench_fake_trial import fake_successes
from typer.testing import CliRunner

from jointpnp_cli.bench.runner import trial_seed
from jointpnp_cli.bench.trials_csv import read_trials
from jointpnp_cli.cli.main import app

FAKE = "bench_fake_trial:run_trial"
TESTS = Path(__file__).resolve().parents[1]
DASK = Path(sys.executable).with_name("dask")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _command(*args: str) -> list[str]:
    if DASK.is_file():
        return [str(DASK), *args]
    module = "distributed.cli.dask_scheduler" if args[0] == "scheduler" else "distributed.cli.dask_worker"
    return [sys.executable, "-m", module, *args[1:]]


def _stop(procs: list[subprocess.Popen[bytes]]) -> None:
    """SIGTERM each process group we started, then SIGKILL what is left; wait for all."""
    for proc in procs:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
    deadline = time.monotonic() + 15
    for proc in procs:
        try:
            proc.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


def _wait_for_workers(address: str, n: int, timeout_s: float) -> None:
    from distributed import Client

    with Client(address, timeout="20s") as client:
        client.wait_for_workers(n, timeout=timeout_s)


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[str]:
    """The address of a scheduler with two single-thread workers, all on 127.0.0.1; stopped afterwards."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")]),
           "OMP_NUM_THREADS": "1", "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "0"}  # fmt: skip
    procs: list[subprocess.Popen[bytes]] = []
    log = (tmp_path / "dask.log").open("wb")
    try:
        scheduler = _command("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")
        procs.append(subprocess.Popen(scheduler, env=env, stdout=log, stderr=log, start_new_session=True))
        for k in range(2):
            worker = _command("worker", address, "--nthreads", "1", "--no-dashboard", "--name", f"w{k}",
                              "--local-directory", str(tmp_path / f"w{k}"))  # fmt: skip
            procs.append(subprocess.Popen(worker, env=env, stdout=log, stderr=log, start_new_session=True))
        _wait_for_workers(address, 2, timeout_s=90)
        yield address
    finally:
        _stop(procs)
        log.close()
        assert all(p.poll() is not None for p in procs), "every process of the cluster stopped"


def _seed_with_a_valid_fake_record(scene: str) -> int:
    """A config seed whose trial seed the fake trial turns into a plain record (seed % 5 == 0 gives the fake
    a failure stage the record does not know)."""
    return next(s for s in range(50) if trial_seed(s, "unreachable_target", scene, 0) % 5 != 0)


@pytest.mark.slow
def test_benchmark_on_an_external_dask_cluster(cluster: str, tmp_path: Path) -> None:
    scene, run = "unreachable_target_000", tmp_path / "run"
    seed = _seed_with_a_valid_fake_record(scene)
    args = ["benchmark", "--scheduler", cluster, "--suite", "unreachable_target", "--method", "joint",
            "--n-scenes", "1", "--timeout", "120", "--trial-fn", FAKE, "--out", str(run), f"seed={seed}"]  # fmt: skip
    start = time.perf_counter()
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    assert time.perf_counter() - start < 120
    (row,) = read_trials(run / "trials.csv").records
    assert (row.suite, row.scene, row.method, row.repeat) == ("unreachable_target", scene, "joint", 0)
    assert row.status != "error", row.failure_reason
    assert (row.grasp_success, row.place_success) == fake_successes(row.seed, "joint")
    assert (run / "trials" / f"{scene}__joint__0" / "outcome.json").is_file()
    assert (run / "summary.md").is_file()
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["sessions"][0]["cluster"] == cluster and manifest["finished"]
