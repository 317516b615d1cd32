"""A stand-in trial function for testing the benchmark runner's own bookkeeping — and only that.

It plans and simulates nothing: it returns a made-up :class:`TrialRecord` whose successes are a pure function
of the seed (so tests can check pairing and determinism), after writing its pid to ``pid.txt`` and the top-level
modules it started with (those its process had imported before it was called) to ``modules.txt`` and the names of
its environment variables to ``environ.txt``, and behaving as
the scene's ``extra["fake"]`` asks:

* ``ok`` (default): return at once (``extra["sleep"]`` or ``$PNP_FAKE_SLEEP`` seconds later, if given);
* ``hang``: sleep far past any test timeout;
* ``exit``: end the process with ``os._exit(3)`` (a trial that crashes its process);
* ``kill_worker``: SIGKILL the Dask worker that started this trial (a worker that dies), then sleep;
* ``raise``: raise ``RuntimeError``;
* ``numpy``: return numpy scalars in the record (as numpy code easily does);
* ``other_scene``: return a record that names another scene.

Never use it to produce benchmark numbers. The runner imports it by path (``bench_fake_trial:run_trial``);
pytest puts ``tests/`` on ``sys.path`` (``pythonpath`` in pyproject.toml) and the workers inherit it.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.trial.record import TrialRecord


def fake_successes(seed: int, method: str) -> tuple[bool, bool]:
    """(grasp, place) of the fake trial: the same seed gives the same outcome, methods differ by rule."""
    grasp = seed % 5 != 0
    place = grasp and (seed % 3 != 0 if method == "joint" else seed % 2 == 0)
    return grasp, place


def _behave(mode: str, extra: dict[str, Any]) -> None:
    if mode == "hang":
        time.sleep(3600)
    elif mode == "exit":
        os._exit(3)
    elif mode == "kill_worker":
        os.kill(int(os.environ["PNP_BENCH_WORKER_PID"]), signal.SIGKILL)
        time.sleep(3600)
    elif mode == "raise":
        raise RuntimeError("fake trial failed on purpose")
    time.sleep(float(os.environ.get("PNP_FAKE_SLEEP", extra.get("sleep", 0.0))))


def run_trial(
    scene: Any, method: str, cfg: Any, seed: int, out_dir: Path | None = None, suite: str = "", repeat: int = 0
) -> TrialRecord:
    """The fake trial (signature of ``jointpnp_cli.trial.run.run_trial``)."""
    extra = dict(scene.extra)
    mode = str(extra.get("fake", "ok"))
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        (Path(out_dir) / "pid.txt").write_text(str(os.getpid()))
        (Path(out_dir) / "modules.txt").write_text("\n".join(sorted(m for m in sys.modules if "." not in m)))
        (Path(out_dir) / "environ.txt").write_text("\n".join(sorted(os.environ)))
    _behave(mode, extra)
    grasp, place = fake_successes(seed, method)
    if out_dir is not None:
        (Path(out_dir) / "outcome.json").write_text(f'{{"seed": {seed}}}\n')
    return TrialRecord(
        suite=suite,
        scene=scene.name if mode != "other_scene" else "somewhere_else",
        method=method,
        repeat=repeat,
        seed=seed,
        status="ok" if grasp else "exec_failed",
        failure_stage="" if place else ("close" if not grasp else "place"),
        failure_reason="" if place else ("dropped" if not grasp else "fell_over"),
        grasp_success=np.bool_(grasp) if mode == "numpy" else grasp,
        place_success=place,
        placement_likelihood=float(np.float32(0.5)) * place if mode != "numpy" else np.float32(0.5 * place),
        plan_time_s=1.0,
        total_time_s=2.0,
        n_clutter=len(scene.objects) - 1,
    )
