"""The problem's scene from the sensed clouds: the pick object's SDF grid and surface points, the surroundings'
field, the tables, the placement region and the task (:class:`~jointpnp_cli.planning.problem.PlanScene`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import torch

from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.scene_model import SceneModel, Surroundings
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane
from jointpnp_cli.mapping.sdf_grid import SDFGrid, build_object_sdf
from jointpnp_cli.perception.cloud import voxel_downsample
from jointpnp_cli.perception.sense import Observation
from jointpnp_cli.planning.costs import PlacementTask, from_scene
from jointpnp_cli.planning.problem import PlanScene
from jointpnp_cli.scene.spec import SceneSpec


def surface_points(grid: SDFGrid, spacing: float, limit: int, rng: np.random.Generator) -> np.ndarray:
    """Up to ``limit`` points (M, 3) on the object's surface in its own frame: the grid's inner shell
    (−voxel < sd ≤ 0), thinned to ``spacing``."""
    values = grid.values.detach().cpu().numpy()  # (Z, Y, X)
    k, j, i = np.nonzero((values <= 0) & (values > -grid.voxel))
    pts = grid.origin.cpu().numpy() + np.column_stack([i, j, k]) * grid.voxel
    pts = voxel_downsample(pts, spacing)
    if len(pts) > limit:
        pts = pts[np.sort(rng.choice(len(pts), limit, replace=False))]
    return pts


def build_plan_scene(
    scene: SceneSpec, obs: Observation, cfg: Config, rng: np.random.Generator, around: Surroundings | None = None
) -> PlanScene:
    """The problem's scene from the sensed clouds: the pick object's SDF and points, the others' SDF (``around``:
    from a :class:`~jointpnp_cli.mapping.scene_model.SceneModel` kept over a sequence; default: built from ``obs``), the
    task. On a stack the placement surface is the support's top: region = its centre ± ``planning.stack_tol``."""
    device = torch_device(cfg)
    around = around or SceneModel.from_observation(scene, obs, cfg, exclude=(obs.pick,)).surroundings(obs.pick)
    tables = tuple(TablePlane.from_spec(t) for t in scene.tables)
    pick_table = scene.table(scene.object(obs.pick).on)
    frame = obs.object_frame
    pick_grid = build_object_sdf(obs.Z_O.points, frame.matrix(), cfg.sdf, table_z=pick_table.top_z).to(device)
    pick_field = SceneSDF((), cfg.sdf.truncation)
    pick_field.add(pick_grid, name=obs.pick)
    region_table = scene.table(scene.task.region)
    region = scene.task.bounds or region_table.bounds()
    place_top = region_table.top_z
    points = surface_points(pick_grid, cfg.planning.object_spacing, cfg.planning.object_points, rng)
    dims = tuple(float(d) for d in frame.dims)
    if around.support is not None:
        sup, tol = around.support, cfg.planning.stack_tol
        region = (sup.xy[0] - tol, sup.xy[0] + tol, sup.xy[1] - tol, sup.xy[1] + tol)
        place_top = sup.top
        tables += () if sup.plane is None else (sup.plane,)

    def t(a: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(np.asarray(a, dtype=np.float64), device=device)

    return PlanScene(
        object_pose=t(frame.matrix()),
        object_dims=(dims[0], dims[1], dims[2]),
        object_points=t(points),
        rest_height=float(frame.pose.position[2]) - pick_table.top_z,
        pick_field=pick_field,
        env_field=around.env,
        tables=tables,
        region=(float(region[0]), float(region[1]), float(region[2]), float(region[3])),
        place_top=place_top,
        clutter_at_pick=around.clutter_at_pick,
        task=placement_task(scene, dims, around),
    )


def placement_task(scene: SceneSpec, dims: Sequence[float], around: Surroundings | None = None) -> PlacementTask:
    """The task cost of placing an object of box ``dims`` (m) in ``scene``; on a stack, onto ``around.support``."""
    task = from_scene(scene, dims)
    if around is None or around.support is None:
        return task
    return replace(task, support_xy=around.support.xy, support_top=around.support.top)
