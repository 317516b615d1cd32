"""Scripted pick and place motions for the execution tests (tests/execution/): a top grasp of the quickstart
scene's sugar box (0.09 × 0.04 × 0.175 m at (0.45, −0.32)), IK by ``ArmKinematics.ik``, joint interpolation from home
to the pre-grasp, IK waypoints every 5 mm for the straight segments and every 2 cm along the transfer, and a
placement at the task's target (0.62, 0.42) on the other table; and ``executed``: a motion run in physics and
judged. Nothing is mocked.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace

import numpy as np
import torch
from scipy.spatial.transform import Rotation, Slerp

from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import PHASES as EXECUTION_PHASES
from jointpnp_cli.execution.execute import Adjust, StepHook, execute
from jointpnp_cli.execution.outcome import Outcome, judge
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.motion.trajectory import PickPlaceMotion, Segment
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, load_scene
from jointpnp_cli.sim.world import World

QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"
PICK_XY, BOX_TOP, BOX_HALF = (0.45, -0.32), 0.175, (0.045, 0.02, 0.0875)  # the sugar box, m
PLACE_XY = (0.62, 0.42)  # the quickstart task's target
GAP = 0.03  # m of palm above the box's top at the grasp
LIFT, OFFSET = 0.12, 0.10  # m: lift height; pre-grasp above the grasp and pre-place above the place
PHASES = [p for p in EXECUTION_PHASES if p not in ("to_home", "adjust")]  # no way back home, no adjusted release


# ----------------------------------------------------------------------------- scripted motions


def palm_down(xy: tuple[float, float], z: float, tilt_x: float = 0.0) -> np.ndarray:
    """(4, 4) palm pose straight down over ``xy`` at height ``z`` closing along world y, tilted ``tilt_x`` rad
    about world x."""
    rot = np.column_stack([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # x_p down, z_p along world y
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("x", tilt_x).as_matrix() @ rot
    pose[:3, 3] = [xy[0], xy[1], z]
    return pose


def raised(pose: np.ndarray, dz: float) -> np.ndarray:
    out = pose.copy()
    out[2, 3] += dz
    return out


def line(a: np.ndarray, b: np.ndarray, step: float) -> np.ndarray:
    """Palm poses (M, 4, 4) from ``a`` (excluded) to ``b`` about ``step`` m apart: linear and slerped."""
    n = max(1, int(np.ceil(np.linalg.norm(b[:3, 3] - a[:3, 3]) / step)))
    s = np.arange(1, n + 1) / n
    out = np.tile(np.eye(4), (n, 1, 1))
    out[:, :3, :3] = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([a[:3, :3], b[:3, :3]])))(s).as_matrix()
    out[:, :3, 3] = a[:3, 3] + s[:, None] * (b[:3, 3] - a[:3, 3])
    return out


def ik_path(kin: ArmKinematics, poses: np.ndarray, q0: np.ndarray, max_jump: float = 0.3) -> np.ndarray:
    """Joint waypoints (M, 7) for palm poses (M, 4, 4), each IK seeded by the previous solution."""
    out, q = [], torch.as_tensor(q0, dtype=torch.float64)
    for pose in poses:
        res = kin.ik(torch.as_tensor(pose[None]), q_seed=q[None], n_seeds=4)
        assert bool(res.success[0]), f"IK failed at {pose[:3, 3]}"
        q = res.q[0]
        out.append(q.numpy().copy())
    path = np.array(out)
    assert np.abs(np.diff(np.vstack([q0, path]), axis=0)).max() < max_jump, "IK jumped between waypoints"
    return path


def straight(name: str, kin: ArmKinematics, q0: np.ndarray, a: np.ndarray, b: np.ndarray) -> Segment:
    path = ik_path(kin, line(a, b, 0.005), q0)
    return Segment(name, np.vstack([q0, path]), True, float(np.linalg.norm(b[:3, 3] - a[:3, 3])))


def scripted_motion(
    kin: ArmKinematics, cfg: Config, place: np.ndarray, via: tuple[float, float] | None = None, gap: float = GAP
) -> PickPlaceMotion:
    """Top grasp of the box (the palm ``gap`` above its top), lift, transfer (through ``via`` at the lift height if
    given), place with the palm at ``place`` (4, 4), release, retract 0.10 m along palm −x."""
    home = np.asarray(cfg.robot.home, dtype=float)
    grasp = palm_down(PICK_XY, BOX_TOP + gap)
    q_pre = ik_path(kin, raised(grasp, OFFSET)[None], home, max_jump=np.pi)[0]
    to_pre = Segment("to_pregrasp", home + np.linspace(0, 1, 30)[:, None] * (q_pre - home))
    approach = straight("approach", kin, q_pre, raised(grasp, OFFSET), grasp)
    lift = straight("lift", kin, approach.end, grasp, raised(grasp, LIFT))
    stops = [raised(grasp, LIFT)]
    if via is not None:
        stops.append(raised(grasp, LIFT))
        stops[-1][:2, 3] = via
    stops.append(raised(place, OFFSET))
    poses = np.concatenate([line(a, b, 0.02) for a, b in itertools.pairwise(stops)])
    transfer = Segment("transfer", np.vstack([lift.end, ik_path(kin, poses, lift.end)]))
    descend = straight("descend", kin, transfer.end, raised(place, OFFSET), place)
    back = place.copy()
    back[:3, 3] -= OFFSET * place[:3, 0]
    retract = straight("retract", kin, descend.end, place, back)
    box = np.eye(4)
    box[:3, 3] = [*PICK_XY, BOX_HALF[2]]  # standing, unturned
    return PickPlaceMotion(0.0, to_pre, approach, lift, transfer, descend, retract,
                           palm_in_object=np.linalg.inv(box) @ grasp)  # fmt: skip


@dataclass
class Run:
    world: World
    execution: Execution
    outcome: Outcome


def near_target(pose: np.ndarray) -> float:
    """A simple placement likelihood: exp(−distance to the target) of the object's x-y."""
    return float(np.exp(-np.linalg.norm(pose[:2, 3] - np.asarray(PLACE_XY))))


@contextmanager
def executed(
    motion: PickPlaceMotion, cfg: Config, scene: SceneSpec | None = None, hook: StepHook | None = None,
    adjust: Adjust | None = None,
) -> Iterator[Run]:  # fmt: skip
    """Build the scene (default: quickstart), execute ``motion`` on its pick object and judge it."""
    scene = scene or load_scene(QUICKSTART)
    world = World.build(scene, cfg)
    try:
        ex = execute(world, motion, cfg, "pick", hook=hook, adjust=adjust)
        yield Run(world, ex, judge(world, scene, "pick", None, ex, cfg, near_target))
    finally:
        world.close()


def with_can(on: str, xy: tuple[float, float]) -> SceneSpec:
    """Quickstart with a chips can (⌀0.075 × 0.25 m, 0.2 kg) standing on table ``on`` at ``xy``."""
    scene = load_scene(QUICKSTART)
    return replace(scene, objects=(*scene.objects, ObjectSpec("can", "ycb/chips_can", on, xy, 0.0, "clutter")))
