"""One trial (DESIGN §2): build the world → sense → plan → motion (OMPL) → execute (physics) → judge.

:func:`run_trial` returns the :class:`~jointpnp_cli.trial.record.TrialRecord` of ``trials.csv``; :func:`trial` also
keeps the plan, the motion and the outcome, and writes the trial's files when given a folder: ``plan.json``,
``outcome.json``, ``config.yaml`` and the pictures ``scene.png`` (before), ``grasp.png`` / ``place.png`` (the
robot at the planned grasp and placement) and ``final.png`` (after the release and settling).

A sequence task (``task.sequence``: several objects, placed in order on the same world) runs one *step* per
object: sense (the arm is stowed for the cameras) → plan with the :class:`~jointpnp_cli.mapping.scene_model.SceneModel`
kept since the first step (the placed objects' grids moved by their achieved motion, nothing rebuilt; on a stack
the last block is the support) → motion, ending back at home (``to_home``) → execute → judge. Each step's
sensing also checks the model against a rebuild from that fresh sensing around the object placed before
(:func:`agreement`); a final sensing checks the last one. The first failed step stops the sequence. Its files go to
``steps/<k>_<object>/``; the trial's ``outcome.json`` lists the ``steps`` and ``strip.png`` puts their final
pictures side by side (:mod:`jointpnp_cli.trial.sequence`).

When motion planning fails for the best plan, the method's next feasible solutions are tried, best first, up to
``pipeline.motion_retries`` plans in all (the paper's operator re-planned by hand). Every stage is timed.
``outcome.json`` and the console tables come from :mod:`jointpnp_cli.trial.report`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import torch

from jointpnp_cli.config.compose import to_yaml
from jointpnp_cli.config.device import torch_threads
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import execute
from jointpnp_cli.execution.outcome import Outcome, judge
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.geometry import Pose
from jointpnp_cli.mapping.scene_model import Agreement, SceneModel, Surroundings, agreement
from jointpnp_cli.motion.pick_place import MotionFailure, plan_pick_place
from jointpnp_cli.motion.trajectory import PickPlaceMotion
from jointpnp_cli.perception.sense import Observation, SensingError, sense
from jointpnp_cli.planning.costs import PlacementTask, likelihood
from jointpnp_cli.planning.plan import plan_observed
from jointpnp_cli.planning.plan_scene import placement_task
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.plan_only import write_plan
from jointpnp_cli.trial.record import TrialRecord
from jointpnp_cli.trial.report import write_outcome
from jointpnp_cli.trial.sequence import sequence_record, write_strip
from jointpnp_cli.viz.plan import render_plan
from jointpnp_cli.viz.scene import render_scene

PLAN_STAGES = ("sdf", "grasp_model", "init", "solve", "plan")


@dataclass
class Trial:
    """Everything one trial (or one step of a sequence) produced (``record`` is the CSV row). A sequence's trial
    has its ``steps``, each a :class:`Trial` of one object with the model ``check`` made after it; its plan,
    motion and outcome fields are the last step's."""

    record: TrialRecord
    plan: PickPlacePlan | None = None
    motion: PickPlaceMotion | None = None
    motion_failures: list[MotionFailure] = field(default_factory=list)
    execution: Execution | None = None
    outcome: Outcome | None = None
    files: list[Path] = field(default_factory=list)
    steps: list[Trial] = field(default_factory=list)
    check: Agreement | None = None
    pick: str = ""


def run_trial(
    scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None = None, suite: str = "", repeat: int = 0
) -> TrialRecord:
    """The ``trials.csv`` row of one trial (see :func:`trial`)."""
    return trial(scene, method, cfg, seed, out_dir, suite, repeat).record


@contextmanager
def timed(times: dict[str, float], name: str) -> Iterator[None]:
    start = time.perf_counter()
    try:
        yield
    finally:
        times[name] = times.get(name, 0.0) + time.perf_counter() - start


def trial(
    scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None = None, suite: str = "", repeat: int = 0
) -> Trial:
    """Plan ``scene`` with ``method`` and execute the plan in PyBullet; files go to ``out_dir`` when given."""
    times: dict[str, float] = {}
    start = time.perf_counter()
    base = TrialRecord(suite or scene.suite, scene.name, method, repeat, seed, "ok", n_clutter=_n_clutter(scene))
    result = Trial(base)
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "config.yaml").write_text(to_yaml(cfg))
    with timed(times, "world"):
        world = World.build(scene, cfg)
    picks = [o.name for o in scene.pick_objects]
    with world, torch_threads(cfg.planning.threads):
        _picture(world, cfg, out_dir, "scene.png", result, times)
        if len(picks) == 1:
            _run_stages(world, scene, picks[0], method, cfg, seed, out_dir, result, times)
        else:
            _run_sequence(world, scene, picks, method, cfg, seed, out_dir, result)
    times["total"] = time.perf_counter() - start
    if result.steps:  # the stages' times are the steps' sums already
        result.record = replace(result.record, total_time_s=times["total"])
    else:
        result.record = _with_times(result.record, times)
    if out_dir is not None:
        result.files.append(write_outcome(result, out_dir))
    return result


def _run_sequence(
    world: World, scene: SceneSpec, picks: list[str], method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial,
) -> None:  # fmt: skip
    """The steps of a sequence task, one per object of ``picks``, until one fails; fills ``result.steps``."""
    rng = np.random.default_rng(seed)
    model: SceneModel | None = None
    moved: tuple[str, float] | None = None  # the last placed object and its model update's seconds
    for k, name in enumerate(picks):
        step = Trial(replace(result.record, seed=seed + k), pick=name)
        result.steps.append(step)
        step_dir = None if out_dir is None else out_dir / "steps" / f"{k + 1}_{name}"
        times: dict[str, float] = {}
        obs = _sense(world, cfg, rng, name, step, times)
        if obs is None:
            break
        if model is None:
            model = SceneModel.from_observation(scene, obs, cfg)
        elif moved is not None:
            result.steps[-2].check = agreement(model, obs, moved[0], cfg, moved[1])
        around = model.surroundings(name)
        _plan_to_outcome(world, scene, obs, method, cfg, seed + k, step_dir, step, times, around)
        step.record = _with_times(step.record, times)
        if not step.record.place_success or step.execution is None:
            break
        before = step.execution.start_poses[name].matrix()
        moved = (name, model.move(name, world.object_pose(name).matrix() @ np.linalg.inv(before)))
        model.placed.append(name)
    if moved is not None and model is not None and moved[0] == picks[-1]:
        final = _sense(world, cfg, rng, picks[-1], None, {})
        if final is not None:
            result.steps[-1].check = agreement(model, final, moved[0], cfg, moved[1])
    last = result.steps[-1]
    result.plan, result.motion, result.motion_failures = last.plan, last.motion, last.motion_failures
    result.execution, result.outcome = last.execution, last.outcome
    result.record = sequence_record(result.record, [s.record for s in result.steps], len(picks))
    for s in result.steps:
        result.files += s.files
    if out_dir is not None:
        result.files.append(render_scene(world, cfg, out_dir / "final.png"))
        result.files += write_strip([s.files for s in result.steps], out_dir / "strip.png")


def _sense(
    world: World, cfg: Config, rng: np.random.Generator, pick: str, result: Trial | None, times: dict[str, float]
) -> Observation | None:
    """The cameras' observation with ``pick`` as the pick object, or None (``result``, if given, says why)."""
    try:
        with timed(times, "sense"):
            return sense(world, cfg, rng, pick=pick)
    except SensingError as exc:
        if result is not None:
            result.record = replace(result.record, status="plan_failed", failure_stage="sense", failure_reason=str(exc))
        return None


def _run_stages(
    world: World, scene: SceneSpec, pick: str, method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial, times: dict[str, float],
) -> None:  # fmt: skip
    """sense → plan → motion → execute → judge, filling ``result``; a stage that fails names itself and stops."""
    obs = _sense(world, cfg, np.random.default_rng(seed), pick, result, times)
    if obs is not None:
        _plan_to_outcome(world, scene, obs, method, cfg, seed, out_dir, result, times)


def _plan_to_outcome(
    world: World, scene: SceneSpec, obs: Observation, method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial, times: dict[str, float], around: Surroundings | None = None,
) -> None:  # fmt: skip
    """plan → motion (from where the arm is) → execute → judge, filling ``result``."""
    plan = plan_observed(scene, obs, method, cfg, seed, around=around)
    times |= {k: v for k, v in plan.times.items() if k in PLAN_STAGES}
    result.plan = plan
    result.record = _with_plan(result.record, plan)
    if out_dir is not None:
        result.files.append(write_plan(plan, out_dir))
    if not plan.feasible:
        result.record = replace(result.record, status="plan_failed", failure_stage="plan", failure_reason=plan.status)
        return
    stack = around.stack if around is not None else ()
    with timed(times, "motion"):
        chosen = _motion(world, scene, obs, plan, cfg, seed, result, stack, around is not None)
    if chosen is None:
        worst = result.motion_failures[0] if result.motion_failures else None
        reason = worst.reason if worst else "no_motion"
        result.record = replace(result.record, status="motion_failed", failure_stage="motion", failure_reason=reason)
        return
    if out_dir is not None:
        with timed(times, "render"):
            result.files += render_plan(world, chosen, cfg, out_dir)
    _execute(world, scene, obs, chosen, cfg, out_dir, result, times, around)


def _motion(
    world: World, scene: SceneSpec, obs: Observation, plan: PickPlacePlan, cfg: Config, seed: int, result: Trial,
    stack: tuple[str, ...] = (), sequence: bool = False,
) -> PickPlacePlan | None:  # fmt: skip
    """The first of the plan's candidates with a full motion from the arm's configuration (``result.motion``),
    or None. ``stack``: objects the placement rests on (the descent may touch them); in a ``sequence`` the motion
    ends back at home."""
    start, home = world.arm_q(), (cfg.robot.home if sequence else None)
    for k, candidate in enumerate(plan.candidates()[: max(cfg.pipeline.motion_retries, 1)]):
        result.record = replace(result.record, plans_tried=k + 1)
        motion = plan_pick_place(candidate, scene, obs, start, cfg, seed + k, stack, home)
        if isinstance(motion, PickPlaceMotion):
            result.motion = motion
            return candidate
        result.motion_failures.append(motion)
    return None


def _execute(
    world: World, scene: SceneSpec, obs: Observation, plan: PickPlacePlan, cfg: Config, out_dir: Path | None,
    result: Trial, times: dict[str, float], around: Surroundings | None = None,
) -> None:  # fmt: skip
    """Run the motion in physics and judge it (on a stack: resting on the support, in the planned orientation)."""
    assert result.motion is not None
    before = world.object_poses()
    with timed(times, "exec"):
        try:
            result.execution = execute(world, result.motion, cfg, obs.pick)
        except Exception as exc:  # a crashed simulation is a failed trial, not a crashed benchmark
            result.record = replace(result.record, status="exec_failed", failure_stage="execute",
                                    failure_reason=f"{type(exc).__name__}: {exc}")  # fmt: skip
            return
    task = placement_task(scene, [float(d) for d in obs.object_frame.dims], around)
    support = around.support.name if around is not None and around.support is not None else ""
    upright = planned_body_pose(plan, before[obs.pick]) if task.kind == "stack" else None
    g = achieved_likelihood(task, obs, before)
    outcome = judge(world, scene, obs.pick, before, result.execution, cfg, g, support=support or None, upright=upright)
    result.outcome = outcome
    _picture(world, cfg, out_dir, "final.png", result, times)
    result.record = replace(
        result.record,
        grasp_success=outcome.grasp_success,
        place_success=outcome.place_success,
        steps_grasped=int(outcome.grasp_success),
        steps_placed=int(outcome.place_success),
        placement_likelihood=outcome.placement_likelihood,
        failure_stage=outcome.failure_stage,
        failure_reason=outcome.failure_reason,
        knocked_over=len(outcome.knocked_over),
        target_distance_m=_target_distance(scene, outcome.object_pose),
    )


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


def _n_clutter(scene: SceneSpec) -> int:
    return sum(1 for o in scene.objects if o.role != "pick")


def _with_plan(record: TrialRecord, plan: PickPlacePlan) -> TrialRecord:
    def num(v: float | None) -> float:
        return math.nan if v is None else float(v)

    return replace(record, planned_likelihood=num(plan.placement_likelihood),
                   grasp_probability=num(plan.grasp_probability), max_violation=num(plan.max_violation),
                   iterations=plan.iterations)  # fmt: skip


def _with_times(record: TrialRecord, times: dict[str, float]) -> TrialRecord:
    def t(name: str) -> float:
        return float(times[name]) if name in times else math.nan

    return replace(record, sdf_time_s=t("sdf"), init_time_s=t("init"), solve_time_s=t("solve"),
                   plan_time_s=t("plan"), motion_time_s=t("motion"), exec_time_s=t("exec"),
                   total_time_s=t("total"))  # fmt: skip


def _picture(
    world: World, cfg: Config, out_dir: Path | None, name: str, result: Trial, times: dict[str, float]
) -> None:
    if out_dir is None:
        return
    with timed(times, "render"):
        result.files.append(render_scene(world, cfg, out_dir / name))
