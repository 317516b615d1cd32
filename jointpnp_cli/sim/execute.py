"""Physical execution of a planned pick and place (DESIGN §6 "Execution"): joint position control at 240 Hz.

:func:`execute` runs a :class:`~jointpnp_cli.sim.trajectory.PickPlaceMotion` in a :class:`World` whose arm is
at the motion's start (home): preshape → ``to_pregrasp`` → ``approach`` → ``close`` → ``lift`` → ``hold`` →
``transfer`` → ``descend`` → ``open`` → ``retract`` → ``settle``. The object is held by friction alone (never a
constraint between hand and object); the hand is actuated by :class:`HandController` (setting V4).

Timing of a segment (its waypoints ``q`` (N, 7) rad, joined by straight lines in joint space): one min-jerk
profile over the whole segment. A free segment is parametrised by the largest joint change between waypoints,
so its peak speed (fastest joint) is ``execution.joint_speed``; a straight one by waypoint index (its IK
waypoints are equally spaced along the palm's line) and lasts ``length_m / straight_speed`` (the mean palm
speed). Either is slowed where a joint would pass its URDF velocity limit. Every physics step the 7 arm joints
get a POSITION_CONTROL target and a feed-forward velocity, with motor forces of the URDF torque limits ×
``arm_force_scale`` and the config's position and velocity gains.

While the object is carried (lift, hold, transfer, descend) the execution checks every ``CHECK_EVERY`` steps
whether it is lost: no hand link touches it and it has moved ``LOST_SLIP`` m in the palm frame since the end of
the close. A lost object, or an arm that cannot reach a segment's end (``BLOCKED_TOL`` rad), stops the motion
early: the arm holds where it is and the world settles for ``settle_s`` so that the outcome can be judged.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from jointpnp_cli import robot
from jointpnp_cli.config import Config
from jointpnp_cli.geometry import Pose, quat_to_matrix
from jointpnp_cli.schemas.motion import ExecutionConfig
from jointpnp_cli.sim.bullet import pybullet
from jointpnp_cli.sim.hand import HandController, link_index, min_jerk
from jointpnp_cli.sim.trajectory import PickPlaceMotion, Segment
from jointpnp_cli.sim.world import World

if TYPE_CHECKING:
    from jointpnp_cli.kinematics import ArmKinematics

PHASES = ("to_pregrasp", "approach", "close", "lift", "hold", "transfer", "descend", "touchdown", "relax", "open",
          "retract", "settle")  # fmt: skip
CARRY_PHASES = frozenset({"lift", "hold", "transfer", "descend", "touchdown"})  # the object must stay in the hand
CHECK_EVERY = 12  # physics steps between checks for a lost object (20 Hz)
LOST_SLIP = 0.03  # m the object must have moved in the palm frame (with no hand contact) to count as lost
BLOCKED_TOL = 0.05  # rad: the arm ending a segment farther than this from its end is blocked
MIN_SEGMENT_S = 0.05  # s: the shortest segment duration (a single-waypoint segment takes no time)
MIN_JERK_PEAK = 1.875  # peak speed of a min-jerk profile / its mean speed
EXPLOSION_SPEED = 5.0  # m/s: an object faster than this was thrown by the solver (grasp-physics.md §1.4)


@dataclass(frozen=True)
class StepInfo:
    """What the ``hook`` of :func:`execute` is told: the phase, physics steps and simulated seconds since the
    start, the world (e.g. to render a frame) and the hand (for its state and contacts)."""

    phase: str
    step: int
    sim_s: float
    world: World
    hand: HandController


StepHook = Callable[[StepInfo], None]


@dataclass(frozen=True)
class PhaseRecord:
    """One executed phase. ``sim_s``/``wall_s``: simulated and wall-clock seconds; ``poses``: every object's world
    pose at the phase end; ``finger_contacts``: finger links touching the pick object then; arm tracking error
    |q_cmd − q| in rad over the phase's steps and joints: ``tracking_max``, ``tracking_rms``, and the largest
    joint's error at the end, ``tracking_end``; ``palm_error_m``: the palm's distance (m) from where the
    commanded joints would put it, at the phase end; ``peak_speed``: the fastest object's linear speed (m/s),
    sampled every ``CHECK_EVERY`` steps (> ``EXPLOSION_SPEED``: a simulation artefact, not a real motion)."""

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

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name, "sim_s": self.sim_s, "wall_s": self.wall_s,
            "finger_contacts": list(self.finger_contacts), "tracking_max_rad": self.tracking_max,
            "tracking_rms_rad": self.tracking_rms, "tracking_end_rad": self.tracking_end,
            "palm_error_m": self.palm_error_m, "peak_speed_m_s": self.peak_speed,
        }  # fmt: skip


@dataclass(frozen=True)
class Execution:
    """A finished execution of ``pick``'s motion. ``start_poses``/``final_poses``: every object's world pose
    before the motion and after the final settling; ``phases`` in execution order (a stopped execution ends
    with the phase it stopped in, then ``settle``); ``stopped_in`` is that phase and ``stop_reason`` why
    (``object_lost`` | ``arm_blocked``), both "" when the whole motion ran."""

    pick: str
    preshape: float
    start_poses: Mapping[str, Pose]
    phases: tuple[PhaseRecord, ...]
    final_poses: Mapping[str, Pose]
    stopped_in: str = ""
    stop_reason: str = ""
    start_offset: float = 0.0  # rad: the arm's distance from the motion's first waypoint before it started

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
        """Fastest object speed (m/s) seen; above ``EXPLOSION_SPEED`` the physics blew up somewhere."""
        return max((p.peak_speed for p in self.phases), default=0.0)

    @property
    def exploded(self) -> bool:
        return self.peak_speed > EXPLOSION_SPEED

    def phase(self, name: str) -> PhaseRecord | None:
        """The record of phase ``name``, None when it was not reached."""
        return next((p for p in self.phases if p.name == name), None)

    def to_json(self) -> dict[str, Any]:
        return {
            "pick": self.pick, "preshape": self.preshape, "completed": self.completed,
            "stopped_in": self.stopped_in, "stop_reason": self.stop_reason, "sim_s": self.sim_s,
            "wall_s": self.wall_s, "tracking_max_rad": self.tracking_max, "start_offset_rad": self.start_offset,
            "peak_speed_m_s": self.peak_speed, "exploded": self.exploded,
            "phases": [p.to_json() for p in self.phases],
        }  # fmt: skip


# ----------------------------------------------------------------------------- time parametrisation


def segment_duration(seg: Segment, ex: ExecutionConfig) -> float:
    """Seconds to execute ``seg`` before the velocity-limit check (module docstring); 0 for one waypoint."""
    if len(seg.q) < 2:
        return 0.0
    if seg.straight and seg.length_m is not None:
        return max(seg.length_m / ex.straight_speed, MIN_SEGMENT_S)
    joint_len = float(np.abs(np.diff(seg.q, axis=0)).max(axis=1).sum())  # rad, the fastest joint's travel
    return max(MIN_JERK_PEAK * joint_len / ex.joint_speed, MIN_SEGMENT_S)


def _path_parameter(seg: Segment) -> np.ndarray:
    """Normalised path parameter (N,) ∈ [0, 1] of the waypoints: index for straight segments, cumulative largest
    joint change for free ones."""
    steps = np.abs(np.diff(seg.q, axis=0)).max(axis=1)
    if seg.straight:
        steps = np.ones_like(steps)
    u = np.concatenate([[0.0], np.cumsum(steps)])
    return u / u[-1] if u[-1] > 0 else np.linspace(0.0, 1.0, len(u))


def sample_segment(seg: Segment, ex: ExecutionConfig, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Joint targets ``(n, 7)`` rad and velocities ``(n, 7)`` rad/s, one per physics step of ``dt`` s, of ``seg``
    (the last target is the segment's end). Empty arrays for a one-waypoint segment."""
    duration = segment_duration(seg, ex)
    if duration == 0.0:
        return np.zeros((0, 7)), np.zeros((0, 7))
    u = _path_parameter(seg)
    keep = np.concatenate([[True], np.diff(u) > 1e-12])  # drop repeated waypoints (np.interp needs growth)
    u, q = u[keep], seg.q[keep]
    limits = np.asarray(robot.ARM_VELOCITY_LIMITS)
    for _ in range(3):
        n = max(1, math.ceil(duration / dt))
        s = min_jerk(np.arange(1, n + 1) / n)
        targets = np.stack([np.interp(s, u, q[:, j]) for j in range(7)], axis=1)
        velocities = np.gradient(np.vstack([seg.q[:1], targets]), dt, axis=0)[1:]
        velocities[-1] = 0.0
        ratio = float((np.abs(velocities).max(axis=0) / limits).max())
        if ratio <= 1.0:
            break
        duration *= ratio * 1.05
    return targets, velocities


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

    def track(self, err: np.ndarray) -> None:
        """Add one step's tracking error ``err`` (7,) rad."""
        self.steps += 1
        self.err_end = float(err.max())
        self.err_max = max(self.err_max, self.err_end)
        self.err_sq += float(err @ err)


@dataclass
class _Runner:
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
    q_cmd: np.ndarray = field(default_factory=lambda: np.zeros(7))

    def __post_init__(self) -> None:
        c, rid = self.world.client, self.world.robot_id
        assert rid is not None, "execution needs a world with a robot"
        self.client, self.robot = c, rid
        self.dt = self.world.cfg.sim.physics.time_step
        self.forces = (np.asarray(robot.ARM_TORQUE_LIMITS) * self.ex.arm_force_scale).tolist()
        self.kp, self.kd = [self.ex.position_gain] * 7, [self.ex.velocity_gain] * 7
        self.palm_link = link_index(c, rid, robot.PALM_LINK)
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
        """One physics step: distal springs, the step, the tracking error, the hook."""
        self.hand.pre_step()
        self.client.stepSimulation()
        self.step_count += 1
        ph = self._current
        assert ph is not None
        q = np.array([s[0] for s in self.client.getJointStates(self.robot, self.world.arm_joints)])
        ph.track(np.abs(q - self.q_cmd))
        if ph.steps % CHECK_EVERY == 0:
            speeds = [self.world.object_speed(n) for n in self.world.body_ids]
            ph.peak_speed = max(ph.peak_speed, *speeds, 0.0)
        if self.hook is not None and self.step_count % self.hook_every == 0:
            self.hook(StepInfo(ph.name, self.step_count, self.step_count * self.dt, self.world, self.hand))

    def begin(self, name: str) -> None:
        self._current = _Phase(name, time.perf_counter())

    def end(self) -> None:
        ph = self._current
        assert ph is not None
        n = max(ph.steps, 1)
        self.records.append(
            PhaseRecord(
                ph.name, ph.steps * self.dt, time.perf_counter() - ph.wall0, self.world.object_poses(),
                self.hand.finger_contacts(self.body), ph.err_max, math.sqrt(ph.err_sq / (7 * n)), ph.err_end,
                self.palm_error(), ph.peak_speed,
            )
        )  # fmt: skip
        self._current = None

    # -- state

    def palm_pose(self) -> Pose:
        state = self.client.getLinkState(self.robot, self.palm_link, computeForwardKinematics=True)
        return Pose(np.array(state[4]), np.array(state[5]))

    def palm_error(self) -> float:
        """Distance (m) of the palm from where the commanded joint angles put it (torch FK of the same URDF)."""
        import torch

        with torch.no_grad():
            target = _kinematics().fk(torch.as_tensor(self.q_cmd, dtype=torch.float64))[:3, 3].numpy()
        return float(np.linalg.norm(target - self.palm_pose().position))

    def object_in_palm(self) -> np.ndarray:
        palm, obj = self.palm_pose(), self.world.object_pose(self.pick)
        return quat_to_matrix(palm.quat).T @ (obj.position - palm.position)

    def lost(self) -> bool:
        """The carried object is gone: no hand link touches it and it moved ``LOST_SLIP`` in the palm frame."""
        if self.grip is None or self.hand.hand_contacts(self.body):
            return False
        return bool(np.linalg.norm(self.object_in_palm() - self.grip) > LOST_SLIP)

    # -- phases

    def follow(self, name: str, seg: Segment) -> bool:
        """Execute ``seg`` as phase ``name``; False when the motion must stop (lost object, blocked arm)."""
        self.begin(name)
        targets, velocities = sample_segment(seg, self.ex, self.dt)
        carry = name in CARRY_PHASES
        for k in range(len(targets)):
            self.command(targets[k], velocities[k])
            self.step()
            if carry and (k + 1) % CHECK_EVERY == 0 and self.lost():
                self.stop_reason = "object_lost"
                break
        ok = not self.stop_reason and self._reached(seg.end)
        self.end()
        return ok

    def touchdown(self, descend: Segment) -> None:
        """Guarded end of the descent: keep going down the descent's last joint-space direction at
        ``touchdown_speed`` until the carried object touches something other than the hand (or ``touchdown`` m
        more), so that it is released resting rather than dropped from the planned height (≤ the rest band)."""
        self.begin("touchdown")
        length = descend.length_m or 0.0
        if len(descend.q) >= 2 and length > 0 and self.ex.touchdown > 0 and not self.supported():
            step = (descend.q[-1] - descend.q[0]) / length  # rad per metre of palm travel, near the end
            n = max(1, round(self.ex.touchdown / self.ex.touchdown_speed / self.dt))
            for k in range(1, n + 1):
                self.command(descend.q[-1] + step * self.ex.touchdown * k / n, step * self.ex.touchdown_speed)
                self.step()
                if k % 4 == 0 and self.supported():
                    break
        self.command(self.world.arm_q(), np.zeros(7))
        self.end()

    def supported(self) -> bool:
        """The carried object touches a body other than the robot (its support)."""
        contacts = self.client.getContactPoints(bodyA=self.body)
        return any(c[2] != self.robot for c in contacts)

    def _reached(self, q_end: np.ndarray) -> bool:
        if float(np.abs(self.world.arm_q() - q_end).max()) <= BLOCKED_TOL:
            return True
        self.stop_reason = "arm_blocked"
        return False

    def still(self, name: str, seconds: float, check: bool = False) -> bool:
        """``seconds`` with the arm holding its last target (the hand does what it was told)."""
        self.begin(name)
        self.command(self.q_cmd, np.zeros(7))
        for k in range(max(0, round(seconds / self.dt))):
            self.step()
            if check and (k + 1) % CHECK_EVERY == 0 and self.lost():
                self.stop_reason = "object_lost"
                break
        self.end()
        return not self.stop_reason


@functools.lru_cache(maxsize=1)
def _kinematics() -> ArmKinematics:
    from jointpnp_cli.kinematics import ArmKinematics

    return ArmKinematics()


# ----------------------------------------------------------------------------- execute


def execute(
    world: World, motion: PickPlaceMotion, cfg: Config, pick: str, hook: StepHook | None = None, hook_every: int = 8
) -> Execution:
    """Run ``motion`` in ``world`` by physics and return what happened (see the module docstring).

    ``pick`` names the object to carry (a key of ``world.body_ids``). The arm is teleported to the motion's first
    waypoint if it is not there (the distance is recorded as ``start_offset``) and the hand reset open at the
    motion's preshape. ``hook`` (if any) is called every ``hook_every`` physics steps (8: 30 Hz) with a
    :class:`StepInfo`, e.g. to draw a GUI or record video frames. Nothing is judged here: see
    :func:`jointpnp_cli.sim.outcome.judge`.
    """
    assert world.robot_id is not None, "execution needs a world with a robot"
    start = motion.to_pregrasp.start
    offset = float(np.abs(world.arm_q() - start).max())
    if offset > 1e-6:
        world.set_arm(start)
    hand = HandController(world.client, world.robot_id, world.cfg.sim.physics)
    hand.reset(motion.preshape)
    start_poses = world.object_poses()
    run = _Runner(world, hand, cfg.execution, pick, hook, max(1, hook_every))
    run.command(start, np.zeros(7))
    _run_phases(run, motion)
    stopped = run.records[-1].name if run.stop_reason else ""
    run.command(world.arm_q() if run.stop_reason else run.q_cmd, np.zeros(7))
    run.still("settle", cfg.execution.settle_s)
    return Execution(
        pick, motion.preshape, start_poses, tuple(run.records), world.object_poses(), stopped, run.stop_reason, offset
    )


def _run_phases(run: _Runner, motion: PickPlaceMotion) -> None:
    """to_pregrasp … retract, stopping at the first phase that fails (``run.stop_reason`` says why)."""
    ex, hand = run.ex, run.hand
    if not (run.follow("to_pregrasp", motion.to_pregrasp) and run.follow("approach", motion.approach)):
        return
    hand.close()
    run.still("close", ex.close_s)
    run.grip = run.object_in_palm()
    if not (run.follow("lift", motion.lift) and run.still("hold", ex.hold_s, check=True)):
        return
    if not (run.follow("transfer", motion.transfer) and run.follow("descend", motion.descend)):
        return
    run.touchdown(motion.descend)
    hand.relax()
    run.still("relax", ex.relax_s)
    hand.open()
    run.grip = None
    run.still("open", ex.open_s)
    retract = motion.retract
    run.follow("retract", Segment(retract.name, np.vstack([run.q_cmd, retract.q]), True, retract.length_m))
