"""What a trial leaves for people: its ``outcome.json`` (the record, the outcome, execution phases, motion tries and,
for a sequence, its ``steps``) and the console tables of ``pnp plan``."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.trial.record import TrialStatus

if TYPE_CHECKING:
    from jointpnp_cli.trial.in_hand import InHandCheck
    from jointpnp_cli.trial.record import Trial


# ----------------------------------------------------------------------------- outcome.json


def outcome_json(result: Trial) -> dict[str, Any]:
    """The trial as JSON: the record's fields, the outcome, motion-planning tries, per-stage times; a sequence's
    trial also its ``steps`` (each the same, with ``step``, ``object`` and the model's ``sdf_check``; the
    record's step count is then ``n_steps``)."""
    rec = result.record.to_row()
    out: dict[str, Any] = {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in rec.items()}
    if result.outcome is not None:
        out["outcome"] = result.outcome.to_json()
    if result.execution is not None:
        out["execution"] = result.execution.to_json()
    if result.motion is not None:
        out["motion_times_s"] = result.motion.times
    out["in_hand_checks"] = [check.to_json() for check in result.in_hand]
    out["motion_failures"] = [
        {"stage": f.stage, "reason": f.reason, "detail": f.detail} for f in result.motion_failures
    ]
    if result.steps:  # the record's step count is ``n_steps`` here: ``steps`` lists them
        out["n_steps"] = out.pop("steps")
        out["steps"] = [_step_json(k, s) for k, s in enumerate(result.steps)]
    return out


def _step_json(k: int, step: Trial) -> dict[str, Any]:
    check = None if step.check is None else step.check.to_json()
    return {"step": k, "object": step.pick} | outcome_json(step) | {"sdf_check": check}


def write_outcome(result: Trial, out_dir: Path) -> Path:
    path = out_dir / "outcome.json"
    path.write_text(json.dumps(outcome_json(result), indent=2) + "\n")
    return path


# ----------------------------------------------------------------------------- console


def print_outcome(result: Trial, console: Any) -> None:
    """The trial's outcome: status, grasp and place success, likelihood, failure, motion tries, times per stage;
    for a sequence first a table of its steps."""
    from rich.table import Table

    rec = result.record
    if result.steps:
        print_steps(result, console)
    table = Table("", "value", title=f"outcome {rec.scene} ({rec.method})", show_header=False)
    colour = "green" if rec.status == TrialStatus.OK and rec.place_success else "red"
    table.add_row("status", f"[{colour}]{rec.status}[/]")
    if result.steps:
        table.add_row("steps grasped / placed", f"{rec.steps_grasped} / {rec.steps_placed} of {rec.steps}")
    table.add_row("grasp success", _yes(rec.grasp_success))
    table.add_row("place success", _yes(rec.place_success))
    table.add_row("placement likelihood (achieved / planned)", f"{rec.placement_likelihood:.3f} / "
                  f"{rec.planned_likelihood:.3f}")  # fmt: skip
    if not math.isnan(rec.target_distance_m):
        table.add_row("distance to target", f"{rec.target_distance_m:.3f} m")
    if rec.failure_reason:
        where = f"step {rec.failed_step + 1}, " if result.steps else ""
        table.add_row("failure", f"{where}{rec.failure_stage}: {rec.failure_reason}")
    if result.outcome is not None and result.outcome.knocked_over:
        table.add_row("knocked over", ", ".join(result.outcome.knocked_over))
    if not result.steps:
        tries = ", ".join(f"{f.stage}: {f.reason}" for f in result.motion_failures)
        table.add_row("plans tried for motion", f"{rec.plans_tried}" + (f" ({tries})" if tries else ""))
    if result.motion is not None and not result.steps:
        table.add_row("motion (s)", ", ".join(f"{k} {v:.2f}" for k, v in result.motion.times.items()))
    if not result.steps:
        for k, check in enumerate(result.in_hand):
            table.add_row("in-hand check" + (f" {k + 1}" if len(result.in_hand) > 1 else ""), in_hand_line(check))
    stages = {"plan": rec.plan_time_s, "motion": rec.motion_time_s, "execute": rec.exec_time_s,
              "total": rec.total_time_s}  # fmt: skip
    table.add_row("times (s)", ", ".join(f"{k} {v:.2f}" for k, v in stages.items() if not math.isnan(v)))
    console.print(table)


def in_hand_line(check: InHandCheck) -> str:
    """The in-hand check in words: what the release would have missed by, and what was done."""
    seen = f"{check.n_points} points, fitness {check.fitness:.2f}"
    if math.isnan(check.landing_deg):
        return f"{check.reason} ({seen}): the planned release"
    miss = f"would land {check.landing_deg:.1f}° / {check.landing_m * 1e3:.0f} mm off"
    moved = f", landing {check.shift_m * 1e3:.0f} mm nearer the base" if check.shift_m > 0 else ""
    again = " to a placement planned again for the grasp as sensed" if check.replaced_place else ""
    done = f"release re-planned{again}{moved}" if check.adjusted else f"{check.reason}, the planned release"
    return f"{miss}: {done} ({seen})"


def print_steps(result: Trial, console: Any) -> None:
    """One row per step of a sequence: object, grasp, place, G, failure, plans tried, times, model check."""
    from rich.table import Table

    table = Table("step", "object", "grasp", "place", "G", "failure", "plans", "plan s", "exec s",
                  "SDF check p95 / max (mm)", title=f"steps of {result.record.scene}")  # fmt: skip
    for k, s in enumerate(result.steps):
        r, c = s.record, s.check
        check = "-" if c is None else f"{c.p95_m * 1e3:.1f} / {c.max_m * 1e3:.1f}"
        table.add_row(str(k + 1), s.pick, _yes(r.grasp_success), _yes(r.place_success),
                      f"{r.placement_likelihood:.3f}", f"{r.failure_stage}: {r.failure_reason}" if r.failure_reason
                      else "", str(r.plans_tried), f"{r.plan_time_s:.1f}", f"{r.exec_time_s:.1f}", check)  # fmt: skip
    console.print(table)


def _yes(flag: bool) -> str:
    return "[green]yes[/]" if flag else "[red]no[/]"


def print_summary(plan: PickPlacePlan, console: Any) -> None:
    """A short table: status, F, G, H, violations, iterations, times per stage."""
    from rich.table import Table

    def num(v: float | None, fmt: str = ".3f") -> str:
        return "-" if v is None else format(v, fmt)

    table = Table("", "value", title=f"plan {plan.scene} ({plan.method})", show_header=False)
    colour = "green" if plan.feasible else "red"
    table.add_row("status", f"[{colour}]{plan.status}[/]" + (f" — {plan.reason}" if plan.reason else ""))
    table.add_row("grasp probability F", num(plan.grasp_probability))
    table.add_row("placement likelihood G", num(plan.placement_likelihood))
    table.add_row("task cost H", num(plan.task_cost, ".4g"))
    table.add_row("max violation", num(plan.max_violation, ".2e"))
    worst = {k: v for k, v in plan.violations.items() if v > 0}
    table.add_row("violations", ", ".join(f"{k} {v:.1e}" for k, v in worst.items()) or "none")
    table.add_row("costs", ", ".join(f"{k} {v:.3f}" for k, v in plan.costs.items()) or "-")
    table.add_row("inits / outer iterations", f"{plan.n_inits} / {plan.iterations}")
    table.add_row("times (s)", ", ".join(f"{k} {v:.2f}" for k, v in plan.times.items()))
    console.print(table)
