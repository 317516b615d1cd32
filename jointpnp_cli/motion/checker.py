"""Collision checking of the *perceived* world for motion planning (DESIGN §6 "Motion").

:class:`MotionChecker` owns its own PyBullet DIRECT client (never the simulator's) holding

* the arm + hand URDF (the robot spec's, implicit cylinders), the hand's swivels at the plan's preshape and the
  fingers open (closing joints at the hand's open target, passive ones at 0) — or, while an object is carried,
  closed onto it;
* the floor and the tables of the scene spec (known furniture) as boxes from the floor up to ``top_z``;
* every sensed object as a convex hull of its cloud (built by :mod:`jointpnp_cli.motion.perceived_world`).

It owns the validity of configurations (collisions, joint limits), the robot's kinematic queries in that client
(palm pose, Jacobian: the IK built on them is :func:`~jointpnp_cli.motion.straight.palm_ik`), the
carried object and the bound of the dense re-checks (:meth:`MotionChecker.densify`).

Every obstacle (the tables too, as hulls of their boxes) is inflated by ``margin`` (m): Bullet's collision margin
rounds the hulls (an exact Minkowski sum with a ball). The carried object is not inflated itself, so every pair
of bodies keeps one margin; :meth:`MotionChecker.inflated` grows them all further while a search runs. A
configuration is valid when nothing penetrates (signed distance < 0) after ``performCollisionDetection`` (one
broad/narrow phase pass in C++); then the robot's (and the carried object's) contacts are read and filtered by
obstacle name in Python (≈ 0.04–0.1 ms per check; ``getClosestPoints`` agrees on random configurations).

Self-collision. Links are grouped into rigid groups (base, links 1…6, link 7 + the whole hand, whose joints are
fixed while planning); pairs within a group or of adjacent groups never count. Arm links 5 and 7 are excluded as
well: their cylinders (our approximation of the iiwa's shells) overlap whenever |J6| > ≈ 2.0 rad (114.6°), while
the real arm is built to bend J6 to its ±120° limit, and the simulator does not model self-collision either.
Hand vs. link 5 and every other non-adjacent pair are checked (random sampling: only base/link 1/link 2 vs. the
hand ever collide besides 5–7).

Names: objects by their scene names, tables as ``"table:<name>"``, ``"floor"``, ``"self"`` (the robot itself and
the carried object against the arm). An :class:`Allowance` ignores some names or lets them be penetrated to a
depth (the last centimetres of an approach, a placement touching its surface).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from jointpnp_cli.geometry import invert_transform, make_transform, matrix_to_quat
from jointpnp_cli.motion.perceived_world import Hull, object_hull, table_hull
from jointpnp_cli.robot.spec import RobotSpec, load_robot, zero_pose_points
from jointpnp_cli.scene.bullet import BulletClient, connect, pybullet
from jointpnp_cli.scene.spec import TableSpec
from jointpnp_cli.sim.world import FLOOR_Z

SELF, FLOOR, TABLE_PREFIX = "self", "floor", "table:"
FINGER_STEP, FINGER_MAX = 0.05, 2.2  # rad: closing the fingers onto a carried object in steps, at most this far
CARRIED_INFLATION = 0.0  # m: the carried hull is not inflated (the obstacles it passes are: one margin per pair)
CARRIED_MASS = 1.0  # kg: the pick object's body is dynamic so that Bullet checks it against the static world
JointVector = Sequence[float] | np.ndarray  # (n_arm,) arm joint angles, rad


def table_name(name: str) -> str:
    """The obstacle name of table ``name``."""
    return TABLE_PREFIX + name


@dataclass(frozen=True)
class Allowance:
    """Relaxations of one query: obstacles named in ``ignore`` are not checked; one named in ``touch`` may be
    penetrated up to that depth (m, its inflation by the margin included)."""

    ignore: frozenset[str] = frozenset()
    touch: Mapping[str, float] = field(default_factory=dict)


STRICT = Allowance()


def _quat(rot: np.ndarray) -> list[float]:
    return [float(v) for v in matrix_to_quat(rot)]


class MotionChecker:
    """Validity of arm configurations ``q`` (n_arm,) rad against the perceived world; see the module docstring.

    ``pick`` names the hull that :meth:`attach` carries. Use as a context manager or call :meth:`close`.
    """

    def __init__(self, tables: Sequence[TableSpec], hulls: Sequence[Hull], pick: str | None, preshape: float,
                 margin: float, robot: RobotSpec | None = None) -> None:  # fmt: skip
        self.spec = robot or load_robot()
        self.client: BulletClient | None = connect()
        self.cid = self.client._client
        self.margin, self.pick = float(margin), pick
        self.names: dict[int, str] = {}
        self.hulls = {h.name: h for h in hulls}
        self._arm_q: tuple[float, ...] | None = None  # the arm's joints as last set, and the palm there (pos, quat):
        self._palm: tuple[tuple[float, ...], tuple[float, ...]] | None = None  # both by set_q, the palm on demand
        self._load_robot()
        self._filter_self_pairs()
        self._extra = 0.0
        self._add_furniture(tables)
        self.bodies = {h.name: self._add_hull(h, h.name == pick) for h in hulls}
        self.names.update({b: n for n, b in self.bodies.items()})
        self._carry: tuple[list[float], list[float]] | None = None  # object pose in the palm frame
        self._closed_fingers = [0.0] * len(self.spec.hand.closing)
        self.set_preshape(preshape)

    @classmethod
    def from_observation(cls, tables: Sequence[TableSpec], objects: Mapping[str, np.ndarray], pick: str,
                         pick_frame: np.ndarray, preshape: float, margin: float,
                         robot: RobotSpec | None = None) -> MotionChecker:  # fmt: skip
        """From sensed world clouds (name → (N, 3)); the pick object's hull lives in ``pick_frame`` (4, 4)."""
        hulls = [object_hull(n, p, tables, pick_frame if n == pick else None) for n, p in objects.items() if len(p)]
        return cls(tables, hulls, pick, preshape, margin, robot)

    # ------------------------------------------------------------------ construction

    def _load_robot(self) -> None:
        p, cid = pybullet, self.cid
        flags = p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT | p.URDF_USE_IMPLICIT_CYLINDER
        spec = self.spec
        self.robot = p.loadURDF(str(spec.urdf), useFixedBase=True, flags=flags, physicsClientId=cid)
        n = p.getNumJoints(self.robot, physicsClientId=cid)
        info = [p.getJointInfo(self.robot, j, physicsClientId=cid) for j in range(n)]
        self.joint = {i[1].decode(): i[0] for i in info}
        self.link = {i[12].decode(): i[0] for i in info} | {spec.base_link: -1}
        self.link_names = {v: k for k, v in self.link.items()}
        self.arm = [self.joint[j] for j in spec.arm_joints]
        self.lower, self.upper = np.array(spec.lower), np.array(spec.upper)
        self.movable = [i[0] for i in info if i[2] != p.JOINT_FIXED]
        self.palm_link, self.flange_link = self.link[spec.grasp_link], self.link[spec.flange_link]
        shaped = [-1, *range(n)]
        self.collision_links = [k for k in shaped if p.getCollisionShapeData(self.robot, k, physicsClientId=cid)]
        self.hand_links = [self.link[name] for name in spec.hand.links if self.link[name] in self.collision_links]
        self.names[self.robot] = SELF

    def _group(self, link: int) -> int:
        """Rigid group of a link: 0 base, k for arm link k (1 … dof − 1), dof for the last arm link and the hand."""
        for k, name in enumerate((self.spec.base_link, *self.spec.arm_links[:-1])):
            if self.link[name] == link:
                return k
        return self.spec.n_arm

    def _filter_self_pairs(self) -> None:
        excluded = {frozenset((self.link[a], self.link[b])) for a, b in self.spec.self_collision_exclusions}
        links = self.collision_links
        self.self_pairs: list[tuple[int, int]] = []
        for i, a in enumerate(links):
            for b in links[i + 1 :]:
                checked = abs(self._group(a) - self._group(b)) >= 2 and frozenset((a, b)) not in excluded
                if checked:
                    self.self_pairs.append((a, b))
                else:
                    pybullet.setCollisionFilterPair(self.robot, self.robot, a, b, 0, physicsClientId=self.cid)

    def _add_furniture(self, tables: Sequence[TableSpec]) -> None:
        p, cid, m = pybullet, self.cid, self.margin
        self.obstacles: list[int] = []  # inflated bodies: tables and sensed objects
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid)
        self.names[p.createMultiBody(0, plane, basePosition=[0, 0, FLOOR_Z + m], physicsClientId=cid)] = FLOOR
        for t in tables:  # a box from the floor to the top, as a hull so that it is inflated like the objects
            self.names[self._add_hull(table_hull(table_name(t.name), t), False)] = table_name(t.name)

    def _add_hull(self, hull: Hull, dynamic: bool) -> int:
        p, cid = pybullet, self.cid
        shape = p.createCollisionShape(p.GEOM_MESH, vertices=hull.vertices.tolist(), physicsClientId=cid)
        mass = CARRIED_MASS if dynamic else 0.0
        pos, quat = hull.pose[:3, 3].tolist(), _quat(hull.pose[:3, :3])
        body = p.createMultiBody(mass, shape, basePosition=pos, baseOrientation=quat, physicsClientId=cid)
        p.changeDynamics(body, -1, collisionMargin=self.margin, physicsClientId=cid)
        self.obstacles.append(body)
        return body

    # ------------------------------------------------------------------ robot state

    def set_q(self, q: JointVector, carry: bool = True) -> None:
        """Put the arm at ``q`` (n_arm,) rad (and, with ``carry``, the carried object, if any, in the hand); reset only
        when ``q`` differs from the last one set (a validity check and a tilt of one state share it)."""
        key = tuple(float(v) for v in q)
        if key != self._arm_q:
            pybullet.resetJointStatesMultiDof(self.robot, self.arm, [[v] for v in key], physicsClientId=self.cid)
            self._arm_q, self._palm = key, None
        if carry and self._carry is not None:
            obj_pos, obj_quat = pybullet.multiplyTransforms(*self._palm_state(), *self._carry)
            body = self.bodies[str(self.pick)]
            pybullet.resetBasePositionAndOrientation(body, obj_pos, obj_quat, physicsClientId=self.cid)

    def _palm_state(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """World (position, quaternion) of the palm at the arm's current joints (forward kinematics once per q)."""
        if self._palm is None:
            fk = pybullet.getLinkState(self.robot, self.palm_link, computeForwardKinematics=1, physicsClientId=self.cid)
            self._palm = tuple(fk[4]), tuple(fk[5])
        return self._palm

    def set_preshape(self, preshape: float) -> None:
        """Swivels at ``preshape`` rad; the fingers as they are (open, or closed on a carried object)."""
        self.preshape = float(preshape)
        self._set_hand()

    def _set_hand(self) -> None:
        hand = self.spec.hand
        values = dict.fromkeys(hand.names("preshape"), self.preshape)
        closed = self._closed_fingers if self._carry is not None else [hand.control.open_target] * len(hand.closing)
        values |= dict(zip(hand.names("closing"), closed, strict=True))
        values |= dict.fromkeys(hand.names("passive"), 0.0)
        for name, v in values.items():
            pybullet.resetJointState(self.robot, self.joint[name], v, physicsClientId=self.cid)
        by_index = {self.joint[name]: v for name, v in values.items()}
        self._hand_q = [float(by_index.get(j, 0.0)) for j in self.movable[self.spec.n_arm :]]

    def palm_pose(self, q: JointVector) -> np.ndarray:
        """Palm pose (4, 4) world at ``q``."""
        self.set_q(q, carry=False)
        return make_transform(*self._palm_state())

    def palm_rotation(self, q: JointVector) -> np.ndarray:
        """Palm orientation (3, 3) world at ``q``."""
        self.set_q(q, carry=False)
        return np.array(pybullet.getMatrixFromQuaternion(self._palm_state()[1])).reshape(3, 3)

    def palm_jacobian(self, q: JointVector) -> np.ndarray:
        """Geometric palm Jacobian (6, dof) at ``q``: linear (m/rad) over angular (world frame) rows."""
        pos = [float(v) for v in q] + self._hand_q
        zeros = [0.0] * len(pos)
        lin, ang = pybullet.calculateJacobian(self.robot, self.palm_link, [0.0, 0.0, 0.0], pos, zeros, zeros,
                                              physicsClientId=self.cid)  # fmt: skip
        n = self.spec.n_arm
        return np.vstack([np.asarray(lin)[:, :n], np.asarray(ang)[:, :n]])

    def vertical_in_palm(self, q: JointVector) -> np.ndarray:
        """The world vertical (3,) expressed in the palm frame at ``q`` (Rᵀ e_z, the last row of R)."""
        return self.palm_rotation(q)[2]

    # ------------------------------------------------------------------ checks

    def valid(self, q: JointVector, allow: Allowance = STRICT) -> bool:
        """Whether ``q`` (n_arm,) is within the joint limits and free of collisions (under ``allow``)."""
        qa = np.asarray(q, dtype=float)
        if np.any(qa < self.lower) or np.any(qa > self.upper):
            return False
        return not self._contacts(qa, allow, first=True)

    def collisions(self, q: JointVector, allow: Allowance = STRICT) -> list[tuple[str, str, float]]:
        """Every offending contact at ``q``: (robot link or "carried", obstacle name, depth m), for diagnostics;
        a joint beyond its limit is reported as (joint name, "limit", excess rad)."""
        qa = np.asarray(q, dtype=float)
        excess = np.maximum(self.lower - qa, qa - self.upper)
        limits = [(self.spec.arm_joints[i], "limit", float(excess[i])) for i in np.flatnonzero(excess > 0)]
        return limits + self._contacts(qa, allow, first=False)

    def _contacts(self, q: np.ndarray, allow: Allowance, first: bool) -> list[tuple[str, str, float]]:
        self.set_q(q)
        pybullet.performCollisionDetection(physicsClientId=self.cid)
        found: list[tuple[str, str, float]] = []
        bodies = [self.robot] if self._carry is None else [self.robot, self.bodies[str(self.pick)]]
        for body in bodies:
            for cp in pybullet.getContactPoints(bodyA=body, physicsClientId=self.cid):
                hit = self._offending(cp, body, allow)
                if hit is not None:
                    found.append(hit)
                    if first:
                        return found
        return found

    def _offending(self, cp: tuple, body: int, allow: Allowance) -> tuple[str, str, float] | None:
        """(part, obstacle, depth) if contact ``cp`` of ``body`` violates ``allow``, else None."""
        other, part_link = (cp[2], cp[3]) if cp[1] == body else (cp[1], cp[4])
        carried = body != self.robot
        name = SELF if carried and other == self.robot else self.names.get(other, "?")
        if name in allow.ignore or cp[8] >= -allow.touch.get(name, 0.0):
            return None
        return ("carried" if carried else self.link_names.get(part_link, "?"), name, -float(cp[8]))

    # ------------------------------------------------------------------ the carried object

    @property
    def attached(self) -> bool:
        return self._carry is not None

    def attach(self, q: JointVector, palm_in_object: np.ndarray) -> None:
        """Carry the pick object rigidly in the hand: its hull follows palm(q) · palm_in_object⁻¹ from now on and is
        checked against everything but the hand, no longer inflated itself (so every pair keeps one margin); the
        fingers close onto it (from open, in ``FINGER_STEP``s until they would touch its inflated hull)."""
        if self.pick is None or self.pick not in self.bodies:
            raise ValueError("no sensed pick object to attach")
        obj = invert_transform(np.asarray(palm_in_object, dtype=float))
        self._carry = (obj[:3, 3].tolist(), _quat(obj[:3, :3]))
        body = self.bodies[self.pick]
        for link in self.hand_links:
            pybullet.setCollisionFilterPair(body, self.robot, -1, link, 0, physicsClientId=self.cid)
        self._closed_fingers = [0.0] * len(self.spec.hand.closing)
        self.set_q(q)
        self._close_fingers(body)
        self._apply_margins()

    def _close_fingers(self, body: int) -> None:
        """Each finger from open toward the palm until it would touch the carried hull or any other obstacle (a
        table stops a finger that would curl under the object, as the real one is stopped)."""
        p, cid = pybullet, self.cid
        stops = [body, *(b for b in self.names if b not in (self.robot, body))]
        for k, (joint, finger) in enumerate(zip(self.spec.hand.names("closing"), self.spec.hand.fingers, strict=True)):
            links = [self.link[name] for name in finger]
            angle = 0.0
            while angle + FINGER_STEP <= FINGER_MAX:
                p.resetJointState(self.robot, self.joint[joint], angle + FINGER_STEP, physicsClientId=cid)
                if any(c[8] < 0 for b in stops for ln in links
                       for c in p.getClosestPoints(self.robot, b, 0.0, ln, -1, physicsClientId=cid)):  # fmt: skip
                    break
                angle += FINGER_STEP
            self._closed_fingers[k] = angle
        self._set_hand()

    def detach(self, object_pose: np.ndarray | None = None) -> None:
        """Let go (if carrying: the hand opens and collides with the object again) and leave the pick object's hull
        at ``object_pose`` (4, 4, world; default: where it was sensed)."""
        body = self.bodies[str(self.pick)] if self.pick in self.bodies else None
        if self._carry is not None and body is not None:
            for link in self.hand_links:
                pybullet.setCollisionFilterPair(body, self.robot, -1, link, 1, physicsClientId=self.cid)
        self._carry = None
        self._apply_margins()
        self._set_hand()
        if body is not None:
            pose = self.hulls[str(self.pick)].pose if object_pose is None else np.asarray(object_pose, dtype=float)
            pybullet.resetBasePositionAndOrientation(body, pose[:3, 3].tolist(), _quat(pose[:3, :3]),
                                                     physicsClientId=self.cid)  # fmt: skip

    def _apply_margins(self) -> None:
        """Collision margins of every obstacle for the current state (carrying, extra inflation); Bullet's cached
        contact points of the old margins are flushed (they would survive at an unchanged configuration)."""
        carried = self.bodies.get(str(self.pick)) if self._carry is not None else None
        for body in self.obstacles:
            base = CARRIED_INFLATION if body == carried else self.margin
            pybullet.changeDynamics(body, -1, collisionMargin=base + self._extra, physicsClientId=self.cid)
        moving = [self.robot, *([self.bodies[str(self.pick)]] if self.pick in self.bodies else [])]
        poses = [pybullet.getBasePositionAndOrientation(b, physicsClientId=self.cid) for b in moving]
        for b, (pos, quat) in zip(moving, poses, strict=True):
            pybullet.resetBasePositionAndOrientation(b, np.add(pos, 1e3).tolist(), quat, physicsClientId=self.cid)
        pybullet.performCollisionDetection(physicsClientId=self.cid)  # no overlaps: the pairs and their caches go
        for b, (pos, quat) in zip(moving, poses, strict=True):
            pybullet.resetBasePositionAndOrientation(b, pos, quat, physicsClientId=self.cid)

    @contextmanager
    def inflated(self, extra: float) -> Iterator[None]:
        """Inside the block, every obstacle (and the carried object) is grown by a further ``extra`` m: for
        searches whose own motion checks are coarser than the dense re-check that follows them."""
        if extra <= 0:
            yield
            return
        self._extra = float(extra)
        self._apply_margins()
        try:
            yield
        finally:
            self._extra = 0.0
            self._apply_margins()

    # ------------------------------------------------------------------ dense re-checks

    def lever_arms(self) -> np.ndarray:
        """(dof,) m: for each joint an upper bound on the distance from its axis of any robot (or carried) point,
        so that a joint step Δq moves no point more than Σ |Δq_i|·r_i. Chain length to the flange plus the
        farthest corner of the hand's (and carried hull's) bounding boxes from the flange at q = 0."""
        p, cid = pybullet, self.cid
        saved = [p.getJointState(self.robot, j, physicsClientId=cid)[0] for j in self.arm]
        self.set_q(np.zeros(len(self.arm)))
        joints, flange = zero_pose_points(self.spec)
        arm = np.array([p.getAABB(self.robot, j, physicsClientId=cid) for j in self.arm])  # (dof, 2, 3)
        boxes = [p.getAABB(self.robot, link, physicsClientId=cid) for link in self.hand_links]
        if self._carry is not None:
            boxes.append(p.getAABB(self.bodies[str(self.pick)], -1, physicsClientId=cid))
        corners = np.array([[b[i][0], b[j][1], b[k][2]] for b in boxes for i in (0, 1) for j in (0, 1) for k in (0, 1)])
        radius = float(np.ptp(arm[:, :, :2], axis=1).max() / 2)  # the arm links' widest half-width
        tool = max(float(np.linalg.norm(corners - flange, axis=1).max()), radius)
        self.set_q(saved)
        return np.linalg.norm(flange - joints, axis=1) + tool

    def densify(self, path: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
        """Joint-space linear interpolation of ``path`` (N, 7) such that no robot point moves more than ``step``
        m between consecutive states (bound of :meth:`lever_arms`). Returns the states (M, 7) and their
        fractional waypoint index t (M,) in [0, N − 1]."""
        path = np.asarray(path, dtype=float)
        arms = self.lever_arms()
        states, ts = [path[:1]], [np.zeros(1)]
        for k in range(len(path) - 1):
            sweep = float(np.abs(path[k + 1] - path[k]) @ arms)
            n = max(1, math.ceil(sweep / step))
            u = np.arange(1, n + 1) / n
            states += [path[k] + u[:-1, None] * (path[k + 1] - path[k]), path[k + 1 : k + 2]]
            ts.append(k + u)
        return np.concatenate(states), np.concatenate(ts)

    # ------------------------------------------------------------------ lifetime

    def close(self) -> None:
        if self.client is not None:
            self.client.disconnect()
            self.client = None

    def __enter__(self) -> MotionChecker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
