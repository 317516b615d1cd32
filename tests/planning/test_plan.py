"""`pnp plan` end to end (--no-execute): every method plans the quickstart scene feasibly, writes plan.json and
the renders, and the plan is feasible when checked independently in PyBullet against the TRUE objects.

The grasp model is a small one trained here in seconds on the heuristic sampler's grasps (labels: sampled = 1,
randomly turned and shifted copies = 0), so the MDN proposes the same kinds of top and side grasps as the
shipped model; the test does not depend on the (long) real training.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import torch
from grasp_synthetic import box_voxels
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.config import GraspDataConfig, GraspModelConfig, GraspTrainConfig
from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import Pose
from jointpnp_cli.grasp.model import save_checkpoint
from jointpnp_cli.grasp.sampler import sample_grasps
from jointpnp_cli.grasp.train import ViewData, fit_model
from jointpnp_cli.planning.methods.registry import METHOD_NAMES
from jointpnp_cli.robot import iiwa7_reflex as robot
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.sim.world import World

QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"
PENETRATION = 0.005  # m
runner = CliRunner()
FAST = ["planning.n_inits=4", "planning.sampling_n=150", "planning.sampling_grasps=15", "planning.sampling_refine=2",
        "sim.render.width=320", "sim.render.height=240"]  # fmt: skip


@dataclass(frozen=True)
class _Data:
    voxels: np.ndarray
    dims: np.ndarray
    view_of_grasp: np.ndarray
    grasps: np.ndarray
    labels: np.ndarray


def _heuristic_data(seed: int, n_boxes: int = 12, per_box: int = 60) -> _Data:
    rng = np.random.default_rng(seed)
    cfg = GraspDataConfig()
    vox, dims, view, grasps, labels = [], [], [], [], []
    for b in range(n_boxes):
        d = rng.uniform([0.04, 0.04, 0.08], [0.1, 0.12, 0.25])
        vox.append(box_voxels(d, rng))
        dims.append(d)
        for fg in sample_grasps(d, np.array([-1.0, 0.3]), -d[2] / 2, per_box, cfg, rng):
            v = fg.grasp.vector()
            turned = Rotation.from_euler("xyz", v[3:6]) * Rotation.from_rotvec(rng.normal(0, 1.2, 3))
            bad = np.r_[v[:3] + rng.normal(0, 0.06, 3), turned.as_euler("xyz"), v[6]]
            grasps += [v, bad]
            labels += [1, 0]
            view += [b, b]
    return _Data(np.stack(vox), np.array(dims, np.float32), np.array(view), np.array(grasps, np.float32),
                 np.array(labels, np.uint8))  # fmt: skip


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    mcfg = GraspModelConfig(channels=[4, 8, 8], feature_dim=16, object_hidden=32, grasp_hidden=32, head_hidden=32,
                            prior_hidden=32)  # fmt: skip
    tcfg = GraspTrainConfig(epochs=4, prior_epochs=60, views_per_batch=4)
    train, val = ViewData.from_dataset(_heuristic_data(0)), ViewData.from_dataset(_heuristic_data(1, 3))
    model, _ = fit_model(mcfg, tcfg, train, val, torch.device("cpu"))
    return save_checkpoint(model, tmp_path_factory.mktemp("ckpt") / "grasp_voxel.pt")


def _plan(args: list[str], checkpoint: Path) -> tuple[int, str]:
    result = runner.invoke(app, ["plan", *args, f"grasp.model.checkpoint={checkpoint}", *FAST])
    return result.exit_code, result.output


# ----------------------------------------------------------------------------- exit codes


def test_bad_method_and_missing_files_exit_2(tmp_path: Path, checkpoint: Path) -> None:
    code, out = _plan([str(QUICKSTART), "--method", "nope", "--no-execute", "--out", str(tmp_path)], checkpoint)
    assert code == 2 and "joint, sequential, sampling" in out
    assert _plan([str(tmp_path / "none.yaml"), "--no-execute"], checkpoint)[0] == 2
    result = runner.invoke(app, ["plan", str(QUICKSTART), "--no-execute", f"grasp.model.checkpoint={tmp_path}/x.pt"])
    assert result.exit_code == 2 and "pnp train-grasp" in result.output


@pytest.mark.sim
def test_no_feasible_plan_exits_1_with_the_reason(tmp_path: Path, checkpoint: Path) -> None:
    """A clearance no placement can meet: the place prior finds nothing, exit 1, the reason printed and saved."""
    code, out = _plan([str(QUICKSTART), "--no-execute", "--out", str(tmp_path), "planning.object_clearance=2.0"],
                      checkpoint)  # fmt: skip
    assert code == 1 and "no feasible plan" in out
    plan = json.loads((tmp_path / "plan.json").read_text())
    assert plan["status"] == "no_init" and "placement" in plan["reason"]


# ----------------------------------------------------------------------------- feasible plans, checked in PyBullet


@pytest.mark.sim
@pytest.mark.slow
@pytest.mark.parametrize("method", METHOD_NAMES)
def test_quickstart_plan_is_feasible_in_pybullet(method: str, tmp_path: Path, checkpoint: Path) -> None:
    code, out = _plan([str(QUICKSTART), "--method", method, "--no-execute", "--out", str(tmp_path)], checkpoint)
    assert code == 0, out
    plan = json.loads((tmp_path / "plan.json").read_text())
    for key in ("status", "max_violation", "method", "q_grasp", "q_place", "preshape", "costs", "times"):
        assert key in plan
    assert plan["status"] == "feasible" and plan["method"] == method and plan["max_violation"] <= 1e-3
    assert {"init", "solve", "plan", "sdf"} <= set(plan["times"])
    assert (tmp_path / "grasp.png").stat().st_size > 0 and (tmp_path / "place.png").stat().st_size > 0
    check_in_pybullet(plan, compose([]))
    if method == "joint":  # the check is not vacuous: the same plan with the object pushed 3 cm into the table fails
        sunk = np.asarray(plan["palm_place"])
        sunk[2, 3] -= 0.03
        with pytest.raises(AssertionError):
            check_in_pybullet({**plan, "palm_place": sunk.tolist()}, compose([]))


def check_in_pybullet(plan: dict, cfg: object) -> None:
    """Against the true objects: at q_grasp the palm is at FK and the open hand penetrates nothing by > 5 mm; at
    q_place, with the object carried rigidly, neither object nor hand penetrates the scene and the object rests
    upright on the place table inside the region."""
    scene = load_scene(QUICKSTART)
    with World.build(scene, cfg) as world:  # type: ignore[arg-type]
        c, rid, pick = world.client, world.robot_id, world.body_ids[scene.pick.name]
        assert rid is not None
        links = _hand_links(world)
        _set_hand(world, plan["preshape"])
        world.set_arm(plan["q_grasp"])
        palm = c.getLinkState(rid, world.joint_index[_joint_of(world, robot.PALM_LINK)], computeForwardKinematics=1)
        assert np.allclose(palm[4], np.asarray(plan["palm_grasp"])[:3, 3], atol=1e-4)
        others = [b for n, b in world.body_ids.items() if n != scene.pick.name] + list(world.table_ids.values())
        assert _depth(c, rid, links, [pick, *others]) <= PENETRATION
        pick_pose = world.object_pose(scene.pick.name).matrix()
        carried = np.asarray(plan["palm_place"]) @ np.linalg.inv(np.asarray(plan["palm_grasp"])) @ pick_pose
        pose = Pose.from_matrix(carried)
        c.resetBasePositionAndOrientation(pick, pose.position.tolist(), pose.quat.tolist())
        world.set_arm(plan["q_place"])
        assert _depth(c, rid, links, others) <= PENETRATION
        assert max(_pair_depth(c, pick, b) for b in others) <= PENETRATION
        _assert_resting_inside(c, pick, scene, carried @ np.linalg.inv(pick_pose))


def _joint_of(world: World, link: str) -> str:
    c = world.client
    for j in range(c.getNumJoints(world.robot_id)):
        info = c.getJointInfo(world.robot_id, j)
        if info[12].decode() == link:
            return str(info[1].decode())
    raise KeyError(link)


def _hand_links(world: World) -> list[int]:
    names = {*robot.HAND_LINKS, "iiwa_link_6", "iiwa_link_7"}
    c = world.client
    return [j for j in range(c.getNumJoints(world.robot_id)) if c.getJointInfo(world.robot_id, j)[12].decode() in names]


def _set_hand(world: World, preshape: float) -> None:
    for name in robot.HAND_JOINTS:
        value = preshape if name in robot.PRESHAPE_JOINTS else 0.0
        world.client.resetJointState(world.robot_id, world.joint_index[name], value)


def _depth(c: object, rid: int, links: list[int], bodies: list[int]) -> float:
    """Deepest penetration (m, ≥ 0) of the robot links into the bodies."""
    deepest = 0.0
    for body in bodies:
        for link in links:
            pts = c.getClosestPoints(rid, body, 0.0, linkIndexA=link)  # type: ignore[attr-defined]
            deepest = max(deepest, -min((p[8] for p in pts), default=0.0))
    return deepest


def _pair_depth(c: object, a: int, b: int) -> float:
    pts = c.getClosestPoints(a, b, 0.0)  # type: ignore[attr-defined]
    return max(0.0, -min((p[8] for p in pts), default=0.0))


def _assert_resting_inside(c: object, body: int, scene: object, motion: np.ndarray) -> None:
    """On the region's table, inside it (the AABB bounds the body), and turned about z only (``motion``: the
    carry transform)."""
    task = scene.task  # type: ignore[attr-defined]
    table = scene.table(task.region)  # type: ignore[attr-defined]
    x0, x1, y0, y1 = task.bounds or table.bounds()
    lo, hi = c.getAABB(body)  # type: ignore[attr-defined]
    assert table.top_z - PENETRATION <= lo[2] <= table.top_z + 0.025, lo
    assert lo[0] >= x0 - 0.01 and hi[0] <= x1 + 0.01 and lo[1] >= y0 - 0.01 and hi[1] <= y1 + 0.01, (lo, hi)
    assert math.degrees(math.acos(min(1.0, motion[2, 2]))) < 5.0
