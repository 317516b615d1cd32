"""What an execution of a pick and place reports (DESIGN §6 "Execution"): one :class:`PhaseRecord` per executed
phase and the whole :class:`Execution`, as :func:`~jointpnp_cli.execution.execute.execute` returns it and
:func:`~jointpnp_cli.execution.outcome.judge` reads it (``to_json`` for ``outcome.json``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.motion import ExecutionConfig
from jointpnp_cli.geometry import Pose, invert_transform

IN_HAND = ("in_hand_shift_m", "in_hand_turn_deg")


def in_palm(palm: Pose, obj: Pose) -> np.ndarray:
    """The object's pose (4, 4) in the palm frame."""
    return invert_transform(palm.matrix()) @ obj.matrix()


@dataclass(frozen=True)
class PhaseRecord:
    """One executed phase. ``sim_s``/``wall_s``: simulated and wall-clock seconds; ``poses``: every object's world
    pose at the phase end; ``finger_contacts``: finger links touching the pick object then; arm tracking error
    |q_cmd − q| in rad over the phase's steps and joints: ``tracking_max``, ``tracking_rms``, and the largest
    joint's error at the end, ``tracking_end``; ``palm_error_m``: the palm's distance (m) from where the
    commanded joints would put it, at the phase end; ``peak_speed``: the fastest object's linear speed (m/s),
    sampled every ``execution.check_every`` steps (> ``execution.explosion_speed``: a simulation artefact, not a
    real motion); ``pick_peak_speed``: the pick object's own, every physics step (a drop of a few millimetres
    lasts a dozen steps: sampled at 20 Hz, `unreachable_target_011`'s 0.23 m/s read 0.02); ``palm``: the palm's
    world pose at the phase end."""

    name: str
    sim_s: float
    wall_s: float
    poses: Mapping[str, Pose]
    finger_contacts: tuple[str, ...]
    tracking_max: float
    tracking_rms: float
    tracking_end: float
    palm_error_m: float
    peak_speed: float
    pick_peak_speed: float = 0.0
    palm: Pose | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name, "sim_s": self.sim_s, "wall_s": self.wall_s,
            "finger_contacts": list(self.finger_contacts), "tracking_max_rad": self.tracking_max,
            "tracking_rms_rad": self.tracking_rms, "tracking_end_rad": self.tracking_end,
            "palm_error_m": self.palm_error_m, "peak_speed_m_s": self.peak_speed,
            "pick_peak_speed_m_s": self.pick_peak_speed,
        }  # fmt: skip


@dataclass(frozen=True)
class Execution:
    """A finished execution of ``pick``'s motion. ``start_poses``/``final_poses``: every object's world pose
    before the motion and after the final settling; ``phases`` in execution order (a stopped execution ends
    with the phase it stopped in, then ``settle``); ``stopped_in`` is that phase and ``stop_reason`` why
    (``object_lost`` | ``arm_blocked``), both "" when the whole motion ran; ``explosion_speed`` (m/s) is the
    ``execution.explosion_speed`` it ran with."""

    pick: str
    preshape: float
    start_poses: Mapping[str, Pose]
    phases: tuple[PhaseRecord, ...]
    final_poses: Mapping[str, Pose]
    stopped_in: str = ""
    stop_reason: str = ""
    start_offset: float = 0.0  # rad: the arm's distance from the motion's first waypoint before it started
    explosion_speed: float = ExecutionConfig.explosion_speed  # m/s: a faster object means the physics blew up

    @property
    def completed(self) -> bool:
        return not self.stopped_in

    @property
    def sim_s(self) -> float:
        return float(sum(p.sim_s for p in self.phases))

    @property
    def wall_s(self) -> float:
        return float(sum(p.wall_s for p in self.phases))

    @property
    def tracking_max(self) -> float:
        """Largest arm tracking error (rad) over every phase."""
        return max((p.tracking_max for p in self.phases), default=0.0)

    @property
    def peak_speed(self) -> float:
        """Fastest object speed (m/s) seen; above ``explosion_speed`` the physics blew up somewhere."""
        return max((p.peak_speed for p in self.phases), default=0.0)

    @property
    def exploded(self) -> bool:
        return self.peak_speed > self.explosion_speed

    @property
    def release_peak_speed(self) -> float:
        """The pick object's peak speed (m/s) from touchdown to the end of the settling; NaN without a touchdown."""
        after = self._after_touchdown()
        return max((p.pick_peak_speed for p in after), default=0.0) if after else float("nan")

    @property
    def release_shift(self) -> float:
        """How far (m) the pick object moved from where it came to rest at touchdown to the end of the settling."""
        touchdown = self.phase("touchdown")
        if touchdown is None:
            return float("nan")
        return float(((self.final_poses[self.pick].position - touchdown.poses[self.pick].position) ** 2).sum() ** 0.5)

    def in_hand_change(self, until: str = "touchdown") -> tuple[float, float]:
        """How the pick object moved in the hand from the end of the close to the end of phase ``until``:
        ``(shift_m, turn_deg)`` of its pose in the palm frame (NaN without both phases). A placement planned for
        the grasp lands off by its value at touchdown."""
        return self._in_hand_at(self.phase(until))

    def _in_hand_at(self, later: PhaseRecord | None) -> tuple[float, float]:
        """:meth:`in_hand_change` until the end of the record ``later``."""
        close = self.phase("close")
        if close is None or later is None or close.palm is None or later.palm is None:
            return float("nan"), float("nan")
        a, b = in_palm(close.palm, close.poses[self.pick]), in_palm(later.palm, later.poses[self.pick])
        turn = np.degrees(np.arccos(np.clip((np.trace(a[:3, :3].T @ b[:3, :3]) - 1) / 2, -1.0, 1.0)))
        return float(np.linalg.norm(a[:3, 3] - b[:3, 3])), float(turn)

    def tilt(self, name: str = "touchdown") -> float:
        """How far (deg) the pick object's vertical axis turned from the start to the end of phase ``name`` (NaN
        when not reached): an object placed in the orientation it stood in (SE(2) tasks) touches down tilted by this
        (the in-hand turn about the vertical does not count)."""
        return self._tilt_at(self.phase(name))

    def _tilt_at(self, later: PhaseRecord | None) -> float:
        """:meth:`tilt` at the end of the record ``later``."""
        if later is None:
            return float("nan")
        up_then = self.start_poses[self.pick].matrix()[2, :3]  # world z in the object frame
        up_now = later.poses[self.pick].matrix()[2, :3]
        return float(np.degrees(np.arccos(np.clip(up_then @ up_now, -1.0, 1.0))))

    def _held(self, k: int) -> tuple[float, float]:
        """:meth:`in_hand_change` until the end of phase record ``k`` if it comes at or after the close, else NaN
        (by record, not by name: a phase such as ``adjust`` may run more than once)."""
        names = [p.name for p in self.phases]
        held = "close" in names and k >= names.index("close")
        return self._in_hand_at(self.phases[k]) if held else (float("nan"), float("nan"))

    def _after_touchdown(self) -> tuple[PhaseRecord, ...]:
        names = [p.name for p in self.phases]
        return self.phases[names.index("touchdown") :] if "touchdown" in names else ()

    def phase(self, name: str) -> PhaseRecord | None:
        """The record of phase ``name``, None when it was not reached."""
        return next((p for p in self.phases if p.name == name), None)

    def to_json(self) -> dict[str, Any]:
        return {
            "pick": self.pick, "preshape": self.preshape, "completed": self.completed,
            "stopped_in": self.stopped_in, "stop_reason": self.stop_reason, "sim_s": self.sim_s,
            "wall_s": self.wall_s, "tracking_max_rad": self.tracking_max, "start_offset_rad": self.start_offset,
            "peak_speed_m_s": self.peak_speed, "exploded": self.exploded,
            "release_peak_speed_m_s": self.release_peak_speed, "release_shift_m": self.release_shift,
            **dict(zip(IN_HAND, self.in_hand_change(), strict=True)), "touchdown_tilt_deg": self.tilt(),
            "phases": [p.to_json() | dict(zip(IN_HAND, self._held(k), strict=True))
                       | {"tilt_deg": self._tilt_at(p)} for k, p in enumerate(self.phases)],
        }  # fmt: skip
