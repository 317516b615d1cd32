"""A simulated world: one scene in its own PyBullet client (never the global one).

``World.build(scene, cfg)`` creates the floor, the tables (boxes whose tops are at ``top_z``), the
objects (resting on their tables at the requested ``xy``/``yaw`` or ``rpy``; those with ``settle: true``
then dropped and left to come to rest) and the robot, then lets physics settle. States can be saved and
restored; the robot can be moved out of view for sensing.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose
from jointpnp_cli.robot.spec import RobotSpec, robot_spec
from jointpnp_cli.scene.bullet import BulletClient, connect, pybullet
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec
from jointpnp_cli.sim.bodies import spawn_object

FLOOR_Z = -0.75  # m: the floor under the tables; an object below the table tops has fallen
TABLE_RGBA = (0.72, 0.58, 0.42, 1.0)
DROP_GAP = 0.001  # m: objects are spawned this far above their table, then settle
DROP_SETTLE_S = 4.0  # s (simulated): the most a dropped object (settle: true) is given to come to rest
REST_WINDOW_S = 0.3  # s: a dropped object is at rest once it has been still this long
REST_SPIN = 0.05  # rad/s: … turning slower than this
WAKE_DISTANCE = 0.05  # m: with physics.sleeping, an object this near the robot is woken (see wake_near_robot)


class World:
    """One PyBullet world built from a :class:`SceneSpec`. Use as a context manager or call :meth:`close`."""

    def __init__(self, scene: SceneSpec, cfg: Config, client: BulletClient):
        self.scene = scene
        self.cfg = cfg
        self.client = client
        self._closed = False
        self.table_ids: dict[str, int] = {}
        self.body_ids: dict[str, int] = {}  # object name → body id
        self.robot_id: int | None = None
        self._robot_spec: RobotSpec | None = None
        self.arm_joints: list[int] = []
        self._robot_base = Pose.identity()

    # ------------------------------------------------------------------ construction

    @classmethod
    def build(cls, scene: SceneSpec, cfg: Config, robot: bool = True, settle: bool = True) -> World:
        """Build ``scene``; with ``settle``, let the dropped objects come to rest (:meth:`settle_dropped`, before
        the robot is added) and step physics until everything is at rest."""
        world = cls(scene, cfg, connect(cfg.sim.gui))
        world._setup_physics(cfg.sim.physics)
        world._add_floor()
        for table in scene.tables:
            world.table_ids[table.name] = world._add_table(table)
        for obj in scene.objects:
            world.add_object(obj)
        if settle:
            world.settle_dropped()
        if robot:
            world._add_robot()
        if settle:
            world.settle()
        return world

    def _setup_physics(self, phys: PhysicsConfig) -> None:
        c = self.client
        c.setGravity(0.0, 0.0, phys.gravity)
        c.setPhysicsEngineParameter(
            fixedTimeStep=phys.time_step,
            numSolverIterations=phys.solver_iterations,
            enableConeFriction=int(phys.cone_friction),
        )

    def _add_floor(self) -> None:
        c = self.client
        shape = c.createCollisionShape(pybullet.GEOM_PLANE)
        self.floor_id = c.createMultiBody(0, shape, basePosition=[0, 0, FLOOR_Z])

    def _add_table(self, table: TableSpec) -> int:
        c = self.client
        height = table.top_z - FLOOR_Z
        half = [table.size[0] / 2, table.size[1] / 2, height / 2]
        col = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
        vis = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=half, rgbaColor=TABLE_RGBA)
        pos = [table.center[0], table.center[1], table.top_z - height / 2]
        body = c.createMultiBody(0, col, vis, basePosition=pos)
        c.changeDynamics(body, -1, lateralFriction=self.cfg.sim.physics.table_friction)
        return body

    def add_object(self, obj: ObjectSpec, pose: Pose | None = None) -> int:
        """Add ``obj``; by default resting on its table at ``obj.xy`` in its orientation (upright at ``obj.yaw``,
        or ``obj.rpy``), its lowest point :data:`DROP_GAP` above the table top."""
        model = resolve_model(obj.model, obj.scale, obj.mass, self.scene.base_dir)
        if pose is None:
            position, quat = model.rest_pose(obj.xy, obj.quat, self.scene.table(obj.on).top_z + DROP_GAP)
            pose = Pose(position, quat)
        body = spawn_object(self.client, model, pose.position, pose.quat, self.cfg.sim.physics)
        self.body_ids[obj.name] = body
        return body

    def _add_robot(self) -> None:
        c = self.client
        self._robot_spec = spec = robot_spec(self.cfg.robot)
        flags = pybullet.URDF_USE_INERTIA_FROM_FILE
        self.robot_id = c.loadURDF(str(spec.urdf), [0, 0, 0], useFixedBase=True, flags=flags)
        names = {c.getJointInfo(self.robot_id, j)[1].decode(): j for j in range(c.getNumJoints(self.robot_id))}
        self.arm_joints = [names[n] for n in spec.arm_joints]
        self.joint_index = names
        self.set_arm(spec.home)

    @property
    def robot_spec(self) -> RobotSpec:
        """The robot the world holds (a world built with ``robot=False`` has none)."""
        assert self._robot_spec is not None, "world built without a robot"
        return self._robot_spec

    # ------------------------------------------------------------------ state

    def set_arm(self, q: Any) -> None:
        """Teleport the arm to joint angles ``q`` (7,) rad (no physics)."""
        assert self.robot_id is not None, "world built without a robot"
        for j, v in zip(self.arm_joints, q, strict=True):
            self.client.resetJointState(self.robot_id, j, float(v))

    def arm_q(self) -> np.ndarray:
        assert self.robot_id is not None, "world built without a robot"
        return np.array([self.client.getJointState(self.robot_id, j)[0] for j in self.arm_joints])

    def object_pose(self, name: str) -> Pose:
        pos, quat = self.client.getBasePositionAndOrientation(self.body_ids[name])
        return Pose(np.array(pos), np.array(quat))

    def object_poses(self) -> dict[str, Pose]:
        return {name: self.object_pose(name) for name in self.body_ids}

    def object_speed(self, name: str) -> float:
        lin, _ = self.client.getBaseVelocity(self.body_ids[name])
        return float(np.linalg.norm(lin))

    def wake_near_robot(self) -> None:
        """Wake every object within :data:`WAKE_DISTANCE` of the robot (with ``physics.sleeping``; else nothing to
        do): a sleeping object is not always woken by the hand that reaches it — in ``stack_003`` a block that had
        slept on its table through the step before let the closing fingers pass without a contact."""
        if not self.cfg.sim.physics.sleeping or self.robot_id is None:
            return
        for body in self.body_ids.values():
            if self.client.getClosestPoints(self.robot_id, body, WAKE_DISTANCE):
                self.client.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_WAKE_UP)

    def save_state(self) -> int:
        return int(self.client.saveState())

    def restore_state(self, state_id: int) -> None:
        self.client.restoreState(stateId=state_id)

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            self.client.stepSimulation()

    def settle(self, seconds: float | None = None) -> float:
        """Step up to ``seconds`` (default ``physics.settle_s``) and stop early once everything rests.

        Returns the largest object speed (m/s) at the end.
        """
        phys = self.cfg.sim.physics
        steps = round((phys.settle_s if seconds is None else seconds) / phys.time_step)
        speed = 0.0
        for i in range(steps):
            self.client.stepSimulation()
            if i % 24 == 23:
                speed = max((self.object_speed(n) for n in self.body_ids), default=0.0)
                if speed < phys.rest_speed and i > steps // 4:
                    break
        return speed

    def settle_dropped(self) -> None:
        """Let the objects with ``settle: true`` come to rest: step until every one of them has moved slower than
        ``physics.rest_speed`` (and turned slower than :data:`REST_SPIN`) for :data:`REST_WINDOW_S`, at most
        :data:`DROP_SETTLE_S`. Only simulated state decides when to stop, so a scene always rests the same way."""
        dropped = [self.body_ids[o.name] for o in self.scene.objects if o.settle]
        if not dropped:
            return
        phys = self.cfg.sim.physics
        check = max(1, round(0.1 / phys.time_step))
        calm = 0
        for i in range(round(DROP_SETTLE_S / phys.time_step)):
            self.client.stepSimulation()
            if i % check != check - 1:
                continue
            calm = calm + 1 if all(self._resting(body, phys.rest_speed) for body in dropped) else 0
            if calm * check * phys.time_step >= REST_WINDOW_S:
                break

    def _resting(self, body: int, rest_speed: float) -> bool:
        lin, ang = self.client.getBaseVelocity(body)
        return bool(np.linalg.norm(lin) < rest_speed and np.linalg.norm(ang) < REST_SPIN)

    @contextmanager
    def robot_stowed(self) -> Iterator[None]:
        """Move the robot far out of every camera's view, and back afterwards."""
        if self.robot_id is None:
            yield
            return
        c = self.client
        pos, quat = c.getBasePositionAndOrientation(self.robot_id)
        c.resetBasePositionAndOrientation(self.robot_id, np.add(pos, self.robot_spec.stow_offset), quat)
        try:
            yield
        finally:
            c.resetBasePositionAndOrientation(self.robot_id, pos, quat)

    # ------------------------------------------------------------------ checks

    def interpenetrations(self, tolerance: float = 1e-3) -> list[tuple[str, str, float]]:
        """Pairs of bodies (objects, tables, robot) that overlap deeper than ``tolerance`` m."""
        self.client.performCollisionDetection()
        named = self._named_bodies()
        ids = list(named)
        found = []
        for i, a in enumerate(ids):
            for b in ids[i + 1 :]:
                pts = self.client.getClosestPoints(a, b, distance=0.0)
                depth = -min((p[8] for p in pts), default=0.0)
                if depth > tolerance:
                    found.append((named[a], named[b], depth))
        return found

    def _named_bodies(self) -> dict[int, str]:
        named = {body: name for name, body in self.body_ids.items()}
        named.update({body: f"table:{name}" for name, body in self.table_ids.items()})
        if self.robot_id is not None:
            named[self.robot_id] = "robot"
        return named

    # ------------------------------------------------------------------ lifetime

    def close(self) -> None:
        if not self._closed:
            self.client.disconnect()
            self._closed = True

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
