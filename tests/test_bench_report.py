"""The report from a hand-written ``trials.csv`` (tests/data/trials_fixture.csv): its numbers were counted by
hand from that file (see the comments), and every figure is written, with or without images and a manifest."""

from __future__ import annotations

import csv
import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imsave
from rich.console import Console

from jointpnp_cli.bench.command import report
from jointpnp_cli.bench.report import write_report
from jointpnp_cli.errors import InputError

FIXTURE = Path(__file__).parent / "data" / "trials_fixture.csv"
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
# suite, baseline, outcome → pairs, joint only (b), baseline only (c), both, exact McNemar p
PAIRED = {
    ("unreachable_target", "sequential", "place_success"): (10, 4, 1, 4, 0.375),
    ("unreachable_target", "sequential", "grasp_success"): (10, 3, 0, 6, 0.25),
    ("unreachable_target", "sampling", "place_success"): (10, 7, 0, 1, 0.015625),
    ("unreachable_target", "sampling", "grasp_success"): (10, 6, 0, 3, 0.03125),
    ("clutter_pack", "sequential", "place_success"): (4, 1, 0, 1, 1.0),
    ("clutter_pack", "sequential", "grasp_success"): (4, 1, 0, 2, 1.0),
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
