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
    """Import pybullet with its C-level banner silenced (see :mod:`jointpnp_cli.sim.bullet`)."""
    import jointpnp_cli.sim.bullet  # noqa: F401


# ----------------------------------------------------------------------------- config


@config_app.command("show")
@handles_input_errors
def config_show(overrides: Overrides = None) -> None:
    """Print the resolved configuration (after overrides) as YAML."""
    from jointpnp_cli.config import compose, to_yaml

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
    from jointpnp_cli import commands

    commands.generate_scenes(suite, n, seed, out_dir, overrides or [], out)


@scenes_app.command("check")
@handles_input_errors
def scenes_check(
    args: Annotated[list[str], typer.Argument(help="Scene files or folders (searched recursively), then overrides")],
    physics: Annotated[bool, typer.Option(help="Also build each scene in PyBullet and check that it rests")] = True,
) -> None:
    """Validate scene files: schema, references, models; with --physics, that they rest without overlap."""
    from jointpnp_cli import commands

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
    from jointpnp_cli import commands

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
    from jointpnp_cli import commands

    quiet_pybullet()
    commands.train_grasp(out_dir, quick, workers, skip_data, overrides or [], out)


# ----------------------------------------------------------------------------- planning


@app.command("plan")
@handles_input_errors
def plan(
    scene: Annotated[Path, typer.Argument(help="Scene YAML file")],
    method: Annotated[
        str | None, typer.Option(help="joint, sequential or sampling (default: planning.method)")
    ] = None,
    execute: Annotated[bool, typer.Option(help="Execute the plan in PyBullet after planning")] = True,
    out_dir: Annotated[
        Path | None, typer.Option("--out", help="Folder for plan.json and the renders (default: results/plan/...)")
    ] = None,
    overrides: Overrides = None,
) -> None:
    """Plan one pick and place (sense, SDF, grasp model, the method's optimisation); write plan.json and renders.

    Exit 0 with a feasible plan, 1 when the method found none (the reason is printed), 2 on bad input.
    """
    from jointpnp_cli import commands

    quiet_pybullet()
    code = commands.plan(scene, method, execute, out_dir, overrides or [], out)
    if code:
        raise typer.Exit(code)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
