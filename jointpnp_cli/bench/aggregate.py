"""The benchmark's aggregates from ``trials.csv`` rows: per suite × method summaries (Wilson intervals), sequence
steps, the paired rows of joint against each baseline, failure counts."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from jointpnp_cli.bench.stats import PairedTest, Spread, paired_test, spread, wilson_interval
from jointpnp_cli.planning.methods.registry import METHOD_NAMES
from jointpnp_cli.trial.record import TrialRecord, TrialStatus

REFERENCE = "joint"


def ordered(names: set[str] | list[str], first: tuple[str, ...] = METHOD_NAMES) -> list[str]:
    """``first``'s names in its order, then the rest sorted."""
    return [n for n in first if n in names] + sorted(set(names) - set(first))


def _ratio(k: int, n: int) -> float:
    return k / n if n else math.nan


@dataclass(frozen=True)
class StepSummary:
    """The steps of one suite × method's trials; an ordinary trial is a sequence of one step.

    ``outcomes`` holds (steps placed, steps) per trial, ``grasped`` the steps grasped in all. The steps of one
    sequence are not independent trials (they share one world, and a sequence stops at its first failed step), so
    the Wilson interval over steps is narrower than the evidence: it describes, it does not test.
    """

    outcomes: tuple[tuple[int, int], ...]
    grasped: int

    @property
    def total(self) -> int:
        return sum(steps for _, steps in self.outcomes)

    @property
    def placed(self) -> int:
        return sum(placed for placed, _ in self.outcomes)

    @property
    def longest(self) -> int:
        return max((steps for _, steps in self.outcomes), default=0)

    @property
    def place_ci(self) -> tuple[float, float]:
        return wilson_interval(self.placed, self.total)

    @property
    def completed(self) -> int:
        return sum(placed == steps for placed, steps in self.outcomes)

    def stopped_at(self) -> dict[int, int]:
        """Step (numbered from 1) → how many sequences stopped there, having placed only the steps before it."""
        return dict(sorted(Counter(p + 1 for p, steps in self.outcomes if p < steps).items()))

    def reached(self, k: int) -> int:
        """How many sequences placed at least ``k`` steps."""
        return sum(placed >= k for placed, _ in self.outcomes)


@dataclass(frozen=True)
class MethodSummary:
    """One suite × method line of the report."""

    suite: str
    method: str
    n: int
    grasps: int
    places: int
    attempted: int  # trials that reached execution (a grasp was tried): status ok or exec_failed
    likelihood_mean: float
    plan: Spread
    total: Spread
    n_timeout: int
    n_error: int
    steps: StepSummary

    @property
    def grasp_ci(self) -> tuple[float, float]:
        return wilson_interval(self.grasps, self.n)

    @property
    def place_ci(self) -> tuple[float, float]:
        return wilson_interval(self.places, self.n)

    def row(self) -> dict[str, Any]:
        """The ``summary.csv`` row."""
        steps = self.steps
        return {
            "suite": self.suite,
            "method": self.method,
            "n": self.n,
            "grasp_success_rate": _ratio(self.grasps, self.n),
            "grasp_ci_low": self.grasp_ci[0],
            "grasp_ci_high": self.grasp_ci[1],
            "grasps_attempted": self.attempted,
            "grasp_success_of_attempted": _ratio(self.grasps, self.attempted),
            "place_success_rate": _ratio(self.places, self.n),
            "place_ci_low": self.place_ci[0],
            "place_ci_high": self.place_ci[1],
            "likelihood_mean": self.likelihood_mean,
            "plan_time_mean_s": self.plan.mean,
            "plan_time_sd_s": self.plan.sd,
            "plan_time_median_s": self.plan.median,
            "n_timeout": self.n_timeout,
            "n_error": self.n_error,
            "total_time_mean_s": self.total.mean,
            "total_time_sd_s": self.total.sd,
            "total_time_median_s": self.total.median,
            "steps_total": steps.total,
            "step_place_rate": _ratio(steps.placed, steps.total),
            "step_place_ci_low": steps.place_ci[0],
            "step_place_ci_high": steps.place_ci[1],
            "step_grasp_rate": _ratio(steps.grasped, steps.total),
            "mean_steps_placed": _ratio(steps.placed, self.n),
        }


def by_suite_method(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> dict[str, dict[str, list[TrialRecord]]]:
    """Records grouped by suite (in order of first appearance), then method (in :data:`METHOD_NAMES`)."""
    groups: dict[str, dict[str, list[TrialRecord]]] = {}
    for r in records:
        groups.setdefault(r.suite, {}).setdefault(r.method, []).append(r)
    return {s: {m: ms[m] for m in ordered(list(ms))} for s, ms in groups.items()}


def scene_steps(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> dict[tuple[str, str], int]:
    """(suite, scene) → its number of steps: the most any of its rows records (the runner writes its ``timeout``
    and ``error`` rows without loading the scene, so they record one step)."""
    out: dict[tuple[str, str], int] = {}
    for r in records:
        out[r.suite, r.scene] = max(out.get((r.suite, r.scene), 1), r.steps)
    return out


def step_counts(r: TrialRecord, steps: int) -> tuple[int, int]:
    """(steps grasped, steps placed) of a trial of ``steps`` steps: all of them where the whole trial succeeded
    (a ``trials.csv`` written before the step columns existed holds 0 there)."""
    grasped = steps if r.grasp_success else min(r.steps_grasped, steps)
    placed = steps if r.place_success else min(r.steps_placed, steps)
    return grasped, placed


def summarize_steps(rows: list[TrialRecord], lengths: dict[tuple[str, str], int]) -> StepSummary:
    """The steps of ``rows``, each trial as long as ``lengths`` (:func:`scene_steps`) says its scene is."""
    outcomes: list[tuple[int, int]] = []
    grasped = 0
    for r in rows:
        steps = lengths.get((r.suite, r.scene), r.steps)
        g, placed = step_counts(r, steps)
        outcomes.append((placed, steps))
        grasped += g
    return StepSummary(tuple(outcomes), grasped)


def summarize_method(
    suite: str, method: str, rows: list[TrialRecord], lengths: dict[tuple[str, str], int]
) -> MethodSummary:
    """``lengths``: every scene's number of steps (:func:`scene_steps` of the whole run)."""
    likelihood = [r.placement_likelihood if r.place_success else 0.0 for r in rows]
    return MethodSummary(
        suite=suite,
        method=method,
        n=len(rows),
        grasps=sum(r.grasp_success for r in rows),
        places=sum(r.place_success for r in rows),
        attempted=sum(r.status in (TrialStatus.OK, TrialStatus.EXEC_FAILED) for r in rows),
        likelihood_mean=sum(likelihood) / len(rows) if rows else math.nan,
        plan=spread(r.plan_time_s for r in rows),
        total=spread(r.total_time_s for r in rows),
        n_timeout=sum(r.status == TrialStatus.TIMEOUT for r in rows),
        n_error=sum(r.status == TrialStatus.ERROR for r in rows),
        steps=summarize_steps(rows, lengths),
    )


def summarize(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> list[MethodSummary]:
    lengths = scene_steps(records)
    groups = by_suite_method(records)
    return [summarize_method(s, m, rows, lengths) for s, ms in groups.items() for m, rows in ms.items()]


QUIET_RELEASE_M_S = 0.05  # a release is quiet when the placed object's peak speed stays under this (issue 14)
RELEASE_FAILURES = frozenset(
    {("place", "fell_over"), ("place", "knocked_over_clutter"), ("descend", "dropped_in_descent")}
)


@dataclass(frozen=True)
class ReleaseSummary:
    """How one suite × method's releases went: ``touched`` trials reached touchdown (their release columns are
    set), ``quiet`` of them kept the object's peak speed ≤ :data:`QUIET_RELEASE_M_S`; spreads of the peak speed
    (m/s) and the shift (m) from touchdown to the end of settling, of the object's turn in the hand from the close
    to touchdown (°); ``failures``: trials lost to the release (:data:`RELEASE_FAILURES`) out of ``n``."""

    suite: str
    method: str
    n: int
    touched: int
    quiet: int
    peak: Spread
    shift: Spread
    in_hand_turn: Spread
    failures: int


def summarize_release(suite: str, method: str, rows: list[TrialRecord]) -> ReleaseSummary:
    peaks = [r.release_peak_speed_m_s for r in rows if math.isfinite(r.release_peak_speed_m_s)]
    return ReleaseSummary(
        suite=suite,
        method=method,
        n=len(rows),
        touched=len(peaks),
        quiet=sum(p <= QUIET_RELEASE_M_S for p in peaks),
        peak=spread(peaks),
        shift=spread(r.release_shift_m for r in rows),
        in_hand_turn=spread(r.in_hand_turn_deg for r in rows),
        failures=sum((r.failure_stage.value, r.failure_reason) in RELEASE_FAILURES for r in rows),
    )


def release_summaries(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> list[ReleaseSummary]:
    return [summarize_release(s, m, rows) for s, ms in by_suite_method(records).items() for m, rows in ms.items()]


def sequence_suites(summaries: Iterable[MethodSummary]) -> list[str]:
    """The suites (in order) with a trial of more than one step."""
    return list(dict.fromkeys(s.suite for s in summaries if s.steps.longest > 1))


@dataclass(frozen=True)
class PairedRow:
    suite: str
    method: str
    baseline: str
    outcome: str  # place_success | grasp_success
    test: PairedTest

    def row(self) -> dict[str, Any]:
        """The ``paired.csv`` row."""
        t = self.test
        return {"suite": self.suite, "method": self.method, "baseline": self.baseline, "outcome": self.outcome,
                "n_pairs": t.n_pairs, "method_only": t.a_only, "baseline_only": t.b_only, "both": t.both,
                "p_value": t.p_value}  # fmt: skip


def paired_rows(records: tuple[TrialRecord, ...] | list[TrialRecord], reference: str = REFERENCE) -> list[PairedRow]:
    """Exact McNemar tests of ``reference`` against each other method, on the (scene, repeat) pairs both ran."""
    out: list[PairedRow] = []
    for suite, methods in by_suite_method(records).items():
        if reference not in methods:
            continue
        ref = {(r.scene, r.repeat): r for r in methods[reference]}
        for baseline, rows in methods.items():
            if baseline == reference:
                continue
            other = {(r.scene, r.repeat): r for r in rows}
            pairs = sorted(set(ref) & set(other))
            for outcome in ("place_success", "grasp_success"):
                a = [bool(getattr(ref[p], outcome)) for p in pairs]
                b = [bool(getattr(other[p], outcome)) for p in pairs]
                out.append(PairedRow(suite, reference, baseline, outcome, paired_test(a, b)))
    return out


def _why(r: TrialRecord) -> tuple[str, str, str]:
    return r.status, r.failure_stage or "-", r.failure_reason or "-"


def failure_counts(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> Counter[tuple[str, str, str, str, str]]:
    """(suite, method, status, failure_stage, failure_reason) → count, over the trials that did not place."""
    return Counter((r.suite, r.method, *_why(r)) for r in records if not r.place_success)


def failure_examples(records: tuple[TrialRecord, ...] | list[TrialRecord]) -> dict[tuple[str, ...], TrialRecord]:
    """The first trial of each key of :func:`failure_counts` (the one its report row says how to re-run)."""
    out: dict[tuple[str, ...], TrialRecord] = {}
    for r in records:
        if not r.place_success:
            out.setdefault((r.suite, r.method, *_why(r)), r)
    return out


def step_failure_counts(
    records: tuple[TrialRecord, ...] | list[TrialRecord],
) -> Counter[tuple[str, str, int, str, str, str]]:
    """(suite, method, failed step numbered from 1 (``failed_step + 1``; 0: none recorded), status, failure_stage,
    failure_reason) → count, over the trials that did not place every step."""
    return Counter((r.suite, r.method, r.failed_step + 1, *_why(r)) for r in records if not r.place_success)
