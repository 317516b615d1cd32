"""``joint``: grasp × place initialisations ranked by the full cost, every cost and constraint solved at once.

Budget (the same as ``sequential``'s): ``2·n_inits`` IK-feasible MDN grasps drawn, each paired with its best
reachable placement, the ``n_inits`` best pairs by the full terms solved."""

from __future__ import annotations

import time

from jointpnp_cli.planning.methods.base import (
    NO_GRASP,
    NO_PLACE,
    MethodResult,
    PlanContext,
    by_cost,
    finish,
    grasp_pool,
    grasp_samples,
    no_init,
    pairs,
    place_inits,
)
from jointpnp_cli.planning.problem import Stage
from jointpnp_cli.planning.solver import solve_ranked


def joint(ctx: PlanContext) -> MethodResult:
    """Everything at once from ``n_inits`` (grasp, best place) initialisations."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = grasp_samples(ctx, grasp_pool(pl))
    if not len(grasps):
        return no_init(NO_GRASP, start)
    xs = pairs(grasps, place_inits(ctx, grasps, pl.place_candidates, per_grasp=1), ctx.kin.spec.hand.n_preshape)
    if not len(xs):
        return no_init(NO_PLACE, start)
    xs = by_cost(ctx, xs)[0][: pl.n_inits]
    t_init = time.perf_counter() - start
    prob = ctx.problem(Stage.JOINT)
    return finish(ctx, solve_ranked(prob, xs, pl.solver, str(ctx.device)), prob, t_init, len(xs))
