"""Equal budgets (issue 15): ``joint`` and ``sequential`` draw the same IK-feasible grasp pool (2·n_inits, the same
grasps from the same generator) and each solves n_inits initialisations in its (last) stage."""

from __future__ import annotations

from typing import Any

import pytest
import torch
from planning_synthetic import make_hand, make_scene, make_scorer

from jointpnp_cli.config.compose import compose
from jointpnp_cli.planning.methods import base, joint, sequential
from jointpnp_cli.planning.methods.base import PlanContext, grasp_pool, rank_by_terms
from jointpnp_cli.planning.problem import Stage
from jointpnp_cli.robot.kinematics import ArmKinematics


def _context(kin: ArmKinematics, n_inits: int) -> PlanContext:
    cfg = compose([f"planning.n_inits={n_inits}", "planning.solver.outer_iters=2", "planning.solver.inner_iters=5"])
    gen = torch.Generator().manual_seed(5)
    return PlanContext(make_scene(), make_scorer(), kin, make_hand(), cfg, torch.device("cpu"), gen)


def _record(monkeypatch: pytest.MonkeyPatch, module: Any, name: str, log: list[tuple[Any, ...]]) -> None:
    real = getattr(module, name)

    def wrapped(*args: Any, **kw: Any) -> Any:
        out = real(*args, **kw)
        log.append((name, args, out))
        return out

    monkeypatch.setattr(module, name, wrapped)


def test_joint_and_sequential_draw_the_same_grasps_and_solve_n_inits(
    kin: ArmKinematics, monkeypatch: pytest.MonkeyPatch
) -> None:  # fmt: skip
    n = 3
    logs: dict[str, list[tuple[Any, ...]]] = {"joint": [], "sequential": []}
    for mod, key in ((joint, "joint"), (sequential, "sequential")):
        for fn in ("grasp_samples", "solve_ranked") + (("solve",) if key == "sequential" else ()):
            _record(monkeypatch, mod, fn, logs[key])
    joint.joint(_context(kin, n))
    sequential.sequential(_context(kin, n))
    drawn = {k: next(e for e in log if e[0] == "grasp_samples") for k, log in logs.items()}
    assert drawn["joint"][1][1] == drawn["sequential"][1][1] == grasp_pool(_context(kin, n).cfg.planning) == 2 * n
    assert torch.equal(drawn["joint"][2].q, drawn["sequential"][2].q)  # the same pool
    joint_solved = next(e for e in logs["joint"] if e[0] == "solve_ranked")[1][1]
    grasp_solved = next(e for e in logs["sequential"] if e[0] == "solve")[1][1]
    assert len(joint_solved) == len(grasp_solved) == n


def test_rank_by_terms_puts_screened_rows_first_by_cost(kin: ArmKinematics) -> None:
    ctx = _context(kin, 3)
    grasps = base.grasp_samples(ctx, 6)
    prob = ctx.problem(Stage.GRASP)
    xs = torch.cat([grasps.q, grasps.preshape[:, None]], 1).numpy()
    ranked = rank_by_terms(prob, xs)
    x = torch.as_tensor(ranked, dtype=torch.float64)
    with torch.no_grad():
        cost = torch.stack(list(prob.cost_terms(x).values())).sum(0)
        viol = torch.stack([v.reshape(len(x), -1).clamp_min(0).amax(1) for v in prob.constraint_terms(x).values()])
    ok = (viol.amax(0) <= base.SCREEN_TOL).tolist()
    assert ok == sorted(ok, reverse=True)  # screened rows first
    first = cost[: sum(ok)].tolist()
    assert first == sorted(first)
    assert sorted(map(tuple, ranked.tolist())) == sorted(map(tuple, xs.tolist()))  # a permutation
