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

from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.init import PlaceInit, place_candidates, reachable_places, region_occupancy
from jointpnp_cli.planning.init_grasps import GraspSamples, sample_grasps
from jointpnp_cli.planning.init_stack import stack_candidates
from jointpnp_cli.planning.problem import PickPlaceProblem, PlanScene, ReleasePath, Stage
from jointpnp_cli.planning.solver import SolveResult, SolveStatus
from jointpnp_cli.robot.hand_geometry import HandGeometry
from jointpnp_cli.robot.kinematics import ArmKinematics

SCREEN_TOL = 1e-2  # pairs within this violation are ranked by cost first (sampling's screen)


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
        pl, release = self.cfg.planning, ReleasePath.of(self.cfg.motion, self.cfg.planning)
        return PickPlaceProblem(
            self.scene, self.scorer, self.kin, self.hand, pl, stage, fixed_grasp, place_bounds, release
        )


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
    :class:`SolveStatus`); ``reason`` in words when not feasible; ``report`` of the joint terms at x;
    ``init_time_s``/``solve_time_s``; ``n_inits`` solved; ``iterations`` (outer AL iterations of the kept
    solve(s)); ``stages``: per stage, its solve's status (sequential has two)."""

    x: np.ndarray | None
    status: SolveStatus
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
        return self.status == SolveStatus.FEASIBLE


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


def verdict(ctx: PlanContext, x: np.ndarray, reason: str = "") -> tuple[SolveStatus, str, TermReport]:
    """Status and reason of a final ``x`` judged on the joint terms."""
    rep = report(ctx, x)
    if not np.all(np.isfinite(x)) or not math.isfinite(rep.max_violation):
        return SolveStatus.NAN, reason or "non-finite solution", rep
    if rep.max_violation <= ctx.cfg.planning.solver.tol:
        return SolveStatus.FEASIBLE, "", rep
    worst = sorted(rep.violations.items(), key=lambda kv: -kv[1])[:3]
    text = ", ".join(f"{k} {v * 1e3:.1f}e-3" for k, v in worst if v > ctx.cfg.planning.solver.tol)
    return SolveStatus.INFEASIBLE, reason or f"no feasible solution; most violated: {text}", rep


NO_GRASP = "no IK-feasible grasp among the MDN samples"
NO_PLACE = "no reachable collision-free placement for any grasp sample"


def no_init(reason: str, start: float) -> MethodResult:
    """A method that found no initialisation (``reason``), ``start`` its ``perf_counter`` at the beginning."""
    return failed(SolveStatus.NO_INIT, reason, time.perf_counter() - start)


def failed(status: SolveStatus, reason: str, t_init: float, t_solve: float = 0.0, **kw: object) -> MethodResult:
    return MethodResult(None, status, reason, None, t_init, t_solve, **kw)  # type: ignore[arg-type]


def grasp_pool(pl: PlanningConfig) -> int:
    """IK-feasible MDN grasps drawn by ``joint`` and ``sequential`` alike (each then solves ``n_inits``)."""
    return 2 * pl.n_inits


def rank_by_terms(prob: PickPlaceProblem, xs: np.ndarray) -> np.ndarray:
    """Rows of ``xs`` (the problem's own variables) ordered by ``prob``'s terms: violation ≤ SCREEN_TOL first by
    cost, the rest by violation (stable: ties keep the given order)."""
    x = torch.as_tensor(xs, dtype=torch.float64, device=prob.device)
    with torch.no_grad():
        cost = torch.stack(list(prob.cost_terms(x).values())).sum(0).cpu().numpy()
        cons = prob.constraint_terms(x)
        viol = torch.stack([v.reshape(len(x), -1).clamp_min(0).amax(1) for v in cons.values()]).amax(0).cpu().numpy()
    screened = viol <= SCREEN_TOL
    order = sorted(range(len(xs)), key=lambda i: (not screened[i], cost[i] if screened[i] else viol[i]))
    return xs[order]


def grasp_samples(ctx: PlanContext, wanted: int) -> GraspSamples:
    return sample_grasps(ctx.scorer, ctx.scene, ctx.kin, ctx.hand, ctx.cfg.planning, wanted, ctx.generator)


def place_inits(ctx: PlanContext, grasps: GraspSamples, limit: int, per_grasp: int) -> list[PlaceInit]:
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


def pairs(grasps: GraspSamples, places: list[PlaceInit], n_pre: int) -> np.ndarray:
    """Rows [q_place | q_grasp | preshape (``n_pre`` 0 or 1)] of every (grasp, its placements) pair, grasp order
    kept."""
    rows = [
        np.r_[p.q[k].cpu().numpy(), grasps.q[g].cpu().numpy(), [float(grasps.preshape[g])] * n_pre]
        for g, p in enumerate(places)
        for k in range(len(p))
    ]
    return np.asarray(rows, dtype=np.float64).reshape(-1, 2 * grasps.q.shape[-1] + n_pre)


def by_cost(ctx: PlanContext, xs: np.ndarray, fixed_grasp: bool = False) -> tuple[np.ndarray, list[TermReport]]:
    """Rows of ``xs`` ordered: violation ≤ SCREEN_TOL first, by full cost; the rest by violation. With
    ``fixed_grasp`` (the pair's grasp will not move) rows whose grasp terms exceed the solver's tol come last."""
    reps, tol = report_many(ctx, xs), ctx.cfg.planning.solver.tol

    def key(r: TermReport) -> tuple[bool, bool, float]:
        grasp_bad = fixed_grasp and max((v for k, v in r.violations.items() if k.startswith("grasp_")), default=0) > tol
        screened = r.max_violation <= SCREEN_TOL
        return grasp_bad, not screened, r.cost if screened else r.max_violation

    order = sorted(range(len(xs)), key=lambda i: key(reps[i]))
    return xs[order], [reps[i] for i in order]


def finish(
    ctx: PlanContext, ranked: tuple[SolveResult, list[SolveResult]], prob: PickPlaceProblem, t_init: float, n: int
) -> MethodResult:
    res, others = ranked
    x = prob.full(res.x)
    status, reason, rep = verdict(ctx, x, res.message)
    alternatives = tuple(prob.full(r.x) for r in others)
    return MethodResult(x, status, reason, rep, t_init, res.wall_time_s, n, res.outer_iterations,
                        {prob.stage.value: res.status.value}, alternatives)  # fmt: skip


# ----------------------------------------------------------------------------- the methods
