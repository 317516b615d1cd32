"""One planning run: sense the scene → SDFs → grasp code → method → :class:`PickPlacePlan` → plan.json + renders.

Every stage is timed (``PickPlacePlan.times``, seconds): ``world`` (build the PyBullet scene), ``sense``
(cameras → clouds), ``sdf`` (object SDF grids, the carried object's points), ``grasp_model`` (load the checkpoint
and encode the view once), ``init`` and ``solve`` (the method's), ``plan`` = sdf + grasp_model + init + solve
(the planner's time from the sensed clouds to the answer) and ``render``.
"""

from __future__ import annotations

import time
from dataclasses import replace
from functools import lru_cache
from typing import Any

import numpy as np
import torch

from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import invert_transform
from jointpnp_cli.grasp.model import GraspModel, checkpoint_path, load_checkpoint
from jointpnp_cli.mapping.scene_model import Surroundings
from jointpnp_cli.perception.sense import Observation
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.methods.base import MethodResult, PlanContext, verdict
from jointpnp_cli.planning.methods.registry import get_method
from jointpnp_cli.planning.methods.sequential import place_for_grasp
from jointpnp_cli.planning.plan_scene import build_plan_scene
from jointpnp_cli.planning.problem import grasp_vector
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.robot.hand_model import robot_hand_geometry
from jointpnp_cli.robot.kinematics import arm_kinematics
from jointpnp_cli.robot.spec import robot_spec

# ----------------------------------------------------------------------------- building the problem's scene


@lru_cache(maxsize=4)
def _checkpoint(path: str, device: str, mtime: float) -> GraspModel:
    return load_checkpoint(path, device)


def load_model(cfg: Config) -> GraspModel:
    """The grasp model of ``grasp.model.checkpoint`` (cached per file and modification time)."""
    path = checkpoint_path(cfg.grasp.model)
    mtime = path.stat().st_mtime if path.is_file() else 0.0
    return _checkpoint(str(path), str(torch_device(cfg)), mtime)


# ----------------------------------------------------------------------------- planning


def plan_observed(
    request: PlanRequest, obs: Observation, method: str, cfg: Config, seed: int,
    times: dict[str, float] | None = None, around: Surroundings | None = None,
) -> PickPlacePlan:  # fmt: skip
    """Plan ``request`` (tables, task, pick name: no object poses) from the observation ``obs`` with ``method``;
    ``times`` (world, sense, …) are carried into the plan; ``around``: the pick object's surroundings from a kept
    scene model (default: built from ``obs``)."""
    if request.pick != obs.pick:
        raise ValueError(f"the request picks {request.pick!r} but the observation's pick object is {obs.pick!r}")
    times = dict(times or {})
    run = get_method(method)
    ctx = plan_context(request, obs, cfg, seed, times, around)
    result = run(ctx)
    times |= {"init": result.init_time_s, "solve": result.solve_time_s}
    times["plan"] = sum(times[k] for k in ("sdf", "grasp_model", "init", "solve"))
    name = request.scene_name
    plan = to_plan(name, method, seed, ctx, result, times, obs.pick)
    extra = result.alternatives[: max(cfg.pipeline.motion_retries - 1, 0)] if plan.feasible else ()
    others = (to_plan(name, method, seed, ctx, _alternative(ctx, result, x), times, obs.pick) for x in extra)
    return replace(plan, alternatives=tuple(p for p in others if p.feasible))


def plan_context(
    request: PlanRequest, obs: Observation, cfg: Config, seed: int, times: dict[str, float],
    around: Surroundings | None = None,
) -> PlanContext:  # fmt: skip
    """What a method plans with, from the observation: the problem's scene (its time in ``times["sdf"]``), the
    grasp scorer (``times["grasp_model"]``), kinematics, hand sampling and the seeded generator."""
    rng = np.random.default_rng(seed + cfg.planning.seed_offset)
    start = time.perf_counter()
    pscene = build_plan_scene(request, obs, cfg, rng, around)
    times["sdf"] = time.perf_counter() - start
    start = time.perf_counter()
    device = torch_device(cfg)
    scorer = GraspScorer.prepare(load_model(cfg), obs.voxels.occupancy, obs.object_frame.dims,
                                 cfg.grasp.model.w_prior, device)  # fmt: skip
    times["grasp_model"] = time.perf_counter() - start
    pl = cfg.planning
    spec = robot_spec(cfg.robot)
    hand = robot_hand_geometry(spec, pl.palm_spacing, pl.shell_spacing, pl.finger_spacing, device, torch.float64)
    gen = torch.Generator().manual_seed(seed + pl.seed_offset)
    return PlanContext(pscene, scorer, arm_kinematics(spec, str(device)), hand, cfg, device, gen)


def replan_place(
    request: PlanRequest, obs: Observation, plan: PickPlacePlan, palm_in_object: np.ndarray, cfg: Config, seed: int
) -> PickPlacePlan:  # fmt: skip
    """The placement planned again for ``plan``'s grasp as it is held now, ``palm_in_object`` (4, 4: the palm in
    the object frame, as sensed in the hand): the placement problem alone (``sequential``'s second stage) with the
    grasp fixed, on the scene sensed at the pick. The problem's object frame at pick is the one that puts the sensed
    grasp at the plan's palm, FK(q_grasp)·palm_in_object⁻¹, so the coupling carries the object as it is held; the
    returned plan keeps ``plan``'s grasp, ``object_pick`` and method, with the new ``q_place`` and ``object_place``
    and ``palm_in_object`` as sensed (``times``: this re-planning's)."""
    assert plan.q_grasp is not None and plan.palm_grasp is not None
    times: dict[str, float] = {}
    ctx = plan_context(request, obs, cfg, seed, times)
    held = torch.as_tensor(np.asarray(plan.palm_grasp) @ invert_transform(palm_in_object), device=ctx.device)
    ctx = replace(ctx, scene=replace(ctx.scene, object_pose=held.to(ctx.scene.object_pose)))
    result = place_for_grasp(ctx, np.asarray(plan.q_grasp), float(plan.preshape or 0.0))
    times |= {"init": result.init_time_s, "solve": result.solve_time_s}
    moved = to_plan(plan.scene, plan.method, seed, ctx, result, times, obs.pick)
    return replace(moved, object_pick=plan.object_pick)


def _alternative(ctx: PlanContext, result: MethodResult, x: np.ndarray) -> MethodResult:
    """``result`` with ``x`` as its solution, judged on the joint terms again."""
    status, reason, rep = verdict(ctx, x)
    return replace(result, x=x, status=status, reason=reason, report=rep, alternatives=())


def to_plan(
    scene_name: str, method: str, seed: int, ctx: PlanContext, res: MethodResult, times: dict[str, float], pick: str
) -> PickPlacePlan:
    """The :class:`PickPlacePlan` of a method's result (poses by FK; F, G, H at the solution)."""
    base: dict[str, Any] = {"scene": scene_name, "method": method, "status": res.status, "reason": res.reason,
                            "seed": seed, "pick": pick, "iterations": res.iterations, "n_inits": res.n_inits,
                            "stages": res.stages, "times": times,
                            "object_pick": ctx.scene.object_pose.cpu().numpy()}  # fmt: skip
    if res.x is None or res.report is None:
        return PickPlacePlan(**base)
    x = torch.as_tensor(res.x[None], dtype=torch.float64, device=ctx.device)
    n, n_pre = ctx.kin.n, ctx.kin.spec.hand.n_preshape
    with torch.no_grad():
        palms = ctx.kin.fk(torch.cat([x[:, n : 2 * n], x[:, :n]]))
        palm_obj = invert_transform(ctx.scene.object_pose) @ palms[:1]
        g = grasp_vector(palm_obj, x[:, 2 * n] if n_pre else x.new_zeros(1), n_pre)
        obj = palms[1:] @ invert_transform(palm_obj)
        log_f = float(ctx.scorer.log_success(g)[0])
    from jointpnp_cli.planning.costs import task_cost

    h = float(task_cost(ctx.scene.task, obj)[0])

    def a(t: torch.Tensor) -> np.ndarray:
        return t[0].cpu().numpy()

    return PickPlacePlan(
        **base, q_grasp=res.x[n : 2 * n].copy(), q_place=res.x[:n].copy(),
        preshape=float(res.x[2 * n]) if n_pre else 0.0,
        palm_grasp=a(palms[:1]), palm_place=a(palms[1:]), palm_in_object=a(palm_obj), grasp=a(g),
        object_place=a(obj), grasp_probability=float(np.exp(log_f)),
        placement_likelihood=float(np.exp(-ctx.scene.task.alpha * h)), task_cost=h, costs=res.report.costs,
        violations=res.report.violations, max_violation=res.report.max_violation,
    )  # fmt: skip


# ----------------------------------------------------------------------------- files


# ----------------------------------------------------------------------------- `pnp plan`
