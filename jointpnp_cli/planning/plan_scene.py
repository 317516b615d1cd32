"""The problem's scene from the sensed clouds and the :class:`~jointpnp_cli.planning.request.PlanRequest`: the pick
object's SDF grid and surface points, the surroundings' field, the tables, the placement region and the task
(:class:`~jointpnp_cli.planning.problem.PlanScene`). Nothing here reads a scene file: object geometry, the pick
table and a pack cluster's footprint all come from the observation."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace

import numpy as np
import torch

from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.scene_model import SceneModel, Support, Surroundings
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane
from jointpnp_cli.mapping.sdf_grid import SDFGrid, build_object_sdf
from jointpnp_cli.perception.cloud import voxel_downsample
from jointpnp_cli.perception.sense import Observation
from jointpnp_cli.perception.support import table_under
from jointpnp_cli.planning.costs import PlacementTask, from_request
from jointpnp_cli.planning.problem import PlanScene
from jointpnp_cli.planning.request import PlanRequest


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
    request: PlanRequest, obs: Observation, cfg: Config, rng: np.random.Generator, around: Surroundings | None = None
) -> PlanScene:
    """The problem's scene from the sensed clouds and the request (tables, task, pick name): the pick object's SDF
    and points, the others' SDF (``around``: from a :class:`~jointpnp_cli.mapping.scene_model.SceneModel` kept over
    a sequence; default: built from ``obs``), the task. The pick table is the table under the pick object's cloud
    (:func:`~jointpnp_cli.perception.support.table_under`). On a stack the placement surface is the support's top:
    region = its centre ± ``planning.stack_tol``."""
    device = torch_device(cfg)
    pick_table = table_under(obs.Z_O, request.tables)
    around = around or observed_surroundings(request, obs, cfg)
    tables = tuple(TablePlane.from_spec(t) for t in request.tables)
    frame = obs.object_frame
    pick_grid = build_object_sdf(obs.Z_O.points, frame.matrix(), cfg.sdf, table_z=pick_table.top_z).to(device)
    pick_field = SceneSDF((), cfg.sdf.truncation)
    pick_field.add(pick_grid, name=obs.pick)
    region, place_top = request.region, request.region_table.top_z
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
        task=placement_task(request, obs, dims, around),
    )


def stack_foot(request: PlanRequest) -> Support | None:
    """Where a stack task's first block goes (the stack's spot on the region table); None for other tasks."""
    xy = request.task.stack_xy
    if request.task.cost != "stack" or xy is None:
        return None
    return Support(xy, request.region_table.top_z)


def scene_model(request: PlanRequest, obs: Observation, cfg: Config, exclude: Iterable[str] = ()) -> SceneModel:
    """The :class:`SceneModel` of ``obs`` with the request's tables (and, on a stack, its foot)."""
    return SceneModel.from_observation(obs, cfg, request.tables, stack_foot(request), exclude)


def observed_surroundings(request: PlanRequest, obs: Observation, cfg: Config) -> Surroundings:
    """The pick object's surroundings from one observation (no kept model): every other sensed object."""
    model = scene_model(request, obs, cfg, exclude=(obs.pick,))
    return model.surroundings(obs.pick, TablePlane.from_spec(table_under(obs.Z_O, request.tables)))


def cluster_footprint(obs: Observation, names: Iterable[str]) -> tuple[tuple[float, float], ...]:
    """xy points of the sensed footprint of the objects ``names`` (a pack task's cluster): the corners of each
    non-empty cloud's xy bounding box, so the cluster's box is the bounding box of its cloud Z_E (Eq. 8)."""
    out: list[tuple[float, float]] = []
    for name in names:
        cloud = obs.objects.get(name)
        if cloud is None or len(cloud) == 0:
            continue
        lo, hi = cloud.points[:, :2].min(0), cloud.points[:, :2].max(0)
        out += [(float(x), float(y)) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
    return tuple(out)


def placement_task(
    request: PlanRequest, obs: Observation, dims: Sequence[float], around: Surroundings | None = None
) -> PlacementTask:
    """The task cost of placing an object of box ``dims`` (m) as ``request`` asks; a pack's cluster from the sensed
    clouds of ``obs``; on a stack, onto ``around.support``."""
    cluster = cluster_footprint(obs, request.task.cluster) if request.task.cost == "pack" else ()
    if request.task.cost == "pack" and not cluster:
        raise ValueError(f"scene {request.scene_name}: no object of the pack cluster was sensed")
    task = from_request(request, dims, cluster_xy=cluster)
    if around is None or around.support is None:
        return task
    return replace(task, support_xy=around.support.xy, support_top=around.support.top)
