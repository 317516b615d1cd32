"""Hand actuation in PyBullet: preshape, close with a force limit, passive distals, open; state and contacts.

:class:`HandController` drives the hand of any body that carries its joints (the robot spec's arm + hand URDF
or its floating hand URDF), its joints by role (preshape, closing, passive); for the Reflex-like hand with the
measured friction-grasp setting V4 of ``reference/grasp-physics.md``:

* swivels (preshape): POSITION_CONTROL to the preshape angle, 5 N·m;
* proximals (all three, the thumb too): POSITION_CONTROL to 2.0 rad with a 2 N·m limit and 2 rad/s, kept
  commanded; the 2 N·m limit is what squeezes the object;
* distals: passive — the motor is turned off (VELOCITY_CONTROL with 0.003 N·m, acting as Coulomb friction)
  and a weak torsion spring −k·q (k = 0.05 N·m/rad) is applied by TORQUE_CONTROL before *every* step
  (PyBullet clears joint torques after each step, so :meth:`HandController.pre_step` must run each time);
  with ``passive_stop_force`` one past a URDF limit is held there (:mod:`~jointpnp_cli.sim.stops`);
* lateral/spinning friction, contact stiffness and damping of every hand link from :class:`PhysicsConfig`.

Queries: :meth:`HandController.state` (last command and joint angles, a :class:`HandState`),
:meth:`~HandController.finger_contacts` / :meth:`~HandController.hand_contacts` (links touching a body after the
last step), :meth:`~HandController.holds` (≥ 2 finger links on it) and :meth:`~HandController.touches`.

:class:`FloatingHand` is the hand alone, held by a JOINT_FIXED constraint to the world (maxForce 300 N,
gravity on), moved by changing the constraint's target every step. Pitfall handled here: PyBullet's base frame is
the root link's *inertial* frame, which sits at the root's centre of mass (from the URDF) off the adapter (flange)
frame, so the constraint's parent pivot is minus that offset and teleports add it back. Targets are given for the
``palm`` frame (DESIGN §3: +x out of the palm, +z thumb → finger pair), world frame, m.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.config.schema.sim import HandControlConfig
from jointpnp_cli.geometry import Pose, quat_from_euler, quat_to_matrix
from jointpnp_cli.robot.spec import RobotSpec, link_frames, load_robot, root_inertial_origin
from jointpnp_cli.scene.bullet import pybullet
from jointpnp_cli.sim.stops import PassiveStops

StepHook = Callable[[], None]


@dataclass(frozen=True)
class HandState:
    """A snapshot of the hand: ``command`` is the last finger command (``open`` | ``closed``); joint angles in
    rad: ``preshape`` (2,) swivels, ``proximal`` (3,) and ``distal`` (3,) for fingers 1, 2 and the thumb."""

    command: str
    preshape: np.ndarray
    proximal: np.ndarray
    distal: np.ndarray

    @property
    def closed(self) -> bool:
        return self.command == "closed"


def _joint_tables(client: Any, body: int) -> tuple[dict[str, int], dict[str, int]]:
    """(joint name → index, link name → index) of ``body``; the base link is index −1."""
    joints, links = {}, {client.getBodyInfo(body)[0].decode(): -1}
    for j in range(client.getNumJoints(body)):
        info = client.getJointInfo(body, j)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    return joints, links


def link_index(client: Any, body: int, name: str) -> int:
    """PyBullet link index of link ``name`` of ``body`` (−1 for the base link); KeyError if there is none."""
    return _joint_tables(client, body)[1][name]


class HandController:
    """Actuates the hand joints of ``body`` (see the module docstring); angles in rad, torques in N·m."""

    def __init__(self, client: Any, body: int, physics: PhysicsConfig, settings: HandControlConfig | None = None,
                 robot: RobotSpec | None = None):  # fmt: skip
        self.client, self.body, self.physics = client, body, physics
        self.spec = hand = (robot or load_robot()).hand
        self.settings = settings or hand.control
        joints, links = _joint_tables(client, body)
        self.preshape_joints = [joints[n] for n in hand.names("preshape")]
        self.proximal_joints = [joints[n] for n in hand.names("closing")]
        self.distal_joints = [joints[n] for n in hand.names("passive")]
        self.finger_links: dict[int, str] = {links[n]: n for n in hand.finger_links}
        self.hand_links = [links[n] for n in hand.links if n in links]
        self._link_names = {links[n]: n for n in hand.links if n in links}
        self.preshape = 0.0
        self.command = "open"  # the last finger command: open | closed
        self._joint_states = client.getJointStates  # bound once: BulletClient's attribute lookup is slow
        self._motor_array = client.setJointMotorControlArray
        force = self.settings.passive_stop_force
        self._stops = PassiveStops(client, body, self.distal_joints, force) if force > 0 else None
        self.apply_contact_settings()

    def apply_contact_settings(self) -> None:
        """Friction (lateral, spinning), contact stiffness (N/m) and damping of every hand link."""
        ph = self.physics
        for link in self.hand_links:
            self.client.changeDynamics(
                self.body,
                link,
                lateralFriction=ph.hand_friction,
                spinningFriction=ph.spinning_friction,
                rollingFriction=0.0,
                contactStiffness=ph.contact_stiffness,
                contactDamping=ph.contact_damping,
            )

    def reset(self, preshape: float) -> None:
        """Teleport the hand open (closing joints at ``open_target``, passive ones at 0, preshape joints at
        ``preshape``) and set every motor."""
        for j in self.preshape_joints:
            self.client.resetJointState(self.body, j, float(preshape), 0.0)
        for j in self.proximal_joints:
            self.client.resetJointState(self.body, j, self.settings.open_target, 0.0)
        for j in self.distal_joints:
            self.client.resetJointState(self.body, j, 0.0, 0.0)
        self.set_preshape(preshape)
        self.open()
        self.release_distals()

    def set_preshape(self, angle: float) -> None:
        """Command both swivels to ``angle`` ∈ [0, π/2] (0: parallel fingers, π/2: pinch)."""
        self.preshape = float(np.clip(angle, *self.spec.preshape_range))
        for j in self.preshape_joints:
            self.client.setJointMotorControl2(
                self.body, j, pybullet.POSITION_CONTROL, targetPosition=self.preshape,
                force=self.settings.preshape_force,
            )  # fmt: skip

    def _proximals(self, target: float, force: float, velocity: float) -> None:
        for j in self.proximal_joints:
            self.client.setJointMotorControl2(
                self.body, j, pybullet.POSITION_CONTROL, targetPosition=target, force=force, maxVelocity=velocity
            )

    def close(self) -> None:
        """Start closing: proximals to ``close_target`` with the ``close_force`` limit (stays commanded)."""
        s = self.settings
        self._proximals(s.close_target, s.close_force, s.close_velocity)
        self.command = "closed"

    def relax(self, fraction: float = 1.0, angles: list[float] | None = None) -> list[float]:
        """Hold the proximals at ``angles`` (default: where they are; returned) with a force ``fraction`` of the way
        from ``close_force`` down to ``relax_force`` (geometrically): the squeeze goes, the fingers stay. The first
        half of a gentle release — opening straight from a 2 N·m squeeze lets the contacts' stored penetration
        push the object (measured: flung at 1 m/s, then fallen over), and so does a squeeze dropped in one step
        (0.14 m/s in the first step, `unreachable_target_011`); with ``execution.relax_ramp_s`` the execution ramps
        ``fraction`` from 0 to 1 (by default it relaxes at once)."""
        s = self.settings
        held = self._angles(self.proximal_joints) if angles is None else angles
        ramp = float(np.clip(fraction, 0.0, 1.0))
        force = s.relax_force if ramp == 1.0 else s.close_force * (s.relax_force / s.close_force) ** ramp
        for j, angle in zip(self.proximal_joints, held, strict=True):
            self.client.setJointMotorControl2(self.body, j, pybullet.POSITION_CONTROL, targetPosition=angle,
                                              force=force)  # fmt: skip
        self.command = "relaxed"
        return list(held)

    def open(self) -> None:
        """Open the proximals (to ``open_target``); the distals follow by their springs."""
        s = self.settings
        self._proximals(s.open_target, s.open_force, s.open_velocity)
        self.command = "open"

    def ease_open(self) -> float:
        """Start a release: open every proximal by ``release_angle`` at ``release_velocity`` (the fingers let go of
        an object resting on its support without setting it rocking); returns the seconds it takes."""
        s = self.settings
        opening = 1.0 if s.open_target >= s.close_target else -1.0  # the direction a closing joint opens in
        for j, angle in zip(self.proximal_joints, self._angles(self.proximal_joints), strict=True):
            target = s.open_target - opening * max(opening * (s.open_target - angle) - s.release_angle, 0.0)
            self.client.setJointMotorControl2(
                self.body, j, pybullet.POSITION_CONTROL, targetPosition=target, force=s.open_force,
                maxVelocity=s.release_velocity,
            )  # fmt: skip
        self.command = "open"
        return s.release_angle / s.release_velocity

    def opening_time(self) -> float:
        """Seconds the proximals need from where they are to ``open_target`` at ``open_velocity`` (+ 0.2 s)."""
        angles = self._angles(self.proximal_joints)
        s = self.settings
        return max(abs(a - s.open_target) for a in angles) / s.open_velocity + 0.2

    def release_distals(self) -> None:
        """Turn the distal motors off (a tiny velocity-motor force that acts as joint friction)."""
        for j in self.distal_joints:
            self._passive(j)
        if self._stops is not None:
            self._stops.reset()

    def _passive(self, joint: int) -> None:
        self.client.setJointMotorControl2(
            self.body, joint, pybullet.VELOCITY_CONTROL, targetVelocity=0.0, force=self.settings.passive_friction
        )

    def pre_step(self) -> None:
        """Apply the distal torsion springs −k·q for the next step, and hold a distal pushed past one of its stops
        there (``passive_stop_force``); call before every ``stepSimulation``."""
        if not self.distal_joints:
            return
        angles = self._angles(self.distal_joints)
        if self._stops is not None:
            self._stops.hold(angles, self._passive)
        k = self.settings.passive_spring
        self._motor_array(self.body, self.distal_joints, pybullet.TORQUE_CONTROL, forces=[-k * a for a in angles])

    def joint_positions(self) -> dict[str, np.ndarray]:
        """Current angles (rad): ``preshape`` (2,), ``proximal`` (3,), ``distal`` (3,) (fingers 1, 2, thumb)."""
        groups = {"preshape": self.preshape_joints, "proximal": self.proximal_joints, "distal": self.distal_joints}
        return {k: np.array(self._angles(js)) for k, js in groups.items()}

    def _angles(self, joints: list[int]) -> list[float]:
        """Positions of ``joints`` now (PyBullet answers None for an empty list)."""
        return [state[0] for state in self._joint_states(self.body, joints)] if joints else []

    def finger_contacts(self, other: int) -> tuple[str, ...]:
        """Names of the finger links (proximal and distal) now touching body ``other``, sorted.

        Reads the contact points of the last ``stepSimulation``.
        """
        points = self.client.getContactPoints(bodyA=self.body, bodyB=other)
        return tuple(sorted({self.finger_links[p[3]] for p in points if p[3] in self.finger_links}))

    def hand_contacts(self, other: int) -> tuple[str, ...]:
        """Names of every hand link (shell, palm, swivels, fingers) now touching body ``other``, sorted
        (contact points of the last ``stepSimulation``)."""
        points = self.client.getContactPoints(bodyA=self.body, bodyB=other)
        return tuple(sorted({self._link_names[p[3]] for p in points if p[3] in self._link_names}))

    def holds(self, other: int, min_links: int = 2) -> bool:
        """Whether at least ``min_links`` finger links touch body ``other`` (the grasp criterion)."""
        return len(self.finger_contacts(other)) >= min_links

    def state(self) -> HandState:
        """The hand's command and joint angles now (see :class:`HandState`)."""
        angles = self.joint_positions()
        return HandState(self.command, angles["preshape"], angles["proximal"], angles["distal"])

    def touches(self, other: int, margin: float = 0.0) -> bool:
        """Whether any hand link is within ``margin`` m of body ``other`` (closest points, no stepping)."""
        return bool(self.client.getClosestPoints(bodyA=self.body, bodyB=other, distance=margin))


# ----------------------------------------------------------------------------- motion profiles


def min_jerk(s: np.ndarray) -> np.ndarray:
    """Minimum-jerk time scaling 10s³ − 15s⁴ + 6s⁵ of normalised time ``s`` ∈ [0, 1] (zero end velocity)."""
    s = np.clip(s, 0.0, 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s * s)


def straight_line(start: Pose, goal: Pose, duration: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Poses of a min-jerk straight-line motion (positions (N, 3), quats (N, 4)), one per step of ``dt`` s.

    Position is interpolated linearly and orientation by slerp, both along the same min-jerk profile; the
    last sample is ``goal``. ``N = max(1, round(duration / dt))``.
    """
    n = max(1, round(duration / dt))
    s = min_jerk(np.arange(1, n + 1) / n)
    pos = start.position + s[:, None] * (np.asarray(goal.position) - start.position)
    rots = Rotation.from_quat(np.stack([start.quat, goal.quat]))
    quats = Slerp([0.0, 1.0], rots)(s).as_quat()
    return pos, quats


# ----------------------------------------------------------------------------- the floating hand


class FloatingHand:
    """The hand alone (the spec's ``hand_urdf``) held by a fixed constraint; targets are palm poses in the world (m).

    ``hand.controller`` actuates the fingers. :meth:`step` must be used instead of ``stepSimulation`` so that
    the constraint target and the distal springs are applied every step.
    """

    def __init__(
        self, client: Any, physics: PhysicsConfig, palm_pose: Pose | None = None,
        settings: HandControlConfig | None = None, robot: RobotSpec | None = None,
    ):  # fmt: skip
        self.client, self.dt = client, physics.time_step
        spec = robot or load_robot()
        self.settings = settings or spec.hand.control
        palm = link_frames(spec.hand_urdf)[spec.grasp_link]  # in the hand's root (adapter = flange) frame
        self._rot_pa, self._t_pa = palm[:3, :3], palm[:3, 3]
        self._com = root_inertial_origin(spec.hand_urdf)
        palm_pose = palm_pose or Pose(np.array([0.0, 0.0, 1.5]), quat_from_euler(0.0, np.pi / 2, 0.0))
        pos, quat = self._adapter_of(palm_pose.position[None], palm_pose.quat[None])
        base = pos[0] + quat_to_matrix(quat[0]) @ self._com
        flags = pybullet.URDF_USE_INERTIA_FROM_FILE
        self.body = int(client.loadURDF(str(spec.hand_urdf), base.tolist(), quat[0].tolist(), flags=flags))
        inertial = client.getDynamicsInfo(self.body, -1)[4]
        if abs(abs(inertial[3]) - 1.0) > 1e-9:  # Bullet rotated the base frame to the root's principal axes
            raise ValueError(f"{spec.hand_urdf}: the root link's inertia must be diagonal in its frame")
        self.constraint = int(
            client.createConstraint(
                self.body, -1, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0], (-self._com).tolist(), pos[0].tolist(),
                childFrameOrientation=quat[0].tolist(),
            )
        )  # fmt: skip
        self._change, self._step_sim = client.changeConstraint, client.stepSimulation
        self._force = self.settings.mount_force
        self._set_target(pos[0], quat[0])
        self.controller = HandController(client, self.body, physics, self.settings, spec)
        self.controller.reset(0.0)
        self._palm_link = _joint_tables(client, self.body)[1][spec.grasp_link]
        self._apply_target()

    def _adapter_of(self, palm_pos: np.ndarray, palm_quat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Adapter-frame poses (positions (N, 3), quats (N, 4)) that put the palm at the given world poses."""
        rot_p = Rotation.from_quat(palm_quat).as_matrix()  # (N, 3, 3)
        rot_a = rot_p @ self._rot_pa.T
        pos_a = palm_pos - rot_a @ self._t_pa
        return pos_a, Rotation.from_matrix(rot_a).as_quat()

    def _set_target(self, pos: np.ndarray, quat: np.ndarray) -> None:
        self._target = (pos, quat)
        self._dirty = True

    def _apply_target(self) -> None:
        """Send the target to the constraint (only when it changed: PyBullet keeps it between steps)."""
        if not self._dirty:
            return
        pos, quat = self._target
        self._change(self.constraint, pos.tolist(), jointChildFrameOrientation=quat.tolist(), maxForce=self._force)
        self._dirty = False

    def reset_palm(self, palm_pose: Pose, preshape: float = 0.0) -> None:
        """Teleport the hand (at rest, open, swivels at ``preshape``) so that its palm is at ``palm_pose``."""
        pos, quat = self._adapter_of(palm_pose.position[None], palm_pose.quat[None])
        base = pos[0] + quat_to_matrix(quat[0]) @ self._com
        self.client.resetBasePositionAndOrientation(self.body, base.tolist(), quat[0].tolist())
        self.client.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0])
        self.controller.reset(preshape)
        self._set_target(pos[0], quat[0])
        self._apply_target()

    def move_palm(self, palm_pose: Pose) -> None:
        """Set the constraint target so that the palm goes to ``palm_pose`` (takes effect on :meth:`step`)."""
        pos, quat = self._adapter_of(palm_pose.position[None], palm_pose.quat[None])
        self._set_target(pos[0], quat[0])

    def target_palm(self) -> Pose:
        """The palm pose the constraint is now pulling toward (world)."""
        pos, quat = self._target
        rot_a = quat_to_matrix(quat)
        rot_p = rot_a @ self._rot_pa
        return Pose(pos + rot_a @ self._t_pa, Rotation.from_matrix(rot_p).as_quat())

    def palm_pose(self) -> Pose:
        """The palm's actual pose (world), from PyBullet's link state."""
        state = self.client.getLinkState(self.body, self._palm_link, computeForwardKinematics=True)
        return Pose(np.array(state[4]), np.array(state[5]))

    def step(self, n: int = 1, hook: StepHook | None = None) -> None:
        """Advance ``n`` physics steps holding the current target (``hook`` runs before each step)."""
        pre_step = self.controller.pre_step
        for _ in range(n):
            self._apply_target()
            pre_step()
            if hook is not None:
                hook()
            self._step_sim()

    def follow(self, palm_pos: np.ndarray, palm_quat: np.ndarray, hook: StepHook | None = None) -> None:
        """Track a palm trajectory (positions (N, 3), quats (N, 4), world), one sample per physics step."""
        pos_a, quat_a = self._adapter_of(np.asarray(palm_pos, float), np.asarray(palm_quat, float))
        for p, q in zip(pos_a, quat_a, strict=True):
            self._set_target(p, q)
            self.step(1, hook)

    def move_linear(self, goal: Pose, duration: float, hook: StepHook | None = None) -> None:
        """Min-jerk straight-line motion of the palm from the current target to ``goal`` in ``duration`` s."""
        pos, quat = straight_line(self.target_palm(), goal, duration, self.dt)
        self.follow(pos, quat, hook)

    def seconds(self, duration: float) -> int:
        """Number of physics steps in ``duration`` s."""
        return max(0, round(duration / self.dt))

    def remove(self) -> None:
        """Remove the hand and its constraint from the world."""
        self.client.removeConstraint(self.constraint)
        self.client.removeBody(self.body)
