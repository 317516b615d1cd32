"""Range checks that the type schema cannot express (every problem found, none raised here)."""

from __future__ import annotations

import math

from jointpnp_cli.config.device import valid_device
from jointpnp_cli.config.schema.grasp import (
    GraspModelConfig,
    GraspTrainConfig,
)
from jointpnp_cli.config.schema.planning import PlanningConfig, SolverConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.config.schema.sim import (
    SDFConfig,
)
from jointpnp_cli.errors import Problem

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
    if not valid_device(cfg.device):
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
    if not valid_device(sdf.device):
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


def _check_planning(pl: PlanningConfig) -> list[Problem]:
    key, out = "planning.", []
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
