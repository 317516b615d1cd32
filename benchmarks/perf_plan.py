"""Planning performance (issue #5): every method on the `unreachable_target` scenes, in one run.

Each scene is built and sensed once; every method then plans from the same observation (``plan_observed``), so
methods differ only in their own work. Planning time = ``sdf`` (object SDF grids) + ``grasp_model`` (checkpoint
load, one encoding of the view) + ``init`` (MDN grasps with IK, place prior, IK of placements) + ``solve`` (the
augmented-Lagrangian solves). Printed per method: feasible share, median and spread (IQR, min–max) of planning
time, median per stage, mean placement likelihood G, distance to the target and largest joint change between
the grasp and place configurations of the feasible plans, and the ratio of the joint and sequential median planning
times (issue 16).

BLAS threads: scipy's L-BFGS-B calls OpenBLAS on tiny matrices; this script sets ``OPENBLAS_NUM_THREADS=1``
unless the environment sets it (before numpy is imported). Torch threads: ``planning.threads`` (default 1).

Usage: ``.venv/bin/python benchmarks/perf_plan.py [--n 30] [--methods joint,sequential,sampling]
[--checkpoint PATH] [OVERRIDES...]``. The last line is ``plan: <method>_median_s=… <method>_feasible=… …
joint_over_sequential=…``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

import jointpnp_cli.scene.bullet  # noqa: F401  (silences PyBullet's banner)
from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.device import torch_threads
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.planning.plan import plan_observed
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.scene.spec import SceneSpec, load_scene
from jointpnp_cli.sim.world import World

STAGES = ("sdf", "grasp_model", "init", "solve")


def plan_all(scene: SceneSpec, methods: list[str], cfg: Config) -> dict[str, PickPlacePlan]:
    """Build and sense ``scene`` once, then plan it with every method."""
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(cfg.seed))
    with torch_threads(cfg.planning.threads):
        return {m: plan_observed(PlanRequest.from_scene(scene), obs, m, cfg, cfg.seed) for m in methods}


def target_distance(plan: PickPlacePlan, scene: SceneSpec) -> float:
    if plan.object_place is None or scene.task.target is None:
        return float("nan")
    return float(np.hypot(*(plan.object_place[:2, 3] - np.asarray(scene.task.target.xy))))


def joint_travel(plan: PickPlacePlan) -> float:
    """The largest joint change (rad) between the plan's grasp and place configurations: what the transfer must
    move (a free segment's duration grows with it)."""
    if plan.q_grasp is None or plan.q_place is None:
        return float("nan")
    return float(np.abs(np.asarray(plan.q_place) - np.asarray(plan.q_grasp)).max())


def summary(method: str, rows: list[tuple[PickPlacePlan, float]]) -> str:
    times = sorted(p.times["plan"] for p, _ in rows)
    feasible = [(p, d) for p, d in rows if p.feasible]
    q1, med, q3 = np.percentile(times, [25, 50, 75])
    stages = " ".join(f"{s}={statistics.median(p.times[s] for p, _ in rows):.2f}" for s in STAGES)
    like = np.mean([p.placement_likelihood or 0.0 for p, _ in feasible]) if feasible else float("nan")
    dist = np.median([d for _, d in feasible]) if feasible else float("nan")
    travel = np.median([joint_travel(p) for p, _ in feasible]) if feasible else float("nan")
    return (
        f"{method:10s} n={len(rows):2d} feasible={len(feasible) / len(rows):5.1%}  plan_s median={med:6.2f} "
        f"IQR=[{q1:.2f}, {q3:.2f}] range=[{times[0]:.2f}, {times[-1]:.2f}] mean={np.mean(times):.2f}±"
        f"{np.std(times):.2f}\n{'':10s} stage medians (s): {stages}   feasible: G mean={like:.3f} "
        f"target distance median={dist:.3f} m, largest joint change grasp→place median={travel:.2f} rad"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=30, help="scenes (the first n of scenes/unreachable_target)")
    parser.add_argument("--methods", default="joint,sequential,sampling")
    parser.add_argument("--checkpoint", default=None, help="grasp model (default: grasp.model.checkpoint)")
    parser.add_argument("overrides", nargs="*")
    args = parser.parse_args()
    extra = [f"grasp.model.checkpoint={args.checkpoint}"] if args.checkpoint else []
    cfg = compose(args.overrides + extra)
    methods = args.methods.split(",")
    files = sorted(Path(REPO_ROOT / "scenes" / "unreachable_target").glob("*.yaml"))[: args.n]
    rows: dict[str, list[tuple[PickPlacePlan, float]]] = {m: [] for m in methods}
    start = time.perf_counter()
    for k, path in enumerate(files):
        scene = load_scene(path)
        for m, plan in plan_all(scene, methods, cfg).items():
            rows[m].append((plan, target_distance(plan, scene)))
            t = plan.times
            head = f"[{k + 1}/{len(files)}] {scene.name} {m:10s} {plan.status:10s}"
            print(
                f"{head} plan {t['plan']:6.2f} s (init {t['init']:.2f}, solve {t['solve']:.2f}) {plan.reason}",
                flush=True,
            )
    print(f"\n{len(files)} scenes × {len(methods)} methods in {time.perf_counter() - start:.0f} s")
    for m in methods:
        print(summary(m, rows[m]))
    parts = []
    for m in methods:
        times = [p.times["plan"] for p, _ in rows[m]]
        share = sum(p.feasible for p, _ in rows[m]) / len(rows[m])
        parts.append(f"{m}_median_s={statistics.median(times):.2f} {m}_feasible={share:.2f}")
    if "joint" in rows and "sequential" in rows:
        ratio = statistics.median(p.times["plan"] for p, _ in rows["joint"]) / statistics.median(
            p.times["plan"] for p, _ in rows["sequential"]
        )
        print(f"joint/sequential median plan time: {ratio:.2f}")
        parts.append(f"joint_over_sequential={ratio:.2f}")
    print("plan: " + " ".join(parts))


if __name__ == "__main__":
    main()
