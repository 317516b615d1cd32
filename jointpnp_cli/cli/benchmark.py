"""`pnp benchmark`: the suite × scene × method × repeat grid on Dask (:mod:`jointpnp_cli.bench.command`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from jointpnp_cli.cli.app import Overrides, app, handles_input_errors, out, quiet_pybullet


@app.command("benchmark")
@handles_input_errors
def benchmark(
    suite: Annotated[
        str | None, typer.Option(help="Suite(s), comma-separated (default: unreachable_target,clutter_pack)")
    ] = None,
    method: Annotated[
        str | None, typer.Option(help="Methods, comma-separated (default: joint,sequential,sampling)")
    ] = None,
    n_scenes: Annotated[int | None, typer.Option(help="Scenes per suite; beyond the committed ones, generated")] = None,
    repeats: Annotated[int | None, typer.Option(help="Repeats of every scene × method (default 1)")] = None,
    workers: Annotated[int | None, typer.Option(help="LocalCluster worker processes (default: CPU count)")] = None,
    scheduler: Annotated[str | None, typer.Option(help="Address of a running Dask scheduler, tcp://HOST:PORT")] = None,
    out_dir: Annotated[Path | None, typer.Option("--out", help="Run folder (default: results/benchmark/...)")] = None,
    resume: Annotated[Path | None, typer.Option(help="Continue the run in this folder (its rows are kept)")] = None,
    timeout: Annotated[
        float | None, typer.Option(help="Seconds per trial before a timeout row (default 900; 0: none)")
    ] = None,
    scenes: Annotated[
        str | None,
        typer.Option(help="Your own scene files, folders or globs, comma-separated: suites by their suite field"),
    ] = None,
    video: Annotated[
        str | None, typer.Option(help="execution.mp4 per trial: failures (default), all or none (pipeline.video)")
    ] = None,
    pictures: Annotated[
        str | None,
        typer.Option(
            help="PNGs per trial: final (default: final.png, the report's thumbnail), all or none (pipeline.pictures)"
        ),
    ] = None,
    trial_fn: Annotated[str | None, typer.Option(hidden=True, help="module:function of the trial (tests)")] = None,
    overrides: Overrides = None,
) -> None:
    """Run the suite × scene × method × repeat grid on Dask, one trials.csv row per trial, then the report.

    Ctrl-C keeps the rows written; `--resume DIR` runs only the trials without a row.
    """
    from jointpnp_cli.bench.command import BenchmarkArgs
    from jointpnp_cli.bench.command import benchmark as run_benchmark

    quiet_pybullet()
    videos = () if resume is not None and video is None else (f"pipeline.video={video or 'failures'}",)
    pngs = () if resume is not None and pictures is None else (f"pipeline.pictures={pictures or 'final'}",)
    args = BenchmarkArgs(
        suite, method, n_scenes, repeats, workers, scheduler, out_dir, resume, timeout, trial_fn,
        (*videos, *pngs, *(overrides or ())), tuple(Path(p) for p in (scenes or "").split(",") if p.strip()),
    )  # fmt: skip
    try:
        run_benchmark(args, out)
    except KeyboardInterrupt:
        raise typer.Exit(130) from None
