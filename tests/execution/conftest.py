"""Fixtures of the execution tests: the default config and the quickstart's scripted pick and place."""

from __future__ import annotations

import pytest
from execution_scripted import BOX_TOP, GAP, PLACE_XY, palm_down, scripted_motion

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.motion.trajectory import PickPlaceMotion
from jointpnp_cli.robot.kinematics import ArmKinematics


@pytest.fixture(scope="module")
def cfg() -> Config:
    return Config()


@pytest.fixture(scope="module")
def quickstart(kin: ArmKinematics, cfg: Config) -> PickPlaceMotion:
    """The box placed at the target, upright, its bottom about 4 mm above the table when released."""
    return scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + GAP + 0.004))
