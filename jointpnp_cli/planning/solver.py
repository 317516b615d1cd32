"""Augmented-Lagrangian solver: ``min f(x)  s.t.  g(x) ≤ 0, h(x) = 0, lower ≤ x ≤ upper`` (DESIGN §6 "Solver").

f, g and h come from a :class:`Problem` as *named terms* of torch float64 functions of a batch ``x (B, n)``;
gradients come from autograd. Outer loop (PHR / Powell–Hestenes–Rockafellar, per initialisation):

* merit ``L(x) = f + Σ_i [max(0, λ_i + μ g_i)² − λ_i²]/(2μ) + Σ_j [ν_j h_j + ½ μ h_j²]``,
* inner: scipy ``L-BFGS-B`` (the paper's "BFGS with projections") on L with the box bounds, ``inner_iters`` steps,
* multipliers ``λ ← clip(λ + μ g, 0, λ_max)``, ``ν ← ν + μ h``; penalty ``μ ← min(ρ μ, μ_max)`` when the
  violation ``max(g⁺, |h|)`` did not shrink to ``shrink ×`` its previous value,
* stop when the violation is ≤ ``tol`` and the objective or the step stopped moving (``ftol``, ``xtol``), when
  ``μ = μ_max`` and the violation stalls for ``stall_iters`` iterations, or after ``outer_iters``;
* with ``prune_margin`` > 0, an init that has done an outer iteration stops (keeping its last outer iterate) as
  soon as some other init is feasible (violation ≤ ``tol`` at its last outer iterate) and either its f exceeds
  that init's f by more than the margin, or, right after an outer iteration that left it infeasible without
  shrinking its violation by 1 %, it is stuck (the penalty climbs; a late feasible point of such an init was never
  the kept plan on the 30 ``unreachable_target`` scenes): it is dominated, and its remaining evaluations would
  only lengthen the batch.

Several initialisations: with ``batched`` each is solved by its own outer loop and its own L-BFGS-B (exactly the
algorithm of a lone solve) in its own thread, and every merit evaluation they ask for is gathered into ONE torch
pass over the batch of still-running inits (:mod:`lockstep`): passes = the longest solve's, not the sum. (One
L-BFGS-B run on the stacked vector with the summed merits was measured first: it shares one line search and one
curvature memory between the inits, needed as many passes as all lone solves together and reached different,
often worse, local optima; see ``benchmarks/perf_solver.py``.) Rows of x must be independent in the problem.
Pruning is decided at the start of a round, when every running init waits for it (so it does not depend on
thread timing: same inputs, same result).
:func:`solve` keeps the best feasible result (lowest f among violation ≤ tol), else the least infeasible. A run
whose outer iterates left feasibility again ends at its best feasible one: the inits pruned beside it were
stopped on the strength of that feasibility (none of the 90 plans of ``benchmarks/perf_plan.py`` changed by it).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum

import numpy as np
import torch
from scipy.optimize import Bounds, minimize

from jointpnp_cli.config.schema.planning import SolverConfig
from jointpnp_cli.planning.lockstep import Lockstep
from jointpnp_cli.planning.merit import Eval, Problem, Request, Terms, evaluate_batch, terms_at


class SolveStatus(StrEnum):
    """Outcome of one solve: feasible (every violation ≤ tol), infeasible, no initialisation, non-finite, error."""

    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    NO_INIT = "no_init"
    NAN = "nan"
    ERROR = "error"


@dataclass(frozen=True)
class FunctionProblem:
    """A :class:`Problem` from plain functions (tests, benchmarks, small problems)."""

    lower: np.ndarray
    upper: np.ndarray
    costs: Callable[[torch.Tensor], Terms]
    constraints: Callable[[torch.Tensor], Terms] = field(default=lambda x: {})
    equalities: Callable[[torch.Tensor], Terms] = field(default=lambda x: {})

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.asarray(self.lower, dtype=float), np.asarray(self.upper, dtype=float)

    def cost_terms(self, x: torch.Tensor) -> Terms:
        return self.costs(x)

    def constraint_terms(self, x: torch.Tensor) -> Terms:
        return self.constraints(x)

    def equality_terms(self, x: torch.Tensor) -> Terms:
        return self.equalities(x)


@dataclass(frozen=True)
class SolveResult:
    """One solution. ``x (n,)``; ``f`` = Σ ``costs``; ``violations``: per constraint term, the largest ``g⁺``
    (``|h|`` for equalities); ``inner_iterations``/``evaluations``: L-BFGS-B iterations and merit evaluations (one
    evaluation is one torch pass over the batch it ran in); ``wall_time_s``: time of this init's solve (batched:
    of the batch it ran in; :func:`solve`: of all inits); ``multipliers``: final λ (ν) per term, the same sizes as
    the terms (term names must be unique across constraints and equalities)."""

    x: np.ndarray
    status: SolveStatus
    f: float
    costs: dict[str, float]
    violations: dict[str, float]
    max_violation: float
    outer_iterations: int
    inner_iterations: int
    evaluations: int
    wall_time_s: float
    init_index: int = 0
    message: str = ""
    multipliers: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def feasible(self) -> bool:
        return self.status is SolveStatus.FEASIBLE


@dataclass
class _Run:
    """Mutable state of one initialisation during its outer loop."""

    index: int
    x: np.ndarray
    lam: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (m,) inequality multipliers
    nu: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (p,) equality multipliers
    mu: float = 1.0
    f: float = float("inf")
    violation: float = float("inf")
    outer: int = 0
    inner: int = 0
    evals: int = 0
    stall: int = 0
    stuck_at: int = -1  # evals when an outer iteration left it infeasible without shrinking its violation by 1 %
    kept: tuple[np.ndarray, np.ndarray, np.ndarray, float, float] | None = None  # best feasible (x, λ, ν, f, viol.)
    done: bool = False
    error: str = ""
    time_s: float = 0.0


class _Pruned(Exception):
    """The response to an evaluation request of a dominated init (see ``prune_margin``): its run stops."""


Evaluate = Callable[[Request], Eval]
Batch = Callable[[Sequence[Request]], list[Eval | BaseException]]


# ----------------------------------------------------------------------------- public API


def solve(
    problem: Problem, x0s: np.ndarray | Sequence[np.ndarray], cfg: SolverConfig | None = None, device: str = "cpu"
) -> SolveResult:
    """Solve from every row of ``x0s (K, n)`` and return the best (see :func:`best_result`)."""
    start = time.perf_counter()
    results = solve_each(problem, x0s, cfg, device)
    if not results:
        n = len(problem.bounds[0])
        return SolveResult(np.full(n, np.nan), SolveStatus.NO_INIT, float("inf"), {}, {}, float("inf"), 0, 0, 0, 0.0)
    return replace(best_result(results), wall_time_s=time.perf_counter() - start)


def solve_each(
    problem: Problem, x0s: np.ndarray | Sequence[np.ndarray], cfg: SolverConfig | None = None, device: str = "cpu"
) -> list[SolveResult]:
    """One :class:`SolveResult` per row of ``x0s (K, n)`` (clipped into the bounds first), in order."""
    cfg = cfg or SolverConfig()
    lower, upper = problem.bounds
    x0 = np.asarray(x0s, dtype=np.float64).reshape(-1, len(lower)) if len(x0s) else np.zeros((0, len(lower)))
    runs = [_Run(k, np.clip(row, lower, upper), mu=cfg.mu0) for k, row in enumerate(x0)]
    dev = torch.device(device)

    def batch(requests: Sequence[Request]) -> list[Eval | BaseException]:
        pruned = [_dominated(runs[q.run], runs, cfg) for q in requests]
        live = [q for q, p in zip(requests, pruned, strict=True) if not p]
        evals = iter(evaluate_batch(problem, live, dev) if live else [])
        return [_Pruned() if p else next(evals) for p in pruned]

    if cfg.batched and len(runs) > 1:
        _solve_lockstep(problem, runs, cfg, batch)
    else:
        for r in runs:
            _solve_guarded(problem, r, cfg, lambda q: _raised(batch([q])[0]))
    return [_result(problem, r, cfg, dev) for r in runs]


def _raised(out: Eval | BaseException) -> Eval:
    if isinstance(out, BaseException):
        raise out
    return out


def _dominated(r: _Run, runs: Sequence[_Run], cfg: SolverConfig) -> bool:
    """Run ``r`` (after an outer iteration) is stuck or has f above a feasible run's f by more than
    ``prune_margin``."""
    if cfg.prune_margin <= 0 or r.outer < 1:
        return False
    stuck = r.stuck_at == r.evals  # decided right after that outer iteration, not later in the next one
    return any(s is not r and s.violation <= cfg.tol and (stuck or r.f > s.f + cfg.prune_margin) for s in runs)


def solve_ranked(
    problem: Problem, x0s: np.ndarray | Sequence[np.ndarray], cfg: SolverConfig | None = None, device: str = "cpu"
) -> tuple[SolveResult, list[SolveResult]]:
    """:func:`solve` and the other feasible results, lowest f first (the next plans to try when one cannot be
    executed, e.g. no collision-free motion to it)."""
    start = time.perf_counter()
    results = solve_each(problem, x0s, cfg, device)
    if not results:
        return solve(problem, x0s, cfg, device), []
    best = best_result(results)
    others = sorted((r for r in results if r.feasible and r is not best), key=lambda r: r.f)
    return replace(best, wall_time_s=time.perf_counter() - start), others


def best_result(results: Sequence[SolveResult]) -> SolveResult:
    """Lowest f among the feasible results, else the lowest max violation (ties: the first); NaN/error last."""
    finite = [r for r in results if r.status in (SolveStatus.FEASIBLE, SolveStatus.INFEASIBLE)]
    feasible = [r for r in finite if r.feasible]
    if feasible:
        return min(feasible, key=lambda r: r.f)
    if finite:
        return min(finite, key=lambda r: r.max_violation)
    return results[0]


# ----------------------------------------------------------------------------- outer loop


def _solve_lockstep(problem: Problem, runs: list[_Run], cfg: SolverConfig, batch: Batch) -> None:
    """Each run in its own thread; their evaluations are gathered into one batched torch pass per round."""
    lock: Lockstep[Request, Eval] = Lockstep(batch, len(runs))

    def client(r: _Run) -> None:
        try:
            _solve_guarded(problem, r, cfg, lambda q: lock.call(r.index, q))
        finally:
            lock.leave()

    threads = [threading.Thread(target=client, args=(r,), name=f"al-init-{r.index}", daemon=True) for r in runs]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def _solve_guarded(problem: Problem, r: _Run, cfg: SolverConfig, evaluate: Evaluate) -> None:
    """:func:`_solve_run`, with an exception (from the problem or the solver) recorded as the run's error."""
    start = time.perf_counter()
    try:
        _solve_run(problem, r, cfg, evaluate)
    except _Pruned:
        r.done = True  # dominated: r keeps its last outer iterate (x, f, violation and multipliers agree)
    except Exception as exc:  # a failing problem is a named outcome, not a crash of the planner
        r.error = f"{type(exc).__name__}: {exc}"
    finally:
        _keep_feasible(r, cfg)
        r.time_s = time.perf_counter() - start


def _keep_feasible(r: _Run, cfg: SolverConfig) -> None:
    """A run that ends infeasible after a feasible outer iterate ends at its best feasible one instead."""
    if r.kept is not None and not r.violation <= cfg.tol:
        r.x, r.lam, r.nu, r.f, r.violation = r.kept


def _solve_run(problem: Problem, r: _Run, cfg: SolverConfig, evaluate: Evaluate) -> None:
    """The AL outer loop of one initialisation, updating ``r`` in place."""
    e = evaluate(Request(r.index, r.x, None, None, r.mu))
    r.lam, r.nu, r.evals = np.zeros(e.g.size), np.zeros(e.h.size), r.evals + 1
    r.f, r.violation = e.f, _violation(e.g, e.h)
    lower, upper = problem.bounds
    while not r.done:
        x_prev = r.x
        e = _inner(r, lower, upper, cfg, evaluate)
        _update(r, e, float(np.max(np.abs(r.x - x_prev), initial=0.0)), cfg)
        r.outer += 1
        r.done = r.done or r.outer >= cfg.outer_iters or not np.isfinite(r.f)


def _update(r: _Run, e: Eval, dx: float, cfg: SolverConfig) -> None:
    """Multiplier and penalty update after an inner solve (``e`` at the new x); sets ``done`` when converged."""
    violation = _violation(e.g, e.h)
    r.lam = np.clip(r.lam + r.mu * e.g, 0.0, cfg.lambda_max)
    r.nu = np.clip(r.nu + r.mu * e.h, -cfg.lambda_max, cfg.lambda_max)
    small_step = dx <= cfg.xtol or abs(e.f - r.f) <= cfg.ftol * max(1.0, abs(e.f))
    stuck = violation > max(cfg.tol, 0.99 * r.violation)
    r.stuck_at = r.evals if stuck else -1
    r.stall = r.stall + 1 if stuck and r.mu >= cfg.mu_max else 0
    r.done = (violation <= cfg.tol and small_step) or r.stall >= cfg.stall_iters
    if violation > max(cfg.tol, cfg.shrink * r.violation):
        r.mu = min(r.mu * cfg.rho, cfg.mu_max)
    r.f, r.violation = e.f, violation
    if violation <= cfg.tol and (r.kept is None or e.f < r.kept[3]):
        r.kept = (r.x.copy(), r.lam.copy(), r.nu.copy(), e.f, violation)


def _violation(g: np.ndarray, h: np.ndarray) -> float:
    return float(max(np.max(g, initial=0.0), np.max(np.abs(h), initial=0.0)))


# ----------------------------------------------------------------------------- inner solve


def _inner(r: _Run, lower: np.ndarray, upper: np.ndarray, cfg: SolverConfig, evaluate: Evaluate) -> Eval:
    """One L-BFGS-B solve of the merit at ``r``'s multipliers; moves ``r.x``; returns the evaluation there."""
    last: list[tuple[np.ndarray, Eval]] = []

    def fun(x: np.ndarray) -> tuple[float, np.ndarray]:
        e = evaluate(Request(r.index, x.copy(), r.lam, r.nu, r.mu))
        r.evals += 1
        last[:] = [(x.copy(), e)]
        if not (np.isfinite(e.merit) and np.all(np.isfinite(e.grad))):
            return 1e30, np.zeros_like(x)  # makes the line search back off
        return e.merit, e.grad

    opts = {"maxiter": cfg.inner_iters, "gtol": cfg.inner_gtol, "ftol": cfg.inner_ftol, "maxcor": cfg.memory}
    res = minimize(fun, r.x, jac=True, method="L-BFGS-B", bounds=Bounds(lower, upper), options=opts)
    r.inner += int(res.nit)
    r.x = np.clip(res.x, lower, upper)
    if last and np.array_equal(last[0][0], r.x):
        return last[0][1]
    r.evals += 1
    return evaluate(Request(r.index, r.x, r.lam, r.nu, r.mu))


def _result(problem: Problem, r: _Run, cfg: SolverConfig, device: torch.device) -> SolveResult:
    """The final report of one run: per-term costs and violations at its x, and its status."""

    def make(
        status: SolveStatus, f: float, cost: dict[str, float], viol: dict[str, float], worst: float
    ) -> SolveResult:
        return SolveResult(
            r.x, status, f, cost, viol, worst, r.outer, r.inner, r.evals, r.time_s, r.index, r.error, multipliers
        )

    multipliers: dict[str, np.ndarray] = {}
    try:
        with torch.no_grad():
            costs, cons, eqs = terms_at(problem, torch.as_tensor(r.x[None], dtype=torch.float64, device=device))
    except Exception as exc:  # as in _solve_guarded
        r.error = r.error or f"{type(exc).__name__}: {exc}"
    if r.error:
        return make(SolveStatus.ERROR, float("inf"), {}, {}, float("inf"))
    cost = {k: float(v[0]) for k, v in costs.items()}
    viol = {k: float(v[0].clamp_min(0).max()) if v.numel() else 0.0 for k, v in cons.items()}
    viol |= {k: float(v[0].abs().max()) if v.numel() else 0.0 for k, v in eqs.items()}
    multipliers |= _split(r.lam, cons) | _split(r.nu, eqs)
    f, worst = float(sum(cost.values())), max(viol.values(), default=0.0)
    if not all(np.isfinite([f, *viol.values()])) or not np.all(np.isfinite(r.x)):
        return make(SolveStatus.NAN, f, cost, viol, float("nan"))
    return make(SolveStatus.FEASIBLE if worst <= cfg.tol else SolveStatus.INFEASIBLE, f, cost, viol, worst)


def _split(values: np.ndarray, terms: Terms) -> dict[str, np.ndarray]:
    """``values`` (concatenated over ``terms``, e.g. multipliers) split per term."""
    sizes = [v.shape[1] for v in terms.values()]
    if len(values) != sum(sizes):
        return {}
    parts = np.split(values, np.cumsum(sizes)[:-1]) if sizes else []
    return {name: part.copy() for name, part in zip(terms, parts, strict=True)}
