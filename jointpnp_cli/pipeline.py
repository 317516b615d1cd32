"""One trial (DESIGN §2): build the world → sense → plan → motion (OMPL) → execute (physics) → judge.

:func:`run_trial` returns the :class:`~jointpnp_cli.records.TrialRecord` of ``trials.csv``; :func:`trial` also
keeps the plan, the motion and the outcome, and writes the trial's files when given a folder: ``plan.json``,
``outcome.json``, ``config.yaml`` and the pictures ``scene.png`` (before), ``grasp.png`` / ``place.png`` (the
robot at the planned grasp and placement) and ``final.png`` (after the release and settling).

When motion planning fails for the best plan, the method's next feasible solutions are tried, best first, up to
``pipeline.motion_retries`` plans in all (the paper's operator re-planned by hand). Every stage is timed.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from jointpnp_cli.config import Config, to_yaml
from jointpnp_cli.geometry import Pose
from jointpnp_cli.motion import MotionFailure, plan_pick_place
from jointpnp_cli.perception import Observation, SensingError, sense
from jointpnp_cli.planning.costs import from_scene, likelihood
from jointpnp_cli.planning.plan import PickPlacePlan, plan_observed, render_plan, torch_threads, write_plan
from jointpnp_cli.records import TrialRecord
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.execute import execute
from jointpnp_cli.sim.execution_record import Execution
from jointpnp_cli.sim.outcome import Outcome, judge
from jointpnp_cli.sim.trajectory import PickPlaceMotion
from jointpnp_cli.sim.world import World
from jointpnp_cli.viz import render_scene

PLAN_STAGES = ("sdf", "grasp_model", "init", "solve", "plan")


@dataclass
class Trial:
    """Everything one trial produced (``record`` is the CSV row)."""

    record: TrialRecord
    plan: PickPlacePlan | None = None
    motion: PickPlaceMotion | None = None
    motion_failures: list[MotionFailure] = field(default_factory=list)
    execution: Execution | None = None
    outcome: Outcome | None = None
    files: list[Path] = field(default_factory=list)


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
    with world, torch_threads(cfg.planning.threads):
        _picture(world, cfg, out_dir, "scene.png", result, times)
        _run_stages(world, scene, method, cfg, seed, out_dir, result, times)
    times["total"] = time.perf_counter() - start
    result.record = _with_times(result.record, times)
    if out_dir is not None:
        result.files.append(write_outcome(result, out_dir))
    return result


def _run_stages(
    world: World, scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None, result: Trial,
    times: dict[str, float],
) -> None:  # fmt: skip
    """sense → plan → motion → execute → judge, filling ``result``; a stage that fails names itself and stops."""
    try:
        with timed(times, "sense"):
            obs = sense(world, cfg, np.random.default_rng(seed))
    except SensingError as exc:
        result.record = replace(result.record, status="plan_failed", failure_stage="sense", failure_reason=str(exc))
        return
    plan = plan_observed(scene, obs, method, cfg, seed)
    times |= {k: v for k, v in plan.times.items() if k in PLAN_STAGES}
    result.plan = plan
    result.record = _with_plan(result.record, plan)
    if out_dir is not None:
        result.files.append(write_plan(plan, out_dir))
    if not plan.feasible:
        result.record = replace(result.record, status="plan_failed", failure_stage="plan", failure_reason=plan.status)
        return
    with timed(times, "motion"):
        chosen = _motion(world, scene, obs, plan, cfg, seed, result)
    if chosen is None:
        worst = result.motion_failures[0] if result.motion_failures else None
        reason = worst.reason if worst else "no_motion"
        result.record = replace(result.record, status="motion_failed", failure_stage="motion", failure_reason=reason)
        return
    if out_dir is not None:
        with timed(times, "render"):
            result.files += render_plan(world, chosen, cfg, out_dir)
    _execute(world, scene, obs, chosen, cfg, out_dir, result, times)


def _motion(
    world: World, scene: SceneSpec, obs: Observation, plan: PickPlacePlan, cfg: Config, seed: int, result: Trial
) -> PickPlacePlan | None:
    """The first of the plan's candidates with a full motion (``result.motion``), or None."""
    home = np.asarray(cfg.robot.home, dtype=np.float64)
    for k, candidate in enumerate(plan.candidates()[: max(cfg.pipeline.motion_retries, 1)]):
        result.record = replace(result.record, plans_tried=k + 1)
        motion = plan_pick_place(candidate, scene, obs, home, cfg, seed + k)
        if isinstance(motion, PickPlaceMotion):
            result.motion = motion
            return candidate
        result.motion_failures.append(motion)
    return None


def _execute(
    world: World, scene: SceneSpec, obs: Observation, plan: PickPlacePlan, cfg: Config, out_dir: Path | None,
    result: Trial, times: dict[str, float],
) -> None:  # fmt: skip
    """Run the motion in physics and judge it."""
    assert result.motion is not None
    before = world.object_poses()
    with timed(times, "exec"):
        try:
            result.execution = execute(world, result.motion, cfg, obs.pick)
        except Exception as exc:  # a crashed simulation is a failed trial, not a crashed benchmark
            result.record = replace(result.record, status="exec_failed", failure_stage="execute",
                                    failure_reason=f"{type(exc).__name__}: {exc}")  # fmt: skip
            return
    outcome = judge(world, scene, obs.pick, before, result.execution, cfg, achieved_likelihood(scene, obs, before))
    result.outcome = outcome
    _picture(world, cfg, out_dir, "final.png", result, times)
    result.record = replace(
        result.record,
        grasp_success=outcome.grasp_success,
        place_success=outcome.place_success,
        placement_likelihood=outcome.placement_likelihood,
        failure_stage=outcome.failure_stage,
        failure_reason=outcome.failure_reason,
        knocked_over=len(outcome.knocked_over),
        target_distance_m=_target_distance(scene, outcome.object_pose),
    )


def achieved_likelihood(scene: SceneSpec, obs: Observation, before: dict[str, Pose]) -> Callable[[np.ndarray], float]:
    """``G(pose)`` of an achieved object pose (the true body pose, 4×4): the sensed object frame is carried by the
    body's motion since sensing, so the achieved pose is measured in the planner's own frame convention."""
    task = from_scene(scene, [float(d) for d in obs.object_frame.dims])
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


# ----------------------------------------------------------------------------- outcome.json


def outcome_json(result: Trial) -> dict[str, Any]:
    """The trial as JSON: the record's fields, the outcome, motion-planning tries, per-stage times."""
    rec = result.record.to_row()
    out: dict[str, Any] = {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in rec.items()}
    if result.outcome is not None:
        out["outcome"] = result.outcome.to_json()
    if result.execution is not None:
        out["execution"] = result.execution.to_json()
    if result.motion is not None:
        out["motion_times_s"] = result.motion.times
    out["motion_failures"] = [
        {"stage": f.stage, "reason": f.reason, "detail": f.detail} for f in result.motion_failures
    ]
    return out


def write_outcome(result: Trial, out_dir: Path) -> Path:
    path = out_dir / "outcome.json"
    path.write_text(json.dumps(outcome_json(result), indent=2) + "\n")
    return path


# ----------------------------------------------------------------------------- console


def print_outcome(result: Trial, console: Any) -> None:
    """The trial's outcome: status, grasp and place success, likelihood, failure, motion tries, times per stage."""
    from rich.table import Table

    rec = result.record

    def yes(flag: bool) -> str:
        return "[green]yes[/]" if flag else "[red]no[/]"

    table = Table("", "value", title=f"outcome {rec.scene} ({rec.method})", show_header=False)
    colour = "green" if rec.status == "ok" and rec.place_success else "red"
    table.add_row("status", f"[{colour}]{rec.status}[/]")
    table.add_row("grasp success", yes(rec.grasp_success))
    table.add_row("place success", yes(rec.place_success))
    table.add_row("placement likelihood (achieved / planned)", f"{rec.placement_likelihood:.3f} / "
                  f"{rec.planned_likelihood:.3f}")  # fmt: skip
    if not math.isnan(rec.target_distance_m):
        table.add_row("distance to target", f"{rec.target_distance_m:.3f} m")
    if rec.failure_reason:
        table.add_row("failure", f"{rec.failure_stage}: {rec.failure_reason}")
    if result.outcome is not None and result.outcome.knocked_over:
        table.add_row("knocked over", ", ".join(result.outcome.knocked_over))
    tries = ", ".join(f"{f.stage}: {f.reason}" for f in result.motion_failures)
    table.add_row("plans tried for motion", f"{rec.plans_tried}" + (f" ({tries})" if tries else ""))
    if result.motion is not None:
        table.add_row("motion (s)", ", ".join(f"{k} {v:.2f}" for k, v in result.motion.times.items()))
    stages = {"plan": rec.plan_time_s, "motion": rec.motion_time_s, "execute": rec.exec_time_s,
              "total": rec.total_time_s}  # fmt: skip
    table.add_row("times (s)", ", ".join(f"{k} {v:.2f}" for k, v in stages.items() if not math.isnan(v)))
    console.print(table)
