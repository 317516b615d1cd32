"""The stages of one trial (or one step of a sequence): sense → plan → motion → execute → judge, each timed, the
first that fails naming itself in the record."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import execute
from jointpnp_cli.execution.outcome import judge
from jointpnp_cli.geometry import Pose
from jointpnp_cli.mapping.scene_model import Surroundings
from jointpnp_cli.motion.free import MotionFailureReason as Reason
from jointpnp_cli.motion.pick_place import plan_pick_place
from jointpnp_cli.motion.trajectory import PickPlaceMotion
from jointpnp_cli.perception.cloud import SensingError
from jointpnp_cli.perception.sense import Observation, sense
from jointpnp_cli.planning.costs import PlacementTask, likelihood
from jointpnp_cli.planning.plan import plan_observed
from jointpnp_cli.planning.plan_scene import placement_task
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.in_hand import in_hand_adjuster
from jointpnp_cli.trial.plan_only import write_plan
from jointpnp_cli.trial.record import FailureStage, Trial, TrialRecord, TrialStatus
from jointpnp_cli.viz.plan import render_plan
from jointpnp_cli.viz.scene import render_scene
from jointpnp_cli.viz.video import keep_video, recorder_for

PLAN_STAGES = ("sdf", "grasp_model", "init", "solve", "plan")
# motion failures where a search ran out of validity checks (a larger budget may still find a path)
SEARCH_FAILURES = frozenset({Reason.NO_MOTION_TO_PREGRASP, Reason.NO_MOTION_TO_PREPLACE, Reason.NO_MOTION_TO_HOME})


@contextmanager
def timed(times: dict[str, float], name: str) -> Iterator[None]:
    start = time.perf_counter()
    try:
        yield
    finally:
        times[name] = times.get(name, 0.0) + time.perf_counter() - start


def sense_step(
    world: World, cfg: Config, rng: np.random.Generator, pick: str, result: Trial | None, times: dict[str, float]
) -> Observation | None:
    """The cameras' observation with ``pick`` as the pick object, or None (``result``, if given, says why)."""
    try:
        with timed(times, "sense"):
            return sense(world, cfg, rng, pick=pick)
    except SensingError as exc:
        if result is not None:
            result.record = replace(
                result.record, status=TrialStatus.PLAN_FAILED, failure_stage=FailureStage.SENSE, failure_reason=str(exc)
            )
        return None


def plan_to_outcome(
    world: World, scene: SceneSpec, obs: Observation, method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial, times: dict[str, float], around: Surroundings | None = None, *,
    request: PlanRequest | None = None, placed: tuple[str, ...] = (),
) -> None:  # fmt: skip
    """plan → motion (from where the arm is) → execute → judge, filling ``result``. The planner and the motion
    planner get ``request`` (default: :meth:`PlanRequest.from_scene` of ``scene`` for ``obs.pick``) and ``obs``,
    never ``scene``: the scene file is the judge's. ``placed``: objects placed before this step (a sequence)."""
    request = request or PlanRequest.from_scene(scene, obs.pick)
    plan = plan_observed(request, obs, method, cfg, seed, around=around)
    times |= {k: v for k, v in plan.times.items() if k in PLAN_STAGES}
    result.plan = plan
    result.record = _with_plan(result.record, plan)
    if out_dir is not None:
        result.files.append(write_plan(plan, out_dir))
    if not plan.feasible:
        result.record = replace(
            result.record, status=TrialStatus.PLAN_FAILED, failure_stage=FailureStage.PLAN, failure_reason=plan.status
        )
        return
    stack = around.stack if around is not None else ()
    with timed(times, "motion"):
        chosen = _motion(world, request, obs, plan, cfg, seed, result, stack, around is not None)
    if chosen is None:
        worst = result.motion_failures[0] if result.motion_failures else None
        reason = worst.reason if worst else "no_motion"
        result.record = replace(
            result.record, status=TrialStatus.MOTION_FAILED, failure_stage=FailureStage.MOTION, failure_reason=reason
        )
        return
    if out_dir is not None and wants_picture(cfg, "grasp.png"):
        with timed(times, "render"):
            result.files += render_plan(world, chosen, cfg, out_dir)
    _execute(world, scene, request, obs, chosen, cfg, out_dir, result, times, around, placed)


def _motion(
    world: World, request: PlanRequest, obs: Observation, plan: PickPlacePlan, cfg: Config, seed: int, result: Trial,
    stack: tuple[str, ...] = (), sequence: bool = False,
) -> PickPlacePlan | None:  # fmt: skip
    """The first of the plan's candidates with a full motion from the arm's configuration (``result.motion``),
    or None. ``stack``: objects the placement rests on (the descent may touch them); in a ``sequence`` the motion
    ends back at home.

    With several candidates and ``motion.quick_checks`` > 0, a quick pass comes first: each candidate in turn with
    every search's budget cut to ``quick_checks``. A candidate that fails it only for want of a path (a search ran
    out: see :data:`SEARCH_FAILURES`) is tried again in the full pass, in order; one that fails for another reason
    (no IK, a blocked straight segment) fails the same with any budget and is not. A best plan whose transfer has
    to change the arm's IK branch under the orientation constraint typically fails 25-50 s of full searches, where
    the next plan's takes about a second."""
    start, home = world.arm_q(), (world.robot_spec.home if sequence else None)
    candidates = plan.candidates()[: max(cfg.pipeline.motion_retries, 1)]
    quick = cfg.motion.quick_checks > 0 and len(candidates) > 1
    retry = list(range(len(candidates)))
    for budget in (quick_budget(cfg), cfg) if quick else (cfg,):
        last = budget is cfg
        again = []
        for k in retry:
            result.record = replace(result.record, plans_tried=max(result.record.plans_tried, k + 1))
            motion = plan_pick_place(candidates[k], request, obs, start, budget, seed + k, stack, home)
            if isinstance(motion, PickPlaceMotion):
                result.motion = motion
                return candidates[k]
            if last or motion.reason not in SEARCH_FAILURES:
                result.motion_failures.append(motion)
            else:
                again.append(k)
        retry = again
    return None


def quick_budget(cfg: Config) -> Config:
    """``cfg`` with every motion search (free, constrained) limited to ``motion.quick_checks`` validity checks."""
    n = cfg.motion.quick_checks
    return replace(cfg, motion=replace(cfg.motion, max_checks=min(n, cfg.motion.max_checks),
                                       constrained_max_checks=min(n, cfg.motion.constrained_max_checks)))  # fmt: skip


def _execute(
    world: World, scene: SceneSpec, request: PlanRequest, obs: Observation, plan: PickPlacePlan, cfg: Config,
    out_dir: Path | None, result: Trial, times: dict[str, float], around: Surroundings | None = None,
    placed: tuple[str, ...] = (),
) -> None:  # fmt: skip
    """Run the motion in physics and judge it against ``scene`` (on a stack: resting on the support, in the
    planned orientation); G of the achieved pose uses the planner's own task (``request`` and the sensed ``obs``)."""
    assert result.motion is not None
    before = world.object_poses()
    recorder = recorder_for(cfg) if out_dir is not None else None
    stack = around.stack if around is not None else ()
    adjust = (in_hand_adjuster(world, obs, plan, request, cfg, result.record.seed, stack, result.in_hand)
              if cfg.pipeline.in_hand_check else None)  # fmt: skip
    with timed(times, "exec"):
        try:
            result.execution = execute(world, result.motion, cfg, obs.pick, recorder.hook if recorder else None,
                                       adjust=adjust)  # fmt: skip
        except Exception as exc:  # a crashed simulation is a failed trial, not a crashed benchmark
            result.record = replace(result.record, status=TrialStatus.EXEC_FAILED, failure_stage=FailureStage.EXECUTE,
                                    failure_reason=f"{type(exc).__name__}: {exc}")  # fmt: skip
            return
    task = placement_task(request, obs, [float(d) for d in obs.object_frame.dims], around)
    support = around.support.name if around is not None and around.support is not None else ""
    upright = planned_body_pose(plan, before[obs.pick]) if task.kind == "stack" else None
    g = achieved_likelihood(task, obs, before)
    outcome = judge(world, scene, obs.pick, before, result.execution, cfg, g, support=support or None,
                    upright=upright, placed=placed)  # fmt: skip
    if task.kind == "pack" and plan.object_place is not None:
        planned = replace(outcome.measures, planned_pack_area_m2=planned_pack_area(task, plan.object_place))
        outcome = replace(outcome, measures=planned)
    result.outcome = outcome
    picture(world, cfg, out_dir, "final.png", result, times)
    if recorder is not None and out_dir is not None and keep_video(cfg, outcome.place_success):
        with timed(times, "render"):
            result.files += [p for p in [recorder.write(out_dir / "execution.mp4")] if p is not None]
    in_hand = result.execution.in_hand_change()
    result.record = replace(
        result.record,
        grasp_success=outcome.grasp_success,
        place_success=outcome.place_success,
        steps_grasped=int(outcome.grasp_success),
        steps_placed=int(outcome.place_success),
        placement_likelihood=outcome.placement_likelihood,
        failure_stage=FailureStage(outcome.failure_stage),
        failure_reason=outcome.failure_reason,
        knocked_over=len(outcome.knocked_over),
        release_peak_speed_m_s=result.execution.release_peak_speed,
        release_shift_m=result.execution.release_shift,
        in_hand_shift_m=in_hand[0],
        in_hand_turn_deg=in_hand[1],
        target_distance_m=_target_distance(scene, outcome.object_pose),
    )


def planned_pack_area(task: PlacementTask, object_place: np.ndarray) -> float:
    """The x-y box area (m²) the plan achieves for a pack task: its sensed cluster with the placed object's box."""
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * np.asarray(
        task.object_dims) / 2  # fmt: skip
    xy = np.vstack([corners @ object_place[:3, :3].T[:, :2] + object_place[:2, 3], np.asarray(task.cluster_xy)])
    return float(np.prod(xy.max(0) - xy.min(0)))


def planned_body_pose(plan: PickPlacePlan, body_before: Pose) -> Pose:
    """The pick body's pose the plan puts it in: carried rigidly with the sensed frame to ``object_place``."""
    assert plan.object_place is not None and plan.object_pick is not None
    return Pose.from_matrix(plan.object_place @ np.linalg.inv(plan.object_pick) @ body_before.matrix())


def achieved_likelihood(
    task: PlacementTask, obs: Observation, before: dict[str, Pose]
) -> Callable[[np.ndarray], float]:
    """``G(pose)`` of ``task`` at an achieved object pose (the true body pose, 4×4): the sensed object frame is
    carried by the body's motion since sensing, so the achieved pose is measured in the planner's own frame
    convention."""
    body_before = before[obs.pick].matrix()
    sensed = obs.object_frame.matrix()
    offset = np.linalg.inv(body_before) @ sensed

    def g(pose: np.ndarray) -> float:
        frame = torch.as_tensor(pose @ offset, dtype=torch.float64)
        return float(likelihood(task, frame))

    return g


def _target_distance(scene: SceneSpec, pose: np.ndarray | None) -> float:
    if pose is None or scene.task.target is None:
        return math.nan
    return float(np.hypot(*(pose[:2, 3] - np.asarray(scene.task.target.xy))))


def _with_plan(record: TrialRecord, plan: PickPlacePlan) -> TrialRecord:
    def num(v: float | None) -> float:
        return math.nan if v is None else float(v)

    return replace(record, planned_likelihood=num(plan.placement_likelihood),
                   grasp_probability=num(plan.grasp_probability), max_violation=num(plan.max_violation),
                   iterations=plan.iterations)  # fmt: skip


def with_times(record: TrialRecord, times: dict[str, float]) -> TrialRecord:
    def t(name: str) -> float:
        return float(times[name]) if name in times else math.nan

    return replace(record, sdf_time_s=t("sdf"), init_time_s=t("init"), solve_time_s=t("solve"),
                   plan_time_s=t("plan"), motion_time_s=t("motion"), exec_time_s=t("exec"),
                   total_time_s=t("total"))  # fmt: skip


def wants_picture(cfg: Config, name: str) -> bool:
    """Whether ``pipeline.pictures`` asks for picture ``name``: ``all``, or ``final`` and it is ``final.png``."""
    return cfg.pipeline.pictures == "all" or (cfg.pipeline.pictures == "final" and name == "final.png")


def picture(world: World, cfg: Config, out_dir: Path | None, name: str, result: Trial, times: dict[str, float]) -> None:
    """Render ``name`` into ``out_dir`` when there is one and ``pipeline.pictures`` asks for it."""
    if out_dir is None or not wants_picture(cfg, name):
        return
    with timed(times, "render"):
        result.files.append(render_scene(world, cfg, out_dir / name))
