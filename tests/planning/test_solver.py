"""Augmented-Lagrangian solver: known constrained optima, bounds, infeasibility, several inits, statuses, lockstep."""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Sequence

import numpy as np
import pytest
import torch

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.planning import SolverConfig
from jointpnp_cli.errors import InputError
from jointpnp_cli.planning.lockstep import Lockstep
from jointpnp_cli.planning.merit import Eval
from jointpnp_cli.planning.solver import (
    FunctionProblem,
    Problem,
    SolveResult,
    SolveStatus,
    _keep_feasible,
    _Run,
    _update,
    best_result,
    solve,
    solve_each,
)

INF = np.inf
LOOP, BATCH = SolverConfig(batched=False), SolverConfig(batched=True)


def free(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.full(n, -INF), np.full(n, INF)


def qp() -> FunctionProblem:
    """min (x−1)² + (y−2)² s.t. x + y ≤ 1: KKT point (0, 1) with λ = 2 (active); x ≥ −5 inactive."""
    return FunctionProblem(
        *free(2),
        lambda x: {"dist": ((x - x.new_tensor([1.0, 2.0])) ** 2).sum(1)},
        lambda x: {"sum": (x.sum(1) - 1.0)[:, None], "floor": -5.0 - x[:, :1]},
    )


def rosenbrock_disk() -> FunctionProblem:
    """Rosenbrock in the unit disk: optimum (0.78641, 0.61770), f = 0.045675 (the constraint is active)."""
    return FunctionProblem(
        *free(2),
        lambda x: {"rosen": (1 - x[:, 0]) ** 2 + 100 * (x[:, 1] - x[:, 0] ** 2) ** 2},
        lambda x: {"disk": (x[:, 0] ** 2 + x[:, 1] ** 2 - 1.0)[:, None]},
    )


@pytest.mark.parametrize("cfg", [LOOP, BATCH], ids=["loop", "batched"])
def test_qp_with_active_linear_constraint_reaches_kkt_point(cfg: SolverConfig) -> None:
    results = solve_each(qp(), np.array([[0.0, 0.0], [5.0, -3.0], [-2.0, 7.0]]), cfg)
    for r in results:
        assert r.status is SolveStatus.FEASIBLE and r.max_violation <= cfg.tol
        assert r.x == pytest.approx([0.0, 1.0], abs=1e-4)
        assert r.f == pytest.approx(2.0, abs=1e-4) and r.costs == {"dist": pytest.approx(r.f)}
        assert r.multipliers["sum"] == pytest.approx([2.0], abs=1e-3) and r.multipliers["floor"] == [0.0]
        assert set(r.violations) == {"sum", "floor"} and r.outer_iterations >= 1 and r.evaluations > r.inner_iterations


def test_rosenbrock_with_disk_constraint() -> None:
    res = solve(rosenbrock_disk(), np.array([[0.0, 0.0], [-1.0, 1.0], [0.5, -0.8]]))
    assert res.feasible
    assert res.x == pytest.approx([0.786415, 0.617698], abs=2e-5)
    assert res.f == pytest.approx(0.0456748, abs=1e-6)


def test_optimum_on_a_bound_and_every_iterate_within_bounds() -> None:
    """min (x−3)² + (y+1)² over [0, 2]² with x ≤ 5 (inactive): (2, 0) lies on the bounds; no iterate leaves them."""
    seen: list[torch.Tensor] = []

    def costs(x: torch.Tensor) -> dict[str, torch.Tensor]:
        seen.append(x.detach().clone())
        return {"q": (x[:, 0] - 3) ** 2 + (x[:, 1] + 1) ** 2}

    problem = FunctionProblem(np.zeros(2), np.full(2, 2.0), costs, lambda x: {"cap": x[:, :1] - 5.0})
    for cfg in (LOOP, BATCH):
        results = solve_each(problem, np.array([[1.0, 1.0], [7.0, -4.0]]), cfg)  # the second starts outside
        for r in results:
            assert r.feasible and r.x == pytest.approx([2.0, 0.0], abs=1e-6)
    every = torch.cat(seen)
    assert torch.all(every >= 0.0) and torch.all(every <= 2.0)


def test_equality_constraint() -> None:
    """min x² + y² s.t. x + y = 1: (½, ½), ν = −1."""
    problem = FunctionProblem(
        *free(2), lambda x: {"sq": (x * x).sum(1)}, equalities=lambda x: {"line": (x.sum(1) - 1.0)[:, None]}
    )
    res = solve(problem, np.array([[3.0, -1.0]]))
    assert res.feasible and res.x == pytest.approx([0.5, 0.5], abs=1e-5)
    assert res.multipliers["line"] == pytest.approx([-1.0], abs=1e-3) and res.violations["line"] <= 1e-3


def test_disjoint_constraints_are_reported_infeasible() -> None:
    """x ≥ 2 and x ≤ 1 cannot both hold: the best compromise violates each by ½."""
    problem = FunctionProblem(
        *free(2),
        lambda x: {"q": (x * x).sum(1)},
        lambda x: {"above": (2.0 - x[:, 0])[:, None], "below": (x[:, 0] - 1.0)[:, None]},
    )
    res = solve(problem, np.array([[0.0, 0.0], [3.0, 1.0]]))
    assert res.status is SolveStatus.INFEASIBLE and not res.feasible
    assert res.max_violation > 1e-3 and res.max_violation == pytest.approx(0.5, abs=1e-3)
    assert res.violations == {"above": pytest.approx(0.5, abs=1e-3), "below": pytest.approx(0.5, abs=1e-3)}
    assert res.outer_iterations < SolverConfig().outer_iters  # stopped by the stall test, not the iteration cap


def test_keeps_the_best_of_several_inits() -> None:
    """f = (x² − 1)² + 0.3x has a deep minimum near −1 and a shallow one near +1; each init finds its own."""
    problem = FunctionProblem(*free(1), lambda x: {"w": (x[:, 0] ** 2 - 1) ** 2 + 0.3 * x[:, 0]})
    x0s = np.array([[1.2], [0.9], [-1.3], [1.5]])
    each = solve_each(problem, x0s, LOOP)
    assert [r.x[0] > 0 for r in each] == [True, True, False, True]
    best = solve(problem, x0s)
    assert best.init_index == 2 and best.x[0] < -0.9 and best.f == min(r.f for r in each)


@pytest.mark.parametrize("batched", [False, True], ids=["loop", "batched"])
def test_prune_margin_stops_dominated_inits_and_keeps_the_best(batched: bool) -> None:
    """The shallow minima (f ≈ 0.3) are 0.6 above the deep one: with a 0.1 margin, the inits there stop once the
    deep one is feasible and they have done an outer iteration; the best result and its x do not change."""
    problem = FunctionProblem(*free(1), lambda x: {"w": (x[:, 0] ** 2 - 1) ** 2 + 0.3 * x[:, 0]})
    x0s = np.array([[-1.3], [1.2], [0.9], [1.5]])
    plain = SolverConfig(batched=batched, ftol=1e-12, xtol=1e-12)
    pruned = dataclasses.replace(plain, prune_margin=0.1)
    base, each = solve_each(problem, x0s, plain), solve_each(problem, x0s, pruned)
    assert best_result(each).init_index == 0 and np.array_equal(best_result(each).x, best_result(base).x)
    assert all(p.evaluations <= b.evaluations for p, b in zip(each, base, strict=True))
    assert sum(p.evaluations for p in each) < sum(b.evaluations for b in base)
    again = solve_each(problem, x0s, pruned)
    assert [r.evaluations for r in again] == [r.evaluations for r in each]


@pytest.mark.parametrize("batched", [False, True], ids=["loop", "batched"])
def test_a_stuck_infeasible_init_stops_once_another_is_feasible(batched: bool) -> None:
    """g = (x² − 1)² − 0.2·x ≤ 0 holds near x = 1, but g has a local minimum ≈ 0.2 near x = −0.95: the init from
    −1.3 stays infeasible whatever the penalty. Pruned, it stops after the outer iteration that did not shrink its
    violation (once the other init is feasible) instead of climbing to μ_max; the best result does not change."""
    problem = FunctionProblem(*free(1), lambda x: {"f": 0.01 * x[:, 0] ** 2},
                              lambda x: {"g": ((x[:, 0] ** 2 - 1) ** 2 - 0.2 * x[:, 0])[:, None]})  # fmt: skip
    x0s = np.array([[1.2], [-1.3]])
    plain = SolverConfig(batched=batched, mu0=10.0)
    pruned = dataclasses.replace(plain, prune_margin=0.1)
    base, each = solve_each(problem, x0s, plain), solve_each(problem, x0s, pruned)
    assert base[0].feasible and each[0].feasible and np.array_equal(each[0].x, base[0].x)
    assert not base[1].feasible and not each[1].feasible and each[1].max_violation > 0.15
    assert each[1].outer_iterations == 2 < base[1].outer_iterations  # one that did not shrink the violation
    assert each[1].evaluations < base[1].evaluations


def test_a_run_that_leaves_feasibility_ends_at_its_best_feasible_iterate() -> None:
    """Outer iterates are not monotone in feasibility; a run pruned away beside a feasible one relied on it."""
    cfg, run = SolverConfig(), _Run(0, np.zeros(1))

    def outer(x: float, f: float, g: float) -> None:
        run.x = np.array([x])
        _update(run, Eval(f, np.zeros(1), f, np.array([g]), np.zeros(0)), 0.1, cfg)

    run.lam, run.nu = np.zeros(1), np.zeros(0)
    outer(0.5, 2.0, -0.1)  # feasible
    outer(0.7, 1.0, -0.2)  # feasible and better: the one kept
    outer(0.9, 0.5, 0.3)  # infeasible
    _keep_feasible(run, cfg)
    assert run.x.tolist() == [0.7] and run.f == 1.0 and run.violation == 0.0
    outer(1.1, 0.2, -0.1)  # a run that ends feasible keeps its end
    _keep_feasible(run, cfg)
    assert run.x.tolist() == [1.1]


def _fake(f: float, viol: float, status: SolveStatus, index: int) -> SolveResult:
    return SolveResult(np.zeros(1), status, f, {}, {}, viol, 1, 1, 1, 0.0, init_index=index)


def test_best_result_prefers_feasible_then_least_infeasible() -> None:
    feas, infeas, nan = SolveStatus.FEASIBLE, SolveStatus.INFEASIBLE, SolveStatus.NAN
    results = [_fake(0.1, 0.5, infeas, 0), _fake(3.0, 0.0, feas, 1), _fake(2.0, 1e-4, feas, 2), _fake(0, 0, nan, 3)]
    assert best_result(results).init_index == 2  # lowest f among the feasible, not the lowest f overall
    assert best_result([results[0], _fake(9.0, 0.2, infeas, 4), results[3]]).init_index == 4
    assert best_result([results[3]]).init_index == 3


def test_deterministic_and_batched_equals_looped() -> None:
    x0s = np.array([[0.0, 0.0], [-1.0, 1.0], [0.5, -0.8], [2.0, 2.0]])
    a = solve_each(rosenbrock_disk(), x0s, BATCH)
    b = solve_each(rosenbrock_disk(), x0s, BATCH)
    c = solve_each(rosenbrock_disk(), x0s, LOOP)
    for ra, rb, rc in zip(a, b, c, strict=True):
        assert np.array_equal(ra.x, rb.x) and ra.outer_iterations == rb.outer_iterations
        assert np.allclose(ra.x, rc.x, atol=1e-10) and ra.inner_iterations == rc.inner_iterations


def test_batched_inits_share_torch_passes() -> None:
    """Lockstep: every pass serves all running inits, so there are as many passes as the longest solve needs."""
    batches: list[int] = []

    def costs(x: torch.Tensor) -> dict[str, torch.Tensor]:
        batches.append(x.shape[0])
        return rosenbrock_disk().costs(x)

    problem = dataclasses.replace(rosenbrock_disk(), costs=costs)
    results = solve_each(problem, np.array([[0.0, 0.0], [-1.0, 1.0], [0.5, -0.8]]), BATCH)
    assert max(batches) == 3 and all(r.feasible for r in results)
    # every evaluation of an init is one pass (+ one for its final report)
    assert len(batches) == max(r.evaluations for r in results) + len(results)


def test_statuses_no_init_error_nan() -> None:
    assert solve(qp(), np.zeros((0, 2))).status is SolveStatus.NO_INIT
    assert solve_each(qp(), []) == []

    def broken(x: torch.Tensor) -> dict[str, torch.Tensor]:
        raise RuntimeError("model exploded")

    for cfg in (LOOP, BATCH):
        errs = solve_each(FunctionProblem(*free(2), broken), np.zeros((2, 2)), cfg)
        assert all(r.status is SolveStatus.ERROR and "model exploded" in r.message for r in errs)
    nan = FunctionProblem(*free(1), lambda x: {"bad": torch.sqrt(-1.0 - x[:, 0] ** 2)})
    assert solve(nan, np.zeros((1, 1))).status is SolveStatus.NAN


def test_function_problem_is_a_problem() -> None:
    assert isinstance(qp(), Problem)


def test_lockstep_batches_every_running_client() -> None:
    sizes: list[int] = []

    def batch(requests: Sequence[int]) -> list[int]:
        sizes.append(len(requests))
        return [r * 10 for r in requests]

    lock: Lockstep[int, int] = Lockstep(batch, 3)
    out: dict[int, list[int]] = {}

    def client(cid: int) -> None:
        try:
            out[cid] = [lock.call(cid, cid + k) for k in range(cid + 1)]  # client c makes c + 1 calls
        finally:
            lock.leave()

    threads = [threading.Thread(target=client, args=(c,)) for c in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=10)
    assert sizes == [3, 2, 1] and lock.rounds == 3
    assert out == {0: [0], 1: [10, 20], 2: [20, 30, 40]}


def test_solver_config_in_composed_config() -> None:
    cfg = compose(["planning.solver.tol=1e-4", "planning.solver.batched=false"])
    assert cfg.planning.solver.tol == 1e-4 and not cfg.planning.solver.batched
    assert cfg.planning.solver.outer_iters == 40
    with pytest.raises(InputError) as info:
        compose(["planning.solver.rho=0.5"])
    assert any(p.field == "planning.solver.rho" for p in info.value.problems)


def test_solves_under_a_callers_no_grad() -> None:
    with torch.no_grad():
        for cfg in (LOOP, BATCH):
            res = solve(qp(), np.array([[0.0, 0.0], [1.0, 1.0]]), cfg)
            assert res.feasible and res.x == pytest.approx([0.0, 1.0], abs=1e-4)
