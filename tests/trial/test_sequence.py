"""Sequence tasks (issue #8): the kept scene model's incremental SDF update against rebuilds (the same cloud moved,
and a fresh re-sensing), the row of a sequence from its steps, and a real sequence whose failed step stops it."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from jointpnp_cli.bench.runner import trial_seed
from jointpnp_cli.cli.main import app
from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import Pose, yaw_quat
from jointpnp_cli.mapping.scene_model import agreement, box_points, field_values
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane, build_scene_sdf
from jointpnp_cli.mapping.tracking import registration_error
from jointpnp_cli.perception.object_frame import object_frame
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.planning.plan_scene import scene_model
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.scene.spec import load_scene, save_scene
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.record import TrialRecord
from jointpnp_cli.trial.sequence import sequence_record

REPO = Path(__file__).resolve().parents[2]
INLINE = REPO / "scenes" / "inline" / "inline_000.yaml"
STACK = REPO / "scenes" / "stack" / "stack_000.yaml"
STOP = Path(__file__).parents[1] / "data" / "sequence_stop.yaml"
runner = CliRunner()


def _teleport(world: World, name: str, pose: Pose) -> np.ndarray:
    """Put ``name`` at ``pose`` (no physics) and return its world-frame motion (4, 4)."""
    before = world.object_pose(name).matrix()
    world.client.resetBasePositionAndOrientation(world.body_ids[name], pose.position.tolist(), pose.quat.tolist())
    return world.object_pose(name).matrix() @ np.linalg.inv(before)


@pytest.mark.sim
def test_moved_grid_equals_a_rebuild_of_the_moved_cloud_and_of_a_fresh_sensing() -> None:
    """A cup carried to the place table: (1) the moved grid equals a grid rebuilt from the same cloud moved by the
    same motion within one voxel everywhere near its surface in the touched region (the update loses nothing);
    (2) against a fresh re-sensing from the new spot, the model's distances at the newly seen surface agree with
    the rebuild's within one voxel (median; p95 within two: the two views see different sides)."""
    cfg = compose([])
    scene = load_scene(INLINE)
    voxel = cfg.sdf.resolution
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0), pick="cup4")
        model = scene_model(PlanRequest.from_scene(scene), obs, cfg)
        lift = world.object_pose("cup4").position[2]
        motion = _teleport(world, "cup4", Pose(np.array([0.50, 0.30, lift]), yaw_quat(0.7)))
        update_s = model.move("cup4", motion)
        moved = obs.objects["cup4"].points @ motion[:3, :3].T + motion[:3, 3]
        tables = [TablePlane.from_spec(t) for t in scene.tables]  # the same extrusion down to the table
        grid = build_scene_sdf({"cup4": (moved, object_frame(moved).matrix())}, tables, cfg.sdf).grids["cup4"]
        rebuilt = SceneSDF((), cfg.sdf.truncation)
        rebuilt.add(grid)
        region = box_points(model.pose("cup4"), model.dims["cup4"], 0.02, voxel)
        a, b = field_values((model.without(n for n in model.field.grids if n != "cup4"), rebuilt), region, cfg)
        near = (np.abs(a) <= 2 * voxel) | (np.abs(b) <= 2 * voxel)
        assert near.sum() > 500
        assert float(np.abs(a - b)[near].max()) <= voxel
        fresh = sense(world, cfg, np.random.default_rng(1), pick="cup2")
        check = agreement(model, fresh, "cup4", cfg, update_s)
    assert check.n > 100 and check.median_m <= voxel and check.p95_m <= 2 * voxel
    assert check.update_s < 0.02 < check.rebuild_s  # moving a grid vs building every object's grid again


@pytest.mark.sim
def test_a_block_laid_on_its_side_is_moved_in_se3_and_agrees_with_re_sensing() -> None:
    """The stack's tall block turned onto its side and set on the place table: the model (grids unclipped for a
    stack) puts its surface where the cameras now see it (median within one voxel)."""
    cfg = compose([])
    scene = load_scene(STACK)
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0), pick="block5")
        model = scene_model(PlanRequest.from_scene(scene), obs, cfg)
        assert not model.sdf_cfg.clip_at_table
        side = Pose.from_matrix(np.block([[np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), np.c_[[0.45, 0.40, 0.025]]],
                                          [np.zeros((1, 3)), np.ones((1, 1))]]))  # fmt: skip
        model.move("block5", _teleport(world, "block5", side))
        assert model.top("block5") == pytest.approx(0.05, abs=0.006)  # lying: its 5 cm side is vertical
        fresh = sense(world, cfg, np.random.default_rng(1), pick="block1")
        check = agreement(model, fresh, "block5", cfg)
    assert check.n > 50 and check.median_m <= cfg.sdf.resolution


@pytest.mark.sim
@pytest.mark.parametrize(("scene_file", "name", "pose"), [
    (INLINE, "cup4", Pose(np.array([0.50, 0.30, 0.0]), yaw_quat(0.7))),
    (STACK, "block2", Pose(np.array([0.45, 0.40, 0.0]), yaw_quat(-0.4))),
])  # fmt: skip
def test_a_moved_object_is_tracked_by_sensing_to_millimetres(scene_file: Path, name: str, pose: Pose) -> None:
    """The object is carried (teleported upright) to the place table; the tracker starts from a guess 1.5 cm and 5°
    off (a placement that slipped) and registers the kept cloud to a fresh sensing from the place table's cameras:
    the model's pose is within 3 mm of the truth (the true pose only scores it)."""
    cfg = compose([])
    scene = load_scene(scene_file)
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0), pick=name)
        model = scene_model(PlanRequest.from_scene(scene), obs, cfg)
        before = model.pose(name)
        lift = world.object_pose(name).position[2]
        truth = _teleport(world, name, Pose(pose.position + [0.0, 0.0, lift], pose.quat))
        centre = truth @ before
        slip = Pose(np.array([0.012, -0.009, 0.0]), yaw_quat(math.radians(5))).matrix()
        guess = centre @ slip @ np.linalg.inv(centre) @ truth
        other = next(o.name for o in scene.pick_objects if o.name != name)
        reg = model.track(name, guess, sense(world, cfg, np.random.default_rng(1), pick=other).objects[name])
    err_m, _, adds = registration_error(model.clouds[name], model.pose(name), centre)
    assert reg.registered and reg.fitness > 0.5
    assert err_m < 0.003 and adds < 0.003 and reg.correction_m > 0.01


def test_sequence_record_is_the_whole_sequence_and_counts_steps() -> None:
    base = TrialRecord("inline", "s", "joint", 0, 7, "ok")
    ok = TrialRecord("inline", "s", "joint", 0, 7, "ok", grasp_success=True, place_success=True, steps_grasped=1,
                     steps_placed=1, placement_likelihood=0.9, planned_likelihood=1.0, plan_time_s=2.0,
                     plans_tried=2, max_violation=1e-4)  # fmt: skip
    bad = TrialRecord("inline", "s", "joint", 0, 8, "ok", "place", "fell_over", grasp_success=True, steps_grasped=1,
                      planned_likelihood=0.8, plan_time_s=3.0, plans_tried=1, max_violation=2e-4)  # fmt: skip
    row = sequence_record(base, [ok, ok, bad], length=4)
    assert (row.grasp_success, row.place_success, row.steps, row.steps_grasped, row.steps_placed) == (
        False, False, 4, 3, 2)  # fmt: skip
    assert (row.failed_step, row.status, row.failure_stage, row.failure_reason) == (2, "ok", "place", "fell_over")
    assert row.placement_likelihood == pytest.approx((0.9 + 0.9) / 4)
    assert row.planned_likelihood == pytest.approx((1.0 + 1.0 + 0.8) / 3)
    assert (row.plan_time_s, row.plans_tried, row.max_violation) == (7.0, 5, 2e-4)
    assert math.isnan(row.exec_time_s) and row.seed == 7
    whole = sequence_record(base, [ok, ok], length=2)
    assert whole.place_success and whole.grasp_success and whole.failed_step == -1 and whole.failure_reason == ""


@pytest.mark.sim
@pytest.mark.slow
def test_a_failed_step_stops_the_sequence_with_its_reason(tmp_path: Path) -> None:
    """A sequence stops at its first failed step and names it; the steps after it are never tried. Step 2's can
    stands out of reach (no plan); step 1, the tall sugar box, is placed or not by physics (at 68c1978 it falls over
    when the fingers open, issue 14), so the sequence stops at step 1 or step 2 — never later. The trial's
    outcome.json lists the steps tried, names the failed one, and the pictures are written."""
    result = runner.invoke(app, ["plan", str(STOP), "--method", "joint", "--out", str(tmp_path),
                                 "sim.render.width=320", "sim.render.height=240"])  # fmt: skip
    assert result.exit_code == 1, result.output
    out = json.loads((tmp_path / "outcome.json").read_text())
    placed = out["steps_placed"]
    assert out["n_steps"] == 3 and out["failed_step"] == placed <= 1 and not out["place_success"]
    steps = out["steps"]
    assert [s["object"] for s in steps] == ["box", "far_can"][: placed + 1]
    assert steps[-1]["failure_reason"] == out["failure_reason"] != ""
    if placed:  # the box placed: the scene model was checked after it, and the far can has no plan
        assert out["status"] == "plan_failed" and out["failure_stage"] == "plan" and not steps[1]["grasp_success"]
        assert (tmp_path / "steps" / "2_far_can" / "plan.json").is_file()
        check = steps[0]["sdf_check"]
        assert check is not None and check["median_m"] <= check["voxel"]
    else:
        assert not (tmp_path / "steps" / "2_far_can").exists()
    for name in ("steps/1_box/final.png", "steps/1_box/grasp.png", "strip.png"):
        assert (tmp_path / name).is_file(), name
    assert not (tmp_path / "steps" / "3_last_box").exists()


@pytest.mark.sim
@pytest.mark.slow
def test_blocks_are_stacked_each_on_the_one_before(tmp_path: Path) -> None:
    """``pnp plan scenes/stack/stack_003.yaml`` with the benchmark's seed for it (repeat 0): the joint method stacks
    the first block in physics, each placed block resting on the one before and upright, the first lost one carried
    to touchdown and lost at or after its release (measured at 3a39fc4: one placed, the second tips over, 91°, as
    the fingers open — issue 14's release failure; at c215fe5 two, the third 6 cm off the second; since 213a17b
    three, the fourth knocks the stack over as the fingers open, and the arm's move home through the fallen blocks
    throws them: ``exploded`` at ``to_home``; since 5609745, resting objects asleep and woken near the robot, four,
    the fifth knocks the stack over), and the pictures are written."""
    seed = trial_seed(0, "stack", "stack_003", 0)
    result = runner.invoke(app, ["plan", str(STACK.with_name("stack_003.yaml")), "--out", str(tmp_path), f"seed={seed}",
                                 "sim.render.width=320", "sim.render.height=240"])  # fmt: skip
    out = json.loads((tmp_path / "outcome.json").read_text())
    assert result.exit_code == (0 if out["place_success"] else 1), result.output
    assert out["n_steps"] == 5 and out["steps_placed"] >= 1
    lost = [s for s in out["steps"] if not s["place_success"]]
    if lost:  # released, then lost
        phases = [p["name"] for p in lost[0]["execution"]["phases"]]
        assert {"touchdown", "open"} <= set(phases) and lost[0]["failure_stage"] in ("place", "to_home", "settle")
    placed = [s for s in out["steps"] if s["place_success"]]
    assert all(s["outcome"]["tilt_deg"] < 20.0 for s in placed)  # within 20° of each planned orientation
    heights = [np.asarray(s["outcome"]["object_pose"])[2, 3] for s in placed]
    assert all(b > a for a, b in itertools.pairwise(heights))  # each block above the one before
    last = len(placed) + len(lost[:1])  # the steps run: the placed ones and the first lost one, where it stops
    assert (tmp_path / "strip.png").is_file() and (tmp_path / "steps" / f"{last}_block{last}" / "final.png").is_file()


@pytest.mark.sim
@pytest.mark.slow
def test_the_tall_block_is_planned_on_its_side(tmp_path: Path) -> None:
    """SE(3) stacking: planning the tall block (0.2 m) onto the large cube, the joint method lays it on its side
    (its standing axis ends horizontal: the lower stack); the first block is placed by physics."""
    scene = replace_sequence(STACK.with_name("stack_003.yaml"), ("block1", "block5"), tmp_path / "tall.yaml")
    seed = trial_seed(0, "stack", "stack_003", 0)
    runner.invoke(app, ["plan", str(scene), "--out", str(tmp_path / "out"), f"seed={seed}",
                        "sim.render.width=320", "sim.render.height=240"])  # fmt: skip
    out = json.loads((tmp_path / "out" / "outcome.json").read_text())
    assert out["steps"][0]["place_success"]
    plan = json.loads((tmp_path / "out" / "steps" / "2_block5" / "plan.json").read_text())
    assert plan["status"] == "feasible" and abs(np.asarray(plan["object_place"])[2, 2]) < 0.2


def replace_sequence(path: Path, sequence: tuple[str, ...], out: Path) -> Path:
    """A copy of the scene file at ``path`` whose task places only ``sequence``, written to ``out``."""
    scene = load_scene(path)
    save_scene(dataclasses.replace(scene, task=dataclasses.replace(scene.task, sequence=sequence)), out)
    return out
