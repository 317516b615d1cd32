"""What success measures per task (issue 15): an inline step within LINE_TOL of the line and overlapping none of the
cups before it; a stack's centre offset from its support; a pack's achieved bounding-box area."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.footprint import convex_hull, overlap_depth
from jointpnp_cli.execution.outcome import OutcomeReason, _place_failure
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.execution.task_measures import LINE_TOL, OVERLAP_TOL, box_area, line_distance, measure
from jointpnp_cli.planning.costs import PlacementTask
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TaskSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.stages import planned_pack_area

TABLE = TableSpec("table", (0.6, 0.0), (1.2, 1.2), 0.0)
LINE = {"point": [0.5, -0.3], "angle": math.pi / 2}  # the line x = 0.5
CUP_R = 0.033  # ycb/cup_small's outer radius (m)


def test_line_distance_is_the_perpendicular_distance() -> None:
    assert line_distance(np.array([0.53, 7.0]), (0.5, -0.3), math.pi / 2) == pytest.approx(0.03)
    assert line_distance(np.array([1.0, 1.0]), (0.0, 0.0), math.pi / 4) == pytest.approx(0.0, abs=1e-12)
    assert line_distance(np.array([0.0, 1.0]), (0.0, 0.0), 0.0) == pytest.approx(1.0)


def test_overlap_depth_of_squares_and_a_hull() -> None:
    square = convex_hull(np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]], dtype=float))
    assert len(square) == 4  # the inner point is not on the hull
    assert overlap_depth(square, square + [0.9, 0.0]) == pytest.approx(0.1)
    assert overlap_depth(square, square + [1.2, 0.0]) == pytest.approx(-0.2)
    assert overlap_depth(square, square + [1.05, 1.05]) < 0  # diagonal: apart though the boxes' x and y overlap


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose([])


def _inline_world(cfg: Config, cups: dict[str, tuple[float, float]]) -> World:
    objs = tuple(ObjectSpec(n, "ycb/cup_small", TABLE.name, xy, role="pick") for n, xy in cups.items())
    task = TaskSpec("inline", TABLE.name, sequence=tuple(cups), extra={"line": LINE})
    return World.build(SceneSpec("inline_test", "test", 0, (TABLE,), objs, task), cfg, robot=False)


@pytest.fixture(scope="module")
def inline(cfg: Config) -> Iterator[World]:
    """Cups: a on the line, b touching a along it, c 3 cm off the line, d resting half on a's rim."""
    cups = {"a": (0.5, -0.3), "b": (0.5, -0.3 + 2 * CUP_R + 0.001), "c": (0.53, 0.1), "d": (0.9, 0.3)}
    with _inline_world(cfg, cups) as world:
        c = world.client
        c.resetBasePositionAndOrientation(world.body_ids["d"], [0.5 + CUP_R, -0.3, 0.075 + 0.04], [0, 0, 0, 1])
        world.settle()
        yield world


@pytest.mark.sim
def test_inline_measures_the_line_distance_and_overlaps_with_the_cups_before(inline: World) -> None:
    task = inline.scene.task
    a = measure(inline.client, inline.body_ids, task, "a")
    b = measure(inline.client, inline.body_ids, task, "b", placed=("a",))
    c = measure(inline.client, inline.body_ids, task, "c", placed=("a", "b"))
    assert a.line_distance_m < 0.002 and b.line_distance_m < 0.002 and not b.overlaps  # touching is not overlapping
    assert c.line_distance_m == pytest.approx(0.03, abs=0.002) and not c.overlaps
    d = measure(inline.client, inline.body_ids, task, "d", placed=("a", "b", "c"))
    assert "a" in d.overlaps and "c" not in d.overlaps


@pytest.mark.sim
def test_an_inline_step_succeeds_only_on_the_line_and_clear_of_the_cups_before(inline: World, cfg: Config) -> None:
    task, poses = inline.scene.task, inline.object_poses()

    def failure(name: str, placed: tuple[str, ...]) -> str | None:
        ex = Execution(name, 0.0, poses, (), poses)
        m = measure(inline.client, inline.body_ids, task, name, placed)
        judged = _place_failure(ex, inline, inline.scene, task, cfg.outcome, None, poses[name], m)
        return None if judged is None else str(judged.reason)

    assert failure("b", ("a",)) is None
    assert failure("c", ("a", "b")) == OutcomeReason.OFF_LINE  # 3 cm > LINE_TOL
    assert LINE_TOL == 0.02 and OVERLAP_TOL < 0.005


@pytest.mark.sim
def test_stack_offset_and_pack_areas(cfg: Config) -> None:
    """A cube on a cube 1 cm off centre; a cluster of two sugar boxes and a placed can: the areas are those of the
    true footprints (not the margin-padded AABBs)."""
    objs = (
        ObjectSpec("low", "ycb/block_cube", TABLE.name, (0.5, 0.0)),
        ObjectSpec("up", "ycb/block_cube_small", TABLE.name, (0.9, 0.4)),
        ObjectSpec("b1", "ycb/sugar_box", TABLE.name, (0.3, -0.3)),
        ObjectSpec("b2", "ycb/sugar_box", TABLE.name, (0.5, -0.3)),
        ObjectSpec("can", "ycb/soup_can", TABLE.name, (0.4, -0.45)),
    )
    task = TaskSpec("pack", TABLE.name, extra={"cluster": ["b1", "b2"]})
    with World.build(SceneSpec("t", "test", 0, (TABLE,), objs, task), cfg, robot=False) as world:
        c, ids = world.client, world.body_ids
        top = c.getAABB(ids["low"])[1][2]
        c.resetBasePositionAndOrientation(ids["up"], [0.51, 0.0, top + 0.03], [0, 0, 0, 1])
        world.settle()
        stack = measure(c, ids, TaskSpec("stack", TABLE.name), "up", support="low")
        assert stack.support_offset_m == pytest.approx(0.01, abs=0.002)
        pack = measure(c, ids, task, "can")
        empty = box_area(c, [])
    # sugar boxes 0.09 × 0.04 (x × y) at x 0.3, 0.5; the can ⌀0.066 at (0.4, −0.45): x 0.255 … 0.545
    # cluster: x 0.255 … 0.545, y −0.32 … −0.28; with the can y from −0.483
    assert pack.cluster_area_m2 == pytest.approx(0.29 * 0.04, rel=0.03)
    assert pack.pack_area_m2 == pytest.approx(0.29 * 0.203, rel=0.03)
    assert math.isnan(empty) and math.isnan(pack.line_distance_m) and math.isnan(pack.support_offset_m)


def test_the_planned_pack_area_is_the_box_of_the_sensed_cluster_and_the_planned_object() -> None:
    task = PlacementTask("pack", object_dims=(0.1, 0.05, 0.2), cluster_xy=((0.0, 0.0), (0.2, 0.1)))
    place = np.eye(4)
    place[:3, 3] = (0.3, 0.05, 0.1)  # x 0.25 … 0.35, y 0.025 … 0.075
    assert planned_pack_area(task, place) == pytest.approx(0.35 * 0.1)
    place[:2, :2] = [[0.0, -1.0], [1.0, 0.0]]  # turned 90°: x 0.275 … 0.325, y 0 … 0.1
    assert planned_pack_area(task, place) == pytest.approx(0.325 * 0.1)
