"""What runs on a Dask worker: one trial, in a child process of its own, under a wall-clock limit.

Isolating each trial in a child process is what turns a hang and a crash into rows: the worker waits for the
child at most ``timeout_s`` and then kills it (a ``timeout`` row), and a child that dies without a result
(segfault, ``os._exit``, the OOM killer) becomes an ``error`` row naming its exit code or signal. The worker
itself stays healthy, and every trial starts from a clean process (no PyBullet or torch state carried over).

Children come from a ``forkserver`` that has imported the trial function's module once, so a trial starts in
milliseconds. In a daemonic worker (where ``multiprocessing`` may not start children; our ``LocalCluster`` turns
that off) the child is a fresh interpreter (``python -m jointpnp_cli.bench.worker``) instead, a few seconds
slower. Children exit on their own (within a second) when the worker that started them dies.
"""

from __future__ import annotations

import importlib
import json
import multiprocessing as mp
import os
import pickle
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from jointpnp_cli.trial.record import FailureStage, TrialRecord, TrialStatus
from jointpnp_cli.trial.run import n_clutter

if TYPE_CHECKING:
    from jointpnp_cli.config.schema.root import Config
    from jointpnp_cli.scene.spec import SceneSpec

DEFAULT_TRIAL_FN = "jointpnp_cli.trial.run:run_trial"
THREAD_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
# Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536 (glibc hands every freed block over 64 kB back
# to the system), and the trials' children inherited it: each trial's numpy, torch and PyBullet buffers were mapped
# anew for every use. Measured on one joint trial forked as in a benchmark: 454k page faults, 0.94 s of system time
# and its planning's init 1.09 s with it; 88k, 0.22 s and 0.54 s without (issue 16). A child is one short trial:
# glibc's own threshold suits it.
CHILD_ENV_UNSET = ("MALLOC_TRIM_THRESHOLD_",)
PRELOAD = ("jointpnp_cli.bench.worker", "jointpnp_cli.config", "jointpnp_cli.scene.spec")  # what unpickles a task
# imported lazily by the library, but by every trial (the in-hand check's ICP): 1.9 s each when a child imports it
HEAVY = ("open3d",)
WORKER_PID_ENV = "PNP_BENCH_WORKER_PID"


@dataclass(frozen=True)
class TrialTask:
    """One cell of the benchmark grid, everything a worker needs (the config and scene travel with it)."""

    suite: str
    scene: SceneSpec
    method: str
    repeat: int
    seed: int
    cfg: Config
    out_dir: str  # the trial's artefact folder (a shared file system when workers are remote)
    trial_fn: str = DEFAULT_TRIAL_FN  # "module:function"
    timeout_s: float | None = None  # None or ≤ 0: no limit

    @property
    def key(self) -> tuple[str, str, str, int]:
        return self.suite, self.scene.name, self.method, self.repeat

    @property
    def label(self) -> str:
        """``<scene>__<method>__<repeat>``: the artefact folder's name."""
        return f"{self.scene.name}__{self.method}__{self.repeat}"


def failure_record(task: TrialTask, status: TrialStatus, reason: str, elapsed_s: float = float("nan")) -> TrialRecord:
    """A row the runner writes for a trial that produced none (``timeout`` or ``error``)."""
    return TrialRecord(
        suite=task.suite,
        scene=task.scene.name,
        method=task.method,
        repeat=task.repeat,
        seed=task.seed,
        status=status,
        robot=task.cfg.robot.name,
        failure_stage=FailureStage.RUNNER,
        failure_reason=reason,
        total_time_s=elapsed_s,
        n_clutter=n_clutter(task.scene),
        steps=len(task.scene.pick_objects),
    )


def resolve(path: str) -> Callable[..., Any]:
    """The callable named ``"package.module:function"``."""
    module, sep, name = path.partition(":")
    if not sep or not module or not name:
        raise ValueError(f"expected 'module:function', got {path!r}")
    fn = getattr(importlib.import_module(module), name)
    if not callable(fn):
        raise TypeError(f"{path} is not callable")
    return fn


def limit_threads() -> None:
    """One BLAS/OpenMP/torch thread per process: a worker is one trial on one core."""
    os.environ.update(THREAD_ENV)
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)


# ----------------------------------------------------------------------------- the child


def _worker_alive(worker: Any) -> bool:
    import psutil

    try:
        return bool(worker.is_running() and worker.status() != psutil.STATUS_ZOMBIE)
    except psutil.Error:
        return False


def _exit_with_worker(worker_pid: int, period_s: float = 1.0) -> None:
    """Watchdog thread: end this process once the worker that started it has gone.

    It watches the worker itself, not the parent: a forkserver child's parent is the forkserver, which stays up
    while any of its children run. psutil (a dependency of distributed) guards against a reused pid.
    """
    import psutil

    try:
        worker = psutil.Process(worker_pid)
    except psutil.Error:
        os._exit(70)

    def watch() -> None:
        while True:
            time.sleep(period_s)
            if not _worker_alive(worker):
                os._exit(70)

    threading.Thread(target=watch, name="worker-watchdog", daemon=True).start()


def _short(exc: BaseException, limit: int = 160) -> str:
    text = f"{type(exc).__name__}: {exc}".splitlines()[0] if str(exc) else type(exc).__name__
    return text[:limit]


def _check_key(task: TrialTask, record: TrialRecord) -> TrialRecord:
    """The record as the grid names it; a record of another trial is an error."""
    if not isinstance(record, TrialRecord):
        raise TypeError(f"{task.trial_fn} returned {type(record).__name__}, not a TrialRecord")
    expect = {"suite": task.suite, "scene": task.scene.name, "method": task.method, "repeat": task.repeat}
    expect["seed"] = task.seed
    wrong = {k: getattr(record, k) for k, v in expect.items() if getattr(record, k) != v}
    if wrong:
        raise ValueError(f"{task.trial_fn} returned a record of another trial: {wrong} (expected {expect})")
    return record


def _plain(value: Any) -> Any:
    """JSON for numpy scalars (``np.bool_``, ``np.float32``, …) a trial may leave in its record."""
    if hasattr(value, "item"):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def _result_json(result: dict[str, Any]) -> str:
    try:
        return json.dumps(result, default=_plain)
    except (TypeError, ValueError) as exc:
        return json.dumps({"error": f"unserialisable record: {_short(exc)}", "traceback": traceback.format_exc()})


def child_main(task: TrialTask, result_path: str, worker_pid: int) -> None:
    """Run the trial; write ``{"record": row}`` or ``{"error": short, "traceback": text}`` to ``result_path``.

    Ctrl-C reaches every process of the terminal's group: the child ignores it and ends with its worker, so an
    interrupted trial leaves no row (and runs again on resume) rather than an ``error`` row.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _exit_with_worker(worker_pid)
    limit_threads()
    try:
        fn = resolve(task.trial_fn)
        limit_threads()
        record = fn(task.scene, task.method, task.cfg, task.seed, Path(task.out_dir), task.suite, task.repeat)
        result: dict[str, Any] = {"record": _check_key(task, record).to_row()}
    except BaseException as exc:  # the trial's own failure, reported as an error row
        result = {"error": _short(exc), "traceback": traceback.format_exc()}
    tmp = result_path + ".part"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(_result_json(result))
    os.replace(tmp, result_path)


# ----------------------------------------------------------------------------- the worker side


class _Child(Protocol):
    def wait(self, timeout: float | None) -> bool: ...  # True when it has exited
    def kill(self) -> None: ...
    def exit_code(self) -> int | None: ...


class _ForkedChild:
    """A child forked from the worker's forkserver (the trial function's module already imported there)."""

    def __init__(self, task: TrialTask, result_path: str):
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload([*PRELOAD, *HEAVY, task.trial_fn.partition(":")[0]])
        self.proc = ctx.Process(target=child_main, args=(task, result_path, os.getpid()), name=task.label)
        self.proc.start()

    def wait(self, timeout: float | None) -> bool:
        self.proc.join(timeout)
        return not self.proc.is_alive()

    def kill(self) -> None:
        self.proc.kill()
        self.proc.join()

    def exit_code(self) -> int | None:
        return self.proc.exitcode


class _SpawnedChild:
    """A fresh interpreter running this module (for daemonic workers), the task handed over as a pickle."""

    def __init__(self, task: TrialTask, result_path: str):
        task_path = result_path + ".task.pkl"
        with open(task_path, "wb") as fh:
            pickle.dump(task, fh)
        env = {**os.environ, **THREAD_ENV, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
        cmd = [sys.executable, "-m", "jointpnp_cli.bench.worker", task_path, result_path, str(os.getpid())]
        self.proc = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL)

    def wait(self, timeout: float | None) -> bool:
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            return False
        return True

    def kill(self) -> None:
        self.proc.kill()
        self.proc.wait()

    def exit_code(self) -> int | None:
        return self.proc.returncode


def _died(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"killed_by_{signal.Signals(-code).name}"
        except ValueError:
            return f"killed_by_signal_{-code}"
    return f"exited_{code}_without_result"


def _start(task: TrialTask, result_path: str, mode: str) -> _Child:
    if mode == "auto":
        mode = "spawn" if mp.current_process().daemon else "fork"
    return _ForkedChild(task, result_path) if mode == "fork" else _SpawnedChild(task, result_path)


def run_task(task: TrialTask, mode: str = "auto") -> TrialRecord:
    """Run ``task`` in a child process (``mode``: ``auto``, ``fork`` (forkserver) or ``spawn``); always a row."""
    limit_threads()
    for name in CHILD_ENV_UNSET:  # before the forkserver starts: glibc reads it when a process starts
        os.environ.pop(name, None)
    os.environ[WORKER_PID_ENV] = str(os.getpid())  # children can tell which worker runs them (diagnostics, tests)
    out_dir = Path(task.out_dir)
    shutil.rmtree(out_dir, ignore_errors=True)  # files of an interrupted earlier attempt would mislead
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="pnp-trial-") as tmp:
        result_path = os.path.join(tmp, "result.json")
        child = _start(task, result_path, mode)
        limit = task.timeout_s if task.timeout_s and task.timeout_s > 0 else None
        if not child.wait(limit):
            child.kill()
            return failure_record(task, TrialStatus.TIMEOUT, f"exceeded_{limit:g}s", time.perf_counter() - start)
        elapsed = time.perf_counter() - start
        if not os.path.exists(result_path):
            return failure_record(task, TrialStatus.ERROR, _died(child.exit_code()), elapsed)
        with open(result_path, encoding="utf-8") as fh:
            result = json.load(fh)
    if "record" in result:
        return TrialRecord(**{f.name: result["record"][f.name] for f in fields(TrialRecord)})
    (out_dir / "error.txt").write_text(result.get("traceback", ""), encoding="utf-8")
    return failure_record(task, TrialStatus.ERROR, result["error"], elapsed)


def _spawned_main(argv: list[str]) -> None:
    task_path, result_path, worker_pid = argv
    with open(task_path, "rb") as fh:
        task = pickle.load(fh)
    child_main(task, result_path, int(worker_pid))


if __name__ == "__main__":
    _spawned_main(sys.argv[1:])
