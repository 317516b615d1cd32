"""Stopping a running `pnp benchmark` with SIGTERM (``kill PID``, how a background run is stopped: a
non-interactive shell starts it with SIGINT ignored) works as Ctrl-C does: the driver exits 130 soon, the rows
written stay, the manifest says interrupted, none of its LocalCluster's processes is left running, and
``--resume`` runs only the trials without a row. A real driver process and cluster; the fake trial function
(``bench_fake_trial``, 2 s per trial) so that the test takes seconds."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from jointpnp_cli.bench.trials_csv import read_trials

FAKE = "bench_fake_trial:run_trial"
TESTS = Path(__file__).resolve().parents[1]
PNP = [sys.executable, "-c", "from jointpnp_cli.cli.main import main; main()"]


def _rows(run: Path) -> int:
    path = run / "trials.csv"
    return len(read_trials(path).records) if path.is_file() else 0


@pytest.mark.slow
def test_sigterm_stops_the_benchmark_like_ctrl_c_and_leaves_no_worker(tmp_path: Path) -> None:
    run = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")]),
           "OMP_NUM_THREADS": "1", "PNP_FAKE_SLEEP": "2"}  # fmt: skip
    args = ["benchmark", "--suite", "unreachable_target", "--method", "joint", "--n-scenes", "6", "--workers", "1",
            "--trial-fn", FAKE, "--video", "none", "--out", str(run)]  # fmt: skip
    log = (tmp_path / "driver.log").open("wb")
    driver = subprocess.Popen([*PNP, *args], env=env, stdout=log, stderr=log, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while _rows(run) < 1 and driver.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
        assert driver.poll() is None and _rows(run) >= 1, (tmp_path / "driver.log").read_text()
        cluster = psutil.Process(driver.pid).children(recursive=True)
        assert cluster, "the LocalCluster runs in child processes"
        driver.send_signal(signal.SIGTERM)  # the driver alone, not its process group
        assert driver.wait(60) == 130, (tmp_path / "driver.log").read_text()
        _, alive = psutil.wait_procs(cluster, timeout=30)
        assert not alive, f"left running: {[p.pid for p in alive]}"
    finally:
        if driver.poll() is None:
            os.killpg(driver.pid, signal.SIGKILL)
            driver.wait(10)
        log.close()
    written = _rows(run)
    assert 1 <= written < 6
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["sessions"][-1]["interrupted"] and not manifest.get("finished")
    assert "--resume" in (tmp_path / "driver.log").read_text()

    resumed = subprocess.run([*PNP, "benchmark", "--resume", str(run), "--workers", "1"], env=env, timeout=300,
                             capture_output=True, text=True)  # fmt: skip
    assert resumed.returncode == 0, resumed.stdout + resumed.stderr
    assert _rows(run) == 6 and f"{6 - written} trials written ({written} already there)" in resumed.stdout
