"""`pnp scenes generate` and `pnp scenes check`: write a suite's scenes from its seed; validate scene files."""

from __future__ import annotations

import math
import os
import time
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

from jointpnp_cli.cli.app import Overrides, handles_input_errors, out, quiet_pybullet, scenes_app
from jointpnp_cli.cli.validate import Validation
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.ranges import SEED_MAX
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import Problem
from jointpnp_cli.geometry import euler_from_quat
from jointpnp_cli.scene.files import scene_files
from jointpnp_cli.scene.generate import SUITES, generate_suite, quickstart_scene, write_suite
from jointpnp_cli.scene.spec import SceneSpec, save_scene
from jointpnp_cli.sim.check import Rest, check_scene_physics, rested_scene, settle_scene


def generate_scenes(
    suite: str, n: int | None, seed: int | None, out_dir: Path | None, overrides: list[str], console: Console
) -> list[Path]:
    """`pnp scenes generate`: write a suite's scenes; returns the files written."""
    check = Validation()
    cfg = check.config(overrides)
    if suite not in (*SUITES, "quickstart"):
        check.add([Problem("--suite", "suite", "one of " + ", ".join((*SUITES, "quickstart")), suite)])
    check.positive(n, "--n")
    if seed is not None and not 0 <= seed <= SEED_MAX:
        check.add([Problem("--seed", "seed", f"a whole number in [0, {SEED_MAX}]", str(seed))])
    folder = out_dir or REPO_ROOT / "scenes" / ("examples" if suite == "quickstart" else suite)
    check.folder(folder, "--out")
    check.done()
    assert cfg is not None
    start = time.perf_counter()
    if suite == "quickstart":
        scenes = [quickstart_scene(cfg)]
    else:
        scenes = generate_suite(suite, n, cfg.scenes.seed if seed is None else seed, cfg, check_scene_physics)
    paths = []
    for scene in scenes:
        path = folder / f"{scene.name}.yaml"
        save_scene(scene, path)
        paths.append(path)
    console.print(f"wrote {len(paths)} scenes to {folder} in {time.perf_counter() - start:.1f} s")
    return paths


def check_scenes(
    paths: list[Path], physics: bool, overrides: list[str], console: Console, settle: bool = False, write: bool = False
) -> None:
    """`pnp scenes check`: every problem of every file (and of the config); raises :class:`InputError` if any.
    The physics check (building each scene) is the work: it runs once every file and the config validated.
    With ``settle`` (or ``write``) every object is dropped and left to rest, and how far it moved and tilted is
    reported; with ``write`` each file that then rests without problems gets its rested poses (``xy`` + ``rpy``)."""
    check = Validation()
    cfg = check.config(overrides)
    files, missing = scene_files(paths)
    check.add(missing)
    settle = settle or write
    if settle and not physics:
        check.add([Problem("--no-physics", "--settle", "the physics build (drop --no-physics)", "--no-physics")])
    if write:
        check.add(Problem(str(p), "file", "a scene file that may be written (--write)", "read-only") for p in files
                  if not os.access(p, os.W_OK))  # fmt: skip
    scenes = {path: check.scene(path) for path in files}
    build = physics and cfg is not None and not check.found
    table = Table("scene", "objects", "result", title=f"{len(files)} scene files")
    moves = Table("scene", "object", "moved (mm)", "tilted (°)", "rpy at rest (rad)", title="dropped and left to rest")
    for path, scene in scenes.items():
        found: list[str] = []
        if build and scene is not None and cfg is not None:
            found, rests = settle_scene(scene, cfg, drop_all=settle)
            for rest in rests if settle else []:
                moves.add_row(str(path), *_move_row(rest))
            if write and not found:
                save_scene(rested_scene(scene, rests), path)
        check.add(Problem(str(path), "physics", "a scene that rests without overlap", f) for f in found)
        table.add_row(str(path), *_row(scene, found, build, write and build))
    if settle and build:
        console.print(moves)
    console.print(table)
    check.done()


def _move_row(rest: Rest) -> tuple[str, str, str, str]:
    rpy = " ".join(f"{a:+.2f}" for a in euler_from_quat(rest.pose.quat))
    return rest.name, f"{rest.shift * 1000:.1f}", f"{math.degrees(rest.tilt):.1f}", rpy


def _row(scene: SceneSpec | None, unstable: list[str], built: bool, written: bool = False) -> tuple[str, str]:
    if scene is None:
        return "-", "[red]invalid[/]"
    if unstable:
        return str(len(scene.objects)), "[red]unstable[/]"
    return str(len(scene.objects)), "[green]ok, written[/]" if written else ("[green]ok[/]" if built else "valid")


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
    generate_scenes(suite, n, seed, out_dir, overrides or [], out)


@scenes_app.command("check")
@handles_input_errors
def scenes_check(
    args: Annotated[list[str], typer.Argument(help="Scene files or folders (searched recursively), then overrides")],
    physics: Annotated[bool, typer.Option(help="Also build each scene in PyBullet and check that it rests")] = True,
    settle: Annotated[
        bool, typer.Option(help="Drop every object, let it come to rest, report how far it moved and tilted")
    ] = False,
    write: Annotated[
        bool,
        typer.Option(help="Write the rested poses (xy + rpy) back into each scene file that rests (implies --settle)"),
    ] = False,
) -> None:
    """Validate scene files: schema, references, models; with --physics, that they rest without overlap."""
    quiet_pybullet()
    paths = [Path(a) for a in args if "=" not in a]
    check_scenes(paths, physics, [a for a in args if "=" in a], out, settle=settle, write=write)


def write_committed(root: str | Path | None = None, cfg: Config | None = None) -> list[Path]:
    """(Re)write the committed scenes: ``<root>/<suite>/*.yaml`` at each suite's default size and seed
    (``cfg.scenes``), and ``<root>/examples/quickstart.yaml``. ``root`` defaults to the repo's ``scenes/``::

        python -c "from jointpnp_cli.cli.scenes import write_committed; write_committed()"
    """
    from jointpnp_cli.config.compose import compose
    from jointpnp_cli.config.paths import REPO_ROOT

    cfg = cfg or compose()
    folder = Path(root) if root is not None else REPO_ROOT / "scenes"
    paths = []
    for suite in SUITES:
        paths += write_suite(generate_suite(suite, None, cfg.scenes.seed, cfg, check_scene_physics), folder / suite)
    return paths + write_suite([quickstart_scene(cfg)], folder / "examples")
