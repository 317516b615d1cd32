"""Joint-space trajectories handed from motion planning (:mod:`jointpnp_cli.motion.pick_place`) to execution
(:mod:`jointpnp_cli.execution.execute`).

A :class:`Segment` is a path of arm configurations (rad) that the execution follows by joint position control;
a *straight* segment is a Cartesian line of the palm (approach, lift, descent, retract) solved by IK at close
waypoints, executed at ``execution.straight_speed`` over ``length_m``; a free segment (to the pre-grasp, the
transfer) at ``execution.joint_speed``. :class:`PickPlaceMotion` is the whole pick and place, in execution order.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Segment:
    """``q`` (N, n_arm) waypoints, rad, the first equal to where the previous segment ended; ``length_m`` is the palm's
    Cartesian path length of a straight segment (None for free ones)."""

    name: str
    q: np.ndarray
    straight: bool = False
    length_m: float | None = None

    def __post_init__(self) -> None:
        if self.q.ndim != 2 or len(self.q) < 1:
            raise ValueError(f"segment {self.name}: q must be (N ≥ 1, n_arm), got {self.q.shape}")

    @property
    def start(self) -> np.ndarray:
        return self.q[0]

    @property
    def end(self) -> np.ndarray:
        return self.q[-1]


@dataclass(frozen=True)
class PickPlaceMotion:
    """home → ``to_pregrasp`` → ``approach`` → close → ``lift`` → ``transfer`` → ``descend`` → open → ``retract``
    [→ ``to_home``: back to home clear of the placed object, between the steps of a sequence]. ``preshape`` (rad)
    is set before the approach; ``times`` are the motion planner's seconds per segment; ``palm_in_object`` (4, 4):
    the grasp in the sensed object frame that the descent was planned for (where the release's level turn finds the
    object's centre, :mod:`~jointpnp_cli.execution.level`; None: unknown)."""

    preshape: float
    to_pregrasp: Segment
    approach: Segment
    lift: Segment
    transfer: Segment
    descend: Segment
    retract: Segment
    times: dict[str, float] = field(default_factory=dict)
    to_home: Segment | None = None
    palm_in_object: np.ndarray | None = None

    def segments(self) -> tuple[Segment, ...]:
        tail = () if self.to_home is None else (self.to_home,)
        return (self.to_pregrasp, self.approach, self.lift, self.transfer, self.descend, self.retract, *tail)


@dataclass(frozen=True)
class ReleaseMotion:
    """The release re-planned for the carried object's sensed pose in the hand
    (:func:`~jointpnp_cli.motion.pick_place.plan_release`): ``adjust`` from where the transfer ended to the new
    pre-place, then ``descend`` and ``retract``, in place of the motion's own; ``times`` per segment (s);
    ``shift`` (m): how much nearer the robot's base than the plan's placement it lands the object; ``landing``: the
    object pose (4, 4, world) it lands the object at (None: the plan's ``object_place``); ``palm_in_object``: the
    grasp as sensed that it was planned for."""

    adjust: Segment
    descend: Segment
    retract: Segment
    times: dict[str, float] = field(default_factory=dict)
    shift: float = 0.0
    landing: np.ndarray | None = None
    palm_in_object: np.ndarray | None = None
