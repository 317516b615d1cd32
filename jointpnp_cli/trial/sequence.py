"""A sequence task's summary: one ``trials.csv`` row from its steps' rows, and the strip of their pictures.

:func:`sequence_record` folds the steps (each a :class:`~jointpnp_cli.trial.record.TrialRecord` of one object) into
the trial's row: success of the whole sequence (every step grasped / placed), per-step counts, the failed step
and its status, stage and reason, likelihoods averaged over the sequence's length (a step not reached counts 0
for the achieved one), times and counts summed. :func:`write_strip` puts each step's final picture side by side.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.scene_model import SceneModel, agreement
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.record import FailureStage, Trial, TrialRecord, TrialStatus
from jointpnp_cli.trial.stages import plan_to_outcome, sense_step, with_times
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
        obs = sense_step(world, cfg, rng, name, step, times)
        if obs is None:
            break
        if model is None:
            model = SceneModel.from_observation(scene, obs, cfg)
        elif moved is not None:
            result.steps[-2].check = agreement(model, obs, moved[0], cfg, moved[1])
        around = model.surroundings(name)
        plan_to_outcome(world, scene, obs, method, cfg, seed + k, step_dir, step, times, around)
        step.record = with_times(step.record, times)
        if not step.record.place_success or step.execution is None:
            break
        before = step.execution.start_poses[name].matrix()
        moved = (name, model.move(name, world.object_pose(name).matrix() @ np.linalg.inv(before)))
        model.placed.append(name)
    if moved is not None and model is not None and moved[0] == picks[-1]:
        final = sense_step(world, cfg, rng, picks[-1], None, {})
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
