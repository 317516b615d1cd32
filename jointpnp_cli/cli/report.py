"""`pnp report`: tables, paired tests and plots from a benchmark folder's ``trials.csv``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from jointpnp_cli.cli.app import app, handles_input_errors, out
from jointpnp_cli.cli.validate import Validation


@app.command("report")
@handles_input_errors
def report(run_dir: Annotated[Path, typer.Argument(help="A benchmark run folder (with trials.csv)")]) -> None:
    """Write summary.csv, summary.md (Wilson intervals, McNemar tests, the paper's numbers) and plots/."""
    from jointpnp_cli.bench.command import report as write_report

    if run_dir.is_dir():  # a missing folder or trials.csv is reported by the report itself
        check = Validation()
        check.folder(run_dir, "run_dir")
        check.done()
    write_report(run_dir, out)
