"""One planning run: sense the scene → SDFs → grasp code → method → :class:`PickPlacePlan` → plan.json + renders.

Every stage is timed (``PickPlacePlan.times``, seconds): ``world`` (build the PyBullet scene), ``sense``
(cameras → clouds), ``sdf`` (object SDF grids, the carried object's points), ``grasp_model`` (load the checkpoint
and encode the view once), ``init`` and ``solve`` (the method's), ``plan`` = sdf + grasp_model + init + solve
(the planner's time from the sensed clouds to the answer) and ``render``.
"""

from __future__ import annotations

import json
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import torch

from jointpnp_cli.config import Config, torch_device
from jointpnp_cli.grasp.model import GraspModel, checkpoint_path, load_checkpoint
from jointpnp_cli.hand_geometry import make_hand_geometry
from jointpnp_cli.kinematics import ArmKinematics
from jointpnp_cli.perception import Observation, sense, voxel_downsample
from jointpnp_cli.planning.costs import PlacementTask, from_scene
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.methods import MethodResult, PlanContext, get_method, verdict
from jointpnp_cli.planning.problem import PlanScene, grasp_vector, invert
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.scene_model import SceneModel, Surroundings
from jointpnp_cli.scene_sdf import SceneSDF, TablePlane
from jointpnp_cli.sdf import SDFGrid, build_object_sdf


@dataclass(frozen=True)
class PickPlacePlan:
    """A planned pick and place, world frame (m, rad); poses are (4, 4) arrays, None where no solution.

    ``q_grasp``/``q_place`` (7,) arm joints, ``preshape`` rad; ``palm_grasp`` = FK(q_grasp), ``palm_place`` =
    FK(q_place); ``palm_in_object`` the grasp in the sensed object frame and ``grasp`` its 7-D model vector;
    ``object_pick`` the sensed object frame, ``object_place`` the planned one (the rigid-grasp coupling);
    ``grasp_probability`` F, ``placement_likelihood`` G = exp(−αH), ``task_cost`` H (m²·…); ``costs`` and
    ``violations`` per term (the joint problem's), ``max_violation``; ``status`` feasible | infeasible |
    no_init | nan | error and ``reason``; ``times`` per stage (s); ``alternatives``: the method's other feasible
    solutions as plans, best first (at most ``pipeline.motion_retries − 1``), to try when this one cannot be
    executed.
    """

    scene: str
    method: str
    status: str
    reason: str
    seed: int
    pick: str = ""
    q_grasp: np.ndarray | None = None
    q_place: np.ndarray | None = None
    preshape: float | None = None
    palm_grasp: np.ndarray | None = None
    palm_place: np.ndarray | None = None
    palm_in_object: np.ndarray | None = None
    grasp: np.ndarray | None = None
    object_pick: np.ndarray | None = None
    object_place: np.ndarray | None = None
    grasp_probability: float | None = None
    placement_likelihood: float | None = None
    task_cost: float | None = None
    costs: dict[str, float] = field(default_factory=dict)
    violations: dict[str, float] = field(default_factory=dict)
    max_violation: float | None = None
    iterations: int = 0
    n_inits: int = 0
    stages: dict[str, str] = field(default_factory=dict)
    times: dict[str, float] = field(default_factory=dict)
    alternatives: tuple[PickPlacePlan, ...] = ()

    @property
    def feasible(self) -> bool:
        return self.status == "feasible"

    def candidates(self) -> tuple[PickPlacePlan, ...]:
        """This plan and its feasible alternatives, best first (empty when infeasible)."""
        return (self, *self.alternatives) if self.feasible else ()

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict (arrays as nested lists); alternatives are counted, not written."""
        out = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()}
        out.pop("alternatives")
        return out | {"n_alternatives": len(self.alternatives)}


# ----------------------------------------------------------------------------- building the problem's scene


@lru_cache(maxsize=4)
def _kinematics(device: str) -> ArmKinematics:
    return ArmKinematics(device=device)


@lru_cache(maxsize=4)
def _checkpoint(path: str, device: str, mtime: float) -> GraspModel:
    return load_checkpoint(path, device)


def load_model(cfg: Config) -> GraspModel:
    """The grasp model of ``grasp.model.checkpoint`` (cached per file and modification time)."""
    path = checkpoint_path(cfg.grasp.model)
    mtime = path.stat().st_mtime if path.is_file() else 0.0
    return _checkpoint(str(path), str(torch_device(cfg)), mtime)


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
    from a :class:`~jointpnp_cli.scene_model.SceneModel` kept over a sequence; default: built from ``obs``), the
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


# ----------------------------------------------------------------------------- planning


def plan_observed(
    scene: SceneSpec, obs: Observation, method: str, cfg: Config, seed: int, times: dict[str, float] | None = None,
    around: Surroundings | None = None,
) -> PickPlacePlan:  # fmt: skip
    """Plan a sensed scene with ``method``; ``times`` (world, sense, …) are carried into the plan; ``around``: the
    pick object's surroundings from a kept scene model (default: built from ``obs``)."""
    times = dict(times or {})
    run = get_method(method)
    rng = np.random.default_rng(seed + cfg.planning.seed_offset)
    start = time.perf_counter()
    pscene = build_plan_scene(scene, obs, cfg, rng, around)
    times["sdf"] = time.perf_counter() - start
    start = time.perf_counter()
    device = torch_device(cfg)
    scorer = GraspScorer.prepare(load_model(cfg), obs.voxels.occupancy, obs.object_frame.dims,
                                 cfg.grasp.model.w_prior, device)  # fmt: skip
    times["grasp_model"] = time.perf_counter() - start
    pl = cfg.planning
    hand = make_hand_geometry(pl.palm_spacing, pl.shell_spacing, pl.finger_spacing, device=device, dtype=torch.float64)
    gen = torch.Generator().manual_seed(seed + pl.seed_offset)
    ctx = PlanContext(pscene, scorer, _kinematics(str(device)), hand, cfg, device, gen)
    result = run(ctx)
    times |= {"init": result.init_time_s, "solve": result.solve_time_s}
    times["plan"] = sum(times[k] for k in ("sdf", "grasp_model", "init", "solve"))
    plan = to_plan(scene, method, seed, ctx, result, times, obs.pick)
    extra = result.alternatives[: max(cfg.pipeline.motion_retries - 1, 0)] if plan.feasible else ()
    others = (to_plan(scene, method, seed, ctx, _alternative(ctx, result, x), times, obs.pick) for x in extra)
    return replace(plan, alternatives=tuple(p for p in others if p.feasible))


def _alternative(ctx: PlanContext, result: MethodResult, x: np.ndarray) -> MethodResult:
    """``result`` with ``x`` as its solution, judged on the joint terms again."""
    status, reason, rep = verdict(ctx, x)
    return replace(result, x=x, status=status, reason=reason, report=rep, alternatives=())


def to_plan(
    scene: SceneSpec, method: str, seed: int, ctx: PlanContext, res: MethodResult, times: dict[str, float], pick: str
) -> PickPlacePlan:
    """The :class:`PickPlacePlan` of a method's result (poses by FK; F, G, H at the solution)."""
    base: dict[str, Any] = {"scene": scene.name, "method": method, "status": res.status, "reason": res.reason,
                            "seed": seed, "pick": pick, "iterations": res.iterations, "n_inits": res.n_inits,
                            "stages": res.stages, "times": times,
                            "object_pick": ctx.scene.object_pose.cpu().numpy()}  # fmt: skip
    if res.x is None or res.report is None:
        return PickPlacePlan(**base)
    x = torch.as_tensor(res.x[None], dtype=torch.float64, device=ctx.device)
    with torch.no_grad():
        palms = ctx.kin.fk(torch.cat([x[:, 7:14], x[:, :7]]))
        palm_obj = invert(ctx.scene.object_pose) @ palms[:1]
        g = grasp_vector(palm_obj, x[:, 14])
        obj = palms[1:] @ invert(palm_obj)
        log_f = float(ctx.scorer.log_success(g)[0])
    from jointpnp_cli.planning.costs import task_cost

    h = float(task_cost(ctx.scene.task, obj)[0])

    def a(t: torch.Tensor) -> np.ndarray:
        return t[0].cpu().numpy()

    return PickPlacePlan(
        **base, q_grasp=res.x[7:14].copy(), q_place=res.x[:7].copy(), preshape=float(res.x[14]),
        palm_grasp=a(palms[:1]), palm_place=a(palms[1:]), palm_in_object=a(palm_obj), grasp=a(g),
        object_place=a(obj), grasp_probability=float(np.exp(log_f)),
        placement_likelihood=float(np.exp(-ctx.scene.task.alpha * h)), task_cost=h, costs=res.report.costs,
        violations=res.report.violations, max_violation=res.report.max_violation,
    )  # fmt: skip


def plan_scene(scene: SceneSpec, method: str, cfg: Config, seed: int | None = None) -> tuple[PickPlacePlan, Any]:
    """Build the world, sense it and plan; returns the plan and the (open) world — close it when done."""
    from jointpnp_cli.sim.world import World

    seed = cfg.seed if seed is None else seed
    get_method(method)
    start = time.perf_counter()
    world = World.build(scene, cfg)
    times = {"world": time.perf_counter() - start}
    try:
        start = time.perf_counter()
        obs = sense(world, cfg, np.random.default_rng(seed))
        times["sense"] = time.perf_counter() - start
        return plan_observed(scene, obs, method, cfg, seed, times), world
    except BaseException:
        world.close()
        raise


# ----------------------------------------------------------------------------- files


def write_plan(plan: PickPlacePlan, out_dir: Path) -> Path:
    """``out_dir/plan.json``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "plan.json"
    path.write_text(json.dumps(plan.to_json(), indent=2, allow_nan=True) + "\n")
    return path


def render_plan(world: Any, plan: PickPlacePlan, cfg: Config, out_dir: Path) -> list[Path]:
    """``grasp.png`` (arm at q_grasp, hand at the preshape, fingers open) and ``place.png`` (arm at q_place, the
    pick object carried rigidly from its true pose by FK(q_place)·FK(q_grasp)⁻¹). The world is restored."""
    from jointpnp_cli.geometry import Pose
    from jointpnp_cli.viz import render_scene

    if plan.q_grasp is None or plan.q_place is None or plan.palm_grasp is None or plan.palm_place is None:
        return []
    pick = plan.pick or world.scene.pick.name
    state, body = world.save_state(), world.body_ids[pick]
    pick_pose = world.object_pose(pick).matrix()
    try:
        set_hand(world, float(plan.preshape or 0.0))
        world.set_arm(plan.q_grasp)
        paths = [render_scene(world, cfg, out_dir / "grasp.png")]
        carried = Pose.from_matrix(plan.palm_place @ np.linalg.inv(plan.palm_grasp) @ pick_pose)
        world.client.resetBasePositionAndOrientation(body, carried.position.tolist(), carried.quat.tolist())
        world.set_arm(plan.q_place)
        paths.append(render_scene(world, cfg, out_dir / "place.png"))
    finally:
        world.restore_state(state)
    return paths


def set_hand(world: Any, preshape: float) -> None:
    """Teleport the hand open: swivels at ``preshape``, proximal and distal joints at 0."""
    from jointpnp_cli import robot

    for name in robot.HAND_JOINTS:
        value = preshape if name in robot.PRESHAPE_JOINTS else 0.0
        world.client.resetJointState(world.robot_id, world.joint_index[name], value)


@contextmanager
def torch_threads(n: int) -> Iterator[None]:
    """Run with ``n`` torch CPU threads (0: leave torch's setting), restoring the previous count after."""
    before = torch.get_num_threads()
    if n > 0:
        torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


# ----------------------------------------------------------------------------- `pnp plan`


def default_out_dir(scene: SceneSpec) -> Path:
    """``results/plan/<scene>/<YYYYmmdd-HHMMSS>/`` (DESIGN §7)."""
    from jointpnp_cli.config import REPO_ROOT

    return REPO_ROOT / "results" / "plan" / scene.name / time.strftime("%Y%m%d-%H%M%S")


def run_plan(
    scene: SceneSpec, method: str, cfg: Config, out_dir: Path, execute: bool = False
) -> tuple[PickPlacePlan, list[Path]]:
    """`pnp plan`: plan, then write ``config.yaml``, ``plan.json`` and (with a solution) the two renders."""
    from jointpnp_cli.config import to_yaml

    with torch_threads(cfg.planning.threads):
        plan, world = plan_scene(scene, method, cfg)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "config.yaml").write_text(to_yaml(cfg))
        start = time.perf_counter()
        paths = render_plan(world, plan, cfg, out_dir)
        plan = replace(plan, times=plan.times | {"render": time.perf_counter() - start})
    finally:
        world.close()
    return plan, [write_plan(plan, out_dir), *paths]


def print_summary(plan: PickPlacePlan, console: Any) -> None:
    """A short table: status, F, G, H, violations, iterations, times per stage."""
    from rich.table import Table

    def num(v: float | None, fmt: str = ".3f") -> str:
        return "-" if v is None else format(v, fmt)

    table = Table("", "value", title=f"plan {plan.scene} ({plan.method})", show_header=False)
    colour = "green" if plan.feasible else "red"
    table.add_row("status", f"[{colour}]{plan.status}[/]" + (f" — {plan.reason}" if plan.reason else ""))
    table.add_row("grasp probability F", num(plan.grasp_probability))
    table.add_row("placement likelihood G", num(plan.placement_likelihood))
    table.add_row("task cost H", num(plan.task_cost, ".4g"))
    table.add_row("max violation", num(plan.max_violation, ".2e"))
    worst = {k: v for k, v in plan.violations.items() if v > 0}
    table.add_row("violations", ", ".join(f"{k} {v:.1e}" for k, v in worst.items()) or "none")
    table.add_row("costs", ", ".join(f"{k} {v:.3f}" for k, v in plan.costs.items()) or "-")
    table.add_row("inits / outer iterations", f"{plan.n_inits} / {plan.iterations}")
    table.add_row("times (s)", ", ".join(f"{k} {v:.2f}" for k, v in plan.times.items()))
    console.print(table)
