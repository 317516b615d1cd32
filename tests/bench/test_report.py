"""The report from hand-written ``trials.csv`` files (tests/data/trials_fixture.csv, and
tests/data/trials_sequence_fixture.csv for sequence tasks): their numbers were counted by hand from those files (see
the comments), and every figure is written, with or without images and a manifest."""

from __future__ import annotations

import csv
import json
import math
import shutil
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imsave
from rich.console import Console

from jointpnp_cli.bench.aggregate import summarize
from jointpnp_cli.bench.command import report
from jointpnp_cli.bench.report import write_report
from jointpnp_cli.bench.stats import wilson_interval
from jointpnp_cli.bench.trials_csv import read_trials
from jointpnp_cli.errors import InputError

FIXTURE = Path(__file__).parents[1] / "data" / "trials_fixture.csv"
SEQUENCE_FIXTURE = Path(__file__).parents[1] / "data" / "trials_sequence_fixture.csv"
QUIET = Console(quiet=True)
PLOTS = ("success.png", "likelihood.png", "runtime.png", "executions.png")

# suite, method → n, grasp successes, place successes, likelihood mean, plan mean, plan sd, plan median
EXPECTED = {
    ("unreachable_target", "joint"): (10, 9, 8, 0.44, 60.0, math.sqrt(2000 / 9), 60.0),
    ("unreachable_target", "sequential"): (10, 6, 5, 0.25, 50.0, math.sqrt(750), 50.0),  # one timeout: 9 timed
    ("unreachable_target", "sampling"): (10, 3, 1, 0.01, 35.0, 0.0, 35.0),  # one error: 9 timed
    ("clutter_pack", "joint"): (4, 3, 2, 0.325, 95.0, math.sqrt(500 / 3), 95.0),
    ("clutter_pack", "sequential"): (4, 2, 1, 0.1, 70.0, 0.0, 70.0),
}
# suite, method → trials that reached execution (status ok or exec_failed): every grasp counted above was tried
ATTEMPTED = {
    ("unreachable_target", "joint"): 10,
    ("unreachable_target", "sequential"): 6,
    ("unreachable_target", "sampling"): 3,
    ("clutter_pack", "joint"): 4,
    ("clutter_pack", "sequential"): 2,
}
# suite, baseline, outcome → pairs, joint only (b), baseline only (c), both, exact McNemar p
PAIRED = {
    ("unreachable_target", "sequential", "place_success"): (10, 4, 1, 4, 0.375),
    ("unreachable_target", "sequential", "grasp_success"): (10, 3, 0, 6, 0.25),
    ("unreachable_target", "sampling", "place_success"): (10, 7, 0, 1, 0.015625),
    ("unreachable_target", "sampling", "grasp_success"): (10, 6, 0, 3, 0.03125),
    ("clutter_pack", "sequential", "place_success"): (4, 1, 0, 1, 1.0),
    ("clutter_pack", "sequential", "grasp_success"): (4, 1, 0, 2, 1.0),
}

# sequence fixture: suite, method → trials, steps, steps grasped, steps placed, Wilson 95% of placed/steps (the
# roots of (1 + z²/K)p² − (2k/K + z²/K)p + (k/K)² = 0). The sampling stack_002 row is a runner timeout that records
# one step; its scene has five, so stack sampling counts 15 steps.
STEPS = {
    ("unreachable_target", "joint"): (2, 2, 2, 1, (0.0945, 0.9055)),
    ("unreachable_target", "sequential"): (2, 2, 1, 1, (0.0945, 0.9055)),
    ("inline", "joint"): (3, 12, 4 + 4 + 3, 4 + 4 + 2, (0.5520, 0.9530)),
    ("inline", "sequential"): (3, 12, 0 + 2 + 4, 0 + 1 + 4, (0.1933, 0.6805)),
    ("stack", "joint"): (3, 15, 5 + 5 + 4, 5 + 4 + 3, (0.5481, 0.9295)),
    ("stack", "sampling"): (3, 15, 4 + 0 + 0, 3 + 0 + 0, (0.0705, 0.4519)),
}
# suite, method → sequences placed completely, sequences with ≥ k steps placed for k = 1 … steps
REACHED = {
    ("inline", "joint"): (2, [3, 3, 2, 2]),
    ("inline", "sequential"): (1, [2, 1, 1, 1]),
    ("stack", "joint"): (1, [3, 3, 3, 2, 1]),
    ("stack", "sampling"): (0, [1, 1, 1, 0, 0]),
}


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("run")
    shutil.copy(FIXTURE, folder / "trials.csv")
    rng = np.random.default_rng(0)
    for label in ("unreachable_target_000__joint__0", "clutter_pack_001__sequential__0"):
        (folder / "trials" / label).mkdir(parents=True)
        imsave(folder / "trials" / label / "final.png", rng.random((48, 64, 3)))
    (folder / "trials" / "unreachable_target_001__joint__0").mkdir()
    (folder / "trials" / "unreachable_target_001__joint__0" / "final.png").write_bytes(b"not a png")
    write_report(folder)
    return folder


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def test_summary_csv_matches_hand_counts(run_dir: Path) -> None:
    rows = {(r["suite"], r["method"]): r for r in _rows(run_dir / "summary.csv")}
    assert list(rows) == list(EXPECTED), "suites in file order, methods joint, sequential, sampling"
    for key, (n, grasps, places, lik, mean, sd, median) in EXPECTED.items():
        r = rows[key]
        assert int(r["n"]) == n
        assert float(r["grasp_success_rate"]) == pytest.approx(grasps / n, abs=1e-6)
        assert float(r["place_success_rate"]) == pytest.approx(places / n, abs=1e-6)
        assert float(r["likelihood_mean"]) == pytest.approx(lik, abs=1e-6)
        assert float(r["plan_time_mean_s"]) == pytest.approx(mean, abs=1e-4)
        assert float(r["plan_time_sd_s"]) == pytest.approx(sd, abs=1e-4)
        assert float(r["plan_time_median_s"]) == pytest.approx(median, abs=1e-4)
    for key, attempted in ATTEMPTED.items():
        assert int(rows[key]["grasps_attempted"]) == attempted
        assert float(rows[key]["grasp_success_of_attempted"]) == pytest.approx(EXPECTED[key][1] / attempted)
    joint = rows[("unreachable_target", "joint")]
    assert (float(joint["place_ci_low"]), float(joint["place_ci_high"])) == pytest.approx((0.490, 0.943), abs=5e-4)
    assert rows[("unreachable_target", "sequential")]["n_timeout"] == "1"
    assert rows[("unreachable_target", "sampling")]["n_error"] == "1"


def test_paired_tests_match_hand_counts(run_dir: Path) -> None:
    rows = {(r["suite"], r["baseline"], r["outcome"]): r for r in _rows(run_dir / "paired.csv")}
    assert set(rows) == set(PAIRED)
    for key, (pairs, b, c, both, p) in PAIRED.items():
        r = rows[key]
        assert r["method"] == "joint"
        counts = tuple(int(r[k]) for k in ("n_pairs", "method_only", "baseline_only", "both"))
        assert counts == (pairs, b, c, both)
        assert float(r["p_value"]) == pytest.approx(p, rel=1e-5)


def test_summary_md_sets_ours_beside_the_papers(run_dir: Path) -> None:
    md = (run_dir / "summary.md").read_text()
    assert "8/10 = 80.0% [49.0, 94.3]" in md
    assert "80% (≈24/30) [62.7, 90.5]" in md and "69% (≈11/16) [44.4, 85.8]" in md
    for paper_time in ("58.2 ± 26.8", "71.5 ± 37.3", "39.9 ± 5.6", "82.0 ± 28.9", "73.6 ± 39.7"):
        assert paper_time in md
    assert "fig:benchmark_suc" in md and "fig:pack_suc" in md
    assert "| sequential | timeout | runner | exceeded_900s | 1 |" in md
    assert "| sampling | plan_failed | plan | infeasible | 6 |" in md
    assert "| joint vs sampling | place success | 10 | 7 | 0 | 1 | 0.01562 |" in md
    assert md.count("### Release") == 2  # one per suite (the fixture has no release columns: nothing touched)


def test_every_plot_is_written(run_dir: Path) -> None:
    for name in PLOTS:
        data = (run_dir / "plots" / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000, name


def test_report_of_an_incomplete_run_says_so(tmp_path: Path) -> None:
    shutil.copy(FIXTURE, tmp_path / "trials.csv")
    with (tmp_path / "trials.csv").open("a") as fh:
        fh.write("clutter_pack,clutter_pack_003,samp")  # a row torn by a hard kill
    spec = {"suites": ["unreachable_target", "clutter_pack"], "methods": ["joint"], "repeats": 1, "timeout_s": 900}
    manifest = {"spec": spec, "expected_trials": 50, "git_commit": "abc", "started": "then"}
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    paths = report(tmp_path, console=QUIET)
    assert {p.name for p in paths} >= {"summary.csv", "summary.md", *PLOTS}
    md = (tmp_path / "summary.md").read_text()
    assert "trials: 38 of 50 (**incomplete**" in md and "1 unreadable line(s)" in md


def test_report_without_trials_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"trials\.csv"):
        report(tmp_path, console=QUIET)


@pytest.fixture(scope="module")
def sequence_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[Path]]:
    folder = tmp_path_factory.mktemp("sequence_run")
    shutil.copy(SEQUENCE_FIXTURE, folder / "trials.csv")
    return folder, write_report(folder)


def _sections(md: str) -> dict[str, str]:
    """``summary.md`` split at its ``## suite`` headings."""
    return {part.split("\n", 1)[0]: part for part in md.split("\n## ")[1:]}


def test_step_columns_match_hand_counts(sequence_run: tuple[Path, list[Path]]) -> None:
    rows = {(r["suite"], r["method"]): r for r in _rows(sequence_run[0] / "summary.csv")}
    assert list(rows) == list(STEPS)
    for key, (n, steps, grasped, placed, ci) in STEPS.items():
        r = rows[key]
        assert int(r["n"]) == n and int(r["steps_total"]) == steps, key
        assert float(r["step_place_rate"]) == pytest.approx(placed / steps, abs=1e-6), key
        assert float(r["step_grasp_rate"]) == pytest.approx(grasped / steps, abs=1e-6), key
        assert float(r["mean_steps_placed"]) == pytest.approx(placed / n, rel=1e-5), key  # 6 digits
        low_high = (float(r["step_place_ci_low"]), float(r["step_place_ci_high"]))
        assert low_high == pytest.approx(ci, abs=5e-5), key
        assert wilson_interval(placed, steps) == pytest.approx(ci, abs=5e-5), key


def test_whole_sequence_columns_keep_their_meaning(sequence_run: tuple[Path, list[Path]]) -> None:
    rows = {(r["suite"], r["method"]): r for r in _rows(sequence_run[0] / "summary.csv")}
    # stack joint: stack_000 placed all; stack_001 grasped all five but dropped the last; stack_002 stopped at 4
    stack = rows[("stack", "joint")]
    assert float(stack["grasp_success_rate"]) == pytest.approx(2 / 3, abs=1e-6)
    assert float(stack["place_success_rate"]) == pytest.approx(1 / 3, abs=1e-6)
    assert (float(stack["place_ci_low"]), float(stack["place_ci_high"])) == pytest.approx((0.0615, 0.7923), abs=5e-5)
    # likelihood of failed sequences is 0, not their partial mean: (0.8 + 0.6 + 0) / 3
    assert float(rows[("inline", "joint")]["likelihood_mean"]) == pytest.approx(1.4 / 3, abs=1e-6)
    assert rows[("stack", "sampling")]["n_timeout"] == "1"


def test_steps_reached_and_stopped_at(sequence_run: tuple[Path, list[Path]]) -> None:
    summaries = {(s.suite, s.method): s for s in summarize(read_trials(sequence_run[0] / "trials.csv").records)}
    for key, (completed, reached) in REACHED.items():
        steps = summaries[key].steps
        assert steps.completed == completed, key
        assert [steps.reached(k) for k in range(1, len(reached) + 1)] == reached, key
    assert summaries[("stack", "sampling")].steps.stopped_at() == {1: 2, 4: 1}
    assert summaries[("inline", "sequential")].steps.stopped_at() == {1: 1, 2: 1}


def test_summary_md_per_step_tables_for_sequence_suites_only(sequence_run: tuple[Path, list[Path]]) -> None:
    md = (sequence_run[0] / "summary.md").read_text()
    sections = _sections(md)
    assert list(sections) == ["unreachable_target", "inline", "stack"]
    single = sections["unreachable_target"]
    assert "### Per step" not in single and "Failures by step" not in single and "stopped at" not in single
    inline, stack = sections["inline"], sections["stack"]
    per_step = [
        (inline, "| joint | 2/3 = 66.7% [20.8, 93.9] | 11/12 = 91.7% [64.6, 98.5] | 10/12 = 83.3% [55.2, 95.3] "
                 "| 3.33 of 4 | stopped at step 3: 1, completed: 2 |"),
        (inline, "| sequential | 1/3 = 33.3% [6.1, 79.2] | 6/12 = 50.0% [25.4, 74.6] | 5/12 = 41.7% [19.3, 68.0] "
                 "| 1.67 of 4 | stopped at step 1: 1, step 2: 1, completed: 1 |"),
        (stack, "| joint | 1/3 = 33.3% [6.1, 79.2] | 14/15 = 93.3% [70.2, 98.8] | 12/15 = 80.0% [54.8, 93.0] "
                "| 4.00 of 5 | stopped at step 4: 1, step 5: 1, completed: 1 |"),
        (stack, "| sampling | 0/3 = 0.0% [0.0, 56.1] | 4/15 = 26.7% [10.9, 52.0] | 3/15 = 20.0% [7.0, 45.2] "
                "| 1.00 of 5 | stopped at step 1: 2, step 4: 1, completed: 0 |"),
    ]  # fmt: skip
    for section, line in per_step:
        assert line in section, line
    assert "not independent" in inline
    for line in (
        "| joint | 3 | exec_failed | place | fell_over | 1 |",
        "| sequential | 1 | plan_failed | plan | no_feasible_place | 1 |",
        "| sequential | 2 | exec_failed | transfer | dropped_in_transfer | 1 |",
    ):
        assert line in inline, line
    sampling = [
        "| sampling | 1 | plan_failed | plan | infeasible | 1 |",
        "| sampling | 4 | exec_failed | place | fell_over | 1 |",
        "| sampling | — | timeout | runner | exceeded_900s | 1 |",
    ]
    assert [stack.index(line) for line in sampling] == sorted(stack.index(line) for line in sampling)
    assert "| joint | 4 | exec_failed | place | fell_over | 1 |" in stack
    assert "| joint | 5 | exec_failed | place | fell_over | 1 |" in stack
    assert "plots/steps.png" in md


def test_paired_tests_count_whole_sequences(sequence_run: tuple[Path, list[Path]]) -> None:
    rows = {(r["suite"], r["baseline"], r["outcome"]): r for r in _rows(sequence_run[0] / "paired.csv")}
    # inline place: joint placed 000, 001; sequential 002. stack grasp: joint 000, 001; sampling none → p = 2/4
    expected = {
        ("inline", "sequential", "place_success"): (3, 2, 1, 0, 1.0),
        ("stack", "sampling", "place_success"): (3, 1, 0, 0, 1.0),
        ("stack", "sampling", "grasp_success"): (3, 2, 0, 0, 0.5),
    }
    for key, (pairs, b, c, both, p) in expected.items():
        r = rows[key]
        assert tuple(int(r[k]) for k in ("n_pairs", "method_only", "baseline_only", "both")) == (pairs, b, c, both)
        assert float(r["p_value"]) == pytest.approx(p)


def test_steps_plot_only_with_sequence_suites(sequence_run: tuple[Path, list[Path]], run_dir: Path) -> None:
    folder, paths = sequence_run
    assert {p.name for p in paths} == {"summary.csv", "paired.csv", "summary.md", *PLOTS, "steps.png", "report.html"}
    data = (folder / "plots" / "steps.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    assert not (run_dir / "plots" / "steps.png").exists()
    md = (run_dir / "summary.md").read_text()
    assert "### Per step" not in md and "steps.png" not in md


def test_step_columns_of_single_step_suites_equal_trial_rates(run_dir: Path) -> None:
    """trials_fixture.csv predates the step columns: every trial is one step, placed when the trial placed."""
    for r in _rows(run_dir / "summary.csv"):
        assert r["steps_total"] == r["n"]
        for step, trial in (("step_place_rate", "place_success_rate"), ("step_grasp_rate", "grasp_success_rate"),
                            ("step_place_ci_low", "place_ci_low"), ("step_place_ci_high", "place_ci_high"),
                            ("mean_steps_placed", "place_success_rate")):  # fmt: skip
            assert float(r[step]) == pytest.approx(float(r[trial]), abs=1e-9), (r["suite"], r["method"], step)


class _Links(HTMLParser):
    """Every href / src of a page, every trial row's data attributes, every filter's options."""

    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []
        self.rows: list[dict[str, str]] = []
        self.options: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v or "" for k, v in attrs}
        self.links += [a[k] for k in ("href", "src") if k in a]
        if tag == "tr" and "data-method" in a:
            self.rows.append(a)
        if tag == "option":
            self.options.append(a["value"])


def test_report_html_links_only_files_that_exist(run_dir: Path) -> None:
    """``report.html``: one self-contained page, every trial a row with its suite, method and reason for the
    filters, and every image or video it links present in the folder (relative links)."""
    (run_dir / "trials" / "unreachable_target_000__joint__0" / "execution.mp4").write_bytes(b"\x00" * 16)
    write_report(run_dir)
    page = _Links()
    page.feed((run_dir / "report.html").read_text(encoding="utf-8"))
    assert page.links and all(not link.startswith(("/", "http")) for link in page.links)
    assert all((run_dir / link).is_file() for link in page.links), page.links
    assert "trials/unreachable_target_000__joint__0/final.png" in page.links
    assert "trials/unreachable_target_000__joint__0/execution.mp4" in page.links
    assert "plots/success.png" in page.links
    records = list(csv.DictReader(FIXTURE.open()))
    assert len(page.rows) == len(records)
    assert {r["data-method"] for r in page.rows} == {r["method"] for r in records}
    assert {r["data-reason"] for r in page.rows} == {r["failure_reason"] or "-" for r in records}
    assert {"fell_over", "joint", "clutter_pack"} <= set(page.options)
