"""The planning methods (DESIGN §6, paper §V-A) behind one signature ``method(ctx) -> MethodResult``.

* ``joint``: grasp × place initialisations (MDN grasps with IK, each with its best IK-reachable place-prior
  candidate), ranked by the full cost; every constraint and cost solved at once (lockstep-batched inits).
* ``sequential``: the grasp problem alone (grasp cost + grasp constraints) from MDN inits; its best grasp is
  frozen; the place prior for that grasp gives the place inits of the placement problem (q_place only).
* ``sampling``: ``sampling_n`` (grasp, place) pairs from the same priors, scored by the full cost (the least
  violating first: max violation ≤ 1e-2, the authors' filter); the best ``sampling_refine`` are refined locally
  with the grasp fixed (q_place within ± ``sampling_trust``; no gradient through the grasp model); the best
  feasible pair is kept.

Every method reports its solution through the *joint* problem's terms, so costs, violations and the
feasibility verdict (every violation ≤ ``solver.tol``) mean the same for all three.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import torch

from jointpnp_cli.config import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.hand_geometry import HandGeometry
from jointpnp_cli.kinematics import ArmKinematics
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.init import (
    GraspSamples,
    PlaceInit,
    place_candidates,
    rank_grasps,
    reachable_places,
    region_occupancy,
    sample_grasps,
)
from jointpnp_cli.planning.init_stack import stack_candidates
from jointpnp_cli.planning.problem import N_ARM, PickPlaceProblem, PlanScene, Stage
from jointpnp_cli.planning.solver import SolveResult, SolveStatus, solve, solve_ranked

SCREEN_TOL = 1e-2  # sampling: pairs within this violation are ranked by cost first


@dataclass(frozen=True, eq=False)
class PlanContext:
    """What a method gets: the problem's scene, grasp scorer, kinematics, hand sampling, config, torch device
    and the seeded generator of every random draw."""

    scene: PlanScene
    scorer: GraspScorer
    kin: ArmKinematics
    hand: HandGeometry
    cfg: Config
    device: torch.device
    generator: torch.Generator

    def problem(
        self,
        stage: Stage = Stage.JOINT,
        fixed_grasp: tuple[np.ndarray, float] | None = None,
        place_bounds: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> PickPlaceProblem:
        """The problem of ``stage`` (place: with ``fixed_grasp`` = (q_grasp, preshape), optional bounds)."""
        pl = self.cfg.planning
        return PickPlaceProblem(self.scene, self.scorer, self.kin, self.hand, pl, stage, fixed_grasp, place_bounds)


@dataclass(frozen=True)
class TermReport:
    """The joint problem's terms at one 15-D ``x``: costs, largest violation per constraint, the worst one."""

    costs: dict[str, float]
    violations: dict[str, float]
    max_violation: float

    @property
    def cost(self) -> float:
        return float(sum(self.costs.values()))


@dataclass(frozen=True)
class MethodResult:
    """A method's answer: ``x`` (15,) [q_place | q_grasp | preshape] or None; ``status`` (a
    :class:`SolveStatus` value); ``reason`` in words when not feasible; ``report`` of the joint terms at x;
    ``init_time_s``/``solve_time_s``; ``n_inits`` solved; ``iterations`` (outer AL iterations of the kept
    solve(s)); ``stages``: per stage, its solve's status (sequential has two)."""

    x: np.ndarray | None
    status: str
    reason: str
    report: TermReport | None
    init_time_s: float
    solve_time_s: float
    n_inits: int = 0
    iterations: int = 0
    stages: dict[str, str] = field(default_factory=dict)
    alternatives: tuple[np.ndarray, ...] = ()

    @property
    def feasible(self) -> bool:
        return self.status == SolveStatus.FEASIBLE.value


Method = Callable[[PlanContext], MethodResult]


# ----------------------------------------------------------------------------- shared pieces


def report(ctx: PlanContext, x: np.ndarray) -> TermReport:
    """The joint problem's cost and constraint terms at ``x (15,)``."""
    return report_many(ctx, x[None])[0]


def report_many(ctx: PlanContext, xs: np.ndarray, chunk: int = 64) -> list[TermReport]:
    """:func:`report` for every row of ``xs (N, 15)``, in batches of ``chunk``."""
    prob, out = ctx.problem(Stage.JOINT), []
    for start in range(0, len(xs), chunk):
        x = torch.as_tensor(xs[start : start + chunk], dtype=torch.float64, device=ctx.device)
        with torch.no_grad():
            costs, cons = prob.cost_terms(x), prob.constraint_terms(x)
        c = {k: v.cpu().numpy() for k, v in costs.items()}
        g = {k: v.reshape(len(x), -1).clamp_min(0).amax(1).cpu().numpy() for k, v in cons.items()}
        for r in range(len(x)):
            viol = {k: float(v[r]) for k, v in g.items()}
            out.append(TermReport({k: float(v[r]) for k, v in c.items()}, viol, max(viol.values(), default=0.0)))
    return out


def verdict(ctx: PlanContext, x: np.ndarray, reason: str = "") -> tuple[str, str, TermReport]:
    """Status and reason of a final ``x`` judged on the joint terms."""
    rep = report(ctx, x)
    if not np.all(np.isfinite(x)) or not math.isfinite(rep.max_violation):
        return SolveStatus.NAN.value, reason or "non-finite solution", rep
    if rep.max_violation <= ctx.cfg.planning.solver.tol:
        return SolveStatus.FEASIBLE.value, "", rep
    worst = sorted(rep.violations.items(), key=lambda kv: -kv[1])[:3]
    text = ", ".join(f"{k} {v * 1e3:.1f}e-3" for k, v in worst if v > ctx.cfg.planning.solver.tol)
    return SolveStatus.INFEASIBLE.value, reason or f"no feasible solution; most violated: {text}", rep


def _failed(status: SolveStatus, reason: str, t_init: float, t_solve: float = 0.0, **kw: object) -> MethodResult:
    return MethodResult(None, status.value, reason, None, t_init, t_solve, **kw)  # type: ignore[arg-type]


def _grasps(ctx: PlanContext, wanted: int) -> GraspSamples:
    return sample_grasps(ctx.scorer, ctx.scene, ctx.kin, ctx.hand, ctx.cfg.planning, wanted, ctx.generator)


def _places(ctx: PlanContext, grasps: GraspSamples, limit: int, per_grasp: int) -> list[PlaceInit]:
    """Ranked IK-reachable placements of every grasp (the place prior for that grasp; on a stack: the SE(3)
    candidates on the support's faces and headings)."""
    pl = ctx.cfg.planning
    if ctx.scene.task.kind == "stack":
        cands = [stack_candidates(ctx.scene, ctx.hand, grasps.palm_in_object[g], pl, limit) for g in range(len(grasps))]
    else:
        occ = region_occupancy(ctx.scene, pl)
        cands = [place_candidates(occ, ctx.scene, ctx.hand, grasps.palm_in_object[g], grasps.preshape[g], pl, limit)
                 for g in range(len(grasps))]  # fmt: skip
    return reachable_places(cands, grasps, ctx.kin, ctx.cfg.planning, ctx.generator, per_grasp)


def _pairs(grasps: GraspSamples, places: list[PlaceInit]) -> np.ndarray:
    """15-D rows [q_place | q_grasp | preshape] of every (grasp, its placements) pair, grasp order kept."""
    rows = [
        np.r_[p.q[k].cpu().numpy(), grasps.q[g].cpu().numpy(), float(grasps.preshape[g])]
        for g, p in enumerate(places)
        for k in range(len(p))
    ]
    return np.asarray(rows, dtype=np.float64).reshape(-1, 2 * N_ARM + 1)


def _by_cost(ctx: PlanContext, xs: np.ndarray, fixed_grasp: bool = False) -> tuple[np.ndarray, list[TermReport]]:
    """Rows of ``xs`` ordered: violation ≤ SCREEN_TOL first, by full cost; the rest by violation. With
    ``fixed_grasp`` (the pair's grasp will not move) rows whose grasp terms exceed the solver's tol come last."""
    reps, tol = report_many(ctx, xs), ctx.cfg.planning.solver.tol

    def key(r: TermReport) -> tuple[bool, bool, float]:
        grasp_bad = fixed_grasp and max((v for k, v in r.violations.items() if k.startswith("grasp_")), default=0) > tol
        screened = r.max_violation <= SCREEN_TOL
        return grasp_bad, not screened, r.cost if screened else r.max_violation

    order = sorted(range(len(xs)), key=lambda i: key(reps[i]))
    return xs[order], [reps[i] for i in order]


def _finish(
    ctx: PlanContext, ranked: tuple[SolveResult, list[SolveResult]], prob: PickPlaceProblem, t_init: float, n: int
) -> MethodResult:
    res, others = ranked
    x = prob.full(res.x)
    status, reason, rep = verdict(ctx, x, res.message)
    alternatives = tuple(prob.full(r.x) for r in others)
    return MethodResult(x, status, reason, rep, t_init, res.wall_time_s, n, res.outer_iterations,
                        {prob.stage.value: res.status.value}, alternatives)  # fmt: skip


# ----------------------------------------------------------------------------- the methods


def joint(ctx: PlanContext) -> MethodResult:
    """Everything at once from ``n_inits`` (grasp, best place) initialisations."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = _grasps(ctx, 2 * pl.n_inits)
    if not len(grasps):
        return _failed(SolveStatus.NO_INIT, "no IK-feasible grasp among the MDN samples", time.perf_counter() - start)
    xs = _pairs(grasps, _places(ctx, grasps, pl.place_candidates, per_grasp=1))
    if not len(xs):
        return _failed(SolveStatus.NO_INIT, "no reachable collision-free placement for any grasp sample",
                       time.perf_counter() - start)  # fmt: skip
    xs = _by_cost(ctx, xs)[0][: pl.n_inits]
    t_init = time.perf_counter() - start
    prob = ctx.problem(Stage.JOINT)
    return _finish(ctx, solve_ranked(prob, xs, pl.solver, str(ctx.device)), prob, t_init, len(xs))


def sequential(ctx: PlanContext) -> MethodResult:
    """Pick then place: the best grasp alone, frozen, then the placement that suits it."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = _grasps(ctx, pl.n_inits)
    if not len(grasps):
        return _failed(SolveStatus.NO_INIT, "no IK-feasible grasp among the MDN samples", time.perf_counter() - start)
    x0 = torch.cat([grasps.q, grasps.preshape[:, None]], 1).cpu().numpy()
    t_init = time.perf_counter() - start
    gprob = ctx.problem(Stage.GRASP)
    first = solve(gprob, x0, pl.solver, str(ctx.device))
    stages = {"grasp": first.status.value}
    if not first.feasible:
        reason = f"grasp stage found no feasible grasp ({first.status.value})"
        return _failed(SolveStatus.INFEASIBLE, reason, t_init, first.wall_time_s, **_counts(len(x0), first, stages))
    q_grasp, preshape = first.x[:N_ARM], float(first.x[N_ARM])
    start = time.perf_counter()
    chosen = _grasps_from(ctx, q_grasp, preshape)
    places = _places(ctx, chosen, 2 * pl.place_candidates, per_grasp=pl.n_inits)[0]
    t_init += time.perf_counter() - start
    if not len(places):
        reason = "no feasible place init for the grasp chosen first"
        return _failed(SolveStatus.NO_INIT, reason, t_init, first.wall_time_s, **_counts(len(x0), first, stages))
    pprob = ctx.problem(Stage.PLACE, fixed_grasp=(q_grasp, preshape))
    ranked = solve_ranked(pprob, places.q.cpu().numpy(), pl.solver, str(ctx.device))
    second, out = ranked[0], _finish(ctx, ranked, pprob, t_init, len(x0) + len(places))
    return MethodResult(out.x, out.status, out.reason, out.report, t_init, first.wall_time_s + second.wall_time_s,
                        out.n_inits, first.outer_iterations + second.outer_iterations,
                        stages | {"place": second.status.value}, out.alternatives)  # fmt: skip


def _counts(n: int, res: SolveResult, stages: dict[str, str]) -> dict[str, object]:
    return {"n_inits": n, "iterations": res.outer_iterations, "stages": stages}


def _grasps_from(ctx: PlanContext, q: np.ndarray, preshape: float) -> GraspSamples:
    """One-row :class:`GraspSamples` of a solved grasp (q (7,), preshape)."""
    qt = torch.as_tensor(q[None], dtype=torch.float64, device=ctx.device)
    return rank_grasps(ctx.scorer, ctx.scene, ctx.kin, qt, qt.new_tensor([preshape]))


def sampling(ctx: PlanContext) -> MethodResult:
    """Monte-Carlo pairs from the priors, the best few refined with the grasp fixed."""
    start, pl = time.perf_counter(), ctx.cfg.planning
    grasps = _feasible_first(ctx, _grasps(ctx, 3 * pl.sampling_grasps)).take(slice(0, pl.sampling_grasps))
    if not len(grasps):
        return _failed(SolveStatus.NO_INIT, "no IK-feasible grasp among the MDN samples", time.perf_counter() - start)
    per = math.ceil(pl.sampling_n / len(grasps))
    xs = _pairs(grasps, _places(ctx, grasps, max(pl.place_candidates, 2 * per), per_grasp=per))[: pl.sampling_n]
    if not len(xs):
        return _failed(SolveStatus.NO_INIT, "no reachable collision-free placement for any grasp sample",
                       time.perf_counter() - start)  # fmt: skip
    ranked, reps = _by_cost(ctx, xs, fixed_grasp=True)
    t_init = time.perf_counter() - start
    return _refine_best(ctx, ranked[: pl.sampling_refine], reps[: pl.sampling_refine], t_init, len(xs))


def _feasible_first(ctx: PlanContext, grasps: GraspSamples) -> GraspSamples:
    """The grasps meeting every grasp constraint (≤ tol) first, each group in grasp-cost order: the refinement
    cannot move a sampled grasp, so one that violates them makes every pair it is in infeasible."""
    if not len(grasps):
        return grasps
    x = torch.cat([grasps.q, grasps.preshape[:, None]], 1)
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
    for x, rep in zip(xs, reps, strict=True):
        lo, hi = ctx.problem(Stage.PLACE, fixed_grasp=(x[N_ARM:-1], float(x[-1]))).bounds
        box = (np.maximum(lo, x[:N_ARM] - pl.sampling_trust), np.minimum(hi, x[:N_ARM] + pl.sampling_trust))
        prob = ctx.problem(Stage.PLACE, fixed_grasp=(x[N_ARM:-1], float(x[-1])), place_bounds=box)
        res = solve(prob, x[None, :N_ARM], pl.solver, str(ctx.device))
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


METHODS: dict[str, Method] = {"joint": joint, "sequential": sequential, "sampling": sampling}


def get_method(name: str) -> Method:
    """The method registered as ``name``; an unknown name is an :class:`InputError` (exit 2)."""
    if name not in METHODS:
        raise InputError.single("--method", "method", "one of " + ", ".join(METHODS), name)
    return METHODS[name]
