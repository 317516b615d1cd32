"""Faults inside a trial, turned into its record (a row of ``trials.csv``) instead of a crash.

* :func:`failed`: an unexpected exception (OMPL, PyBullet, torch, a bug) → status ``error``, reason ``exception``,
  the stage where it was raised (:func:`stage_of`), the traceback in ``<out_dir>/error.txt``.
* :func:`mark_explosion`: physics that blew up (an object faster than ``execution.explosion_speed``, or a
  non-finite speed or pose) → status ``exec_failed``, reason ``exploded``, the phase where it first showed.
"""

from __future__ import annotations

import math
import traceback
from collections.abc import Iterable, Mapping
from dataclasses import replace
from pathlib import Path

import numpy as np

from jointpnp_cli.execution.record import Execution
from jointpnp_cli.geometry import Pose
from jointpnp_cli.trial.record import FailureStage, Trial, TrialStatus

ERROR_FILE = "error.txt"
EXCEPTION = "exception"
EXPLODED = "exploded"

# The deepest frame of the traceback inside one of these packages names the stage (sim/, scene/, robot/ and
# geometry serve every stage, so they name none).
STAGE_OF_PACKAGE = {
    "jointpnp_cli.perception": FailureStage.SENSE,
    "jointpnp_cli.mapping": FailureStage.PLAN,
    "jointpnp_cli.grasp": FailureStage.PLAN,
    "jointpnp_cli.planning": FailureStage.PLAN,
    "jointpnp_cli.motion": FailureStage.MOTION,
    "jointpnp_cli.execution": FailureStage.EXECUTE,
}


def stage_of(exc: BaseException, result: Trial) -> FailureStage:
    """Where ``exc`` was raised: the stage package of its deepest frame; else ``plan`` before a plan exists and
    ``execute`` after."""
    stage = None
    for frame, _ in traceback.walk_tb(exc.__traceback__):
        module = str(frame.f_globals.get("__name__", ""))
        stage = next((s for pkg, s in STAGE_OF_PACKAGE.items() if module.startswith(pkg + ".")), stage)
    if stage is not None:
        return stage
    current = result.steps[-1] if result.steps else result
    return FailureStage.PLAN if current.plan is None else FailureStage.EXECUTE


def failed(result: Trial, exc: BaseException, out_dir: Path | None, steps: int = 1) -> None:
    """Make ``result`` the ``error`` record of a trial that raised ``exc`` (``steps``: objects of its task)."""
    rec = replace(result.record, status=TrialStatus.ERROR, failure_stage=stage_of(exc, result),
                  failure_reason=EXCEPTION, grasp_success=False, place_success=False, placement_likelihood=0.0,
                  steps=steps)  # fmt: skip
    if result.steps:  # a sequence: the step that raised is the failed one, the ones before it count
        done = [s.record for s in result.steps[:-1]]
        rec = replace(rec, failed_step=len(result.steps) - 1, steps_grasped=sum(r.steps_grasped for r in done),
                      steps_placed=sum(r.steps_placed for r in done))  # fmt: skip
    result.record = rec
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        path = out_dir / ERROR_FILE
        path.write_text("".join(traceback.format_exception(exc)), encoding="utf-8")
        result.files.append(path)


def explosion(execution: Execution | None) -> str | None:
    """The first phase of ``execution`` whose physics blew up (see the module docstring), or None."""
    if execution is None:
        return None
    for phase in execution.phases:
        if not math.isfinite(phase.peak_speed) or phase.peak_speed > execution.explosion_speed:
            return phase.name
        if not _finite(phase.poses.values()):
            return phase.name
    if not _finite(execution.final_poses.values()):
        return execution.phases[-1].name if execution.phases else "settle"
    return None


def _finite(poses: Iterable[Pose]) -> bool:
    return all(np.isfinite(p.position).all() and np.isfinite(p.quat).all() for p in poses)


def phase_stage(phase: str) -> FailureStage:
    """The :class:`FailureStage` of an execution phase."""
    values: Mapping[str, FailureStage] = {s.value: s for s in FailureStage}
    return values.get(phase, FailureStage.EXECUTE)


def mark_explosion(result: Trial) -> None:
    """Make ``result`` an ``exploded`` record when the physics of its execution (or of a step's) blew up."""
    runs = result.steps or [result]
    for k, run in enumerate(runs):
        phase = explosion(run.execution)
        if phase is None:
            continue
        rec = replace(result.record, status=TrialStatus.EXEC_FAILED, failure_stage=phase_stage(phase),
                      failure_reason=EXPLODED, grasp_success=False, place_success=False,
                      placement_likelihood=0.0)  # fmt: skip
        if result.steps:
            done = [s.record for s in runs[:k]]
            rec = replace(rec, failed_step=k, steps_grasped=sum(r.steps_grasped for r in done),
                          steps_placed=sum(r.steps_placed for r in done))  # fmt: skip
        else:
            rec = replace(rec, steps_grasped=0, steps_placed=0)
        result.record = rec
        return
