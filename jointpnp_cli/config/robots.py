"""The robot configs of ``conf/robot/`` read alone (no Hydra composition): the default robot of a bare
:class:`~jointpnp_cli.config.schema.root.Config` and of run folders written before robots were data."""

from __future__ import annotations

import functools
from typing import Any

from omegaconf import OmegaConf

from jointpnp_cli.config.paths import CONF_DIR
from jointpnp_cli.config.schema.sim import RobotConfig
from jointpnp_cli.errors import InputError

DEFAULT_ROBOT = "iiwa7_reflex"  # conf/config.yaml's default robot


def robot_config(name: str = DEFAULT_ROBOT) -> RobotConfig:
    """``conf/robot/<name>.yaml`` checked against the schema (a fresh object each call)."""
    node = OmegaConf.merge(OmegaConf.structured(RobotConfig), _values(name))
    return OmegaConf.to_object(node)  # type: ignore[return-value]


@functools.cache
def _values(name: str) -> dict[str, Any]:
    """The file's values without its Hydra ``defaults`` list (read once; merging does not change it)."""
    path = CONF_DIR / "robot" / f"{name}.yaml"
    if not path.is_file():
        raise InputError.single(str(path), "robot", "a robot config in conf/robot/", name)
    values = OmegaConf.to_container(OmegaConf.load(path))
    assert isinstance(values, dict), path
    return {str(k): v for k, v in values.items() if k != "defaults"}
