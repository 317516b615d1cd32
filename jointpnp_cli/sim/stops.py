"""Mechanical stops for a hand's passive joints (``robot.hand.control.passive_stop_force`` > 0; off by default).

Bullet's joint limit stops a joint moving into it but never pushes it back: a grasp's forces fold the Reflex-like
hand's 0.01 kg distals 20–40° past their stop at 0, and they stay there (``tests/sim/test_hand.py``). With the
stops, a passive joint found past one of its URDF limits is held at it by a position motor of that force until it
moves back inside; Bullet's own limit is moved out of the way.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from jointpnp_cli.scene.bullet import pybullet

GAIN = 1.0  # the stop motor's position gain (Bullet's default 0.1 left a distal 9–11° past its stop)


class PassiveStops:
    """The URDF limits of ``joints`` of ``body``, held by motors of ``force`` (N·m or N)."""

    def __init__(self, client: Any, body: int, joints: Sequence[int], force: float):
        self.client, self.body, self.joints, self.force = client, body, list(joints), force
        self.limits = [tuple(float(v) for v in client.getJointInfo(body, j)[8:10]) for j in self.joints]
        for j, (lower, upper) in zip(self.joints, self.limits, strict=True):
            client.changeDynamics(body, j, jointLowerLimit=lower - np.pi, jointUpperLimit=upper + np.pi)
        self.reset()

    def reset(self) -> None:
        """Every joint free (its motors were just set passive)."""
        self.held: list[float | None] = [None] * len(self.joints)

    def hold(self, angles: Sequence[float], passive: Callable[[int], None]) -> None:
        """Before a step: a joint past a limit is held at it, one back inside is handed to ``passive``."""
        for i, (j, angle, (lower, upper)) in enumerate(zip(self.joints, angles, self.limits, strict=True)):
            stop = lower if angle < lower else upper if angle > upper else None
            if stop == self.held[i]:
                continue
            if stop is None:
                passive(j)
            else:
                self.client.setJointMotorControl2(self.body, j, pybullet.POSITION_CONTROL, targetPosition=stop,
                                                  force=self.force, positionGain=GAIN)  # fmt: skip
            self.held[i] = stop
