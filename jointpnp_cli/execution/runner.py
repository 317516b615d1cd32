"""The runner of a physical execution (:func:`~jointpnp_cli.execution.execute.execute`): one world stepped at the
physics rate with the arm under joint position control and the hand's pre-step, the phases it runs (follow a
segment, touch down, relax, unload, hold still) and what it records of each.

Every physics step the 7 arm joints get a POSITION_CONTROL target and a feed-forward velocity, with motor forces of
the URDF torque limits × ``arm_force_scale`` and the config's position and velocity gains. While the object is
carried (``CARRY_PHASES``) the runner checks every ``execution.check_every`` steps whether it is lost: no hand link
touches it and it has moved ``execution.lost_slip`` m in the palm frame since the end of the close.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from jointpnp_cli.config.schema.motion import ExecutionConfig
from jointpnp_cli.execution.record import PhaseRecord
from jointpnp_cli.execution.timing import sample_segment
from jointpnp_cli.geometry import Pose, quat_to_matrix
from jointpnp_cli.motion.trajectory import Segment
from jointpnp_cli.robot.kinematics import arm_kinematics
from jointpnp_cli.scene.bullet import pybullet
from jointpnp_cli.sim.hand import HandController, link_index
from jointpnp_cli.sim.world import World

SUPPORT_BAND = 0.01  # m: contacts this close to the carried object's lowest point hold it up
GUARD_EVERY = 4  # physics steps between the guarded descent's support checks (60 Hz)
UNLOAD_STEP = 0.0005  # m of palm travel per step of backing off a pressed placement
UNLOAD_FACTOR = 1.2  # the support may push with this × the object's weight (the hand no longer presses)
CARRY_PHASES = frozenset({"lift", "hold", "transfer", "adjust", "descend", "touchdown"})  # the object stays in hand


@dataclass(frozen=True)
class StepInfo:
    """What the ``hook`` of :func:`~jointpnp_cli.execution.execute.execute` is told: the phase, physics steps and
    simulated seconds since the start, the world (e.g. to render a frame) and the hand (for its state and
    contacts)."""

    phase: str
    step: int
    sim_s: float
    world: World
    hand: HandController


StepHook = Callable[[StepInfo], None]


# ----------------------------------------------------------------------------- the runner


@dataclass
class _Phase:
    """Accumulators of the phase being executed."""

    name: str
    wall0: float
    steps: int = 0
    err_max: float = 0.0
    err_sq: float = 0.0
    err_end: float = 0.0
    peak_speed: float = 0.0
    pick_peak_speed: float = 0.0

    def track(self, err: np.ndarray) -> None:
        """Add one step's tracking error ``err`` (7,) rad."""
        self.steps += 1
        self.err_end = float(err.max())
        self.err_max = max(self.err_max, self.err_end)
        self.err_sq += float(err @ err)


@dataclass
class Runner:
    """Steps one world with the arm under position control and the hand's pre-step; records the phases."""

    world: World
    hand: HandController
    ex: ExecutionConfig
    pick: str
    hook: StepHook | None
    hook_every: int
    records: list[PhaseRecord] = field(default_factory=list)
    step_count: int = 0
    stop_reason: str = ""
    grip: np.ndarray | None = None  # the pick object's position in the palm frame at the end of the close
    q_cmd: np.ndarray = field(default_factory=lambda: np.zeros(0))  # set from the arm at the start

    def __post_init__(self) -> None:
        c, rid = self.world.client, self.world.robot_id
        assert rid is not None, "execution needs a world with a robot"
        self.client, self.robot = c, rid
        self.dt = self.world.cfg.sim.physics.time_step
        spec = self.world.robot_spec
        self.forces = (np.asarray(spec.effort) * self.ex.arm_force_scale).tolist()
        self.kp, self.kd = [self.ex.position_gain] * spec.n_arm, [self.ex.velocity_gain] * spec.n_arm
        self.palm_link = link_index(c, rid, spec.grasp_link)
        self.body = self.world.body_ids[self.pick]
        self.q_cmd = self.world.arm_q()
        self._current: _Phase | None = None

    # -- stepping

    def command(self, q: np.ndarray, v: np.ndarray) -> None:
        self.q_cmd = q
        self.client.setJointMotorControlArray(
            self.robot, self.world.arm_joints, pybullet.POSITION_CONTROL, targetPositions=q.tolist(),
            targetVelocities=v.tolist(), forces=self.forces, positionGains=self.kp, velocityGains=self.kd,
        )  # fmt: skip

    def step(self) -> None:
        """One physics step: distal springs, the step, the tracking error, the checks (waking, speeds), the hook."""
        self.hand.pre_step()
        self.client.stepSimulation()
        self.step_count += 1
        ph = self._current
        assert ph is not None
        q = np.array([s[0] for s in self.client.getJointStates(self.robot, self.world.arm_joints)])
        ph.track(np.abs(q - self.q_cmd))
        ph.pick_peak_speed = max(ph.pick_peak_speed, _finite_or_inf(self.world.object_speed(self.pick)))
        if ph.steps % self.ex.check_every == 0:
            self.world.wake_near_robot()
            speeds = [_finite_or_inf(self.world.object_speed(n)) for n in self.world.body_ids]
            ph.peak_speed = max(ph.peak_speed, ph.pick_peak_speed, *speeds)
            if ph.peak_speed > self.ex.explosion_speed and not self.stop_reason:
                self.stop_reason = "exploded"  # the physics blew up: stop and let the judge say so
        if self.hook is not None and self.step_count % self.hook_every == 0:
            self.hook(StepInfo(ph.name, self.step_count, self.step_count * self.dt, self.world, self.hand))

    def begin(self, name: str) -> None:
        self._current = _Phase(name, time.perf_counter())

    def end(self) -> None:
        ph = self._current
        assert ph is not None
        n, palm = max(ph.steps, 1), self.palm_pose()
        self.records.append(
            PhaseRecord(
                ph.name, ph.steps * self.dt, time.perf_counter() - ph.wall0, self.world.object_poses(),
                self.hand.finger_contacts(self.body), ph.err_max, math.sqrt(ph.err_sq / (len(self.q_cmd) * n)),
                ph.err_end, self.palm_error(palm), ph.peak_speed, ph.pick_peak_speed, palm,
            )
        )  # fmt: skip
        self._current = None

    # -- state

    def palm_pose(self) -> Pose:
        state = self.client.getLinkState(self.robot, self.palm_link, computeForwardKinematics=True)
        return Pose(np.array(state[4]), np.array(state[5]))

    def palm_error(self, palm: Pose) -> float:
        """Distance (m) of the palm (its pose ``palm`` now) from where the commanded joint angles put it (torch FK
        of the same URDF)."""
        import torch

        with torch.no_grad():
            q = torch.as_tensor(self.q_cmd, dtype=torch.float64)
            target = arm_kinematics(self.world.robot_spec).fk(q)[:3, 3].numpy()
        return float(np.linalg.norm(target - palm.position))

    def object_in_palm(self) -> np.ndarray:
        palm, obj = self.palm_pose(), self.world.object_pose(self.pick)
        return quat_to_matrix(palm.quat).T @ (obj.position - palm.position)

    def lost(self) -> bool:
        """The carried object is gone: no hand link touches it and it moved ``lost_slip`` in the palm frame."""
        if self.grip is None or self.hand.hand_contacts(self.body):
            return False
        return bool(np.linalg.norm(self.object_in_palm() - self.grip) > self.ex.lost_slip)

    # -- phases

    def follow(self, name: str, seg: Segment, guarded: bool = False, empty: bool = False) -> bool:
        """Execute ``seg`` as phase ``name``; False when the motion must stop (lost object, blocked arm). ``guarded``
        (the descent): stop where the carried object comes to rest on something, so that it is not pressed on.
        ``empty`` (a free segment with the hand empty): at ``free_joint_speed``."""
        self.begin(name)
        speed = self.ex.free_joint_speed if empty else None
        targets, velocities = sample_segment(seg, self.ex, self.dt, self.world.robot_spec.velocity, speed)
        carry = name in CARRY_PHASES
        for k in range(len(targets)):
            self.command(targets[k], velocities[k])
            self.step()
            if carry and (k + 1) % self.ex.check_every == 0 and self.lost():
                self.stop_reason = "object_lost"
            if self.stop_reason:
                break
            if guarded and (k + 1) % GUARD_EVERY == 0 and self.supported():
                self.command(self.world.arm_q(), np.zeros(self.world.robot_spec.n_arm))
                self.end()
                return True
        ok = not self.stop_reason and self._reached(seg.end)
        self.end()
        return ok

    def touchdown(self, descend: Segment) -> None:
        """Guarded end of the descent: keep going down the descent's last joint-space direction at
        ``touchdown_speed`` until what the carried object rests on carries ``touchdown_load`` × its weight (or
        ``touchdown`` m more), so that it is released resting rather than dropped from the planned height (≤ the
        rest band). At first contact it still hangs in the fingers, and a squeeze relaxed there drops it onto its
        support (`unreachable_target_011`: 0.10 m/s)."""
        self.begin("touchdown")
        load = self.ex.touchdown_load * self.weight()
        if self.support_force() < load or not self.supported():
            every = 1 if load > 0 else GUARD_EVERY  # a load builds within a step or two (10 N in 4 at 0.02 m/s)
            self.lower(descend, self.ex.touchdown, lambda: self.supported() and self.support_force() >= load, every)
        self.command(self.world.arm_q(), np.zeros(self.world.robot_spec.n_arm))
        self.end()

    def relax(self, ramp_s: float, hold_s: float) -> None:
        """Phase ``relax``, the arm still: the squeeze let go over ``ramp_s`` (the hand's force from ``close_force``
        down to ``relax_force``, geometrically, the fingers held where they are; 0: at once), then ``hold_s``."""
        n = round(ramp_s / self.dt)
        angles = self.hand.relax(0.0 if n else 1.0)
        self.begin("relax")
        self.command(self.q_cmd, np.zeros_like(self.q_cmd))
        stopped = bool(self.stop_reason)
        for k in range(n + round(hold_s / self.dt)):
            if k < n:
                self.hand.relax((k + 1) / n, angles)
            self.step()
            if self.stop_reason and not stopped:
                break
        self.end()

    def unload(self, descend: Segment) -> None:
        """With the squeeze relaxed, back the hand off up the descent (``UNLOAD_STEP`` m at a time, at most
        ``touchdown`` m) while the support pushes the object up with more than ``UNLOAD_FACTOR`` × its weight: the
        palm stops pressing it down (a wrist force sensor's guarded move), so nothing springs back on release."""
        self.begin("unload")
        length = descend.length_m or 0.0
        if len(descend.q) < 2 or length <= 0:
            self.end()
            return
        up = (descend.q[0] - descend.q[-1]) / length  # rad per metre of palm travel back up
        weight = self.weight()
        for _ in range(round(self.ex.touchdown / UNLOAD_STEP)):
            if self.support_force() <= UNLOAD_FACTOR * weight:
                break
            self.command(self.q_cmd + up * UNLOAD_STEP, np.zeros_like(self.q_cmd))
            for _ in range(GUARD_EVERY):
                self.step()
        self.end()

    def weight(self) -> float:
        """The carried object's weight (N)."""
        return float(self.client.getDynamicsInfo(self.body, -1)[0] * 9.81)

    def support_force(self) -> float:
        """Total normal force (N) on the carried object from bodies other than the robot."""
        return float(sum(c[9] for c in self.client.getContactPoints(bodyA=self.body) if c[2] != self.robot))

    def lower(self, descend: Segment, distance: float, until: Callable[[], bool], every: int) -> None:
        """Move on down the descent's last joint-space direction by up to ``distance`` m of palm travel, checking
        ``until`` every ``every`` steps."""
        length = descend.length_m or 0.0
        if len(descend.q) < 2 or length <= 0 or distance <= 0:
            return
        step = (descend.q[-1] - descend.q[0]) / length  # rad per metre of palm travel, near the end
        q0 = self.q_cmd
        n = max(1, round(distance / self.ex.touchdown_speed / self.dt))
        for k in range(1, n + 1):
            self.command(q0 + step * distance * k / n, step * self.ex.touchdown_speed)
            self.step()
            if k % every == 0 and until():
                break

    def supported(self) -> bool:
        """The carried object rests on something: it touches (contact distance ≤ 0) a body other than the robot
        within ``SUPPORT_BAND`` of its lowest point (a neighbour touched on the side does not hold it up). Bullet
        reports contact points up to its contact margin before the bodies touch: stopping at the first of them left
        `unreachable_target_011` hanging 3 mm above the table, and the relaxed squeeze dropped it (0.23 m/s)."""
        contacts = self.client.getContactPoints(bodyA=self.body)
        low = self.client.getAABB(self.body)[0][2]
        return any(c[2] != self.robot and c[5][2] <= low + SUPPORT_BAND and c[8] <= 0.0 for c in contacts)

    def _reached(self, q_end: np.ndarray) -> bool:
        if float(np.abs(self.world.arm_q() - q_end).max()) <= self.ex.blocked_tol:
            return True
        self.stop_reason = "arm_blocked"
        return False

    def still(self, name: str, seconds: float, check: bool = False) -> bool:
        """``seconds`` with the arm holding its last target (the hand does what it was told)."""
        self.begin(name)
        self.command(self.q_cmd, np.zeros_like(self.q_cmd))
        stopped = bool(self.stop_reason)  # after a stop (the final settle) the world settles in full
        for k in range(max(0, round(seconds / self.dt))):
            self.step()
            if check and (k + 1) % self.ex.check_every == 0 and self.lost():
                self.stop_reason = "object_lost"
            if self.stop_reason and not stopped:
                break
        self.end()
        return not self.stop_reason


def _finite_or_inf(speed: float) -> float:
    """A speed as measured, or infinity when the physics produced NaN (it must not look calm)."""
    return speed if math.isfinite(speed) else math.inf
