"""`pnp plan`: plan one scene (and by default execute it in physics), print the tables, write the files."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from jointpnp_cli.cli.app import Overrides, app, handles_input_errors, out, quiet_pybullet
from jointpnp_cli.cli.validate import Validation
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.scene.spec import SceneSpec


def plan_scene_file(
    scene_path: Path,
    method: str | None,
    execute: bool,
    out_dir: Path | None,
    overrides: list[str],
    console: Console,
    gui: bool = False,
) -> int:
    """`pnp plan`: plan one scene (and by default execute it), print the summary, write the files.

    Returns the exit code: planning only, 0 with a feasible plan and 1 without; executed, 0 when the object was
    grasped and placed, 1 otherwise (the failing stage and its reason are printed)."""
    cfg, scene, name, folder = validated(scene_path, method, out_dir, overrides + (["sim.gui=true"] if gui else []))
    return (_plan_and_execute if execute else _plan_only)(scene, name, cfg, folder, console)


def validated(
    scene_path: Path, method: str | None, out_dir: Path | None, overrides: list[str]
) -> tuple[Config, SceneSpec, str, Path]:
    """The config, the scene, the method and the output folder, after one pass over all of them (exit 2 with
    every problem found, before any world is built)."""
    from jointpnp_cli.trial.plan_only import default_out_dir

    check = Validation()
    cfg = check.config(overrides)
    scene = check.scene(scene_path)
    name = method or (cfg.planning.method if cfg is not None else None)
    folder = out_dir or (default_out_dir(scene) if scene is not None else None)
    check.folder(folder, "--out")
    check.pipeline(cfg, [name] if name else [])
    check.done()
    assert cfg is not None and scene is not None and name is not None and folder is not None
    return cfg, scene, name, folder


def _plan_only(scene: SceneSpec, method: str, cfg: Config, folder: Path, console: Console) -> int:
    from jointpnp_cli.perception.cloud import SensingError
    from jointpnp_cli.trial.plan_only import run_plan
    from jointpnp_cli.trial.report import print_summary

    try:
        result, paths = run_plan(scene, method, cfg, folder)
    except SensingError as exc:
        console.print(f"[bold red]no plan[/]: sensing failed: {exc}", highlight=False)
        return 1
    print_summary(result, console)
    for path in paths:
        console.print(f"wrote {path}")
    if not result.feasible:
        console.print(f"[bold red]no feasible plan[/] ({result.status}): {result.reason}", highlight=False)
        return 1
    return 0


def _plan_and_execute(scene: SceneSpec, method: str, cfg: Config, folder: Path, console: Console) -> int:
    from jointpnp_cli.trial.report import print_outcome, print_summary
    from jointpnp_cli.trial.run import trial

    with console.status(f"planning and executing {scene.name} with {method} …"):
        result = trial(scene, method, cfg, cfg.seed, folder)
    if result.plan is not None:
        print_summary(result.plan, console)
    print_outcome(result, console)
    for path in result.files:
        console.print(f"wrote {path}")
    rec = result.record
    if not (rec.grasp_success and rec.place_success):
        console.print(f"[bold red]failed[/] at {rec.failure_stage}: {rec.failure_reason}", highlight=False)
        return 1
    return 0


@app.command("plan")
@handles_input_errors
def plan(
    scene: Annotated[Path, typer.Argument(help="Scene YAML file")],
    method: Annotated[str | None, typer.Option(help="joint, sequential or sampling (default: planning.method)")] = None,
    execute: Annotated[
        bool, typer.Option(help="Execute the plan in PyBullet (OMPL motions, physics); --no-execute plans only")
    ] = True,
    out_dir: Annotated[
        Path | None,
        typer.Option("--out", help="Folder for plan.json, outcome.json, pictures (default: results/plan/...)"),
    ] = None,
    gui: Annotated[bool, typer.Option(help="Show PyBullet's window while executing (needs a display)")] = False,
    video: Annotated[bool, typer.Option(help="Write execution.mp4 (pipeline.video_fps frames per sim second)")] = False,
    overrides: Overrides = None,
) -> None:
    """Plan one pick and place and execute it in PyBullet: sense, SDF, grasp model, the method's optimisation,
    OMPL motions, physical execution; write plan.json, outcome.json and pictures (scene, grasp, place, final).

    Exit 0 when the object was grasped and placed (with --no-execute: when a feasible plan was found), 1 when a
    stage failed (the stage and its reason are printed), 2 on bad input.
    """
    quiet_pybullet()
    extra = ["pipeline.video=all"] if video else []
    code = plan_scene_file(scene, method, execute, out_dir, [*extra, *(overrides or [])], out, gui)
    if code:
        raise typer.Exit(code)
