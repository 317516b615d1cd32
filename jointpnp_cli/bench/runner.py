"""The benchmark runner (DESIGN §9): the suite × scene × method × repeat grid as Dask tasks, one row each.

* Seeds are derived from (config seed, suite, scene, repeat) — not the method — so every method meets the same
  draws on the same scene and repeat, and the methods' outcomes are paired.
* Every finished trial's row is appended to ``trials.csv`` (and flushed) as soon as the driver hears of it; a row
  already in the file (``--resume``) is never run or written again.
* A trial over its time limit becomes a ``timeout`` row, a trial whose process dies and a worker that dies
  become ``error`` rows (:mod:`jointpnp_cli.bench.worker`): nothing is lost, nothing written twice.
* Default cluster: a ``LocalCluster`` of single-threaded worker processes; or any running Dask scheduler.
"""

from __future__ import annotations

import logging
import signal
import socket
import threading
import uuid
import zlib
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from jointpnp_cli.bench.trials_csv import Key, TrialWriter, read_trials
from jointpnp_cli.bench.worker import TrialTask, failure_record, run_task
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.trial.record import TrialRecord, TrialStatus

# A LocalCluster that can run a trial per child process and turns a dead worker straight into an error:
#  - daemon False: workers may start child processes (the forkserver of bench.worker);
#  - allowed-failures 0: a task whose worker died is not retried on another worker (it would kill that too);
#  - worker-saturation 1.0: a worker holds only the task it runs, so its death fails no queued bystander.
LOCAL_DASK = {
    "distributed.worker.daemon": False,
    "distributed.scheduler.allowed-failures": 0,
    "distributed.scheduler.worker-saturation": 1.0,
}
WORKER_DIED = "worker_died"
CONNECT_TIMEOUT_S = 5.0  # s to reach an external scheduler
SCHEDULER = "the address of a running Dask scheduler, tcp://HOST:PORT"


def trial_seed(base_seed: int, suite: str, scene: str, repeat: int) -> int:
    """The seed of every method's trial on (``suite``, ``scene``, ``repeat``): stable across runs and hosts."""
    key = (zlib.crc32(suite.encode()), zlib.crc32(scene.encode()), repeat)
    ss = np.random.SeedSequence(base_seed, spawn_key=key)
    return int(ss.generate_state(1, dtype=np.uint32)[0] & 0x7FFFFFFF)


def trial_grid(
    scenes: dict[str, list[SceneSpec]],
    methods: Sequence[str],
    repeats: int,
    cfg: Config,
    run_dir: Path,
    trial_fn: str,
    timeout_s: float | None,
) -> list[TrialTask]:
    """The grid in submission order: repeat, then scene, then method (methods interleaved for fair running
    rates); artefacts under ``<run_dir>/trials/<scene>__<method>__<repeat>/``."""
    tasks = []
    for suite, suite_scenes in scenes.items():
        for repeat in range(repeats):
            for scene in suite_scenes:
                seed = trial_seed(cfg.seed, suite, scene.name, repeat)
                for method in methods:
                    label = f"{scene.name}__{method}__{repeat}"
                    out = str(run_dir / "trials" / label)
                    tasks.append(TrialTask(suite, scene, method, repeat, seed, cfg, out, trial_fn, timeout_s))
    return tasks


def _ignore_interrupts(worker: Any = None) -> None:
    """Ctrl-C belongs to the driver: a worker of our LocalCluster ignores it and runs on until the driver closes
    the cluster, so an interrupt never turns the trials it was running into ``worker_died`` rows."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextmanager
def dask_client(workers: int, scheduler: str | None = None) -> Iterator[Any]:
    """A Dask client: of a new ``LocalCluster`` of ``workers`` one-thread processes, or of ``scheduler``."""
    import dask
    from distributed import Client, LocalCluster, WorkerPlugin

    if scheduler:
        with _connect(Client, scheduler) as client:
            yield client
        return

    class IgnoreInterrupts(WorkerPlugin):
        def setup(self, worker: Any) -> None:
            _ignore_interrupts(worker)

    with (
        dask.config.set(LOCAL_DASK),
        LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},  # health routes: any free port
            silence_logs=logging.ERROR,
        ) as cluster,
        Client(cluster) as client,
    ):
        client.register_plugin(IgnoreInterrupts(), name="pnp-ignore-interrupts")
        yield client


def _connect(client_type: Any, address: str) -> Any:
    """A client of the scheduler at ``address``; one that does not answer soon is an :class:`InputError`."""
    try:
        return client_type(address, timeout=f"{CONNECT_TIMEOUT_S:g}s")
    except (OSError, TimeoutError, ValueError) as exc:
        why = " ".join(str(exc).split()) or type(exc).__name__
        raise InputError.single("--scheduler", "scheduler", SCHEDULER, f"{address}: {why}") from None


def scheduler_problems(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> list[Problem]:
    """Why nothing listens at the Dask scheduler ``address`` (a TCP connection within ``timeout_s``), or []."""
    from distributed.comm.addressing import parse_address, parse_host_port

    try:
        protocol, location = parse_address(address)
        if protocol not in ("tcp", "tls"):
            return []  # other transports (inproc, ucx) are left to the client's own connection
        host, port = parse_host_port(location)
        if not 0 < int(port) < 65536:
            raise ValueError(port)
    except (ValueError, TypeError):
        return [Problem("--scheduler", "scheduler", "an address tcp://HOST:PORT (port 1 to 65535)", address)]
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
        why = _not_a_scheduler(address, timeout_s)
    except TimeoutError:
        why = f"no answer within {timeout_s:g} s"
    except ConnectionRefusedError:
        why = "connection refused"
    except OSError as exc:
        why = exc.strerror or str(exc) or type(exc).__name__
    return [Problem("--scheduler", "scheduler", SCHEDULER, f"{address}: {why}")] if why else []


def _not_a_scheduler(address: str, timeout_s: float) -> str:
    """'' when a Dask scheduler answers ``identity`` at ``address`` within ``timeout_s``, else what answered.

    The client itself would wait forever on a listener that is not Dask; this asks under a hard deadline."""
    import asyncio

    from distributed.comm import connect

    async def identity() -> Any:
        comm = await connect(address, timeout=timeout_s)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    try:
        reply = asyncio.run(asyncio.wait_for(identity(), timeout_s))
    except (TimeoutError, OSError, ValueError, TypeError) as exc:
        return f"no Dask scheduler answered within {timeout_s:g} s ({type(exc).__name__})"
    kind = reply.get("type") if isinstance(reply, dict) else None
    return "" if kind == "Scheduler" else f"a Dask {kind or 'peer'} answered, not a scheduler"


# ----------------------------------------------------------------------------- progress


@dataclass
class Tally:
    """Running counts per method, for the progress line."""

    order: tuple[str, ...] = ()  # methods in the grid's order
    done: dict[str, int] = field(default_factory=dict)
    placed: dict[str, int] = field(default_factory=dict)
    failed_runs: int = 0  # timeout and error rows

    def add(self, record: TrialRecord) -> None:
        self.done[record.method] = self.done.get(record.method, 0) + 1
        self.placed[record.method] = self.placed.get(record.method, 0) + int(record.place_success)
        self.failed_runs += record.status in (TrialStatus.TIMEOUT, TrialStatus.ERROR)

    def text(self) -> str:
        rates = [f"{m} {self.placed[m]}/{self.done[m]} placed" for m in self.order if m in self.done]
        if self.failed_runs:
            rates.append(f"{self.failed_runs} timeout/error")
        return " · ".join(rates)


def _progress(console: Console) -> Progress:
    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        TextColumn("{task.fields[rates]}"),
        console=console,
        transient=False,
    )


def _line(record: TrialRecord, k: int, total: int, tally: Tally) -> str:
    if record.status == TrialStatus.OK or record.grasp_success:
        what = "placed" if record.place_success else ("grasped, not placed" if record.grasp_success else "not grasped")
    else:
        what = record.status
    why = f" ({record.failure_stage}: {record.failure_reason})" if record.failure_reason else ""
    return f"[{k}/{total}] {record.suite} {record.scene} {record.method} r{record.repeat}: {what}{why} — {tally.text()}"


# ----------------------------------------------------------------------------- the grid


@dataclass(frozen=True)
class GridResult:
    """What one pass over the grid did: rows written now, rows found already, tasks left without a row."""

    written: int
    already: int
    missing: int


def _outcome(future: Any, task: TrialTask) -> TrialRecord:
    """The row of a finished future; a dead worker or a failed task becomes an ``error`` row."""
    from distributed import KilledWorker

    try:
        record = future.result()
    except KilledWorker:
        return failure_record(task, TrialStatus.ERROR, WORKER_DIED)
    except Exception as exc:  # run_task failed on the worker (not the trial itself): still a row
        return failure_record(task, TrialStatus.ERROR, f"task_failed: {type(exc).__name__}: {exc}"[:160])
    if not isinstance(record, TrialRecord) or record.key != task.key:
        return failure_record(task, TrialStatus.ERROR, "task_returned_other_trial")
    return record


def run_grid(
    tasks: Sequence[TrialTask],
    csv_path: Path,
    client: Any,
    console: Console | None = None,
    on_row: Callable[[TrialRecord], None] | None = None,
) -> GridResult:
    """Run every task of ``tasks`` without a row in ``csv_path`` on ``client``; append each row as it finishes.

    Rows of an interrupted pass (Ctrl-C: the exception propagates) stay in the file, and the next pass over the
    same file runs only the rest.
    """
    from distributed import as_completed

    done: set[Key] = read_trials(csv_path).keys()
    todo = [t for t in tasks if t.key not in done]
    token = uuid.uuid4().hex[:8]  # keys unique to this pass, even on a shared cluster
    console = console or Console(quiet=True)
    tally, written = Tally(tuple(dict.fromkeys(t.method for t in tasks))), 0
    with TrialWriter(csv_path) as writer, _progress(console) as progress:
        bar = progress.add_task("trials", total=len(todo), rates="")
        futures = {
            client.submit(run_task, t, key=f"trial-{token}-{t.suite}-{t.label}", pure=False, retries=0): t for t in todo
        }
        for future in as_completed(list(futures)):
            task = futures.pop(future)
            record = _outcome(future, task)
            future.release()
            if record.key in done:
                continue
            writer.write(record)
            done.add(record.key)
            written += 1
            tally.add(record)
            progress.update(bar, advance=1, rates=tally.text())
            if not console.is_terminal:
                console.print(_line(record, written, len(todo), tally), highlight=False, markup=False, soft_wrap=True)
            if on_row is not None:
                on_row(record)
    return GridResult(written, len(tasks) - len(todo), len(todo) - written)
