"""The tracking table of ``summary.md``: registrations read from hand-written ``outcome.json`` files of a sequence
run (tests/data/trials_sequence_fixture.csv), their medians and 95th percentiles counted by hand."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

from jointpnp_cli.bench.registration import registration_summaries, step_registrations
from jointpnp_cli.bench.report import write_report
from jointpnp_cli.bench.trials_csv import read_trials

SEQUENCE_FIXTURE = Path(__file__).parents[1] / "data" / "trials_sequence_fixture.csv"


def _reg(error_mm: float, adds_mm: float, registered: bool = True) -> dict[str, object]:
    return {"registered": registered, "error_m": error_mm / 1000, "error_deg": 0.5, "adds_m": adds_mm / 1000}


def _outcome(folder: Path, label: str, regs: list[dict[str, object] | None]) -> None:
    steps = [{"step": k, "sdf_check": None if r is None else {"registration": r}} for k, r in enumerate(regs)]
    (folder / "trials" / label).mkdir(parents=True)
    (folder / "trials" / label / "outcome.json").write_text(json.dumps({"steps": steps}))


@pytest.fixture()
def run(tmp_path: Path) -> Path:
    shutil.copy(SEQUENCE_FIXTURE, tmp_path / "trials.csv")
    _outcome(tmp_path, "inline_000__joint__0", [_reg(1.0, 2.0), _reg(3.0, 4.0), None])
    _outcome(tmp_path, "inline_001__joint__0", [_reg(2.0, 1.0), _reg(5.0, 6.0, registered=False)])
    _outcome(tmp_path, "stack_000__joint__0", [{"registered": True, "error_m": None, "adds_m": None}])
    return tmp_path  # inline_002__joint__0 and the other trials have no outcome.json: they add nothing


def test_registrations_are_grouped_by_suite_method_and_step(run: Path) -> None:
    rows = registration_summaries(run, read_trials(run / "trials.csv").records)
    by_key = {(r.suite, r.method, r.step): r for r in rows}
    assert list(by_key) == [("inline", "joint", 1), ("inline", "joint", 2), ("stack", "joint", 1)]
    first, second, stack = by_key.values()
    assert (first.n, first.accepted) == (2, 2) and (second.n, second.accepted) == (2, 1)
    assert first.centre.median == pytest.approx(0.0015) and first.centre.max == pytest.approx(0.002)
    assert first.centre.p95 == pytest.approx(0.00195)  # 1 + 0.95 × (2 − 1) mm
    assert second.adds.median == pytest.approx(0.005)
    assert stack.n == 1 and stack.centre.n == 0 and math.isnan(stack.centre.median)  # unscored: no spread


def test_step_registrations_skip_steps_without_a_check() -> None:
    outcome = {
        "steps": [{"sdf_check": None}, {"sdf_check": {"registration": None}}, {"sdf_check": {"registration": {}}}]
    }
    assert step_registrations(outcome) == [(3, {})]
    assert step_registrations({"status": "ok"}) == []


def test_summary_md_shows_the_tracking_table_of_sequence_suites(run: Path) -> None:
    write_report(run)
    md = (run / "summary.md").read_text()
    inline = md.split("## inline", 1)[1].split("\n## ", 1)[0]
    assert "### Tracking: registration of each placed object" in inline
    assert "| joint | 1 | 2 | 2 | 1.50 / 1.95 / 2.00 |" in inline
    assert "| joint | 2 | 2 | 1 | 4.00 / 4.90 / 5.00 |" in inline
    unreachable = md.split("## unreachable_target", 1)[1].split("\n## ", 1)[0]
    assert "Tracking" not in unreachable  # no outcome.json with registrations there
