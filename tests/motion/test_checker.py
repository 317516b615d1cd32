"""Motion planning (``jointpnp_cli.motion.pick_place``, ``jointpnp_cli.motion.checker``): the perceived-world checker,
free OMPL paths re-checked densely by independent code, typed failures within the time budget, the orientation-held
transfer, straight segments and the carried object (the whole pick and place: ``test_pick_place.py``)."""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import torch

from jointpnp_cli.config.schema.motion import MotionConfig
from jointpnp_cli.motion.checker import STRICT, Allowance, MotionChecker
from jointpnp_cli.motion.perceived_world import object_hull
from jointpnp_cli.motion.pick_place import MotionError, MotionPlanner, tilt
from jointpnp_cli.robot import iiwa7_reflex as robot
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.scene.bullet import connect, pybullet
from jointpnp_cli.scene.spec import TableSpec

pytestmark = pytest.mark.sim
QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"
MARGIN = 0.005
CORNERS = np.array(list(itertools.product((-0.5, 0.5), repeat=3)))
Q_LEFT = np.array([-0.8, 0.9, 0.0, -1.2, 0.0, 1.0, 0.0])  # palm low in front, to the right (y < 0)
Q_RIGHT = Q_LEFT * np.array([-1, 1, 1, 1, 1, 1, 1])


def box_points(center: tuple[float, float, float], size: tuple[float, float, float]) -> np.ndarray:
    """The 8 corners (8, 3) of an axis-aligned box: a 'sensed' cloud whose hull is the box."""
    return np.asarray(center) + CORNERS * np.asarray(size)


def down_pose(p: tuple[float, float, float], yaw: float = 0.0) -> np.ndarray:
    """(4, 4) palm pose at ``p`` with the approach (palm +x) straight down, palm y at heading ``yaw``."""
    x, y = np.array([0.0, 0.0, -1.0]), np.array([math.cos(yaw), math.sin(yaw), 0.0])
    pose = np.eye(4)
    pose[:3, :3] = np.column_stack([x, y, np.cross(x, y)])
    pose[:3, 3] = p
    return pose


def solve_ik(kin: ArmKinematics, pose: np.ndarray, seed: list[float]) -> np.ndarray:
    res = kin.ik(torch.tensor(pose)[None], n_seeds=8, q_seed=torch.tensor([seed]))
    assert bool(res.success[0])
    return res.q[0].numpy()


def fk_points(kin: ArmKinematics, qs: np.ndarray) -> np.ndarray:
    """(N, P, 3) world points on the robot for configurations (N, 7): every chain frame and 5 points at the hand's
    extremities (the open fingertips, the shell's sides) — FK by torch, independent of the checker."""
    links = kin.fk_links(torch.as_tensor(qs))
    frames = torch.stack([t[..., :3, 3] for t in links.values()], 1)
    local = torch.tensor([[0, 0, 0.17, 1], [0, 0, -0.14, 1], [0, 0.06, 0, 1], [0, -0.06, 0, 1], [-0.14, 0, 0, 1.0]])
    tips = (links[robot.PALM_LINK][:, None] @ local.double()[None, :, :, None])[..., :3, 0]
    return torch.cat([frames, tips], 1).numpy()


def dense_by_fk(kin: ArmKinematics, path: np.ndarray, step: float = 0.01) -> np.ndarray:
    """Linear joint interpolation of ``path`` (N, 7), subdivided until no FK point moves more than ``step`` m."""
    out = [path[:1]]
    for a, b in itertools.pairwise(path):
        n = 2
        while True:
            qs = a + np.linspace(0, 1, n + 1)[:, None] * (b - a)
            pts = fk_points(kin, qs)
            if np.linalg.norm(np.diff(pts, axis=0), axis=-1).max() <= step:
                break
            n *= 2
        out.append(qs[1:])
    return np.concatenate(out)


class IndependentWorld:
    """A second PyBullet client with the robot and exact (uninflated) boxes, checked by getClosestPoints."""

    def __init__(self, boxes: list[tuple[tuple[float, float, float], tuple[float, float, float]]], preshape: float):
        self.client = connect()
        c = self.client
        self.robot = c.loadURDF(str(robot.ARM_URDF), useFixedBase=True, flags=pybullet.URDF_USE_IMPLICIT_CYLINDER)
        names = {c.getJointInfo(self.robot, j)[1].decode(): j for j in range(c.getNumJoints(self.robot))}
        self.arm = [names[n] for n in robot.ARM_JOINTS]
        for n in robot.PRESHAPE_JOINTS:
            c.resetJointState(self.robot, names[n], preshape)
        self.boxes = []
        for center, size in boxes:
            shape = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[s / 2 for s in size])
            self.boxes.append(c.createMultiBody(0, shape, basePosition=list(center)))

    def clearance(self, q: np.ndarray) -> float:
        for j, v in zip(self.arm, q, strict=True):
            self.client.resetJointState(self.robot, j, float(v))
        dists = [p[8] for b in self.boxes for p in self.client.getClosestPoints(self.robot, b, 0.05)]
        return min(dists, default=0.05)

    def close(self) -> None:
        self.client.disconnect()


@pytest.fixture(scope="module")
def wall_world() -> Iterator[tuple[MotionChecker, tuple]]:
    """A box in front of the robot, between Q_LEFT and Q_RIGHT."""
    box = ((0.6, 0.0, 0.4), (0.3, 0.3, 0.8))
    with MotionChecker([], [object_hull("wall", box_points(*box), [])], None, 0.5, MARGIN) as checker:
        yield checker, box


# ----------------------------------------------------------------------------- the checker


def test_checker_hulls_fill_down_to_the_table_and_relaxations_apply() -> None:
    table = TableSpec("t", (0.55, 0.0), (0.5, 1.0), 0.0)
    top_cap = box_points((0.55, 0.2, 0.15), (0.06, 0.06, 0.02))  # only the top of an object was seen
    hull = object_hull("can", top_cap, [table])
    assert hull.vertices[:, 2].min() + hull.pose[2, 3] == pytest.approx(0.0)  # projected onto the table top
    with MotionChecker([table], [hull], None, 0.5, MARGIN) as checker:
        q = solve_ik(ArmKinematics(), down_pose((0.55, 0.2, 0.10)), [0.4, 0.7, 0, -1.4, 0, 1.0, 0])
        hits = {name for _, name, _ in checker.collisions(q)}
        assert "can" in hits  # the palm is where the unseen body of the object is
        assert checker.valid(q, Allowance(frozenset(hits)))
        assert not checker.valid(q, Allowance(touch={"can": 1e-4}))
        assert checker.valid(np.zeros(7))


def test_checker_agrees_with_independent_closest_points() -> None:
    """performCollisionDetection-based validity vs getClosestPoints over the same bodies and self pairs."""
    hulls = [object_hull(f"b{i}", box_points((0.3 + 0.1 * i, -0.5 + 0.25 * i, 0.2 + 0.1 * i), (0.15, 0.2, 0.3)), [])
             for i in range(5)]  # fmt: skip
    rng = np.random.default_rng(3)
    with MotionChecker([TableSpec("t", (0.6, 0.0), (0.4, 0.8), -0.3)], hulls, None, 0.8, MARGIN) as ch:
        p, cid, r = pybullet, ch.cid, ch.robot
        others = [b for b in ch.names if b != r]

        def closest(a: int, b: int, link_a: int = -2, link_b: int = -2) -> bool:
            return any(c[8] < 0 for c in p.getClosestPoints(a, b, 0.0, link_a, link_b, physicsClientId=cid))

        disagree, colliding = 0, 0
        for q in rng.uniform(np.array(robot.ARM_LOWER), np.array(robot.ARM_UPPER), (400, 7)):
            valid = ch.valid(q)  # also resets the arm to q
            hit = any(closest(r, b) for b in others) or any(closest(r, r, a, b) for a, b in ch.self_pairs)
            disagree += valid == hit
            colliding += hit
    assert 50 < colliding < 350  # the sample has both kinds
    assert disagree == 0


def test_self_collision_excludes_links_5_and_7_only() -> None:
    with MotionChecker([], [], None, 0.0, MARGIN) as ch:
        bent = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 2.05, 0.0])  # |J6| > 114.6°: links 5 and 7 overlap
        assert ch.valid(bent)
        names = {(ch.link_names[a], ch.link_names[b]) for a, b in ch.self_pairs}
        assert (robot.ARM_LINKS[5], robot.ARM_LINKS[7]) not in names
        assert (robot.BASE_LINK, robot.SHELL_LINK) in names


# ----------------------------------------------------------------------------- free-space planning


def test_free_path_around_a_box_passes_an_independent_dense_check(wall_world, kin) -> None:
    checker, box = wall_world
    line = np.linspace(Q_LEFT, Q_RIGHT, 60)
    assert not all(checker.valid(q) for q in line)  # the straight joint path goes through the box
    path = MotionPlanner(checker, MotionConfig(), seed=1).free(Q_LEFT, Q_RIGHT, "no_motion_to_pregrasp")
    assert np.array_equal(path[0], Q_LEFT) and np.array_equal(path[-1], Q_RIGHT)
    dense = dense_by_fk(kin, path, 0.01)
    other = IndependentWorld([box], preshape=0.5)
    try:
        clearances = np.array([other.clearance(q) for q in dense])
    finally:
        other.close()
    assert clearances.min() >= 0.0, f"penetration {clearances.min():.4f} m at {int(clearances.argmin())}"
    assert np.all((path >= np.array(robot.ARM_LOWER)) & (path <= np.array(robot.ARM_UPPER)))


def test_free_paths_repeat_with_the_seed(wall_world) -> None:
    checker, _ = wall_world
    cfg = MotionConfig(simplify_checks=0)
    a = MotionPlanner(checker, cfg, seed=5).free(Q_LEFT, Q_RIGHT, "x")
    b = MotionPlanner(checker, cfg, seed=5).free(Q_LEFT, Q_RIGHT, "x")
    assert np.array_equal(a, b)


def test_goal_in_an_obstacle_is_a_typed_failure_at_once(wall_world) -> None:
    checker, _ = wall_world
    goal = 0.5 * (Q_LEFT + Q_RIGHT)  # the arm in the box
    start = time.perf_counter()
    with pytest.raises(MotionError) as err:
        MotionPlanner(checker, MotionConfig(time_limit=2.0)).free(Q_LEFT, goal, "no_motion_to_pregrasp")
    assert err.value.reason == "no_motion_to_pregrasp" and "goal invalid" in err.value.detail
    assert time.perf_counter() - start < 2.0


def _cage() -> list:
    """Six walls of a cube (half-size 0.45 m) around the shoulder: the wrist cannot be ≥ 0.79 m from the shoulder
    inside it, so no configuration with |J4| ≤ 0.3 rad is free and J4 > 0 and J4 < 0 are disconnected."""
    centre, half, thick, walls = np.array([0.0, 0.0, 0.34]), 0.45, 0.02, []
    for axis, sign in itertools.product(range(3), (-1, 1)):
        c, size = centre.copy(), np.full(3, 2 * half + 2 * thick)
        c[axis] += sign * (half + thick / 2)
        size[axis] = thick
        walls.append(object_hull(f"wall{axis}{sign}", box_points(tuple(c), tuple(size)), []))
    return walls


def test_enclosed_goal_fails_within_the_time_budget() -> None:
    rng = np.random.default_rng(0)
    with MotionChecker([], _cage(), None, 0.5, MARGIN) as checker:
        found: dict[int, np.ndarray] = {}
        while len(found) < 2:
            q = rng.uniform(np.array(robot.ARM_LOWER), np.array(robot.ARM_UPPER))
            side = int(np.sign(q[3]))
            if abs(q[3]) > 0.4 and side not in found and checker.valid(q):
                found[side] = q
        budget = 0.5
        start = time.perf_counter()
        with pytest.raises(MotionError) as err:
            MotionPlanner(checker, MotionConfig(time_limit=budget)).free(found[1], found[-1], "no_motion_to_pregrasp")
        elapsed = time.perf_counter() - start
    assert err.value.reason == "no_motion_to_pregrasp" and "no exact path" in err.value.detail
    assert budget <= elapsed < budget + 1.0


# ----------------------------------------------------------------------------- carrying an object


@pytest.fixture(scope="module")
def carry_world(kin) -> Iterator[tuple[MotionChecker, np.ndarray, np.ndarray, np.ndarray]]:
    """An object grasped from the top at (0.55, -0.35), lifted; a low wall across the table at y = 0 that the
    carried object must pass over; start and goal palms 0.42 m high (the object's bottom at 0.12 m)."""
    table = TableSpec("t", (0.55, 0.0), (0.5, 1.2), 0.0)
    frame = np.eye(4)
    frame[:3, 3] = [0.55, -0.35, 0.075]
    hulls = [object_hull("pick", box_points((0.55, -0.35, 0.075), (0.06, 0.06, 0.15)), [table], frame),
             object_hull("wall", box_points((0.55, 0.0, 0.1), (0.5, 0.04, 0.2)), [table])]  # fmt: skip
    q0 = solve_ik(kin, down_pose((0.55, -0.35, 0.42)), [-0.6, 0.7, 0, -1.4, 0, 1.0, 0])
    q1 = solve_ik(kin, down_pose((0.55, 0.35, 0.42), 0.5), [0.6, 0.7, 0, -1.4, 0, 1.0, 0])
    with MotionChecker([table], hulls, "pick", 0.5, MARGIN) as checker:
        checker.attach(q0, np.linalg.inv(frame) @ down_pose((0.55, -0.35, 0.30)))
        yield checker, q0, q1, checker.vertical_in_palm(q0)
        checker.detach()


def palm_tilts(kin: ArmKinematics, qs: np.ndarray, vertical: np.ndarray) -> np.ndarray:
    """Angles (N,) between the world vertical in the palm frame (torch FK) and ``vertical``."""
    up_in_palm = kin.fk(torch.as_tensor(qs))[:, 2, :3].numpy()
    return np.arccos(np.clip(up_in_palm @ vertical, -1.0, 1.0))


def test_constrained_transfer_keeps_the_object_upright(carry_world, kin) -> None:
    checker, q0, q1, vertical = carry_world
    assert not all(checker.valid(q) for q in np.linspace(q0, q1, 40))  # the direct way is blocked
    cfg = MotionConfig()
    path = MotionPlanner(checker, cfg, seed=0).transfer(q0, q1, vertical)
    assert np.array_equal(path[0], q0) and np.array_equal(path[-1], q1)
    dense = dense_by_fk(kin, path, 0.01)
    tilts = palm_tilts(kin, dense, vertical)
    assert tilts.max() <= 0.01 < cfg.orientation_tol  # on the manifold, not merely within the fallback's band
    assert all(checker.valid(q) for q in dense[:: max(1, len(dense) // 200)])


def test_unconstrained_transfer_rejects_tilts_beyond_tolerance(carry_world, kin) -> None:
    checker, q0, q1, vertical = carry_world
    cfg = MotionConfig(constrained=False, orientation_tol=0.25)
    path = MotionPlanner(checker, cfg, seed=0).transfer(q0, q1, vertical)
    assert np.array_equal(path[0], q0) and np.array_equal(path[-1], q1)
    assert palm_tilts(kin, dense_by_fk(kin, path, 0.01), vertical).max() <= cfg.orientation_tol + 1e-3
    assert tilt(checker, q1, vertical) < 1e-3


def test_the_carried_object_is_checked(kin) -> None:
    """A bar that the bare hand passes 0.2 m above but a 0.3 m tall carried object would hit."""
    bar = object_hull("bar", box_points((0.55, 0.0, 0.22), (0.3, 0.04, 0.04)), [])
    frame = np.eye(4)
    frame[:3, 3] = [-0.5, -0.6, 0.15]  # where the object was sensed (out of the way)
    far = object_hull("pick", box_points((-0.5, -0.6, 0.15), (0.05, 0.05, 0.30)), [], frame)
    q0 = solve_ik(kin, down_pose((0.55, -0.25, 0.46)), [-0.45, 0.6, 0, -1.5, 0, 1.0, 0])
    q1 = solve_ik(kin, down_pose((0.55, 0.25, 0.46)), [0.45, 0.6, 0, -1.5, 0, 1.0, 0])
    palm = down_pose((0.0, 0.0, 0.0))
    object_in_palm = np.linalg.inv(palm)  # upright object frame …
    object_in_palm[:3, 3] = [0.16, 0.0, 0.0]  # … centred 0.16 m below the palm (along palm +x)
    line = np.linspace(q0, q1, 30)
    with MotionChecker([], [bar, far], "pick", 0.5, MARGIN) as checker:
        planner = MotionPlanner(checker, MotionConfig())
        assert planner.check_path(line, lambda t: STRICT) is None  # the bare arm clears the bar
        checker.attach(q0, np.linalg.inv(object_in_palm))
        problem = planner.check_path(line, lambda t: STRICT)
        assert problem is not None and "carried" in problem and "bar" in problem
        checker.detach()
        assert planner.check_path(line, lambda t: STRICT) is None


# ----------------------------------------------------------------------------- straight segments


def _line_errors(kin: ArmKinematics, path: np.ndarray, start: np.ndarray, end: np.ndarray) -> tuple[float, float]:
    """Largest palm distance (m) from the segment start → end and largest orientation change (rad), over the
    joint-space linear interpolation of ``path`` at 10 sub-steps per waypoint interval."""
    dense = np.concatenate([a + np.linspace(0, 1, 10, endpoint=False)[:, None] * (b - a)
                            for a, b in itertools.pairwise(path)] + [path[-1:]])  # fmt: skip
    poses = kin.fk(torch.as_tensor(dense)).numpy()
    d = (end - start) / np.linalg.norm(end - start)
    rel = poses[:, :3, 3] - start
    off_line = np.linalg.norm(rel - np.outer(rel @ d, d), axis=1).max()
    rot0 = poses[0, :3, :3]
    turn = max(np.arccos(np.clip((np.trace(rot0.T @ p[:3, :3]) - 1) / 2, -1, 1)) for p in poses)
    return float(off_line), float(turn)


def test_straight_segments_follow_the_line_without_jumps(kin) -> None:
    grasp = down_pose((0.5, -0.3, 0.12), 0.4)
    q_grasp = solve_ik(kin, grasp, [-0.5, 0.8, 0, -1.3, 0, 1.0, 0])
    with MotionChecker([], [], None, 0.5, MARGIN) as checker:
        planner = MotionPlanner(checker, MotionConfig())
        zone = lambda d: STRICT  # noqa: E731
        approach = planner.straight(q_grasp, -0.10 * grasp[:3, 0], True, ("no_ik", "blocked"), zone)
        lift = planner.straight(q_grasp, np.array([0.0, 0.0, 0.12]), False, ("no_ik", "blocked"), zone)
    assert np.array_equal(approach[-1], q_grasp) and np.array_equal(lift[0], q_grasp)
    for path, start, end in ((approach, grasp[:3, 3] - 0.10 * grasp[:3, 0], grasp[:3, 3]),
                             (lift, grasp[:3, 3], grasp[:3, 3] + [0, 0, 0.12])):  # fmt: skip
        off, turn = _line_errors(kin, path, start, end)
        assert off <= 0.002 and turn <= 0.005
        ends = kin.fk(torch.as_tensor(path[[0, -1]])).numpy()[:, :3, 3]
        np.testing.assert_allclose(ends, [start, end], atol=2e-4)
        assert np.abs(np.diff(path, axis=0)).max() <= 0.05  # no jumps: a 5 mm step turns no joint by 3°


def test_a_blocked_straight_segment_is_a_typed_failure(kin) -> None:
    grasp = down_pose((0.5, -0.3, 0.25))
    q_grasp = solve_ik(kin, grasp, [-0.5, 0.8, 0, -1.3, 0, 1.0, 0])
    lid = object_hull("lid", box_points((0.5, -0.3, 0.45), (0.3, 0.3, 0.02)), [])
    with MotionChecker([], [lid], None, 0.5, MARGIN) as checker:
        planner = MotionPlanner(checker, MotionConfig())
        with pytest.raises(MotionError) as err:
            planner.straight(q_grasp, np.array([0.0, 0.0, 0.12]), False, ("lift_blocked", "lift_blocked"),
                             lambda d: STRICT)  # fmt: skip
    assert err.value.reason == "lift_blocked" and "lid" in err.value.detail
