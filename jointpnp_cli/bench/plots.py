"""The report's figures (matplotlib, Agg; no pyplot state), after the paper's §V figures:

* ``success.png``: grasp and place success per method with Wilson 95% intervals, one panel per suite
  (fig:benchmark_suc, fig:pack_suc), the paper's stated place success marked;
* ``likelihood.png``: placement likelihood of every execution for every method (fig:benchmark_cost,
  fig:pack_cost), 0 for failed placements;
* ``runtime.png``: box plots of planning time per method, the paper's mean ± sd beside them;
* ``executions.png``: contact sheet of ``trials/<scene>__<method>__<repeat>/final.png``, executions × methods,
  framed green (placed) or red (fig:execs); a missing image is a grey cell;
* ``steps.png`` (only when a suite has sequence tasks): per sequence suite, the fraction of each method's
  sequences that placed at least k steps, k = 1 … the sequence length.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from jointpnp_cli.bench.aggregate import MethodSummary, by_suite_method, ordered, sequence_suites
from jointpnp_cli.bench.paper import PAPER
from jointpnp_cli.trial.record import TrialRecord

COLOURS = {"joint": "#1f77b4", "sequential": "#ff7f0e", "sampling": "#2ca02c"}
OK, BAD, MISSING = "#2ca02c", "#d62728", "#bbbbbb"


def colour(method: str) -> str:
    return COLOURS.get(method, "#7f7f7f")


def _panels(n: int, width: float = 5.0, height: float = 3.6) -> tuple[Figure, list[Any]]:
    fig = Figure(figsize=(width * max(n, 1), height), layout="constrained")
    axes = fig.subplots(1, max(n, 1), squeeze=False)[0]
    return fig, list(axes)


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path


def success_plot(summaries: Sequence[MethodSummary], path: Path) -> Path:
    suites = list(dict.fromkeys(s.suite for s in summaries))
    fig, axes = _panels(len(suites))
    for ax, suite in zip(axes, suites, strict=False):
        mine = [s for s in summaries if s.suite == suite]
        x = np.arange(2)
        width = 0.8 / max(len(mine), 1)
        for i, s in enumerate(mine):
            rates = [s.grasps / s.n, s.places / s.n] if s.n else [math.nan, math.nan]
            cis = [s.grasp_ci, s.place_ci]
            err = np.array(
                [
                    [r - lo for r, (lo, _) in zip(rates, cis, strict=True)],
                    [hi - r for r, (_, hi) in zip(rates, cis, strict=True)],
                ]
            ).clip(min=0.0)  # Wilson bounds at 0/n and n/n can miss the rate by rounding (5.6e-17 at 0/3)
            pos = x - 0.4 + width * (i + 0.5)
            ax.bar(pos, rates, width, yerr=err, capsize=3, color=colour(s.method), label=f"{s.method} (n={s.n})")
            paper = PAPER.get(suite)
            stated = paper.methods.get(s.method) if paper else None
            if stated is not None and stated.place_success is not None:
                ax.plot(pos[1], stated.place_success, "k*", markersize=10, label=f"paper {s.method} place")
        ax.set_xticks(x, ["grasp success", "place success"])
        ax.set_ylim(0, 1.05)
        ax.set_title(suite)
        ax.legend(fontsize=7, loc="lower left")
    axes[0].set_ylabel("success rate (Wilson 95%)")
    return _save(fig, path)


def steps_plot(summaries: Sequence[MethodSummary], path: Path) -> Path:
    """Per sequence suite, the fraction of each method's sequences with at least k steps placed."""
    suites = sequence_suites(summaries)
    fig, axes = _panels(len(suites))
    for ax, suite in zip(axes, suites, strict=False):
        mine = [s for s in summaries if s.suite == suite]
        longest = max(s.steps.longest for s in mine)
        ks = list(range(1, longest + 1))
        for s in mine:
            reached = [s.steps.reached(k) / s.n for k in ks]
            ax.plot(ks, reached, "o-", color=colour(s.method), label=f"{s.method} (n={s.n})")
        ax.set_xticks(ks)
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(f"{suite}: sequences with ≥ k steps placed")
        ax.set_xlabel("k (steps placed)")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("fraction of sequences")
    return _save(fig, path)


def _executions(methods: dict[str, list[TrialRecord]]) -> list[tuple[str, int]]:
    """The (scene, repeat) executions of a suite, sorted."""
    return sorted({(r.scene, r.repeat) for rows in methods.values() for r in rows})


def likelihood_plot(records: Sequence[TrialRecord], path: Path) -> Path:
    groups = by_suite_method(list(records))
    fig = Figure(figsize=(9, 3.0 * max(len(groups), 1)), layout="constrained")
    axes = fig.subplots(max(len(groups), 1), 1, squeeze=False)[:, 0]
    for ax, (suite, methods) in zip(axes, groups.items(), strict=False):
        execs = _executions(methods)
        index = {e: i + 1 for i, e in enumerate(execs)}
        for k, (method, rows) in enumerate(methods.items()):
            pts = sorted((index[(r.scene, r.repeat)], r.placement_likelihood if r.place_success else 0.0) for r in rows)
            xs = np.array([p[0] for p in pts], dtype=float) + (k - (len(methods) - 1) / 2) * 0.15
            ax.plot(xs, [p[1] for p in pts], "o-", lw=0.6, ms=4, color=colour(method), label=method)
        ax.set_xlim(0.3, len(execs) + 0.7)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(f"{suite}: placement likelihood per execution (0 when the placement failed)")
        ax.set_xlabel("execution (scene, repeat)")
        ax.set_ylabel("likelihood")
        ax.legend(fontsize=7)
    return _save(fig, path)


def runtime_plot(records: Sequence[TrialRecord], path: Path) -> Path:
    groups = by_suite_method(list(records))
    fig, axes = _panels(len(groups))
    for ax, (suite, methods) in zip(axes, groups.items(), strict=False):
        names = list(methods)
        data = [[r.plan_time_s for r in methods[m] if math.isfinite(r.plan_time_s)] or [math.nan] for m in names]
        pos = np.arange(1, len(names) + 1)
        box = ax.boxplot(data, positions=pos, widths=0.45, patch_artist=True)
        for patch, m in zip(box["boxes"], names, strict=True):
            patch.set_facecolor(colour(m))
            patch.set_alpha(0.6)
        paper = PAPER.get(suite)
        for p, m in zip(pos, names, strict=True):
            stated = paper.methods.get(m) if paper else None
            if stated is not None and stated.time_mean_s is not None:
                ax.errorbar(p + 0.35, stated.time_mean_s, yerr=stated.time_sd_s, fmt="kD", ms=5, capsize=3)
        ax.set_xticks(pos, names)
        ax.set_title(f"{suite} (◆ paper mean ± sd)" if paper else suite)
        ax.set_ylabel("planning time (s)")
    return _save(fig, path)


def _thumbnail(path: Path, max_px: int = 320) -> np.ndarray | None:
    from matplotlib.image import imread

    if not path.is_file():
        return None
    try:
        img = imread(path)
    except (OSError, ValueError, SyntaxError):
        return None
    step = max(1, math.ceil(max(img.shape[:2]) / max_px))
    return np.asarray(img[::step, ::step])


def executions_sheet(records: Sequence[TrialRecord], run_dir: Path, path: Path, max_rows: int = 12) -> Path:
    """Executions (suite, scene, repeat) × methods of ``final.png``: the first of each suite, ``max_rows`` in all."""
    by_key = {(r.suite, r.scene, r.repeat, r.method): r for r in records}
    groups = by_suite_method(list(records))
    per_suite = max(1, max_rows // max(len(groups), 1))
    execs = [(suite, *e) for suite, methods in groups.items() for e in _executions(methods)[:per_suite]]
    methods = ordered(list({r.method for r in records}))
    rows, cols = max(len(execs), 1), max(len(methods), 1)
    fig = Figure(figsize=(2.4 * cols + 0.6, 1.9 * rows + 0.4), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False)
    for i, (suite, scene, repeat) in enumerate(execs):
        for j, method in enumerate(methods):
            ax, rec = axes[i, j], by_key.get((suite, scene, repeat, method))
            img = _thumbnail(run_dir / "trials" / f"{scene}__{method}__{repeat}" / "final.png")
            if img is not None:
                ax.imshow(img)
            else:
                ax.set_facecolor(MISSING)
                ax.text(0.5, 0.5, "no image" if rec else "no trial", ha="center", va="center", transform=ax.transAxes)
            frame = MISSING if rec is None else (OK if rec.place_success else BAD)
            for spine in ax.spines.values():
                spine.set_edgecolor(frame)
                spine.set_linewidth(3)
            ax.set_xticks([])
            ax.set_yticks([])
            if i == 0:
                ax.set_title(method, fontsize=9)
            if j == 0:
                ax.set_ylabel(f"{scene}\nr{repeat}", fontsize=7)
    return _save(fig, path)


def write_plots(run_dir: Path, records: Sequence[TrialRecord], summaries: Sequence[MethodSummary]) -> list[Path]:
    plots = Path(run_dir) / "plots"
    paths = [
        success_plot(summaries, plots / "success.png"),
        likelihood_plot(records, plots / "likelihood.png"),
        runtime_plot(records, plots / "runtime.png"),
        executions_sheet(records, Path(run_dir), plots / "executions.png"),
    ]
    if sequence_suites(summaries):
        paths.append(steps_plot(summaries, plots / "steps.png"))
    return paths
