"""The physics a grasp-data folder was simulated in: ``<out_dir>/physics.json`` (``sim.physics`` and
``robot.hand.control``), written by the first generation, checked by every later one and by training, so that
shards of other settings are neither resumed nor trained on as if they were this run's."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import Any

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.robot.spec import robot_spec

PHYSICS_FILE = "physics.json"


def simulated_physics(cfg: Config) -> dict[str, Any]:
    """What labels a grasp besides the grasp itself: the PyBullet settings and how the hand is driven."""
    hand = robot_spec(cfg.robot).hand.control
    return json.loads(json.dumps({"sim.physics": asdict(cfg.sim.physics), "robot.hand.control": asdict(hand)}))


def check_physics(cfg: Config, root: Path, record: bool = False) -> None:
    """The grasps in the data folder ``root`` were simulated in ``cfg``'s physics (its :data:`PHYSICS_FILE` says
    so), else an :class:`InputError` naming the settings that differ. ``record``: write the file where there is
    none yet."""
    path = root / PHYSICS_FILE
    now = simulated_physics(cfg)
    if path.is_file():
        then = json.loads(path.read_text())
        changed = [  # a setting added since the file was written is not in it: its default kept the old way
            (f"{group}.{key}", was)
            for group, values in now.items()
            for key, was in then.get(group, {}).items()
            if key in values and was != values[key]
        ]
        if changed:
            got = ", ".join(f"{name} = {was}" for name, was in changed)
            raise InputError.single(str(path), ", ".join(name for name, _ in changed),
                                    "the settings of this run (the grasps there were simulated with others: move "
                                    "the folder away or set grasp.data.out_dir)", got)  # fmt: skip
    elif record:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(now, indent=1))
        tmp.replace(path)
