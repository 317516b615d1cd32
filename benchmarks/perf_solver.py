"""Solver performance (issue #5): several initialisations solved one after another vs batched (lockstep).

Problem (15 variables, 105 smooth inequalities — the size of the pick-and-place problem): a planar 15-link chain
(link 0.1 m, joint angles x ∈ [−2, 2] rad) reaches for a target, ``f = ‖tip − target‖² + 0.01‖x‖²``, while every
joint point keeps 2 cm clearance from 7 discs, ``g = r + 0.02 − ‖p_j − o_k‖ ≤ 0``. ``--mlp`` adds a small
network term (7 → 64 → 64 → 1, like the grasp classifier's MLP) so that one torch pass costs more, as in the
planner. The same seeded inits are solved with ``SolverConfig(batched=False)`` (baseline: one after another)
and ``batched=True`` (lockstep: every init its own L-BFGS-B, evaluations gathered into one torch pass) in the
same run; both give the same solutions, so only time and torch passes differ.

BLAS threads: scipy's L-BFGS-B calls OpenBLAS on tiny matrices; with its default thread pool on 2 busy cores one
``setulb`` call took ≈2 ms (3.5× the whole solve's torch time). This script sets ``OPENBLAS_NUM_THREADS=1``
unless the environment already sets it (it must be set before numpy is imported).

Usage: ``.venv/bin/python benchmarks/perf_solver.py [--inits K] [--reps N] [--threads N] [--mlp]``. The last line
is ``solver: looped_s=<mean wall> batched_s=<mean wall> speedup=<looped/batched> passes=<looped>/<batched>``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import statistics
import time

import numpy as np
import torch

from jointpnp_cli.config.schema.planning import SolverConfig
from jointpnp_cli.planning.solver import FunctionProblem, SolveResult, solve_each

LINK, N = 0.1, 15
TARGET = (0.6, 0.9)
DISCS = ((0.5, 0.2, 0.08), (0.3, 0.6, 0.1), (0.8, 0.5, 0.07), (0.1, 0.9, 0.09), (0.9, 0.0, 0.1), (0.55, 0.45, 0.05),
         (0.2, 0.3, 0.06))  # fmt: skip


def chain_points(x: torch.Tensor) -> torch.Tensor:
    """Joint points ``(B, N, 2)`` (m) of the planar chain with relative joint angles ``x (B, N)`` (rad)."""
    theta = torch.cumsum(x, dim=1)
    steps = LINK * torch.stack([theta.cos(), theta.sin()], dim=-1)
    return torch.cumsum(steps, dim=1)


def make_problem(mlp: bool) -> FunctionProblem:
    """The chain problem; with ``mlp`` a fixed random network adds ``0.01·softplus(net(x[:, :7]))`` to f."""
    discs = torch.tensor(DISCS, dtype=torch.float64)
    gen = torch.Generator().manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(7, 64), torch.nn.ELU(), torch.nn.Linear(64, 64), torch.nn.ELU())
    head = torch.nn.Linear(64, 1)
    with torch.no_grad():
        for p in [*net.parameters(), *head.parameters()]:
            p.copy_(torch.randn(p.shape, generator=gen) * 0.3)
    net, head = net.double(), head.double()

    def costs(x: torch.Tensor) -> dict[str, torch.Tensor]:
        tip = chain_points(x)[:, -1]
        out = {"reach": ((tip - tip.new_tensor(TARGET)) ** 2).sum(1), "reg": 0.01 * (x * x).sum(1)}
        if mlp:
            out["net"] = 0.01 * torch.nn.functional.softplus(head(net(x[:, :7]))[:, 0])
        return out

    def constraints(x: torch.Tensor) -> dict[str, torch.Tensor]:
        d = discs.to(x.device)
        diff = chain_points(x)[:, :, None, :] - d[None, None, :, :2]  # (B, N, 7, 2)
        dist = torch.sqrt((diff * diff).sum(-1) + 1e-12)
        return {"clearance": (d[:, 2] + 0.02 - dist).reshape(x.shape[0], -1)}

    return FunctionProblem(np.full(N, -2.0), np.full(N, 2.0), costs, constraints)


def run(problem: FunctionProblem, x0s: np.ndarray, batched: bool) -> tuple[float, float, list[SolveResult]]:
    """(wall s, process CPU s, results) of one solve of all inits."""
    wall, cpu = time.perf_counter(), time.process_time()
    results = solve_each(problem, x0s, SolverConfig(batched=batched))
    return time.perf_counter() - wall, time.process_time() - cpu, results


def report(name: str, runs: list[tuple[float, float, list[SolveResult]]]) -> tuple[float, int]:
    """Print one line per mode; returns (mean wall s, torch passes)."""
    results = runs[-1][2]
    walls, cpus = [w for w, _, _ in runs], [c for _, c, _ in runs]
    feas = [r for r in results if r.feasible]
    best = min((r.f for r in feas), default=float("nan"))
    # looped: one pass per evaluation; lockstep: a round serves every running init, the longest one takes part in all
    passes = sum(r.evaluations for r in results) if name == "looped" else max(r.evaluations for r in results)
    outer = statistics.mean(r.outer_iterations for r in results)
    inner = statistics.mean(r.inner_iterations for r in results)
    print(
        f"{name:8s} wall {statistics.mean(walls):.3f} s (sd {statistics.pstdev(walls):.3f}) cpu "
        f"{statistics.mean(cpus):.3f} s  feasible {len(feas)}/{len(results)}  best f {best:.5f}  "
        f"outer {outer:.1f}  inner {inner:.0f}  torch passes {passes}"
    )
    return statistics.mean(walls), passes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inits", type=int, default=10)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--mlp", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    problem = make_problem(args.mlp)
    x0s = np.random.default_rng(0).uniform(-0.6, 0.6, size=(args.inits, N))
    run(problem, x0s[:2], batched=True)  # warm-up
    tl, pl = report("looped", [run(problem, x0s, False) for _ in range(args.reps)])
    tb, pb = report("batched", [run(problem, x0s, True) for _ in range(args.reps)])
    print(f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']} torch threads {torch.get_num_threads()}")
    print(f"solver: looped_s={tl:.3f} batched_s={tb:.3f} speedup={tl / tb:.2f} passes={pl}/{pb}")


if __name__ == "__main__":
    main()
