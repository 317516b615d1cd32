"""Configuration: dataclass schemas for every config group, registered in Hydra's ConfigStore.

``compose(overrides)`` reads ``conf/config.yaml`` with Hydra's compose API, checks every value
against these schemas and returns a typed :class:`Config`. Any problem — an unknown key, a value
of the wrong type, a value out of range, a malformed override — becomes an :class:`InputError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydra import compose as hydra_compose
from hydra import initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.errors import HydraException, MissingConfigException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.schemas.grasp import (
    GraspConfigGroup,
    GraspDataConfig,
    GraspModelConfig,
    GraspQuickConfig,
    GraspTrainConfig,
)
from jointpnp_cli.schemas.motion import ExecutionConfig, MotionConfig, OutcomeConfig, PipelineConfig
from jointpnp_cli.schemas.scenes import ClutterPackSuite, ScenesConfig, SequenceSuite, UnreachableTargetSuite
from jointpnp_cli.schemas.sim import (
    CameraConfig,
    PerceptionConfig,
    PhysicsConfig,
    RenderConfig,
    RobotConfig,
    SDFConfig,
    SimConfig,
)

__all__ = [
    "CONF_DIR",
    "REPO_ROOT",
    "CameraConfig",
    "ClutterPackSuite",
    "Config",
    "ExecutionConfig",
    "GraspConfigGroup",
    "GraspDataConfig",
    "GraspModelConfig",
    "GraspQuickConfig",
    "GraspTrainConfig",
    "MotionConfig",
    "OutcomeConfig",
    "PerceptionConfig",
    "PhysicsConfig",
    "PipelineConfig",
    "PlanningConfig",
    "RenderConfig",
    "RobotConfig",
    "SDFConfig",
    "ScenesConfig",
    "SequenceSuite",
    "SimConfig",
    "SolverConfig",
    "UnreachableTargetSuite",
    "compose",
]

REPO_ROOT = Path(__file__).resolve().parents[1]
CONF_DIR = REPO_ROOT / "conf"


@dataclass
class SolverConfig:
    """Augmented-Lagrangian solver (``planning/solver.py``): outer PHR loop over scipy L-BFGS-B."""

    outer_iters: int = 40  # outer (multiplier/penalty) iterations, as the authors' MAX_ITERS
    inner_iters: int = 100  # L-BFGS-B iterations per outer iteration
    mu0: float = 10.0  # initial penalty
    rho: float = 10.0  # penalty growth when the violation did not shrink enough
    shrink: float = 0.25  # required violation ratio (new / old) to keep the penalty
    mu_max: float = 1.0e8
    lambda_max: float = 1.0e8  # multiplier clip
    tol: float = 1.0e-3  # feasible: every constraint violation ≤ tol (the authors' FP_PRECISION)
    ftol: float = 1.0e-6  # outer stop: relative objective change …
    xtol: float = 1.0e-6  # … or largest step (units of x)
    stall_iters: int = 3  # stop after this many outer iterations at mu_max without progress
    inner_gtol: float = 1.0e-7  # L-BFGS-B projected-gradient tolerance
    inner_ftol: float = 1.0e-12  # L-BFGS-B relative merit-change tolerance
    memory: int = 20  # L-BFGS-B correction pairs
    batched: bool = True  # several inits: one L-BFGS-B run on the stacked vector (else one after another)


@dataclass
class PlanningConfig:
    """The pick-and-place problem, its initialisation and the methods (``planning/``); m, rad, s.

    Cost = w_grasp·(−log F − grasp.model.w_prior·log MDN) + w_place·α·H (+ w_joint_reg·‖q_place − q_grasp‖²).
    Clearances are signed distances to the sensed scene (soft-min over points, temperature ``temperature``).
    """

    # The pick-and-place problem's scale: constraints in m (violations ~1e-2) against costs ~1, so the penalty
    # starts at 1e3 (at 10 the first outer iterations trade clearance for grasp cost); the outer loop stops once
    # feasible and f moves < 1e-3 (SDF-based gradients make the last digits jitter); inner solves stop at 50 steps
    # or a relative merit change < 1e-6 (1e-12 doubled the evaluations for the same optima, benchmarks/perf_plan.py).
    solver: SolverConfig = field(
        default_factory=lambda: SolverConfig(
            mu0=1.0e3, ftol=1.0e-3, xtol=1.0e-3, inner_iters=50, inner_gtol=1.0e-5, inner_ftol=1.0e-6
        )
    )
    method: str = "joint"  # joint | sequential | sampling (`pnp plan --method` overrides)
    w_grasp: float = 1.0  # weight of the grasp cost −log F − w_prior·log MDN
    w_place: float = 10.0  # weight of the placement cost α·H (H in m² for target: ½‖Δxy‖²)
    w_joint_reg: float = 0.0  # ‖q_place − q_grasp‖² (rad²); the authors' regulariser is off too
    object_clearance: float = 0.015  # carried object vs the place scene
    hand_clearance: float = 0.025  # hand + wrist spheres at place vs the place scene
    palm_clearance: float = 0.02  # palm shell + wrist spheres at grasp vs the pick object
    finger_clearance: float = 0.0  # finger sweeps at grasp vs the pick object (not inside it)
    clutter_clearance: float = 0.01  # hand at grasp vs other objects near the pick object (when there are any)
    table_clearance: float = 0.01  # palm shell and wrist spheres above every table top, at grasp and at place
    finger_table_clearance: float = -0.02  # finger sweeps vs the table (the sweep over-reaches the real fingers)
    rest_band: float = 0.02  # object centre height at place: rest height … rest height + rest_band
    upright_tol_deg: float = 2.0  # SE(2) tasks: object z axis within this of world z (stack: some object axis)
    stack_tol: float = 0.01  # stack tasks: the object's centre within this of the support's centre (x and y, m)
    temperature: float = 0.003  # soft-min temperature over points (m)
    joint_margin: float = 0.05  # rad: joint bounds are the limits shrunk by this
    object_points: int = 160  # carried-object points (surface of the pick object's SDF), at most
    object_spacing: float = 0.015  # their spacing
    palm_spacing: float = 0.03  # hand sampling for the constraints: palm face, shell, finger sweeps
    shell_spacing: float = 0.04
    finger_spacing: float = 0.02
    grasp_samples: int = 64  # MDN draws per initialisation round (palms inside the object box rejected)
    n_inits: int = 6  # initialisations solved (joint: grasp × best place; sequential: per stage)
    place_candidates: int = 24  # ranked free cells IK-checked per grasp
    yaws: int = 8  # yaws of the place prior (evenly spaced over 2π)
    prior_cell: float = 0.01  # place-prior grid cell (m)
    prior_height: float = 0.5  # height band of the place occupancy above the table (m)
    prior_free_sd: float = 0.01  # a cell is occupied where the scene SDF is below this in its band
    prior_separation: float = 0.03  # ranked candidates closer than this (same yaw) are merged
    ik_seeds: int = 6
    sampling_n: int = 450  # sampling: (grasp, place) pairs
    sampling_grasps: int = 30  # … from this many IK-feasible grasps (the rest are place candidates per grasp)
    sampling_refine: int = 3  # best pairs refined (q_place only, grasp fixed)
    sampling_trust: float = 0.15  # rad: refinement stays within q_place ± this
    seed_offset: int = 0  # added to the run seed for the planner's random draws
    threads: int = 1  # torch CPU threads while planning (0: torch's default); tiny batches: 1 is fastest


@dataclass
class Config:
    seed: int = 0
    device: str = "auto"  # auto | cpu | cuda | cuda:N
    sim: SimConfig = field(default_factory=SimConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    sdf: SDFConfig = field(default_factory=SDFConfig)
    robot: RobotConfig = field(default_factory=RobotConfig)
    scenes: ScenesConfig = field(default_factory=ScenesConfig)
    grasp: GraspConfigGroup = field(default_factory=GraspConfigGroup)
    planning: PlanningConfig = field(default_factory=PlanningConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    execution: ExecutionConfig = field(default_factory=ExecutionConfig)
    outcome: OutcomeConfig = field(default_factory=OutcomeConfig)
    pipeline: PipelineConfig = field(default_factory=PipelineConfig)


def register() -> None:
    """Register the schemas so that the YAML files in ``conf/`` are checked against them."""
    cs = ConfigStore.instance()
    cs.store(name="base_config", node=Config)
    cs.store(group="sim", name="base_sim", node=SimConfig)
    cs.store(group="perception", name="base_perception", node=PerceptionConfig)
    cs.store(group="sdf", name="base_sdf", node=SDFConfig)
    cs.store(group="robot", name="base_robot", node=RobotConfig)
    cs.store(group="scenes", name="base_scenes", node=ScenesConfig)
    cs.store(group="planning", name="base_planning", node=PlanningConfig)
    cs.store(group="motion", name="base_motion", node=MotionConfig)
    cs.store(group="execution", name="base_execution", node=ExecutionConfig)


def compose(overrides: list[str] | None = None) -> Config:
    """Resolve ``conf/config.yaml`` with Hydra ``overrides``; raise :class:`InputError` on any problem."""
    return to_config(compose_dict(overrides))


def compose_dict(overrides: list[str] | None = None) -> DictConfig:
    """The resolved (and schema-checked) Hydra config as an OmegaConf node."""
    register()
    overrides = list(overrides or [])
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None, job_name="pnp"):
            return hydra_compose(config_name="config", overrides=overrides)
    except (HydraException, OmegaConfBaseException, ValueError) as exc:
        raise InputError([_problem_from(exc, overrides)]) from None


def to_config(node: DictConfig) -> Config:
    try:
        cfg = OmegaConf.to_object(node)
    except OmegaConfBaseException as exc:
        raise InputError([_problem_from(exc, [])]) from None
    assert isinstance(cfg, Config)
    problems = check(cfg)
    if problems:
        raise InputError(problems)
    return cfg


def to_yaml(cfg: Config) -> str:
    return OmegaConf.to_yaml(OmegaConf.structured(cfg))


def _problem_from(exc: Exception, overrides: list[str]) -> Problem:
    """One readable problem from a Hydra/OmegaConf exception (the root cause names the field)."""
    cause = exc.__cause__ or exc
    key = getattr(cause, "full_key", None) or getattr(exc, "full_key", None)
    lines = [ln.strip() for ln in str(cause).splitlines() if ln.strip() and not ln.startswith(("\t", "See "))]
    noise = ("full_key:", "object_type=", "reference_type=", "Config search path")
    lines = [ln for ln in lines if not ln.startswith(noise)]
    detail = "; ".join(lines[:3]) or type(cause).__name__
    if isinstance(exc, MissingConfigException):
        detail = " ".join(str(exc).split("Config search path")[0].split())
    source = "override " + " ".join(overrides) if overrides else str(CONF_DIR / "config.yaml")
    expected = "an existing key with a value of its type" if key else "key=value overrides of existing keys"
    return Problem(source, str(key) if key else "overrides", expected, detail)


# ----------------------------------------------------------------------------- value checks

_POSITIVE = {
    "sim.camera.width": lambda c: c.sim.camera.width,
    "sim.camera.height": lambda c: c.sim.camera.height,
    "sim.camera.per_table": lambda c: c.sim.camera.per_table,
    "sim.render.width": lambda c: c.sim.render.width,
    "sim.render.height": lambda c: c.sim.render.height,
    "sim.physics.time_step": lambda c: c.sim.physics.time_step,
    "sim.physics.solver_iterations": lambda c: c.sim.physics.solver_iterations,
    "perception.voxel_dim": lambda c: c.perception.voxel_dim,
    "perception.voxel_fill": lambda c: c.perception.voxel_fill,
    "sdf.resolution": lambda c: c.sdf.resolution,
    "sdf.truncation": lambda c: c.sdf.truncation,
    "motion.constrained_delta": lambda c: c.motion.constrained_delta,
    "execution.check_every": lambda c: c.execution.check_every,
}


def check(cfg: Config) -> list[Problem]:
    """Range checks that the type schema cannot express; returns every problem found."""
    src = "config"
    problems = [
        Problem(src, key, "a positive number", str(get(cfg))) for key, get in _POSITIVE.items() if get(cfg) <= 0
    ]
    cam = cfg.sim.camera
    if not 1.0 < cam.fov_deg < 179.0:
        problems.append(Problem(src, "sim.camera.fov_deg", "a field of view in (1, 179) degrees", str(cam.fov_deg)))
    if not 0.0 < cam.near < cam.far:
        problems.append(Problem(src, "sim.camera.near", "0 < near < far", f"{cam.near}, {cam.far}"))
    if cam.depth_noise_std < 0:
        problems.append(Problem(src, "sim.camera.depth_noise_std", "≥ 0", str(cam.depth_noise_std)))
    if cam.renderer not in ("tiny", "opengl"):
        problems.append(Problem(src, "sim.camera.renderer", "one of tiny, opengl", cam.renderer))
    if cfg.perception.voxel_fill > cfg.perception.voxel_dim:
        problems.append(Problem(src, "perception.voxel_fill", "≤ perception.voxel_dim", str(cfg.perception.voxel_fill)))
    if len(cfg.robot.home) != 7 or not all(math.isfinite(v) for v in cfg.robot.home):
        problems.append(Problem(src, "robot.home", "7 finite joint angles (rad)", str(cfg.robot.home)))
    problems += _check_sdf(cfg.sdf)
    problems += _check_solver(cfg.planning.solver)
    problems += _check_planning(cfg.planning)
    problems += _check_grasp_model(cfg.grasp.model, cfg.grasp.train)
    if not _valid_device(cfg.device):
        problems.append(Problem(src, "device", "auto, cpu, cuda or cuda:N", cfg.device))
    return problems


def _check_sdf(sdf: SDFConfig) -> list[Problem]:
    src, out = "config", []
    if sdf.method not in ("brushfire", "edt"):
        out.append(Problem(src, "sdf.method", "one of brushfire, edt", sdf.method))
    if sdf.resolution > 0 and sdf.truncation < 2 * sdf.resolution:
        out.append(Problem(src, "sdf.truncation", "≥ 2 × sdf.resolution", f"{sdf.truncation}"))
    if sdf.padding < 0:
        out.append(Problem(src, "sdf.padding", "≥ 0 (m)", str(sdf.padding)))
    if sdf.close_voxels < 0:
        out.append(Problem(src, "sdf.close_voxels", "≥ 0 (voxels)", str(sdf.close_voxels)))
    if not _valid_device(sdf.device):
        out.append(Problem(src, "sdf.device", "auto, cpu, cuda or cuda:N", sdf.device))
    return out


def _check_grasp_model(m: GraspModelConfig, t: GraspTrainConfig) -> list[Problem]:
    src, out = "config", []
    if not m.channels or len(m.channels) > 5 or min(m.channels) < 1:
        out.append(Problem(src, "grasp.model.channels", "1 to 5 positive conv widths", str(m.channels)))
    if m.components < 1:
        out.append(Problem(src, "grasp.model.components", "≥ 1", str(m.components)))
    if m.w_prior < 0:
        out.append(Problem(src, "grasp.model.w_prior", "≥ 0", str(m.w_prior)))
    if t.class_weight not in ("balanced", "none"):
        out.append(Problem(src, "grasp.train.class_weight", "one of balanced, none", t.class_weight))
    if t.views_per_batch < 1 or t.prior_batch < 1:
        out.append(Problem(src, "grasp.train.views_per_batch", "≥ 1 (and prior_batch ≥ 1)", str(t.views_per_batch)))
    return out


PLANNING_METHODS = ("joint", "sequential", "sampling")


def _check_planning(pl: PlanningConfig) -> list[Problem]:
    key, out = "planning.", []
    if pl.method not in PLANNING_METHODS:
        out.append(Problem("config", key + "method", "one of " + ", ".join(PLANNING_METHODS), pl.method))
    counts = ("object_points", "grasp_samples", "n_inits", "place_candidates", "yaws", "ik_seeds", "sampling_n")
    lengths = ("temperature", "prior_cell", "prior_height", "object_spacing", "palm_spacing", "finger_spacing",
               "stack_tol")  # fmt: skip
    for name in (*counts, "sampling_grasps", "sampling_refine", *lengths, "shell_spacing"):
        if getattr(pl, name) <= 0:
            out.append(Problem("config", key + name, "a positive number", str(getattr(pl, name))))
    for name in ("w_grasp", "w_place", "w_joint_reg", "rest_band", "upright_tol_deg", "joint_margin"):
        if getattr(pl, name) < 0:
            out.append(Problem("config", key + name, "≥ 0", str(getattr(pl, name))))
    return out


def _check_solver(sv: SolverConfig) -> list[Problem]:
    key, out = "planning.solver.", []
    for name in ("outer_iters", "inner_iters", "mu0", "mu_max", "tol", "memory"):
        if getattr(sv, name) <= 0:
            out.append(Problem("config", key + name, "a positive number", str(getattr(sv, name))))
    if sv.rho <= 1.0:
        out.append(Problem("config", key + "rho", "> 1", str(sv.rho)))
    if not 0.0 < sv.shrink < 1.0:
        out.append(Problem("config", key + "shrink", "in (0, 1)", str(sv.shrink)))
    return out


def _valid_device(name: str) -> bool:
    return name in ("auto", "cpu", "cuda") or (name.startswith("cuda:") and name[5:].isdigit())


def torch_device(cfg: Config) -> Any:
    """The torch device the config asks for (``auto``: CUDA when present, else CPU)."""
    import torch

    if cfg.device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(cfg.device)
