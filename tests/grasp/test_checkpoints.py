"""The shipped grasp models: one per robot in ``conf/robot/``, each for its own hand and meeting the release bar
(held-out test AUC ≥ 0.80, optimised grasps beating heuristic ones in physics, ≤ 15 MB)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from jointpnp_cli.config import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.grasp.config_space import grasp_dim
from jointpnp_cli.grasp.model import checkpoint_path, checkpoint_problems, load_checkpoint
from jointpnp_cli.robot.spec import load_robot

ROBOTS = sorted(p.stem for p in (REPO_ROOT / "conf" / "robot").glob("*.yaml"))


def test_every_robot_has_a_config() -> None:
    assert {"iiwa7_reflex", "panda"} <= set(ROBOTS)


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_shipped_checkpoint_is_the_robots_own(robot: str) -> None:
    cfg = compose([f"robot={robot}"])
    path = checkpoint_path(cfg.grasp.model)
    assert path.is_file() and path.parent == REPO_ROOT / "checkpoints", path
    assert checkpoint_problems(cfg) == []
    model = load_checkpoint(path)
    assert model.norm.dim == grasp_dim(load_robot(robot).hand.n_preshape)
    assert path.stat().st_size <= 15e6
    report = json.loads(Path(path).with_suffix(".json").read_text())
    assert report.get("robot", "iiwa7_reflex") == robot
    assert report["test_auc"] >= 0.80
    check = report["physics_check"]
    assert check["optimized_successes"] > check["heuristic_successes"] and check["mcnemar_p"] < 0.05


def test_another_robots_checkpoint_is_refused() -> None:
    panda_ckpt = checkpoint_path(compose(["robot=panda"]).grasp.model)
    problems = checkpoint_problems(compose([f"grasp.model.checkpoint={panda_ckpt}"]))
    assert [p.field for p in problems] == ["robot"]
