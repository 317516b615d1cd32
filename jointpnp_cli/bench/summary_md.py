"""``summary.md``: the report's tables in Markdown, ours beside the paper's (:mod:`jointpnp_cli.bench.paper`), and
for a suite of sequence tasks its steps: how far each method's sequences got and why they stopped."""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path
from typing import Any

from jointpnp_cli.bench.aggregate import (
    QUIET_RELEASE_M_S,
    RELEASE_FAILURES,
    MethodSummary,
    PairedRow,
    ReleaseSummary,
    StepSummary,
    failure_examples,
    ordered,
    release_summaries,
    sequence_suites,
)
from jointpnp_cli.bench.paper import PAPER, PaperMethod, PaperSuite
from jointpnp_cli.bench.registration import ErrorSpread, RegistrationSummary, registration_summaries
from jointpnp_cli.bench.stats import Spread, wilson_interval
from jointpnp_cli.bench.trials_csv import TrialTable
from jointpnp_cli.trial.record import TrialRecord

NO = "—"


def table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return lines + ["| " + " | ".join(r) + " |" for r in rows]


def pct(x: float) -> str:
    return NO if math.isnan(x) else f"{100 * x:.1f}"


def rate(k: int, n: int) -> str:
    """``k/n = 80.0% [49.0, 94.3]`` (Wilson 95%)."""
    if n == 0:
        return NO
    low, high = wilson_interval(k, n)
    return f"{k}/{n} = {pct(k / n)}% [{pct(low)}, {pct(high)}]"


def seconds(s: Spread) -> tuple[str, str]:
    """(mean ± sd, median) in seconds."""
    if s.n == 0:
        return NO, NO
    sd = NO if math.isnan(s.sd) else f"{s.sd:.1f}"
    return f"{s.mean:.1f} ± {sd}", f"{s.median:.1f}"


def paper_rate(p: PaperMethod | None, n: int, which: str) -> str:
    if p is None or not p.ran:
        return "not run" if p is not None else NO
    value = getattr(p, which)
    if value is None:
        return "bars only"
    k = round(value * n)
    low, high = wilson_interval(k, n)
    return f"{100 * value:.0f}% (≈{k}/{n}) [{pct(low)}, {pct(high)}]"


def paper_time(p: PaperMethod | None) -> str:
    if p is None or not p.ran:
        return "not run" if p is not None else NO
    if p.time_mean_s is None:
        return NO
    return f"{p.time_mean_s:.1f} ± {p.time_sd_s:.1f}"


def _header(run_dir: Path, records: TrialTable, manifest: dict[str, Any] | None) -> list[str]:
    lines = [f"# Benchmark report: {run_dir.name}", ""]
    n = len(records.records)
    if manifest:
        spec = manifest.get("spec", {})
        expected = manifest.get("expected_trials")
        lines += [
            f"- suites: {', '.join(spec.get('suites', []))}; methods: {', '.join(spec.get('methods', []))}; "
            f"repeats: {spec.get('repeats')}; trial time limit: {spec.get('timeout_s') or 'none'} s",
            f"- trials: {n} of {expected}" + ("" if n == expected else " (**incomplete**: resume the run)"),
            f"- code: {manifest.get('git_commit')}; host: {manifest.get('host', {}).get('hostname')}; "
            f"started {manifest.get('started')}, finished {manifest.get('finished') or NO}",
        ]
    else:
        lines.append(f"- trials: {n} (no manifest.json: run settings unknown)")
    if records.skipped:
        lines.append(f"- {records.skipped} unreadable line(s) of trials.csv skipped")
    lines += [
        "- rates: successes/trials = %, [Wilson 95% interval]; every trial counts (timeout and error rows are "
        "failures of their method); likelihood: mean over trials, 0 for a failed placement",
        "",
    ]
    return lines


def _success(summaries: list[MethodSummary], paper: PaperSuite | None) -> list[str]:
    rows = []
    for s in summaries:
        p = paper.methods.get(s.method) if paper else None
        n = paper.n if paper else 0
        rows.append(
            [
                s.method,
                str(s.n),
                rate(s.grasps, s.n),
                rate(s.grasps, s.attempted),
                rate(s.places, s.n),
                f"{s.likelihood_mean:.3f}" if s.n else NO,
                f"{s.n_timeout} / {s.n_error}",
                paper_rate(p, n, "place_success"),
            ]
        )
    header = ["method", "n", "grasp success", "of grasps attempted", "place success", "likelihood", "timeout / error",
              "paper place"]  # fmt: skip
    note = "Grasps attempted: trials that reached execution (not stopped by planning, motion planning or the runner)."
    return ["### Success", "", *table(header, rows), "", note, ""]


def _times(summaries: list[MethodSummary], paper: PaperSuite | None) -> list[str]:
    rows = []
    for s in summaries:
        (pm, pmed), (tm, tmed) = seconds(s.plan), seconds(s.total)
        p = paper.methods.get(s.method) if paper else None
        rows.append([s.method, str(s.plan.n), pm, pmed, tm, tmed, paper_time(p)])
    header = ["method", "timed", "plan mean ± sd", "plan median", "trial mean ± sd", "trial median", "paper run time"]
    return ["### Run time (s)", "", *table(header, rows), ""]


def _release(summaries: list[ReleaseSummary]) -> list[str]:
    rows = [
        [
            r.method,
            f"{r.touched}/{r.n}",
            rate(r.quiet, r.touched),
            f"{r.peak.median:.3f}" if r.peak.n else NO,
            f"{1000 * r.shift.median:.1f}" if r.shift.n else NO,
            f"{r.in_hand_turn.median:.1f}" if r.in_hand_turn.n else NO,
            rate(r.failures, r.n),
        ]
        for r in summaries
    ]
    header = ["method", "reached touchdown", f"quiet (peak ≤ {QUIET_RELEASE_M_S} m/s)", "peak speed median (m/s)",
              "shift median (mm)", "in-hand turn median (°)", "lost to the release"]  # fmt: skip
    note = ("Peak speed and shift of the placed object from touchdown to the end of settling "
            "(`release_peak_speed_m_s`, `release_shift_m`); in-hand turn: how far the object turned in the hand from "
            "the close to touchdown (`in_hand_turn_deg`); lost to the release: "
            + ", ".join(f"`{r}` at {st}" for st, r in sorted(RELEASE_FAILURES)) + ".")  # fmt: skip
    return ["### Release", "", *table(header, rows), "", note, ""]


def stopped(steps: StepSummary) -> str:
    """``stopped at step 1: 2, step 3: 1, completed: 5``."""
    at = ", ".join(f"step {k}: {n}" for k, n in steps.stopped_at().items())
    done = f"completed: {steps.completed}"
    return f"stopped at {at}, {done}" if at else done


STEP_NOTE = (
    "Steps: k/K over all steps of all sequences, [Wilson 95%]; a sequence stops at its first failed step and its "
    "steps share one world, so they are not independent trials and the step interval is only descriptive. "
    "Sequence success and the paired tests count whole sequences."
)


def _per_step(summaries: list[MethodSummary]) -> list[str]:
    rows = [
        [
            s.method,
            rate(s.places, s.n),
            rate(s.steps.grasped, s.steps.total),
            rate(s.steps.placed, s.steps.total),
            f"{s.steps.placed / s.n:.2f} of {s.steps.longest}" if s.n else NO,
            stopped(s.steps),
        ]
        for s in summaries
    ]
    header = ["method", "whole sequences placed", "steps grasped", "steps placed", "mean steps placed", "stopped"]
    return ["### Per step", "", *table(header, rows), "", STEP_NOTE, ""]


REGISTRATION_NOTE = (
    "After step k the next sensing registers the object placed at step k to its fresh cloud (ICP); accepted: "
    "the ICP result passed its fitness test (else the planned motion was kept). Errors against the true body "
    "motion, which only the report reads: centre distance, rotation angle and ADD-S, median / p95 / max."
)


def _registration(summaries: list[RegistrationSummary]) -> list[str]:
    if not summaries:
        return []

    def mm(e: ErrorSpread) -> str:
        return f"{1000 * e.median:.2f} / {1000 * e.p95:.2f} / {1000 * e.max:.2f}" if e.n else NO

    rows = [
        [r.method, str(r.step), str(r.n), str(r.accepted), mm(r.centre),
         f"{r.angle.median:.2f} / {r.angle.p95:.2f} / {r.angle.max:.2f}" if r.angle.n else NO, mm(r.adds)]
        for r in summaries
    ]  # fmt: skip
    header = ["method", "after step", "registrations", "accepted", "centre error (mm)", "angle error (°)",
              "ADD-S (mm)"]  # fmt: skip
    return ["### Tracking: registration of each placed object", "", *table(header, rows), "", REGISTRATION_NOTE, ""]


def _step_failures(suite: str, failures: Counter[tuple[str, str, int, str, str, str]]) -> list[str]:
    mine = {k[1:]: n for k, n in failures.items() if k[0] == suite}
    rank = {m: i for i, m in enumerate(ordered([k[0] for k in mine]))}
    keys = sorted(mine, key=lambda k: (rank[k[0]], k[1] == 0, k[1], -mine[k], k[2:]))  # unrecorded step last
    rows = [[k[0], str(k[1]) if k[1] else NO, *k[2:], str(mine[k])] for k in keys]
    if not rows:
        return []
    header = ["method", "failed step", "status", "stage", "reason", "count"]
    note = f"Steps numbered from 1 (`failed_step` + 1); {NO}: the row names no step (a runner timeout or error)."
    return ["### Failures by step (sequences not placed completely)", "", *table(header, rows), "", note, ""]


def _paired(paired: list[PairedRow]) -> list[str]:
    if not paired:
        return []
    rows = [
        [
            f"{p.method} vs {p.baseline}",
            p.outcome.replace("_", " "),
            str(p.test.n_pairs),
            str(p.test.a_only),
            str(p.test.b_only),
            str(p.test.both),
            f"{p.test.p_value:.4g}",
        ]
        for p in paired
    ]
    header = ["test", "outcome", "pairs", f"{paired[0].method} only", "baseline only", "both", "p (exact McNemar)"]
    intro = "Same (scene, repeat) pairs; two-sided exact binomial test on the discordant pairs."
    return ["### Paired tests", "", intro, "", *table(header, rows), ""]


def _failures(
    run_dir: Path,
    suite: str,
    failures: Counter[tuple[str, str, str, str, str]],
    examples: dict[tuple[str, ...], TrialRecord],
) -> list[str]:
    mine = {k: n for k, n in failures.items() if k[0] == suite}
    rank = {m: i for i, m in enumerate(ordered([k[1] for k in mine]))}
    keys = sorted(mine, key=lambda k: (rank[k[1]], -mine[k], k[2:]))
    rows = [[*k[1:], str(mine[k]), replay_command(run_dir, examples[k])] for k in keys]
    if not rows:
        return []
    header = ["method", "status", "stage", "reason", "count", "re-run the first"]
    return ["### Failures (trials without a successful placement)", "", *table(header, rows), ""]


def replay_command(run_dir: Path, record: TrialRecord) -> str:
    """The command that re-runs ``record``'s trial from the run's own files (scene copy, config, seed)."""
    return f"`pnp replay {run_dir} {record.scene} {record.method} {record.repeat}`"


def summary_markdown(
    run_dir: Path,
    records: TrialTable,
    manifest: dict[str, Any] | None,
    summaries: list[MethodSummary],
    paired: list[PairedRow],
    failures: Counter[tuple[str, str, str, str, str]],
    step_failures: Counter[tuple[str, str, int, str, str, str]],
) -> str:
    """The whole ``summary.md``; ``step_failures`` (:func:`~jointpnp_cli.bench.report.step_failure_counts`) feeds
    the per-step failures of the sequence suites."""
    lines = _header(run_dir, records, manifest)
    releases = release_summaries(records.records)
    sequences = sequence_suites(summaries)
    registrations = registration_summaries(run_dir, records.records) if sequences else []
    for suite in dict.fromkeys(s.suite for s in summaries):
        mine = [s for s in summaries if s.suite == suite]
        paper = PAPER.get(suite)
        lines += [f"## {suite}", ""]
        lines += _success(mine, paper)
        if suite in sequences:
            lines += _per_step(mine) + _step_failures(suite, step_failures)
            lines += _registration([r for r in registrations if r.suite == suite])
        lines += _times(mine, paper) + _release([r for r in releases if r.suite == suite])
        lines += _paired([p for p in paired if p.suite == suite])
        lines += _failures(run_dir, suite, failures, failure_examples(records.records))
        if paper:
            lines += [f"Paper: {paper.n} executions per method; {paper.source}. {paper.remarks}", ""]
    figures = ["success", "likelihood", "runtime", "executions"]
    if sequences:
        figures.append("steps")
    lines += ["Figures: " + ", ".join(f"plots/{name}.png" for name in figures), ""]
    return "\n".join(lines)
