"""The benchmark report, from a run folder's files only (``trials.csv``, ``manifest.json``, ``trials/*/final.png``).

Writes ``summary.csv`` (DESIGN §7 columns, then counts of timeout/error rows, total-time statistics and the
per-step columns), ``paired.csv`` (exact McNemar tests), ``summary.md`` (every table, with the paper's numbers
beside ours) the figures in ``plots/`` and ``report.html`` (:mod:`jointpnp_cli.bench.html`).
Every row counts: a ``timeout`` or ``error`` trial is a failed trial of
its method (the report lists how many there were). Times ignore trials whose stage did not run (NaN).

A sequence task (several objects placed in order, :mod:`jointpnp_cli.trial.record`) is one trial: the success rates and
the paired tests count whole sequences, and the per-step columns (:class:`StepSummary`) count its steps. For an
ordinary suite (one step per trial) the per-step rates equal the per-trial ones.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

from jointpnp_cli.bench.aggregate import failure_counts, paired_rows, step_failure_counts, summarize
from jointpnp_cli.bench.html import write_report_html
from jointpnp_cli.bench.manifest import TRIALS, read_manifest
from jointpnp_cli.bench.trials_csv import read_trials

SUMMARY_COLUMNS = (
    "suite",
    "method",
    "n",
    "grasp_success_rate",
    "grasp_ci_low",
    "grasp_ci_high",
    "grasps_attempted",
    "grasp_success_of_attempted",
    "place_success_rate",
    "place_ci_low",
    "place_ci_high",
    "likelihood_mean",
    "plan_time_mean_s",
    "plan_time_sd_s",
    "plan_time_median_s",
    "n_timeout",
    "n_error",
    "total_time_mean_s",
    "total_time_sd_s",
    "total_time_median_s",
    "steps_total",
    "step_place_rate",
    "step_place_ci_low",
    "step_place_ci_high",
    "step_grasp_rate",
    "mean_steps_placed",
)
PAIRED_COLUMNS = (
    "suite",
    "method",
    "baseline",
    "outcome",
    "n_pairs",
    "method_only",
    "baseline_only",
    "both",
    "p_value",
)


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return "" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def write_csv(path: Path, columns: tuple[str, ...], rows: list[dict[str, Any]]) -> Path:
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(columns)
        writer.writerows([[_cell(row[c]) for c in columns] for row in rows])
    return path


def write_report(run_dir: Path) -> list[Path]:
    """Every report file of ``run_dir``; returns their paths."""
    from jointpnp_cli.bench.plots import write_plots
    from jointpnp_cli.bench.summary_md import summary_markdown

    run_dir = Path(run_dir)
    table = read_trials(run_dir / TRIALS)
    manifest = read_manifest(run_dir)
    summaries = summarize(table.records)
    paired = paired_rows(table.records)
    paths = [
        write_csv(run_dir / "summary.csv", SUMMARY_COLUMNS, [s.row() for s in summaries]),
        write_csv(run_dir / "paired.csv", PAIRED_COLUMNS, [p.row() for p in paired]),
    ]
    failures = failure_counts(table.records), step_failure_counts(table.records)
    md = summary_markdown(run_dir, table, manifest, summaries, paired, *failures)
    (run_dir / "summary.md").write_text(md, encoding="utf-8")
    paths.append(run_dir / "summary.md")
    paths += write_plots(run_dir, table.records, summaries)
    return [*paths, write_report_html(run_dir, table.records, summaries, paired)]
