"""Config composition: overrides apply, bad keys/values/overrides become InputError naming the field."""

from __future__ import annotations

import pytest

from jointpnp_cli.config.compose import compose, to_yaml
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError


def test_defaults_compose_to_typed_config() -> None:
    cfg = compose()
    assert isinstance(cfg, Config)
    assert cfg.sim.camera.width == 320 and cfg.perception.voxel_dim == 32
    assert cfg.sim.physics.solver_iterations == 150


def test_overrides_apply() -> None:
    cfg = compose(["sim.camera.width=640", "seed=7", "perception.voxel_fill=20"])
    assert (cfg.sim.camera.width, cfg.seed, cfg.perception.voxel_fill) == (640, 7, 20)


def test_yaml_round_trip_shows_overrides() -> None:
    text = to_yaml(compose(["sim.camera.height=123"]))
    assert "height: 123" in text


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ("sim.camera.width=abc", "sim.camera.width"),
        ("sim.camera.nope=1", "sim.camera.nope"),
        ("sim.camera.width=-5", "sim.camera.width"),
        ("sim.camera.fov_deg=400", "sim.camera.fov_deg"),
        ("perception.voxel_fill=40", "perception.voxel_fill"),
        ("device=tpu", "device"),
        ("robot.home=[]", "robot.home"),  # its length is the robot's (robot/spec.py, tests/robot/test_spec.py)
        ("not_an_override", "overrides"),
        ("sim=missing_group_option", "overrides"),
    ],
)
def test_bad_input_names_the_field(override: str, field: str) -> None:
    with pytest.raises(InputError) as info:
        compose([override])
    assert any(p.field == field for p in info.value.problems), info.value
