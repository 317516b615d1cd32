"""`pnp train-grasp`: simulate grasps, train and check the grasp model (:mod:`jointpnp_cli.grasp.command`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from jointpnp_cli.cli.app import Overrides, app, handles_input_errors, out, quiet_pybullet
from jointpnp_cli.cli.validate import Validation
from jointpnp_cli.errors import Problem


def validate(out_dir: Path | None, quick: bool, workers: int | None, skip_data: bool, overrides: list[str]) -> None:
    """One pass over the run's config (with the ``--quick`` profile), its folders and options (exit 2 with every
    problem found) before the long grasp-data simulation starts."""
    from jointpnp_cli.grasp.command import resolve_config
    from jointpnp_cli.grasp.data import data_root
    from jointpnp_cli.grasp.model import checkpoint_path

    check = Validation()
    check.positive(workers, "--workers")
    base = check.config(overrides)
    if base is not None:
        folder = out_dir or checkpoint_path(base.grasp.model).parent
        check.folder(folder, "--out")
        cfg = check.attempt(resolve_config, overrides, quick, folder)
        if cfg is not None:
            check.folder(data_root(cfg), "grasp.data.out_dir")
            missing = [data_root(cfg) / s for s in ("train", "val") if skip_data and not (data_root(cfg) / s).is_dir()]
            expected = "grasp data of a previous run (train/ and val/ shards); leave out --skip-data to make it"
            check.add(Problem("--skip-data", "grasp.data.out_dir", expected, f"{path}: none found") for path in missing)
    check.done()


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

    validate(out_dir, quick, workers, skip_data, overrides or [])
    quiet_pybullet()
    run(out_dir, quick, workers, skip_data, overrides or [], out)
