"""The judge's resting check on the true geometry (issue 15): mesh objects put down resting on the table are on the
surface (getAABB put them 3 cm below it), every built-in shape too, and an object held above the table is not."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.footprint import body_points, extents, rests_on_top, surface_gap
from jointpnp_cli.execution.outcome import OutcomeReason, _place_failure
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.execution.task_measures import TaskMeasures
from jointpnp_cli.geometry import Pose
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TaskSpec
from jointpnp_cli.sim.world import World

pytestmark = pytest.mark.sim

MESHES = ("pybullet/random_urdfs/500", "pybullet/teddy_vhacd", "pybullet/objects/mug")
BUILTINS = (  # a box, a cylinder, a sphere, compounds of boxes and cylinders (hollow cups, handles)
    "ycb/sugar_box", "ycb/soup_can", "ycb/softball", "ycb/cup_small", "ycb/mug", "ycb/pitcher", "ycb/block_tall",
)  # fmt: skip
MODELS = MESHES + BUILTINS
TABLE = TableSpec("table", (0.6, 0.0), (1.2, 1.2), 0.0)


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose([])


@pytest.fixture(scope="module")
def world(cfg: Config) -> Iterator[World]:
    """Every model standing on one table (settled), 0.25 m apart, turned by 0.4 rad."""
    objs = tuple(ObjectSpec(f"o{i}", m, TABLE.name, (0.2 + 0.25 * (i % 4), -0.45 + 0.3 * (i // 4)), yaw=0.4)
                 for i, m in enumerate(MODELS))  # fmt: skip
    scene = SceneSpec("surface", "test", 0, (TABLE,), objs, TaskSpec("target", TABLE.name))
    with World.build(scene, cfg, robot=False) as w:
        yield w


def _name(model: str) -> str:
    return f"o{MODELS.index(model)}"


def _ray_top(world: World, body: int) -> float:
    """The highest point of ``body`` hit by vertical rays (an independent measure of the true geometry)."""
    low, high = (np.asarray(v) for v in world.client.getAABB(body))
    xs, ys = np.meshgrid(np.linspace(low[0], high[0], 40), np.linspace(low[1], high[1], 40))
    starts = [[x, y, 1.0] for x, y in zip(xs.ravel(), ys.ravel(), strict=True)]
    hits = world.client.rayTestBatch(starts, [[x, y, -0.5] for x, y, _ in starts])
    return max(h[3][2] for h in hits if h[0] == body)


@pytest.mark.parametrize("model", MODELS)
def test_a_resting_object_touches_the_table_top_and_its_extents_are_its_geometry(world: World, model: str) -> None:
    body, table = world.body_ids[_name(model)], world.table_ids[TABLE.name]
    assert abs(surface_gap(world.client, body, table)) < 0.002
    low, high = extents(world.client, body)
    assert abs(low[2] - TABLE.top_z) < 0.002 and high[2] == pytest.approx(_ray_top(world, body), abs=0.002)
    assert len(body_points(world.client, body)) >= 8


@pytest.mark.parametrize("model", ("pybullet/random_urdfs/500", "pybullet/teddy_vhacd"))
def test_the_aabb_of_a_convex_mesh_reaches_below_the_table(world: World, model: str) -> None:
    """Why the judge no longer uses getAABB: it includes Bullet's collision margin (≈ 3 cm for these hulls)."""
    assert world.client.getAABB(world.body_ids[_name(model)])[0][2] < TABLE.top_z - 0.02


@pytest.mark.parametrize("model", ("pybullet/teddy_vhacd", "pybullet/random_urdfs/500", "ycb/soup_can", "ycb/mug"))
def test_the_judge_puts_a_resting_object_on_the_surface_and_a_raised_one_not(
    world: World, cfg: Config, model: str
) -> None:  # fmt: skip
    name = _name(model)
    body, start = world.body_ids[name], world.object_pose(name)
    ex = Execution(name, 0.0, world.object_poses(), (), world.object_poses())
    task = world.scene.task
    assert _place_failure(ex, world, world.scene, task, cfg.outcome, None, start, TaskMeasures()) is None
    state = world.save_state()
    try:
        up = Pose(start.position + [0.0, 0.0, 0.03], start.quat)
        world.client.resetBasePositionAndOrientation(body, up.position.tolist(), up.quat.tolist())
        assert surface_gap(world.client, body, world.table_ids[TABLE.name]) == pytest.approx(0.03, abs=0.002)
        raised = Execution(name, 0.0, world.object_poses(), (), world.object_poses())
        failure = _place_failure(raised, world, world.scene, task, cfg.outcome, None, up, TaskMeasures())
        assert failure is not None and failure.reason == OutcomeReason.NOT_ON_SURFACE
    finally:
        world.restore_state(state)


def test_resting_on_top_needs_an_upward_contact(world: World) -> None:
    """A can touching the box's side does not rest on it; set on the box's top (and settled) it does; the table
    carries the box, never the other way round."""
    can, box = world.body_ids[_name("ycb/soup_can")], world.body_ids[_name("ycb/block_tall")]
    table, c = world.table_ids[TABLE.name], world.client
    box_pose = world.object_pose(_name("ycb/block_tall"))
    high = extents(c, box)[1]
    state = world.save_state()
    try:
        side = [float(high[0]) + 0.033 + 0.0005, float(box_pose.position[1]), 0.05]  # the can's radius is 0.033
        c.resetBasePositionAndOrientation(can, side, [0, 0, 0, 1])
        assert c.getClosestPoints(can, box, 0.005) and not rests_on_top(c, can, box, 0.005)
        c.resetBasePositionAndOrientation(can, [*box_pose.position[:2].tolist(), float(high[2]) + 0.051], [0, 0, 0, 1])
        world.step(60)
        assert rests_on_top(c, can, box, 0.005) and not rests_on_top(c, box, can, 0.005)
        assert rests_on_top(c, box, table, 0.005) and not rests_on_top(c, table, box, 0.005)
    finally:
        world.restore_state(state)
