"""What each `pnp` command does, behind the thin Typer layer of ``cli.py``."""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console
from rich.table import Table

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.scene.spec import SceneSpec, load_scene, save_scene

if TYPE_CHECKING:
    import numpy as np

    from jointpnp_cli.perception.sense import Observation


def generate_scenes(
    suite: str, n: int | None, seed: int | None, out_dir: Path | None, overrides: list[str], console: Console
) -> list[Path]:
    """`pnp scenes generate`: write a suite's scenes; returns the files written."""
    from jointpnp_cli.scene.generate import SUITES, generate_suite, quickstart_scene

    cfg = compose(overrides)
    if suite not in (*SUITES, "quickstart"):
        raise InputError.single("--suite", "suite", "one of " + ", ".join((*SUITES, "quickstart")), suite)
    if n is not None and n < 1:
        raise InputError.single("--n", "n", "a positive number of scenes", str(n))
    start = time.perf_counter()
    if suite == "quickstart":
        scenes = [quickstart_scene(cfg)]
        folder = out_dir or REPO_ROOT / "scenes" / "examples"
    else:
        scenes = generate_suite(suite, n, cfg.scenes.seed if seed is None else seed, cfg)
        folder = out_dir or REPO_ROOT / "scenes" / suite
    paths = []
    for scene in scenes:
        path = folder / f"{scene.name}.yaml"
        save_scene(scene, path)
        paths.append(path)
    console.print(f"wrote {len(paths)} scenes to {folder} in {time.perf_counter() - start:.1f} s")
    return paths


def scene_files(paths: list[Path]) -> list[Path]:
    """Expand folders into the scene YAML files below them (sorted)."""
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            files.extend(sorted(path.rglob("*.yaml")))
        elif path.exists():
            files.append(path)
        else:
            raise InputError.single(str(path), "path", "an existing scene file or folder", "not found")
    return files


def check_scenes(paths: list[Path], physics: bool, overrides: list[str], console: Console) -> None:
    """`pnp scenes check`: every problem of every file; raises :class:`InputError` if any."""
    from jointpnp_cli.scene.generate import check_scene_physics

    cfg = compose(overrides)
    files = scene_files(paths)
    problems: list[Problem] = []
    table = Table("scene", "objects", "result", title=f"{len(files)} scene files")
    for path in files:
        try:
            scene = load_scene(path)
        except InputError as exc:
            problems.extend(exc.problems)
            table.add_row(str(path), "-", "[red]invalid[/]")
            continue
        found = check_scene_physics(scene, cfg) if physics else []
        problems.extend(Problem(str(path), "physics", "a scene that rests without overlap", f) for f in found)
        table.add_row(str(path), str(len(scene.objects)), "[red]unstable[/]" if found else "[green]ok[/]")
    console.print(table)
    if problems:
        raise InputError(problems)


def render_scene(
    scene_path: Path, out_png: Path | None, clouds: bool, sdf: bool, overrides: list[str], console: Console
) -> list[Path]:
    """`pnp render`: build the scene, sense it if asked, draw it (and a slice of its SDF) to PNGs."""
    import numpy as np

    from jointpnp_cli.perception.sense import sense
    from jointpnp_cli.sim.world import World
    from jointpnp_cli.viz.scene import render_scene as draw

    cfg = compose(overrides)
    scene = load_scene(scene_path)
    out_png = out_png or REPO_ROOT / "results" / "render" / f"{scene.name}.png"
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(cfg.seed)) if clouds or sdf else None
        paths = [draw(world, cfg, out_png, clouds=obs if clouds else None)]
    if obs is not None and sdf:
        paths.append(_sdf_slice(scene, obs, cfg, out_png.with_name(out_png.stem + "_sdf.png")))
    for path in paths:
        console.print(f"wrote {path}")
    return paths


def _sdf_slice(scene: SceneSpec, obs: Observation, cfg: Config, out: Path) -> Path:
    """The scene SDF's slice through the pick object's centre, with the hand points of a side grasp."""
    from jointpnp_cli.mapping.scene_sdf import TablePlane, observed_scene_sdf
    from jointpnp_cli.robot.hand_geometry import hand_points
    from jointpnp_cli.viz.sdf import save_sdf_slice_png

    scene_sdf = observed_scene_sdf(obs, [TablePlane.from_spec(t) for t in scene.tables], cfg)
    palm = side_grasp_palm(obs.object_frame.pose.position, obs.object_frame.dims)
    points = hand_points(0.0).double().numpy() @ palm[:3, :3].T + palm[:3, 3]
    z = float(obs.object_frame.pose.position[2])
    title = f"{scene.name}: SDF slice at z = {z:.3f} m, hand points (side grasp)"
    return save_sdf_slice_png(scene_sdf, out, z=z, hand_points_world=points, title=title)


def side_grasp_palm(center: np.ndarray, dims: np.ndarray, gap: float = 0.02) -> np.ndarray:
    """(4, 4) world pose of a palm facing the object from the robot's side, thumb-finger axis horizontal."""
    import numpy as np

    approach = np.array([center[0], center[1], 0.0]) / max(float(np.hypot(center[0], center[1])), 1e-9)
    y_axis = np.array([0.0, 0.0, 1.0])
    palm = np.eye(4)
    palm[:3, :3] = np.column_stack([approach, y_axis, np.cross(approach, y_axis)])
    palm[:3, 3] = center - approach * (float(np.max(dims[:2])) / 2 + gap)
    return palm


def plan(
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
    from jointpnp_cli.planning.methods.registry import get_method
    from jointpnp_cli.trial.plan_only import default_out_dir

    cfg = compose(overrides + (["sim.gui=true"] if gui else []))
    scene = load_scene(scene_path)
    name = method or cfg.planning.method
    get_method(name)
    folder = out_dir or default_out_dir(scene)
    return (_plan_and_execute if execute else _plan_only)(scene, name, cfg, folder, console)


def _plan_only(scene: SceneSpec, method: str, cfg: Config, folder: Path, console: Console) -> int:
    from jointpnp_cli.perception.sense import SensingError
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


def train_grasp(
    out_dir: Path | None, quick: bool, workers: int | None, skip_data: bool, overrides: list[str], console: Console
) -> dict:
    """`pnp train-grasp`: simulate grasps, train and check the grasp model (see :mod:`jointpnp_cli.grasp.command`)."""
    from jointpnp_cli.grasp.command import train_grasp as run

    return run(out_dir, quick, workers, skip_data, overrides, console)
