"""``sequential``: the grasp problem alone from MDN inits, its best grasp frozen, then the placement that suits it.

Budget (the same as ``joint``'s): ``2·n_inits`` IK-feasible MDN grasps drawn, the ``n_inits`` best by the grasp
stage's own terms (violation ≤ ``SCREEN_TOL`` first by grasp cost, the rest by violation — as joint ranks its
pairs by the full terms) solved; then ``n_inits`` placements for the frozen grasp."""

from __future__ import annotations

import time

import numpy as np
import torch

from jointpnp_cli.planning.init_grasps import GraspSamples, rank_grasps
from jointpnp_cli.planning.methods.base import (
    NO_GRASP,
    MethodResult,
    PlanContext,
    failed,
    finish,
    grasp_pool,
    grasp_samples,
    no_init,
    place_inits,
    rank_by_terms,
)
from jointpnp_cli.planning.problem import Stage, grasp_columns
from jointpnp_cli.planning.solver import SolveResult, SolveStatus, solve, solve_ranked


def sequential(ctx: PlanContext) -> MethodResult:
    """Pick then place: the best grasp alone, frozen, then the placement that suits it."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = grasp_samples(ctx, grasp_pool(pl))
    if not len(grasps):
        return no_init(NO_GRASP, start)
    gprob = ctx.problem(Stage.GRASP)
    columns = grasp_columns(grasps.q, grasps.preshape, ctx.kin.spec.hand.n_preshape)
    x0 = rank_by_terms(gprob, columns.cpu().numpy())[: pl.n_inits]
    t_init = time.perf_counter() - start
    first = solve(gprob, x0, pl.solver, str(ctx.device))
    stages = {"grasp": first.status.value}
    if not first.feasible:
        reason = f"grasp stage found no feasible grasp ({first.status.value})"
        return failed(SolveStatus.INFEASIBLE, reason, t_init, first.wall_time_s, **_counts(len(x0), first, stages))
    q_grasp, preshape = first.x[: ctx.kin.n], float(first.x[ctx.kin.n]) if ctx.kin.spec.hand.n_preshape else 0.0
    out = place_for_grasp(ctx, q_grasp, preshape)
    if out.status is SolveStatus.NO_INIT:
        reason = "no feasible place init for the grasp chosen first"
        return failed(SolveStatus.NO_INIT, reason, t_init + out.init_time_s, first.wall_time_s,
                      **_counts(len(x0), first, stages))  # fmt: skip
    return MethodResult(out.x, out.status, out.reason, out.report, t_init + out.init_time_s,
                        first.wall_time_s + out.solve_time_s, len(x0) + out.n_inits,
                        first.outer_iterations + out.iterations, stages | out.stages, out.alternatives)  # fmt: skip


def place_for_grasp(ctx: PlanContext, q_grasp: np.ndarray, preshape: float) -> MethodResult:
    """The placement problem alone for the grasp ``(q_grasp (dof,), preshape)`` (held fixed): ``n_inits``
    placements from the place prior for that grasp, solved; the result's ``stages`` is ``{"place": status}``."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    places = place_inits(ctx, _grasps_from(ctx, q_grasp, preshape), 2 * pl.place_candidates, per_grasp=pl.n_inits)[0]
    t_init = time.perf_counter() - start
    if not len(places):
        return failed(SolveStatus.NO_INIT, "no feasible place init for the grasp", t_init)
    pprob = ctx.problem(Stage.PLACE, fixed_grasp=(q_grasp, preshape))
    ranked = solve_ranked(pprob, places.q.cpu().numpy(), pl.solver, str(ctx.device))
    return finish(ctx, ranked, pprob, t_init, len(places))


def _counts(n: int, res: SolveResult, stages: dict[str, str]) -> dict[str, object]:
    return {"n_inits": n, "iterations": res.outer_iterations, "stages": stages}


def _grasps_from(ctx: PlanContext, q: np.ndarray, preshape: float) -> GraspSamples:
    """One-row :class:`GraspSamples` of a solved grasp (q (dof,), preshape)."""
    qt = torch.as_tensor(q[None], dtype=torch.float64, device=ctx.device)
    return rank_grasps(ctx.scorer, ctx.scene, ctx.kin, qt, qt.new_tensor([preshape]))
