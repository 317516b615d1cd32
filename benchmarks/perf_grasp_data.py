"""Grasp-data generation throughput (issue #4): simulated grasp trials per second with 1 and 2 workers.

The same units (training objects × 1 pose × ``--grasps`` grasps: two built-ins, a primitive and a random
blob) are generated into temporary folders, first in this process (1 worker), then by a 2-process pool, at
the configured ``grasp.data.solver_iterations``; the ratio is the parallel speed-up measured in the same run.
World building and sensing are included (they are part of generation), worker start-up is not.

Usage: ``.venv/bin/python benchmarks/perf_grasp_data.py [--grasps N] [--objects K]``. The last line is
``grasp_data: trials_per_s=<2 workers> (workers=2)``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from multiprocessing import get_context
from pathlib import Path

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.grasp.data import Unit, _init_worker, _work, run_unit
from jointpnp_cli.grasp.splits import object_splits


def units(cfg: Config, k: int) -> list[Unit]:
    """``k`` training units (pose 0), cycling through a built-in, a primitive, a random blob, a built-in."""
    names = object_splits(cfg.grasp.data)["train"]
    kinds = [[n for n in names if n.startswith(prefix)] for prefix in ("ycb/", "prim/", "pybullet/")]
    order = [kinds[0][0], kinds[1][0], kinds[2][0], kinds[0][1], kinds[1][1], kinds[2][1]]
    return [Unit("train", order[i % len(order)], i // len(order)) for i in range(k)]


def serial(cfg: Config, todo: list[Unit]) -> tuple[int, float]:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        trials = sum(run_unit(u, cfg, Path(tmp))["trials"] for u in todo)
        return trials, time.perf_counter() - start


def parallel(cfg: Config, todo: list[Unit], workers: int) -> tuple[int, float]:
    with (
        tempfile.TemporaryDirectory() as tmp,
        ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=_init_worker) as pool,
    ):
        list(pool.map(_init_pass, range(workers)))  # start the workers (imports) before the clock
        start = time.perf_counter()
        trials = sum(r["trials"] for r in pool.map(_work, todo, [cfg] * len(todo), [Path(tmp)] * len(todo)))
        return trials, time.perf_counter() - start


def _init_pass(_: int) -> None:
    time.sleep(0.5)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasps", type=int, default=12, help="grasps per unit")
    parser.add_argument("--objects", type=int, default=4, help="units (object poses) per run")
    args = parser.parse_args()
    cfg = Config()
    cfg = replace(cfg, grasp=replace(cfg.grasp, data=replace(cfg.grasp.data, grasps_per_pose=args.grasps)))
    todo = units(cfg, args.objects)
    print(f"{len(todo)} units × {args.grasps} grasps, solver iterations {cfg.grasp.data.solver_iterations}")
    n1, t1 = serial(cfg, todo)
    print(f"1 worker : {n1} trials in {t1:.1f} s = {n1 / t1:.2f} trials/s")
    n2, t2 = parallel(cfg, todo, 2)
    print(f"2 workers: {n2} trials in {t2:.1f} s = {n2 / t2:.2f} trials/s (speed-up {t1 / t2 * n2 / n1:.2f}×)")
    print(f"grasp_data: trials_per_s={n2 / t2:.2f} (workers=2)")


if __name__ == "__main__":
    main()
