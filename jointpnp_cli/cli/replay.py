"""`pnp replay`: one benchmark trial again, exactly as its run ran it (:mod:`jointpnp_cli.bench.replay`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from jointpnp_cli.cli.app import app, handles_input_errors, out, quiet_pybullet


@app.command("replay")
@handles_input_errors
def replay(
    run_dir: Annotated[Path, typer.Argument(help="A benchmark run folder")],
    scene: Annotated[str, typer.Argument(help="The trial's scene name")],
    method: Annotated[str, typer.Argument(help="The trial's method")],
    repeat: Annotated[int, typer.Argument(help="The trial's repeat")] = 0,
) -> None:
    """Re-run one trial of a benchmark (the run's config, scene copy and seed) into RUN_DIR/replays/ and say
    whether it reproduced its row (every column but the times). Exit 0 when it did, 1 when not."""
    from jointpnp_cli.bench.replay import replay as run_replay

    quiet_pybullet()
    with out.status(f"replaying {scene} with {method} (repeat {repeat}) …"):
        result = run_replay(run_dir, scene, method, repeat)
    out.print(f"files in {result.out_dir}")
    if result.reproduced:
        out.print(f"[green]reproduced[/]: the replay's record equals the row of {run_dir / 'trials.csv'}")
        return
    table = Table("column", "run", "replay", title="not reproduced")
    for column, (was, now) in result.differences.items():
        table.add_row(column, str(was), str(now))
    out.print(table)
    raise typer.Exit(1)
