"""No ground truth reaches planning (issue 15): the planner gets a :class:`PlanRequest` (tables, task, pick name) and
the sensed observation, nothing else of the scene file.

The world is built from the true scene file; the plans from it are compared with plans from a copy of the file whose
every object pose, table, model, scale and mass is garbage (only the tables, the task and the names kept): they must
be identical — for every method on a pack scene (whose cluster used to come from the file's object centres, and
whose pick table from the file's ``on``), and over two steps of a stack sequence (the kept scene model, the
tracked support and its height), the world between the steps moved to the first plan's placement.
"""

from __future__ import annotations

import ast
import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose
from jointpnp_cli.mapping.scene_model import SceneModel
from jointpnp_cli.mapping.scene_sdf import TablePlane
from jointpnp_cli.perception.sense import Observation, sense
from jointpnp_cli.perception.support import table_under
from jointpnp_cli.planning.plan import plan_observed
from jointpnp_cli.planning.plan_scene import scene_model
from jointpnp_cli.planning.request import PlanRequest, TaskRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.scene.spec import SceneSpec, load_scene
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.stages import planned_body_pose

REPO = Path(__file__).resolve().parents[2]
PACK = REPO / "scenes" / "clutter_pack" / "clutter_pack_000.yaml"
STACK = REPO / "scenes" / "stack" / "stack_000.yaml"
FAST = ["planning.n_inits=2", "planning.sampling_n=40", "planning.sampling_grasps=6", "planning.sampling_refine=1",
        "planning.solver.outer_iters=15", "planning.solver.inner_iters=25"]  # fmt: skip


def garbage(scene: SceneSpec, seed: int = 7) -> SceneSpec:
    """``scene`` with every object's pose, table, model, scale and mass replaced by nonsense."""
    rng = np.random.default_rng(seed)
    objects = tuple(
        dataclasses.replace(o, model=f"no/such_model_{i}", on="nowhere", xy=(float(rng.uniform(-9, 9)), float(
            rng.uniform(-9, 9))), yaw=float(rng.uniform(-3, 3)), scale=float(rng.uniform(0.1, 9)), mass=123.0)
        for i, o in enumerate(scene.objects)
    )  # fmt: skip
    return dataclasses.replace(scene, objects=objects)


def same(a: PickPlacePlan, b: PickPlacePlan) -> None:
    """The two plans are identical (but their timings)."""

    def body(p: PickPlacePlan) -> dict[str, Any]:
        out = p.to_json()
        out.pop("times", None)
        return out

    assert json.dumps(body(a), sort_keys=True) == json.dumps(body(b), sort_keys=True)


def test_a_request_holds_no_object_poses() -> None:
    """The request's fields are the tables, the task, the pick name and the scene name; the task's, no pose;
    built from the garbage copy it equals the one from the true file."""
    assert {f.name for f in dataclasses.fields(PlanRequest)} == {"scene_name", "tables", "task", "pick"}
    assert {f.name for f in dataclasses.fields(TaskRequest)} == {
        "cost", "region", "alpha", "bounds", "sequence", "target", "cluster", "line", "stack_xy"}  # fmt: skip
    for path in (PACK, STACK):
        scene = load_scene(path)
        assert PlanRequest.from_scene(garbage(scene)) == PlanRequest.from_scene(scene)


def test_no_stage_below_the_trial_reads_a_scene_file_but_the_request() -> None:
    """Only ``planning/request.py`` (below the world builder and the judge) imports SceneSpec or ObjectSpec."""
    readers = []
    for pkg in ("perception", "mapping", "grasp", "planning", "motion"):
        for path in sorted((REPO / "jointpnp_cli" / pkg).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, ast.ImportFrom) and any(a.name in ("SceneSpec", "ObjectSpec") for a in node.names):
                    readers.append(path.relative_to(REPO).as_posix())
    readers = [r for r in readers if r != "jointpnp_cli/grasp/trial.py"]  # the grasp bench builds its own worlds
    assert readers == ["jointpnp_cli/planning/request.py"]


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose(FAST)


@pytest.mark.sim
@pytest.mark.slow
@pytest.mark.parametrize("method", ["joint", "sequential", "sampling"])
def test_plans_from_a_ground_truth_free_copy_are_identical(method: str, cfg: Config) -> None:
    true = load_scene(PACK)
    with World.build(true, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0))
    plans = [plan_observed(PlanRequest.from_scene(s), obs, method, cfg, 3) for s in (true, garbage(true))]
    same(*plans)


def _step(request: PlanRequest, model: SceneModel, obs: Observation, cfg: Config, seed: int) -> PickPlacePlan:
    """One sequence step's planning as :func:`~jointpnp_cli.trial.sequence.run_sequence` does it."""
    around = model.surroundings(obs.pick, TablePlane.from_spec(table_under(obs.Z_O, request.tables)))
    return plan_observed(request.for_pick(obs.pick), obs, "joint", cfg, seed, around=around)


@pytest.mark.sim
@pytest.mark.slow
def test_a_two_step_sequence_without_ground_truth_plans_the_same(cfg: Config) -> None:
    """Two stack steps: each request keeps its own scene model, tracked by registering the placed block to the
    second sensing; the world is moved to the first plan's placement (teleport and settle) in between."""
    true = load_scene(STACK)
    requests = [PlanRequest.from_scene(s) for s in (true, garbage(true))]
    first, second = (o.name for o in true.pick_objects[:2])
    with World.build(true, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0), pick=first)
        models = [scene_model(r, obs, cfg) for r in requests]
        plans = [_step(r, m, obs, cfg, 11) for r, m in zip(requests, models, strict=True)]
        same(*plans)
        assert plans[0].feasible, plans[0].reason
        put = planned_body_pose(plans[0], world.object_pose(first))
        world.client.resetBasePositionAndOrientation(world.body_ids[first], put.position.tolist(), put.quat.tolist())
        world.settle()
        obs = sense(world, cfg, np.random.default_rng(1), pick=second)
        for plan, model in zip(plans, models, strict=True):
            assert plan.object_place is not None and plan.object_pick is not None
            reg = model.track(first, plan.object_place @ np.linalg.inv(plan.object_pick), obs.objects[first])
            assert reg.registered
            model.placed.append(first)
        assert np.array_equal(models[0].pose(first), models[1].pose(first))
        seen = Pose.from_matrix(models[0].pose(first)).position
        assert np.linalg.norm(seen - world.object_pose(first).position) < 0.01  # the support is where it is
        same(*(_step(r, m, obs, cfg, 12) for r, m in zip(requests, models, strict=True)))
