"""The robot as data: ``conf/robot/iiwa7_reflex.yaml`` + its URDF give the spec the rest of the project plans and
simulates with; a config that does not match its URDF is an input error naming the field, before any work."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from jointpnp_cli.bench.command import load_run_config
from jointpnp_cli.cli.main import app
from jointpnp_cli.config import compose
from jointpnp_cli.config.robots import robot_config
from jointpnp_cli.errors import InputError
from jointpnp_cli.robot import iiwa7_reflex as iiwa
from jointpnp_cli.robot.spec import load_robot, robot_spec, urdf_joints, urdf_links, urdf_tree

ROOT = Path(__file__).resolve().parents[2]
QUICKSTART = ROOT / "scenes" / "examples" / "quickstart.yaml"


def test_the_iiwa_spec_is_read_from_its_yaml_and_urdf() -> None:
    spec = load_robot("iiwa7_reflex")
    assert spec == robot_spec(compose([]).robot)  # the default robot of conf/config.yaml
    assert spec.urdf == iiwa.ARM_URDF and spec.hand_urdf == iiwa.HAND_URDF
    assert spec.arm_joints == iiwa.ARM_JOINTS and (spec.n_arm, spec.n_x) == (7, 15)
    # limits are read back from the URDF exactly as the generator wrote them (the planner's bounds)
    assert spec.lower == iiwa.ARM_LOWER and spec.upper == iiwa.ARM_UPPER
    assert spec.effort == iiwa.ARM_TORQUE_LIMITS
    assert spec.velocity == pytest.approx(iiwa.ARM_VELOCITY_LIMITS, abs=1e-11)  # 12 digits (the physics reads it)
    assert spec.hand.preshape_range == iiwa.PRESHAPE_RANGE
    assert spec.hand.joints == iiwa.PRESHAPE_JOINTS + iiwa.PROXIMAL_JOINTS + iiwa.DISTAL_JOINTS
    assert spec.home == (0.0, 0.35, 0.0, -1.4, 0.0, 1.1, 0.0)


def test_urdf_joints_skip_fixed_joints_and_keep_their_limits() -> None:
    joints = urdf_joints(iiwa.ARM_URDF)
    assert "iiwa_joint_ee" not in joints and set(iiwa.ARM_JOINTS) <= set(joints)
    assert joints["distal_1"].upper == pytest.approx(iiwa.DISTAL_RANGE[1])


def test_a_config_that_does_not_match_its_urdf_names_each_field() -> None:
    cfg = robot_config("iiwa7_reflex")
    cfg.arm_joints = [*cfg.arm_joints[:6], "wrist_roll"]
    cfg.hand.closing = ["proximal_1", "finger_9"]
    cfg.grasp_link = "tool0"
    cfg.home = [0.0, 0.1]
    with pytest.raises(InputError) as err:
        robot_spec(cfg)
    fields = {(p.field, p.got) for p in err.value.problems}
    assert {("robot.arm_joints", "wrist_roll"), ("robot.hand", "finger_9"), ("robot links", "tool0")} <= fields
    assert any(f == "robot.home" for f, _ in fields)
    cfg.urdf = "assets/no_such_robot.urdf"
    with pytest.raises(InputError, match=r"robot\.urdf"):
        robot_spec(cfg)


def test_pnp_plan_rejects_a_robot_override_before_any_work(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["plan", str(QUICKSTART), "--out", str(tmp_path), "robot.grasp_link=tool0"])
    assert result.exit_code == 2, result.output
    assert "robot" in result.output and "tool0" in result.output
    assert not (tmp_path / "plan.json").exists()


def test_a_run_from_before_robots_were_data_loads_with_the_iiwa(tmp_path: Path) -> None:
    """A run folder's config.yaml of that time held only the home and the stow offset under ``robot``."""
    own = yaml.safe_load((ROOT / "docs" / "benchmark" / "cf6155b" / "config.yaml").read_text())
    own["robot"] = {"home": own["robot"]["home"], "stow_offset": own["robot"]["stow_offset"]}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(own))
    cfg = load_run_config(tmp_path)
    assert robot_spec(cfg.robot) == load_robot("iiwa7_reflex")


# the frames and parts every hand has (DESIGN §3's palm frame, the arm's flange, a hand's shell): words, not names
GENERIC = {"palm", "flange", "shell"}


def test_no_module_outside_robot_names_a_joint_or_link_of_a_robot() -> None:
    """Every joint and link name of every robot in conf/robot/ (its arm and hand URDFs) appears only in robot/."""
    names: set[str] = set()
    for path in (ROOT / "conf" / "robot").glob("*.yaml"):
        spec = load_robot(path.stem)
        for urdf in (spec.urdf, spec.hand_urdf):
            names |= set(urdf_tree(urdf).child) | urdf_links(urdf)
    assert {"iiwa_joint_4", "proximal_link_2", "hand_adapter"} <= names
    word = re.compile(
        r"(?<![\w.])(" + "|".join(sorted(map(re.escape, names - GENERIC), key=len, reverse=True)) + r")(?!\w)"
    )
    found = [
        f"{path.relative_to(ROOT)}:{k}: {m.group(1)}"
        for path in sorted((ROOT / "jointpnp_cli").rglob("*.py"))
        if "robot" not in path.relative_to(ROOT / "jointpnp_cli").parts[:1]
        for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        for m in word.finditer(line)
    ]
    assert not found, "\n".join(found)
