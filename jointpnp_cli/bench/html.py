"""``report.html``: one self-contained page per benchmark folder, opened from disk (no server, no network).

It holds the summary and paired tables, the plots, and one row per trial with its thumbnails (scene, grasp, place,
final), its video when there is one, status, failure stage and reason, filterable by suite, method and failure
reason (a few lines of inline JavaScript). Images and videos are linked relative to the folder, so the page keeps
working when the folder is moved or copied whole.
"""

from __future__ import annotations

import html
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from jointpnp_cli.bench.aggregate import MethodSummary, PairedRow
from jointpnp_cli.trial.record import TrialRecord

THUMBNAILS = ("scene.png", "grasp.png", "place.png", "final.png")
VIDEO = "execution.mp4"
PLOTS = ("success.png", "likelihood.png", "runtime.png", "executions.png", "steps.png")
STYLE = """
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse;margin:.6em 0}
td,th{border:1px solid #ccc;padding:.25em .5em;font-size:.9em;text-align:left}th{background:#f3f3f3}
img.thumb{height:90px}img.plot{max-width:48%;margin:.3em}.ok{color:#187a18}.failed{color:#b00020}
select{margin-right:1em}
"""
FILTER_JS = """
function applyFilters(){const f={};document.querySelectorAll('select[data-key]').forEach(s=>f[s.dataset.key]=s.value);
document.querySelectorAll('#trials tbody tr').forEach(r=>{r.style.display=Object.keys(f).every(
k=>f[k]===''||r.dataset[k]===f[k])?'':'none';});}
"""


def trial_folder(record: TrialRecord) -> str:
    """The trial's artefact folder relative to the run folder."""
    return f"trials/{record.scene}__{record.method}__{record.repeat}"


def _esc(value: Any) -> str:
    if isinstance(value, float):
        return "" if math.isnan(value) else f"{value:.3g}"
    return html.escape(str(value))


def _table(columns: Sequence[str], rows: Sequence[Sequence[Any]], ident: str = "") -> str:
    head = "".join(f"<th>{_esc(c)}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in rows)
    return f"<table{f' id={ident!r}' if ident else ''}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _summary(summaries: Sequence[MethodSummary]) -> str:
    rows = [
        [_esc(s.suite), _esc(s.method), _esc(s.n), f"{_esc(r['grasp_success_rate'])} [{_esc(r['grasp_ci_low'])}, "
         f"{_esc(r['grasp_ci_high'])}]", f"{_esc(r['place_success_rate'])} [{_esc(r['place_ci_low'])}, "
         f"{_esc(r['place_ci_high'])}]", _esc(r["likelihood_mean"]), _esc(r["plan_time_median_s"]),
         _esc(r["total_time_median_s"])]
        for s in summaries
        for r in [s.row()]
    ]  # fmt: skip
    cols = ("suite", "method", "n", "grasp success [95% CI]", "place success [95% CI]", "likelihood",
            "plan time median (s)", "trial time median (s)")  # fmt: skip
    return _table(cols, rows)


def _paired(paired: Sequence[PairedRow]) -> str:
    keys = ("suite", "method", "baseline", "outcome", "n_pairs", "method_only", "baseline_only", "p_value")
    rows = [[_esc(p.row()[k]) for k in keys] for p in paired]
    return _table(("suite", "method", "baseline", "outcome", "pairs", "only method", "only baseline", "p"), rows)


def _media(run_dir: Path, folder: str) -> tuple[str, str]:
    """The thumbnails' and the video's cells of one trial (only files that exist are linked)."""
    thumbs = "".join(
        f'<a href="{folder}/{name}"><img class="thumb" src="{folder}/{name}" alt="{name}"></a>'
        for name in THUMBNAILS
        if (run_dir / folder / name).is_file()
    )
    video = f'<a href="{folder}/{VIDEO}">video</a>' if (run_dir / folder / VIDEO).is_file() else ""
    return thumbs, video


def _trial_rows(run_dir: Path, records: Sequence[TrialRecord]) -> str:
    rows = []
    for r in records:
        folder = trial_folder(r)
        thumbs, video = _media(run_dir, folder)
        placed = "ok" if r.place_success else "failed"
        reason = r.failure_reason or ""
        failure = _esc(f"{r.failure_stage}: {reason}" if reason else "")
        cells = [_esc(r.suite), _esc(r.scene), _esc(r.method), _esc(r.repeat), _esc(r.seed), _esc(r.status),
                 f'<span class="{placed}">{"placed" if r.place_success else "not placed"}</span>', failure,
                 _esc(r.total_time_s), thumbs, video]  # fmt: skip
        data = f'data-suite="{_esc(r.suite)}" data-method="{_esc(r.method)}" data-reason="{_esc(reason or "-")}"'
        rows.append(f"<tr {data}>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    cols = ("suite", "scene", "method", "repeat", "seed", "status", "placed", "failure", "time (s)", "pictures",
            "video")  # fmt: skip
    head = "".join(f"<th>{c}</th>" for c in cols)
    return f'<table id="trials"><thead><tr>{head}</tr></thead><tbody>{"".join(rows)}</tbody></table>'


def _filters(records: Sequence[TrialRecord]) -> str:
    values = {
        "suite": sorted({r.suite for r in records}),
        "method": sorted({r.method for r in records}),
        "reason": sorted({r.failure_reason or "-" for r in records}),
    }
    out = []
    for key, options in values.items():
        opts = '<option value="">all</option>' + "".join(f'<option value="{_esc(v)}">{_esc(v)}</option>'
                                                         for v in options)  # fmt: skip
        out.append(f'<label>{key} <select data-key="{key}" onchange="applyFilters()">{opts}</select></label>')
    return "<p>" + "".join(out) + "</p>"


def report_html(
    run_dir: Path, records: Sequence[TrialRecord], summaries: Sequence[MethodSummary], paired: Sequence[PairedRow]
) -> str:
    """The page's HTML text."""
    plots = "".join(
        f'<a href="plots/{p}"><img class="plot" src="plots/{p}" alt="{p}"></a>'
        for p in PLOTS
        if (run_dir / "plots" / p).is_file()
    )
    title = f"jointpnp benchmark: {html.escape(run_dir.name)}"
    return (
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{title}</title><style>{STYLE}</style>"
        f"<script>{FILTER_JS}</script></head><body><h1>{title}</h1>"
        f"<h2>Summary</h2>{_summary(summaries)}<h2>Joint against each baseline (exact McNemar)</h2>"
        f"{_paired(paired)}<h2>Plots</h2>{plots}<h2>Trials ({len(records)})</h2>{_filters(records)}"
        f"{_trial_rows(run_dir, records)}</body></html>\n"
    )


def write_report_html(
    run_dir: Path, records: Sequence[TrialRecord], summaries: Sequence[MethodSummary], paired: Sequence[PairedRow]
) -> Path:
    """``<run_dir>/report.html``."""
    path = run_dir / "report.html"
    path.write_text(report_html(run_dir, records, summaries, paired), encoding="utf-8")
    return path
