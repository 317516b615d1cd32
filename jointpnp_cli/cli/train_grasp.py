"""`pnp train-grasp`: simulate grasps, train and check the grasp model (:mod:`jointpnp_cli.grasp.command`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from jointpnp_cli.cli.app import Overrides, app, handles_input_errors, out, quiet_pybullet


@app.command("train-grasp")
@handles_input_errors
def train_grasp(
    quick: Annotated[bool, typer.Option("--quick", help="Tiny model, data and schedules (tests; ~1 min)")] = False,
    out_dir: Annotated[
        Path | None, typer.Option("--out", help="Folder for grasp_voxel.pt and .json (default: checkpoints/)")
    ] = None,
    workers: Annotated[int | None, typer.Option(help="Data-generation processes (default: grasp.data.workers)")] = None,
    skip_data: Annotated[bool, typer.Option("--skip-data", help="Reuse the existing grasp data only")] = False,
    overrides: Overrides = None,
) -> None:
    """Simulate grasps, train the voxel grasp classifier and MDN prior, evaluate them, write the checkpoint."""
    from jointpnp_cli.grasp.command import train_grasp as run

    quiet_pybullet()
    run(out_dir, quick, workers, skip_data, overrides or [], out)
