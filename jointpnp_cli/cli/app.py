"""The `pnp` command line (Typer). Thin: parse arguments, compose the config, call the library.

Every command takes trailing Hydra overrides, e.g. ``pnp render scene.yaml sim.camera.width=640``.
Bad input (a scene file, a config value, an override) is reported with file, field and expectation,
and exits with code 2 — never a traceback.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console

from jointpnp_cli.errors import InputError

app = typer.Typer(
    help="jointpnp: plan a grasp and its placement together, and measure it in PyBullet.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
scenes_app = typer.Typer(help="Generate and check scene files.", no_args_is_help=True)
config_app = typer.Typer(help="Inspect the configuration.", no_args_is_help=True)
app.add_typer(scenes_app, name="scenes")
app.add_typer(config_app, name="config")

out = Console()
err = Console(stderr=True)
F = TypeVar("F", bound=Callable[..., Any])

Overrides = Annotated[
    list[str] | None, typer.Argument(help="Hydra overrides, e.g. sim.camera.width=640 seed=3", show_default=False)
]


def handles_input_errors(fn: F) -> F:
    """Turn :class:`InputError` into a clear message and exit code 2."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            for problem in exc.problems:
                err.print(f"[bold red]error:[/] {problem}", highlight=False, soft_wrap=True)
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]


def quiet_pybullet() -> None:
    """Import pybullet with its C-level banner silenced (see :mod:`jointpnp_cli.scene.bullet`)."""
    import jointpnp_cli.scene.bullet  # noqa: F401


# ----------------------------------------------------------------------------- config


@config_app.command("show")
@handles_input_errors
def config_show(overrides: Overrides = None) -> None:
    """Print the resolved configuration (after overrides) as YAML."""
    from jointpnp_cli.config.compose import compose, to_yaml

    out.print(to_yaml(compose(overrides)), end="", highlight=False, markup=False)


# ----------------------------------------------------------------------------- scenes


@scenes_app.command("generate")
@handles_input_errors
def scenes_generate(
    suite: Annotated[str, typer.Option(help="Suite: unreachable_target, clutter_pack, inline, stack, quickstart")],
    n: Annotated[int | None, typer.Option(help="Number of scenes (default: the suite's size in the config)")] = None,
    seed: Annotated[int | None, typer.Option(help="Suite seed (default: scenes.seed of the config)")] = None,
    out_dir: Annotated[Path | None, typer.Option("--out", help="Folder to write (default: scenes/<suite>)")] = None,
    overrides: Overrides = None,
) -> None:
    """Generate a suite of physically valid scenes from a seed and write them as YAML."""
    from jointpnp_cli.cli import commands

    commands.generate_scenes(suite, n, seed, out_dir, overrides or [], out)


@scenes_app.command("check")
@handles_input_errors
def scenes_check(
    args: Annotated[list[str], typer.Argument(help="Scene files or folders (searched recursively), then overrides")],
    physics: Annotated[bool, typer.Option(help="Also build each scene in PyBullet and check that it rests")] = True,
) -> None:
    """Validate scene files: schema, references, models; with --physics, that they rest without overlap."""
    from jointpnp_cli.cli import commands

    quiet_pybullet()
    paths = [Path(a) for a in args if "=" not in a]
    commands.check_scenes(paths, physics, [a for a in args if "=" in a], out)


# ----------------------------------------------------------------------------- pictures


OutPng = Annotated[Path | None, typer.Option("--out", help="PNG to write (default: results/render/<name>.png)")]


@app.command("render")
@handles_input_errors
def render(
    scene: Annotated[Path, typer.Argument(help="Scene YAML file")],
    out_png: OutPng = None,
    clouds: Annotated[bool, typer.Option(help="Draw the sensed point clouds over the render")] = False,
    sdf: Annotated[bool, typer.Option(help="Also write <out>_sdf.png: a slice of the sensed scene's SDF")] = False,
    overrides: Overrides = None,
) -> None:
    """Render a scene with the robot (and, with --clouds, the sensed points) to a PNG.

    With --sdf, also a horizontal slice of the signed distance field built from the sensed clouds, at the
    pick object's mid-height, with the hand's collision points drawn for a side grasp of the pick object.
    """
    from jointpnp_cli.cli import commands

    quiet_pybullet()
    commands.render_scene(scene, out_png, clouds, sdf, overrides or [], out)


# ----------------------------------------------------------------------------- grasp model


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
    from jointpnp_cli.cli import commands

    quiet_pybullet()
    commands.train_grasp(out_dir, quick, workers, skip_data, overrides or [], out)


# ----------------------------------------------------------------------------- planning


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
    overrides: Overrides = None,
) -> None:
    """Plan one pick and place and execute it in PyBullet: sense, SDF, grasp model, the method's optimisation,
    OMPL motions, physical execution; write plan.json, outcome.json and pictures (scene, grasp, place, final).

    Exit 0 when the object was grasped and placed (with --no-execute: when a feasible plan was found), 1 when a
    stage failed (the stage and its reason are printed), 2 on bad input.
    """
    from jointpnp_cli.cli import commands

    quiet_pybullet()
    code = commands.plan(scene, method, execute, out_dir, overrides or [], out, gui)
    if code:
        raise typer.Exit(code)


# ----------------------------------------------------------------------------- benchmark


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
    trial_fn: Annotated[str | None, typer.Option(hidden=True, help="module:function of the trial (tests)")] = None,
    overrides: Overrides = None,
) -> None:
    """Run the suite × scene × method × repeat grid on Dask, one trials.csv row per trial, then the report.

    Ctrl-C keeps the rows written; `--resume DIR` runs only the trials without a row.
    """
    from jointpnp_cli.bench.command import BenchmarkArgs
    from jointpnp_cli.bench.command import benchmark as run_benchmark

    quiet_pybullet()
    args = BenchmarkArgs(
        suite, method, n_scenes, repeats, workers, scheduler, out_dir, resume, timeout, trial_fn, tuple(overrides or ())
    )
    try:
        run_benchmark(args, out)
    except KeyboardInterrupt:
        raise typer.Exit(130) from None


@app.command("report")
@handles_input_errors
def report(run_dir: Annotated[Path, typer.Argument(help="A benchmark run folder (with trials.csv)")]) -> None:
    """Write summary.csv, summary.md (Wilson intervals, McNemar tests, the paper's numbers) and plots/."""
    from jointpnp_cli.bench.command import report as write_report

    write_report(run_dir, out)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
