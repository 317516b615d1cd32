"""`pnp plan --no-execute`: build the world, sense and plan; write ``config.yaml``, ``plan.json`` and the renders."""

from __future__ import annotations

import json
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.device import torch_threads
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.planning.methods.registry import get_method
from jointpnp_cli.planning.plan import plan_observed
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.viz.plan import render_plan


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
        return plan_observed(PlanRequest.from_scene(scene), obs, method, cfg, seed, times), world
    except BaseException:
        world.close()
        raise


def write_plan(plan: PickPlacePlan, out_dir: Path) -> Path:
    """``out_dir/plan.json``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "plan.json"
    path.write_text(json.dumps(plan.to_json(), indent=2, allow_nan=True) + "\n")
    return path


def default_out_dir(scene: SceneSpec) -> Path:
    """``results/plan/<scene>/<YYYYmmdd-HHMMSS>/`` (DESIGN §7)."""
    from jointpnp_cli.config.paths import REPO_ROOT

    return REPO_ROOT / "results" / "plan" / scene.name / time.strftime("%Y%m%d-%H%M%S")


def run_plan(
    scene: SceneSpec, method: str, cfg: Config, out_dir: Path, execute: bool = False
) -> tuple[PickPlacePlan, list[Path]]:
    """`pnp plan`: plan, then write ``config.yaml``, ``plan.json`` and (with a solution) the two renders."""
    from jointpnp_cli.config.compose import to_yaml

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
