"""`pnp render`: a scene with the robot, optionally its sensed clouds and an SDF slice, to PNG files."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer
from rich.console import Console

from jointpnp_cli.cli.app import OutPng, Overrides, app, handles_input_errors, out, quiet_pybullet
from jointpnp_cli.cli.validate import Validation
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.scene.spec import SceneSpec

if TYPE_CHECKING:
    from jointpnp_cli.perception.sense import Observation


def render_scene_file(
    scene_path: Path, out_png: Path | None, clouds: bool, sdf: bool, overrides: list[str], console: Console
) -> list[Path]:
    """`pnp render`: build the scene, sense it if asked, draw it (and a slice of its SDF) to PNGs."""
    from jointpnp_cli.perception.sense import sense
    from jointpnp_cli.sim.world import World
    from jointpnp_cli.viz.scene import render_scene as draw

    check = Validation()
    cfg, scene = check.config(overrides), check.scene(scene_path)
    if scene is not None:
        out_png = out_png or REPO_ROOT / "results" / "render" / f"{scene.name}.png"
        check.folder(out_png.parent, "--out")
    check.done()
    assert cfg is not None and scene is not None and out_png is not None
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
    from jointpnp_cli.viz.sdf import save_sdf_slice_png

    scene_sdf = observed_scene_sdf(obs, [TablePlane.from_spec(t) for t in scene.tables], cfg)
    points = side_grasp_hand_points(cfg, obs.object_frame.pose.position, obs.object_frame.dims)
    z = float(obs.object_frame.pose.position[2])
    title = f"{scene.name}: SDF slice at z = {z:.3f} m, hand points (side grasp)"
    return save_sdf_slice_png(scene_sdf, out, z=z, hand_points_world=points, title=title)


def side_grasp_hand_points(cfg: Config, center: np.ndarray, dims: np.ndarray) -> np.ndarray:
    """The configured robot's planning hand points (world, m) in the open hand of :func:`side_grasp_palm`."""
    import torch

    from jointpnp_cli.robot.hand_geometry import hand_points
    from jointpnp_cli.robot.hand_model import robot_hand_geometry
    from jointpnp_cli.robot.spec import robot_spec

    palm = side_grasp_palm(center, dims)
    hand = robot_hand_geometry(robot_spec(cfg.robot), dtype=torch.float64)
    return np.asarray(hand_points(0.0, hand).numpy() @ palm[:3, :3].T + palm[:3, 3])


def side_grasp_palm(center: np.ndarray, dims: np.ndarray, gap: float = 0.02) -> np.ndarray:
    """(4, 4) world pose of a palm facing the object from the robot's side, thumb-finger axis horizontal."""
    approach = np.array([center[0], center[1], 0.0]) / max(float(np.hypot(center[0], center[1])), 1e-9)
    y_axis = np.array([0.0, 0.0, 1.0])
    palm = np.eye(4)
    palm[:3, :3] = np.column_stack([approach, y_axis, np.cross(approach, y_axis)])
    palm[:3, 3] = center - approach * (float(np.max(dims[:2])) / 2 + gap)
    return palm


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
    quiet_pybullet()
    render_scene_file(scene, out_png, clouds, sdf, overrides or [], out)
