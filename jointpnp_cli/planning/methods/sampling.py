"""``sampling``: ``sampling_n`` (grasp, place) pairs from the same priors, scored by the full cost (the least
violating first); the best ``sampling_refine`` refined with the grasp fixed (q_place within ± ``sampling_trust``,
no gradient through the grasp model); the best feasible pair is kept.

Budget: unlike ``joint`` and ``sequential`` (``2·n_inits`` grasps drawn, ``n_inits`` solved), sampling draws
``3·sampling_grasps`` MDN grasps, keeps ``sampling_grasps`` (30) and scores ``sampling_n`` (450) pairs — the paper's
sampling baseline (§V-A), which replaces optimisation by many samples; it solves only ``sampling_refine`` (3)
local placement refinements. Its planning time is of the same order as the optimisers' (quickstart: 3.2 s against
3.5–3.6 s), so it is compared at about equal compute, not at equal sample counts."""

from __future__ import annotations

import math
import time

import numpy as np
import torch

from jointpnp_cli.planning.init_grasps import GraspSamples
from jointpnp_cli.planning.methods.base import (
    NO_GRASP,
    NO_PLACE,
    MethodResult,
    PlanContext,
    TermReport,
    by_cost,
    grasp_samples,
    no_init,
    pairs,
    place_inits,
    report,
    verdict,
)
from jointpnp_cli.planning.problem import Stage, fixed_grasp_of, grasp_columns
from jointpnp_cli.planning.solver import solve


def sampling(ctx: PlanContext) -> MethodResult:
    """Monte-Carlo pairs from the priors, the best few refined with the grasp fixed."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = _feasible_first(ctx, grasp_samples(ctx, 3 * pl.sampling_grasps)).take(slice(0, pl.sampling_grasps))
    if not len(grasps):
        return no_init(NO_GRASP, start)
    per = math.ceil(pl.sampling_n / len(grasps))
    inits = place_inits(ctx, grasps, max(pl.place_candidates, 2 * per), per_grasp=per)
    xs = pairs(grasps, inits, ctx.kin.spec.hand.n_preshape)[: pl.sampling_n]
    if not len(xs):
        return no_init(NO_PLACE, start)
    ranked, reps = by_cost(ctx, xs, fixed_grasp=True)
    t_init = time.perf_counter() - start
    return _refine_best(ctx, ranked[: pl.sampling_refine], reps[: pl.sampling_refine], t_init, len(xs))


def _feasible_first(ctx: PlanContext, grasps: GraspSamples) -> GraspSamples:
    """The grasps meeting every grasp constraint (≤ tol) first, each group in grasp-cost order: the refinement
    cannot move a sampled grasp, so one that violates them makes every pair it is in infeasible."""
    if not len(grasps):
        return grasps
    x = grasp_columns(grasps.q, grasps.preshape, ctx.kin.spec.hand.n_preshape)
    with torch.no_grad():
        cons = ctx.problem(Stage.GRASP).constraint_terms(x)
    worst = torch.stack([v.reshape(len(x), -1).amax(1) for v in cons.values()]).amax(0)
    bad = (worst > ctx.cfg.planning.solver.tol).cpu().numpy()
    order = sorted(range(len(grasps)), key=lambda i: (bool(bad[i]), i))
    return grasps.take(torch.as_tensor(order, device=grasps.q.device))


def _refine_best(ctx: PlanContext, xs: np.ndarray, reps: list[TermReport], t_init: float, n_pairs: int) -> MethodResult:
    """Refine each pair's q_place (grasp fixed) inside its trust box; keep the best feasible (else least violating),
    the other feasible ones as alternatives."""
    pl, start = ctx.cfg.planning, time.perf_counter()
    ranked: list[tuple[tuple[bool, float], int, np.ndarray]] = []
    iterations = 0
    n = ctx.kin.n
    for x, rep in zip(xs, reps, strict=True):
        grasp = fixed_grasp_of(x, n, ctx.kin.spec.hand.n_preshape)
        lo, hi = ctx.problem(Stage.PLACE, fixed_grasp=grasp).bounds
        box = (np.maximum(lo, x[:n] - pl.sampling_trust), np.minimum(hi, x[:n] + pl.sampling_trust))
        prob = ctx.problem(Stage.PLACE, fixed_grasp=grasp, place_bounds=box)
        res = solve(prob, x[None, :n], pl.solver, str(ctx.device))
        iterations += res.outer_iterations
        pair = [(prob.full(res.x), report(ctx, prob.full(res.x))), (x, rep)]
        r, cand = min(((_rank_key(r, pl.solver.tol), c) for c, r in pair), key=lambda kc: kc[0])
        ranked.append((r, len(ranked), cand))
    ranked.sort(key=lambda t: (t[0], t[1]))
    best = ranked[0][2]
    status, reason, rep = verdict(ctx, best)
    others = tuple(c for key, _, c in ranked[1:] if not key[0])
    return MethodResult(best, status, reason, rep, t_init, time.perf_counter() - start, n_pairs, iterations,
                        {"refine": status}, others)  # fmt: skip


def _rank_key(r: TermReport, tol: float) -> tuple[bool, float]:
    """Feasible first by cost, then the rest by violation."""
    return r.max_violation > tol, r.cost if r.max_violation <= tol else r.max_violation
