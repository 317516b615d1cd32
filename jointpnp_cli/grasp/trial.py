"""One simulated grasp trial with the floating hand, and the one-object world it runs in.

:func:`build_bench` makes a world with the pick table alone and one object resting on it in a random pose
(upright with a random yaw, or dropped in a random orientation), senses it with the same
``perception.sense`` the planner uses, adds the floating hand far above and saves the state.

:func:`run_trial` restores that state and executes one grasp (palm pose in the sensed object frame):

1. the open hand (at the grasp's preshape) is put at the pre-grasp, ``approach_distance`` back along palm −x;
   if it already touches the object or the table there, the grasp fails (phase ``pregrasp``);
2. min-jerk straight approach to the grasp pose; if the palm ends farther than ``approach_tolerance`` from it,
   it was blocked (palm against the object or the table: an arm would stop) → fails (``approach``);
3. close the proximals for ``close_s`` (force-limited); fewer than ``min_finger_contacts`` finger links on
   the object → fails (``close``);
4. lift ``lift_height`` straight up; not raised by ``success_lift`` or lost → fails (``lift``);
5. a short shake (world x, then z: one sinusoid period of ``shake_amplitude`` at ``shake_hz`` each) and
   a hold; the object must still be raised by ``success_lift`` and touched by ``min_finger_contacts`` finger
   links (else ``shake``);
6. a transport like the arm's transfer: the palm swings ``transport_yaw`` about the robot's base axis (world
   z through the origin) in ``transport_s`` (min-jerk: accelerations, a turn about the vertical and a peak
   speed like the transfer's), then holds; the label is success when the object is still held as in 5 and
   turned in the hand by less than ``transport_tilt_deg`` since the close (else ``transport``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.spatial.transform import Rotation

from jointpnp_cli.config import GraspDataConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose, quat_to_matrix
from jointpnp_cli.grasp.config_space import GraspConfig
from jointpnp_cli.grasp.splits import GraspObject
from jointpnp_cli.perception.cloud import SensingError
from jointpnp_cli.perception.sense import Observation, sense
from jointpnp_cli.robot.spec import robot_spec
from jointpnp_cli.scene.generate import PICK_TABLE
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TargetSpec, TaskSpec
from jointpnp_cli.sim.hand import FloatingHand, min_jerk
from jointpnp_cli.sim.world import World

OBJECT = "object"  # the object's name in the bench scene
PARK_HEIGHT = 1.0  # m above the table: where the hand waits between trials
TABLE_MARGIN = 0.06  # m: a drop pose keeps the object's centre this far inside the table's edge
PHASES = ("pregrasp", "approach", "close", "lift", "shake", "transport")


@dataclass(frozen=True)
class TrialOutcome:
    """Result of one grasp trial. ``lifted_m``: rise (m) of the object's centre over its rest height when the
    trial ended; ``n_finger_contacts``: finger links touching it then; ``failure_phase``: "" on success,
    else one of ``PHASES``; ``sim_time_s``: simulated seconds of the trial."""

    success: bool
    lifted_m: float
    n_finger_contacts: int
    failure_phase: str
    sim_time_s: float


@dataclass
class GraspBench:
    """A world with one object at rest, its sensed :class:`Observation` and a parked floating hand.

    ``state`` is the saved PyBullet state every trial starts from; ``rest_z`` the object's centre height (m).
    """

    world: World
    hand: FloatingHand
    observation: Observation
    state: int
    rest_z: float
    cfg: Config

    @property
    def body(self) -> int:
        return self.world.body_ids[OBJECT]

    @property
    def table(self) -> int:
        return self.world.table_ids[PICK_TABLE.name]

    def close(self) -> None:
        self.world.close()


def bench_config(cfg: Config) -> Config:
    """``cfg`` with the generation's solver iterations (``grasp.data.solver_iterations``), the object awake (the
    shipped labels were simulated so; alone on its table, sleeping saves nothing)."""
    physics = replace(cfg.sim.physics, solver_iterations=cfg.grasp.data.solver_iterations, sleeping=False)
    return replace(cfg, sim=replace(cfg.sim, physics=physics))


def bench_scene(obj: GraspObject, xy: tuple[float, float], yaw: float) -> SceneSpec:
    """The pick table with ``obj`` on it at ``xy`` (world, m) with heading ``yaw`` (default cameras)."""
    spec = ObjectSpec(OBJECT, obj.model, PICK_TABLE.name, xy, yaw, "pick", mass=obj.mass)
    task = TaskSpec(cost="target", region=PICK_TABLE.name, target=TargetSpec((0.0, 0.0)))
    return SceneSpec("grasp_bench", "grasp_data", 0, (PICK_TABLE,), (spec,), task)


def draw_xy(data: GraspDataConfig, rng: np.random.Generator) -> tuple[float, float]:
    """A point on the pick table ``pick_radius`` from the robot base (world origin), inside the edges."""
    x0, x1, y0, y1 = PICK_TABLE.bounds()
    r_min, r_max = data.pick_radius
    for _ in range(100):
        r, phi = rng.uniform(r_min, r_max), rng.uniform(-np.pi, np.pi)
        xy = (float(r * np.cos(phi)), float(r * np.sin(phi)))
        if x0 + TABLE_MARGIN < xy[0] < x1 - TABLE_MARGIN and y0 + TABLE_MARGIN < xy[1] < y1 - TABLE_MARGIN:
            return xy
    return PICK_TABLE.center


def _tumble(world: World, rng: np.random.Generator) -> None:
    """Give the object a uniformly random orientation, its lowest point 2 cm above the table."""
    c, body = world.client, world.body_ids[OBJECT]
    pos, _ = c.getBasePositionAndOrientation(body)
    quat = Rotation.random(random_state=rng).as_quat()
    c.resetBasePositionAndOrientation(body, pos, quat.tolist())
    low = c.getAABB(body)[0][2]
    c.resetBasePositionAndOrientation(body, [pos[0], pos[1], pos[2] - low + PICK_TABLE.top_z + 0.02], quat.tolist())


def _resting(world: World, speed: float, cfg: Config) -> bool:
    """The object came to rest on the pick table (not fallen off, not moving)."""
    pos = world.object_pose(OBJECT).position
    on_table = PICK_TABLE.contains((float(pos[0]), float(pos[1])), margin=0.01) and pos[2] > PICK_TABLE.top_z
    return bool(on_table and speed < 5 * cfg.sim.physics.rest_speed)


def place_object(obj: GraspObject, cfg: Config, rng: np.random.Generator) -> World | None:
    """A world with ``obj`` at rest on the pick table in a random pose; None after ``pose_attempts`` drops."""
    data = cfg.grasp.data
    for _ in range(data.pose_attempts):
        world = World.build(bench_scene(obj, draw_xy(data, rng), float(rng.uniform(-np.pi, np.pi))), cfg, False, False)
        if obj.drop == "tumble":
            _tumble(world, rng)
        if _resting(world, world.settle(data.drop_settle_s), cfg):
            return world
        world.close()
    return None


def build_bench(obj: GraspObject, cfg: Config, rng: np.random.Generator) -> GraspBench | None:
    """Place ``obj``, sense it, park the hand and save the state; None when no pose rests or sensing fails."""
    cfg = bench_config(cfg)
    world = place_object(obj, cfg, rng)
    if world is None:
        return None
    try:
        observation = sense(world, cfg, rng, pick=OBJECT)
    except SensingError:
        world.close()
        return None
    centre = observation.object_frame.pose.position
    park = Pose(np.array([centre[0], centre[1], PARK_HEIGHT]), Rotation.from_euler("y", np.pi / 2).as_quat())
    hand = FloatingHand(world.client, cfg.sim.physics, park, robot=robot_spec(cfg.robot))
    rest_z = float(world.object_pose(OBJECT).position[2])
    return GraspBench(world, hand, observation, world.save_state(), rest_z, cfg)


# ----------------------------------------------------------------------------- one trial


def _shake_path(start: Pose, data: GraspDataConfig, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Palm positions (N, 3) and quats (N, 4): one sine period along world x, then one along world z."""
    n = max(1, round(1.0 / data.shake_hz / dt))
    wave = data.shake_amplitude * np.sin(2 * np.pi * np.arange(1, n + 1) / n)
    offsets = np.zeros((2 * n, 3))
    offsets[:n, 0], offsets[n:, 2] = wave, wave
    return start.position + offsets, np.tile(start.quat, (2 * n, 1))


def _transport_path(start: Pose, data: GraspDataConfig, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Palm positions (N, 3) and quats (N, 4): a min-jerk turn by ``transport_yaw`` about world z (the base axis)."""
    n = max(1, round(data.transport_s / dt))
    turns = Rotation.from_euler("z", data.transport_yaw * min_jerk(np.arange(1, n + 1) / n)[:, None])
    return turns.apply(start.position), (turns * Rotation.from_quat(start.quat)).as_quat()


def _in_hand(bench: GraspBench) -> Rotation:
    """The object's orientation in the palm frame now."""
    palm, obj = bench.hand.palm_pose(), bench.world.object_pose(OBJECT)
    return Rotation.from_quat(palm.quat).inv() * Rotation.from_quat(obj.quat)


def _state(bench: GraspBench) -> tuple[float, int]:
    """(rise of the object's centre over its rest height (m), finger links touching it)."""
    rise = float(bench.world.object_pose(OBJECT).position[2]) - bench.rest_z
    return rise, len(bench.hand.controller.finger_contacts(bench.body))


def _check(bench: GraspBench, phase: str, steps: int, data: GraspDataConfig) -> TrialOutcome | None:
    """The outcome if the trial ends after ``phase`` (failed, or the last phase), else None (go on).

    Held = at least ``min_finger_contacts`` finger links on the object and, after the lift, raised by
    ``success_lift``."""
    rise, contacts = _state(bench)
    held = contacts >= data.min_finger_contacts and (phase == "close" or rise >= data.success_lift)
    if held and phase != PHASES[-1]:
        return None
    return TrialOutcome(held, rise, contacts, "" if held else phase, steps * bench.cfg.sim.physics.time_step)


def _approach(bench: GraspBench, palm: Pose, preshape: float, data: GraspDataConfig) -> TrialOutcome | None:
    """Pre-grasp (open hand, ``approach_distance`` back along palm −x) and the straight approach to ``palm``;
    a failure outcome if the hand touches something at the pre-grasp or is blocked on the way, else None."""
    hand = bench.hand
    approach = quat_to_matrix(palm.quat)[:, 0]
    hand.reset_palm(Pose(palm.position - data.approach_distance * approach, palm.quat), preshape)
    if hand.controller.touches(bench.body) or hand.controller.touches(bench.table):
        return TrialOutcome(False, 0.0, 0, "pregrasp", 0.0)
    hand.move_linear(palm, data.approach_s)
    if np.linalg.norm(hand.palm_pose().position - palm.position) > data.approach_tolerance:
        rise, contacts = _state(bench)  # the palm hit the object or the table: an arm would stop
        return TrialOutcome(False, rise, contacts, "approach", hand.seconds(data.approach_s) * hand.dt)
    return None


def run_trial(bench: GraspBench, grasp: GraspConfig, data: GraspDataConfig | None = None) -> TrialOutcome:
    """Execute ``grasp`` (palm pose in the bench's sensed object frame) from the saved state; see the module
    docstring for the phases and the label."""
    data = data or bench.cfg.grasp.data
    hand = bench.hand
    bench.world.client.restoreState(stateId=bench.state)
    palm = grasp.palm_in_world(bench.observation.object_frame.pose)
    if (out := _approach(bench, palm, grasp.preshape, data)) is not None:
        return out
    hand.controller.close()
    hand.step(hand.seconds(data.close_s))
    steps = hand.seconds(data.approach_s) + hand.seconds(data.close_s)
    if (out := _check(bench, "close", steps, data)) is not None:
        return out
    hand.move_linear(Pose(palm.position + np.array([0.0, 0.0, data.lift_height]), palm.quat), data.lift_s)
    steps += hand.seconds(data.lift_s)
    if (out := _check(bench, "lift", steps, data)) is not None:
        return out
    gripped = _in_hand(bench)
    pos, quat = _shake_path(hand.target_palm(), data, hand.dt)
    hand.follow(pos, quat)
    hand.step(hand.seconds(data.hold_s))
    steps += len(pos) + hand.seconds(data.hold_s)
    if (out := _check(bench, "shake", steps, data)) is not None:
        return out
    pos, quat = _transport_path(hand.target_palm(), data, hand.dt)
    hand.follow(pos, quat)
    hand.step(hand.seconds(data.hold_s))
    result = _check(bench, "transport", steps + len(pos) + hand.seconds(data.hold_s), data)
    assert result is not None
    turned = float(np.degrees((gripped.inv() * _in_hand(bench)).magnitude()))
    if result.success and turned >= data.transport_tilt_deg:
        return replace(result, success=False, failure_phase="transport")
    return result
