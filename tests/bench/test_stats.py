"""Wilson intervals, the exact McNemar test and the spread summary against values worked out by hand."""

from __future__ import annotations

import math

import pytest

from jointpnp_cli.bench.aggregate import release_summaries
from jointpnp_cli.bench.stats import mcnemar_exact, paired_test, spread, wilson_interval
from jointpnp_cli.trial.record import FailureStage, TrialRecord, TrialStatus


@pytest.mark.parametrize(
    ("k", "n", "low", "high"),
    [
        (8, 10, 0.490, 0.943),  # the textbook example
        (5, 10, 0.237, 0.763),
        (24, 30, 0.627, 0.905),  # the paper's joint place success, unreachable target
        (11, 16, 0.444, 0.858),  # ... and clutter + packing
        (0, 10, 0.0, 0.278),
        (10, 10, 0.722, 1.0),
    ],
)
def test_wilson_interval_known_values(k: int, n: int, low: float, high: float) -> None:
    lo, hi = wilson_interval(k, n)
    assert lo == pytest.approx(low, abs=5e-4) and hi == pytest.approx(high, abs=5e-4)


def test_wilson_interval_edge_cases() -> None:
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    with pytest.raises(ValueError):
        wilson_interval(3, 2)


@pytest.mark.parametrize(
    ("b", "c", "p"),
    [
        (1, 8, 0.0390625),  # 2 · (1 + 9) / 2⁹
        (8, 1, 0.0390625),
        (0, 0, 1.0),
        (3, 3, 1.0),
        (0, 5, 0.0625),  # 2 / 2⁵
        (4, 1, 0.375),  # 2 · (1 + 5) / 2⁵
        (7, 0, 0.015625),
    ],
)
def test_mcnemar_exact_known_values(b: int, c: int, p: float) -> None:
    assert mcnemar_exact(b, c) == pytest.approx(p, rel=1e-12)


def test_paired_test_counts_discordant_pairs() -> None:
    a = [True, True, True, False, False, True]
    b = [True, False, False, True, False, True]
    t = paired_test(a, b)
    assert (t.n_pairs, t.a_only, t.b_only, t.both) == (6, 2, 1, 2)
    assert t.p_value == pytest.approx(1.0)
    with pytest.raises(ValueError):
        paired_test([True], [])


def test_spread_ignores_stages_that_did_not_run() -> None:
    s = spread([10.0, math.nan, 20.0, 30.0, 40.0])
    assert (s.n, s.mean, s.median) == (4, 25.0, 25.0)
    assert s.sd == pytest.approx(math.sqrt(500 / 3))
    assert spread([]).n == 0 and math.isnan(spread([math.nan]).mean)
    assert math.isnan(spread([3.0]).sd)


def test_release_summary_counts_touchdowns_quiet_releases_and_release_failures() -> None:
    """Four trials by hand: two reached touchdown (peaks 0.02 and 0.3 m/s: one quiet), one fell over after the
    release, one never got there (a drop in transfer: no release columns, not a release failure)."""

    def row(k: int, peak: float, shift: float, turn: float, stage: str, reason: str) -> TrialRecord:
        return TrialRecord("s", f"s_{k}", "joint", 0, k, TrialStatus.OK if not reason else TrialStatus.EXEC_FAILED,
                           FailureStage(stage), reason, release_peak_speed_m_s=peak, release_shift_m=shift,
                           in_hand_turn_deg=turn)  # fmt: skip

    nan = math.nan
    rows = [row(0, 0.02, 0.001, 3.0, "", ""), row(1, 0.3, 0.04, 40.0, "place", "fell_over"),
            row(2, nan, nan, nan, "transfer", "dropped_in_transfer"), row(3, 0.01, 0.003, 5.0, "", "")]  # fmt: skip
    (r,) = release_summaries(rows)
    assert (r.n, r.touched, r.quiet, r.failures) == (4, 3, 2, 1)
    assert r.peak.median == pytest.approx(0.02) and r.shift.median == pytest.approx(0.003)
    assert (r.in_hand_turn.n, r.in_hand_turn.median) == (3, 5.0)  # the drop in transfer never touched down
