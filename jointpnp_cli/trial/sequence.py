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

from jointpnp_cli.trial.record import TrialRecord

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
        status=last.status if failed >= 0 else "ok",
        failure_stage=last.failure_stage if failed >= 0 else "",
        failure_reason=last.failure_reason if failed >= 0 else "",
        grasp_success=grasped == length,
        place_success=placed == length,
        placement_likelihood=sum(s.placement_likelihood if s.place_success else 0.0 for s in steps) / length,
        planned_likelihood=_mean(s.planned_likelihood for s in steps),
        grasp_probability=_mean(s.grasp_probability for s in steps),
        max_violation=max((s.max_violation for s in steps if not math.isnan(s.max_violation)), default=math.nan),
        steps=length,
        steps_grasped=grasped,
        steps_placed=placed,
        failed_step=failed,
    )
    sums: dict[str, Any] = {name: sum(getattr(s, name) for s in steps) for name in SUMMED}
    sums |= {name: _total(getattr(s, name) for s in steps) for name in TIMES}
    return replace(out, **sums)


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
