"""A sequence task's summary: one ``trials.csv`` row from its steps' rows, and the strip of their pictures.

:func:`sequence_record` folds the steps (each a :class:`~jointpnp_cli.trial.record.TrialRecord` of one object) into
the trial's row: success of the whole sequence (every step grasped / placed), per-step counts, the failed step
and its status, stage and reason, likelihoods averaged over the sequence's length (a step not reached counts 0
for the achieved one), times and counts summed. :func:`write_strip` puts each step's final picture side by side.

:func:`run_sequence` runs the steps. The planner gets a :class:`~jointpnp_cli.planning.request.PlanRequest` and
the step's sensing; the kept :class:`~jointpnp_cli.mapping.scene_model.SceneModel` is built from the first sensing
and follows each placed object by *sensing*: at the next sensing its kept cloud, carried by the step's planned
motion, is registered to its fresh cloud (ICP, :mod:`jointpnp_cli.mapping.tracking`) and its grid moved by the
registered motion. The true body motion only scores that registration in the step's ``sdf_check``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.scene_model import Agreement, SceneModel, agreement
from jointpnp_cli.mapping.scene_sdf import TablePlane
from jointpnp_cli.mapping.tracking import registration_error
from jointpnp_cli.perception.sense import Observation
from jointpnp_cli.perception.support import table_under
from jointpnp_cli.planning.plan_scene import scene_model
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.record import FailureStage, Trial, TrialRecord, TrialStatus
from jointpnp_cli.trial.stages import plan_to_outcome, sense_step, wants_picture, with_times
from jointpnp_cli.viz.scene import render_scene

SUMMED = ("iterations", "knocked_over", "plans_tried")
TIMES = ("sdf_time_s", "init_time_s", "solve_time_s", "plan_time_s", "motion_time_s", "exec_time_s")


def sequence_record(base: TrialRecord, steps: Sequence[TrialRecord], length: int) -> TrialRecord:
    """The row of a sequence of ``length`` objects from the rows of the ``steps`` run (in order; the run stops at
    the first failed step); ``base`` gives the identity (suite, scene, method, repeat, seed)."""
    if not steps:
        raise ValueError("a sequence needs at least one step")
    failed = next((k for k, s in enumerate(steps) if not s.place_success), -1)
    last = steps[failed]
    grasped, placed = sum(s.steps_grasped for s in steps), sum(s.steps_placed for s in steps)
    out = replace(
        base,
        status=last.status if failed >= 0 else TrialStatus.OK,
        failure_stage=last.failure_stage if failed >= 0 else FailureStage.NONE,
        failure_reason=last.failure_reason if failed >= 0 else "",
        grasp_success=grasped == length,
        place_success=placed == length,
        placement_likelihood=sum(s.placement_likelihood if s.place_success else 0.0 for s in steps) / length,
        planned_likelihood=_mean(s.planned_likelihood for s in steps),
        grasp_probability=_mean(s.grasp_probability for s in steps),
        max_violation=_max(s.max_violation for s in steps),
        release_peak_speed_m_s=_max(s.release_peak_speed_m_s for s in steps),
        release_shift_m=_max(s.release_shift_m for s in steps),
        in_hand_shift_m=_max(s.in_hand_shift_m for s in steps),
        in_hand_turn_deg=_max(s.in_hand_turn_deg for s in steps),
        steps=length,
        steps_grasped=grasped,
        steps_placed=placed,
        failed_step=failed,
    )
    sums: dict[str, Any] = {name: sum(getattr(s, name) for s in steps) for name in SUMMED}
    sums |= {name: _total(getattr(s, name) for s in steps) for name in TIMES}
    return replace(out, **sums)


def _max(values: Iterable[float]) -> float:
    """The largest of the values that are not NaN (NaN when none is)."""
    return max((v for v in values if not math.isnan(v)), default=math.nan)


def _mean(values: Iterable[float]) -> float:
    vals = [float(v) for v in values if not math.isnan(v)]
    return float(np.mean(vals)) if vals else math.nan


def _total(values: Iterable[float]) -> float:
    vals = [float(v) for v in values if not math.isnan(v)]
    return float(sum(vals)) if vals else math.nan


def write_strip(step_files: Sequence[Sequence[Path]], out: Path, name: str = "final.png") -> list[Path]:
    """``out``: the steps' ``name`` pictures side by side, in step order (nothing when no step has one)."""
    from PIL import Image

    paths = [next((p for p in files if p.name == name), None) for files in step_files]
    images = [Image.open(p).convert("RGB") for p in paths if p is not None]
    if not images:
        return []
    height = min(im.height for im in images)
    scaled = [im.resize((round(im.width * height / im.height), height)) for im in images]
    strip = Image.new("RGB", (sum(im.width for im in scaled), height), "white")
    x = 0
    for im in scaled:
        strip.paste(im, (x, 0))
        x += im.width
    strip.save(out)
    return [out]


def run_sequence(
    world: World, scene: SceneSpec, picks: list[str], method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial, request: PlanRequest | None = None,
) -> None:  # fmt: skip
    """The steps of a sequence task, one per object of ``picks``, until one fails; fills ``result.steps``. The
    planner sees ``request`` (default: :meth:`PlanRequest.from_scene` of ``scene``) and the sensed clouds; the
    kept :class:`SceneModel` follows each placed object by registering it to the next sensing (:func:`_track`)."""
    request = request or PlanRequest.from_scene(scene, picks[0])
    rng = np.random.default_rng(seed)
    model: SceneModel | None = None
    moved: _Moved | None = None  # the last placed object, awaiting its registration to the next sensing
    for k, name in enumerate(picks):
        step = Trial(replace(result.record, seed=seed + k), pick=name)
        result.steps.append(step)
        step_dir = None if out_dir is None else out_dir / "steps" / f"{k + 1}_{name}"
        times: dict[str, float] = {}
        obs = sense_step(world, cfg, rng, name, step, times)
        if obs is None:
            break
        if model is None:
            model = scene_model(request, obs, cfg)
        elif moved is not None:
            result.steps[-2].check = _track(world, model, obs, moved, cfg)
        around = model.surroundings(name, TablePlane.from_spec(table_under(obs.Z_O, request.tables)))
        plan_to_outcome(world, scene, obs, method, cfg, seed + k, step_dir, step, times, around,
                        request=request.for_pick(name), placed=tuple(model.placed))  # fmt: skip
        step.record = with_times(step.record, times)
        if not step.record.place_success or step.execution is None or step.plan is None:
            break
        moved = _Moved.of(name, step, model)
        model.placed.append(name)
    if moved is not None and model is not None and moved.name == picks[-1]:
        final = sense_step(world, cfg, rng, picks[-1], None, {})
        if final is not None:
            result.steps[-1].check = _track(world, model, final, moved, cfg)
    _summarise(world, picks, cfg, out_dir, result)


@dataclass(frozen=True)
class _Moved:
    """A placed object awaiting registration: its ``name``, the step's ``planned`` world motion of its sensed
    frame (the tracker's initial guess), its model ``pose_before`` the step and — for the report only, never
    given to the model — its true body pose at the step's start (``body_before``)."""

    name: str
    planned: np.ndarray
    pose_before: np.ndarray
    body_before: np.ndarray

    @staticmethod
    def of(name: str, step: Trial, model: SceneModel) -> _Moved:
        assert step.plan is not None and step.execution is not None
        plan = step.plan
        assert plan.object_place is not None and plan.object_pick is not None
        again = [c.replaced_place for c in step.in_hand if c.replaced_place]  # placements planned again in the hand
        place = np.reshape(again[-1], (4, 4)) if again else plan.object_place
        planned = place @ np.linalg.inv(plan.object_pick)
        return _Moved(name, planned, model.pose(name), step.execution.start_poses[name].matrix())


def _track(world: World, model: SceneModel, obs: Observation, moved: _Moved, cfg: Config) -> Agreement:
    """Register ``moved``'s grid to its cloud in ``obs`` (the model moves by the registered motion), then score
    it: against the true body motion (reported only) and against a rebuild from ``obs`` (:func:`agreement`)."""
    reg = model.track(moved.name, moved.planned, obs.objects[moved.name])
    true_motion = world.object_pose(moved.name).matrix() @ np.linalg.inv(moved.body_before)
    reg = reg.scored(registration_error(model.clouds[moved.name], model.pose(moved.name),
                                        true_motion @ moved.pose_before))  # fmt: skip
    return agreement(model, obs, moved.name, cfg, reg.time_s, reg)


def _summarise(world: World, picks: list[str], cfg: Config, out_dir: Path | None, result: Trial) -> None:
    """The sequence's trial from its steps: the last step's plan, motion and outcome, the row, the files."""
    last = result.steps[-1]
    result.plan, result.motion, result.motion_failures = last.plan, last.motion, last.motion_failures
    result.execution, result.outcome = last.execution, last.outcome
    result.record = sequence_record(result.record, [s.record for s in result.steps], len(picks))
    for s in result.steps:
        result.files += s.files
    if out_dir is not None and wants_picture(cfg, "final.png"):
        result.files.append(render_scene(world, cfg, out_dir / "final.png"))
        result.files += write_strip([s.files for s in result.steps], out_dir / "strip.png")
