"""Heuristic grasp sampler on the object's box (Lu et al.'s rule, re-done for the Reflex-like hand).

Everything is in the *object frame* (DESIGN §3: centre of the sensed bounding box, z up, dims (dx, dy, dz)),
metres and radians. Faces: the top face and the two side faces whose outward normals point most toward the
robot base (the faces an arm could approach; the bottom and the two far faces are dropped). Objects whose
top is too low for the hand's shell beside them get top grasps only.

A grasp puts the palm frame (+x approach, +z thumb → finger pair) at a *stand-off* (gap) from a point on the
face, along the face normal, with the approach axis into the face:

* top face: palm +x = −z; the closing axis (palm z for power/tripod preshapes, palm y for pinch) lies across
  the narrower horizontal side with probability ``narrow_axis_prob``; the gap is ``standoff_top`` ± σ, or
  for objects lower than ``short_height`` the fingertip gap ``short_reach − height`` (so that the 0.11 m
  fingers reach the object before the table; grasp-physics.md §1.3);
* side faces: palm +x = −normal, the closing axis along the face, horizontal (palm z either way along it;
  for a pinch palm z points down); the grasp point is at the face-centre height ± a spread, at most 1 cm
  under the top, and the palm never lower than the shell's extent below it + ``side_clearance`` over the table;
* the palm is shifted along palm z so that the preshape's grasp centre (between the fingers) faces the point;
* noise: the point in the face plane (σ ``position_noise``), the roll about the approach axis and two tilts;
  the preshape is uniform on [0, π/2] or near one of the modes 0 (power) and π/2 (pinch).

Another hand (:class:`Gripper`, from the robot): without a preshape every grasp closes across palm z (the
power rule) about the palm origin; its gaps are the Reflex's shifted by the difference of the fingers' reach
(``reach − short_reach``), so its fingertips go as deep; its body below the palm comes from its geometry.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from jointpnp_cli.config import GraspDataConfig
from jointpnp_cli.geometry import Pose
from jointpnp_cli.grasp.config_space import PRESHAPE_MAX, GraspConfig
from jointpnp_cli.perception.object_frame import ObjectFrame
from jointpnp_cli.robot.hand_geometry import shell_below_palm
from jointpnp_cli.robot.hand_model import robot_hand_geometry
from jointpnp_cli.robot.spec import RobotSpec

# Grasp centre (between thumb and fingers, on the palm surface) along palm z from the palm origin (m), at the
# power (0), tripod (π/3) and pinch (π/2) preshapes (grasp-physics.md §1.1 minus the palm's 0.015 offset).
CENTRE_PRESHAPES = (0.0, np.pi / 3, np.pi / 2)
CENTRE_OFFSETS = (0.0002, 0.0047, 0.0354)
PINCH_FROM = 1.2  # rad: from this preshape on the fingers close across palm y (toward each other)
SIDE_FACES = {"+x": (1.0, 0.0), "-x": (-1.0, 0.0), "+y": (0.0, 1.0), "-y": (0.0, -1.0)}


@dataclass(frozen=True)
class Gripper:
    """What the sampler needs of a hand (m): ``preshape`` whether it has one; ``reach`` how far the fingertips
    reach beyond the palm along palm x (None: ``short_reach``, the Reflex's); ``below_power`` / ``below_pinch``
    how far its body reaches below the palm origin at a side grasp (see :func:`side_min_height`)."""

    preshape: bool = True
    reach: float | None = None
    below_power: float = shell_below_palm(False)
    below_pinch: float = shell_below_palm(True)

    def reach_offset(self, cfg: GraspDataConfig) -> float:
        return 0.0 if self.reach is None else self.reach - cfg.short_reach

    def centre_offset(self, preshape: float) -> float:
        return grasp_centre_offset(preshape) if self.preshape else 0.0


REFLEX = Gripper()


def gripper_of(spec: RobotSpec) -> Gripper:
    """The sampler's view of ``spec``'s hand: the Reflex's model, or one measured on its planning geometry."""
    if spec.hand.geometry == "reflex":
        return REFLEX
    geom = robot_hand_geometry(spec)
    below = float(geom.palm[:, 1].abs().max())
    return Gripper(bool(spec.hand.preshape), float(geom.rest[..., 0].max()), below, below)


@dataclass(frozen=True)
class FaceGrasp:
    """A sampled grasp (palm pose in the object frame + preshape) and the face it came from
    (``top``, ``+x``, ``-x``, ``+y``, ``-y``; the face's outward normal in the object frame)."""

    grasp: GraspConfig
    face: str

    @property
    def top(self) -> bool:
        return self.face == "top"


def grasp_centre_offset(preshape: float) -> float:
    """Distance (m) along palm +z from the palm origin to the grasp centre at ``preshape`` (rad)."""
    return float(np.interp(preshape, CENTRE_PRESHAPES, CENTRE_OFFSETS))


def robot_faces(robot_dir: np.ndarray) -> tuple[str, str]:
    """The two side faces whose outward normals point most toward ``robot_dir`` (object frame, horizontal)."""
    d = np.asarray(robot_dir, dtype=float)[:2]
    ranked = sorted(SIDE_FACES, key=lambda f: -float(np.dot(SIDE_FACES[f], d)))
    return ranked[0], ranked[1]


def sample_preshape(cfg: GraspDataConfig, rng: np.random.Generator, hand: Gripper = REFLEX) -> float:
    """A preshape (rad): near a mode (0 or π/2) with ``preshape_mode_prob``, else uniform on [0, π/2]; 0 for a
    hand without one."""
    if not hand.preshape:
        return 0.0
    if rng.random() < cfg.preshape_mode_prob:
        mode = 0.0 if rng.random() < 0.5 else PRESHAPE_MAX
        return float(np.clip(mode + rng.normal(0.0, cfg.preshape_mode_std), 0.0, PRESHAPE_MAX))
    return float(rng.uniform(0.0, PRESHAPE_MAX))


def _noisy(rot: np.ndarray, cfg: GraspDataConfig, rng: np.random.Generator) -> np.ndarray:
    """``rot`` (palm axes as columns) turned by a small random rotation about its own (palm) axes."""
    rotvec = rng.normal(0.0, [cfg.roll_noise, cfg.tilt_noise, cfg.tilt_noise])
    return rot @ Rotation.from_rotvec(rotvec).as_matrix()


def _palm_axes(x_p: np.ndarray, z_p: np.ndarray) -> np.ndarray:
    """Rotation matrix with palm x, y = z × x, z as columns."""
    return np.column_stack([x_p, np.cross(z_p, x_p), z_p])


def top_grasp(
    dims: np.ndarray, preshape: float, cfg: GraspDataConfig, rng: np.random.Generator, hand: Gripper = REFLEX
) -> Pose:
    """Palm pose (object frame) of a top-face grasp: approach straight down, palm ``gap`` above the top."""
    narrow = 0 if dims[0] <= dims[1] else 1
    axis = narrow if rng.random() < cfg.narrow_axis_prob else 1 - narrow
    closing = np.eye(3)[axis]
    z_p = closing if preshape < PINCH_FROM else np.cross([0.0, 0.0, 1.0], closing)  # pinch closes across y
    z_p = z_p * (1.0 if rng.random() < 0.5 else -1.0)
    rot = _noisy(_palm_axes(np.array([0.0, 0.0, -1.0]), z_p), cfg, rng)
    shift = hand.reach_offset(cfg)
    if dims[2] < cfg.short_height:
        gap = cfg.short_reach - dims[2] + rng.normal(0.0, cfg.short_std)
    else:
        gap = cfg.standoff_top + rng.normal(0.0, cfg.standoff_std)
    gap = _clip_gap(gap + shift, shift, cfg)
    half = dims[:2] / 2
    uv = np.clip(rng.normal(0.0, cfg.position_noise, 2), -0.8 * half, 0.8 * half)
    point = np.array([uv[0], uv[1], dims[2] / 2 + gap])
    return Pose(point - hand.centre_offset(preshape) * rot[:, 2], Rotation.from_matrix(rot).as_quat())


def _clip_gap(gap: float, shift: float, cfg: GraspDataConfig) -> float:
    """A gap within [standoff_min, standoff_max + shift] (the upper end follows the fingers' reach)."""
    return float(np.clip(gap, cfg.standoff_min, max(cfg.standoff_max + shift, cfg.standoff_min)))


def side_grasp(
    dims: np.ndarray, face: str, preshape: float, table_z: float, cfg: GraspDataConfig, rng: np.random.Generator,
    hand: Gripper = REFLEX,
) -> Pose:  # fmt: skip
    """Palm pose (object frame) of a grasp on side ``face``; ``table_z`` is the table top in the object frame.

    The closing axis lies along the face, horizontally: palm z along the face (either sign) for power and
    tripod preshapes; for a pinch palm z points down (the thumb up), so the finger pair closes along the face.
    """
    normal = np.array([*SIDE_FACES[face], 0.0])
    axis = 0 if normal[0] != 0 else 1
    tangent = np.eye(3)[1 - axis]
    pinch = preshape >= PINCH_FROM
    z_p = np.array([0.0, 0.0, -1.0]) if pinch else tangent * (1.0 if rng.random() < 0.5 else -1.0)
    rot = _noisy(_palm_axes(-normal, z_p), cfg, rng)
    shift = hand.reach_offset(cfg)
    gap = _clip_gap(cfg.standoff_side + rng.normal(0.0, cfg.standoff_std) + shift, shift, cfg)
    half_t = dims[1 - axis] / 2
    along = float(np.clip(rng.normal(0.0, cfg.position_noise), -0.8 * half_t, 0.8 * half_t))
    z = min(rng.uniform(-cfg.side_height_spread, cfg.side_height_spread) * dims[2], dims[2] / 2 - 0.01)
    point = normal * (dims[axis] / 2 + gap) + tangent * along + np.array([0.0, 0.0, z])
    palm = point - hand.centre_offset(preshape) * rot[:, 2]
    palm[2] = max(palm[2], table_z + side_min_height(pinch, cfg, hand))
    return Pose(palm, Rotation.from_matrix(rot).as_quat())


def side_min_height(pinch: bool, cfg: GraspDataConfig, hand: Gripper = REFLEX) -> float:
    """Lowest palm height (m above the table) of a side grasp: the shell's extent below the palm origin
    (its half-width across palm y for power grasps, its finger-side end along palm z for a pinch, palm z
    down) plus ``side_clearance``."""
    return (hand.below_pinch if pinch else hand.below_power) + cfg.side_clearance


def side_possible(dims: np.ndarray, table_z: float, cfg: GraspDataConfig, hand: Gripper = REFLEX) -> bool:
    """Whether the palm fits beside the object: its top is 1 cm above the lowest power side-grasp palm."""
    return bool(dims[2] / 2 - 0.01 > table_z + side_min_height(False, cfg, hand))


def sample_grasps(
    dims: np.ndarray,
    robot_dir: np.ndarray,
    table_z: float,
    n: int,
    cfg: GraspDataConfig,
    rng: np.random.Generator,
    hand: Gripper = REFLEX,
) -> list[FaceGrasp]:
    """``n`` heuristic grasps of ``hand`` on the box ``dims`` (object frame, m); ``robot_dir`` the horizontal
    direction toward the robot base and ``table_z`` the table-top height, both in the object frame."""
    dims = np.asarray(dims, dtype=float)
    faces = robot_faces(robot_dir)
    sides = side_possible(dims, table_z, cfg, hand)
    out = []
    for _ in range(n):
        preshape = sample_preshape(cfg, rng, hand)
        if not sides or rng.random() < cfg.top_fraction:
            face, pose = "top", top_grasp(dims, preshape, cfg, rng, hand)
        else:
            face = faces[int(rng.integers(2))]
            pose = side_grasp(dims, face, preshape, table_z, cfg, rng, hand)
        if pose.position[2] < table_z + cfg.table_margin:  # cannot happen by construction; kept as a guard
            pose = Pose(np.array([*pose.position[:2], table_z + cfg.table_margin]), pose.quat)
        out.append(FaceGrasp(GraspConfig(pose, preshape), face))
    return out


def sample_for_frame(
    frame: ObjectFrame,
    table_top: float,
    n: int,
    cfg: GraspDataConfig,
    rng: np.random.Generator,
    robot_xy: tuple[float, float] = (0.0, 0.0),
    hand: Gripper = REFLEX,
) -> list[FaceGrasp]:
    """:func:`sample_grasps` for a sensed :class:`ObjectFrame` (world pose), a table top at ``table_top`` m
    (world z) and the robot base at ``robot_xy`` (world)."""
    to_robot = np.array([robot_xy[0], robot_xy[1], 0.0]) - frame.pose.position
    to_robot[2] = 0.0
    yaw = frame.yaw
    c, s = np.cos(yaw), np.sin(yaw)
    local = np.array([c * to_robot[0] + s * to_robot[1], -s * to_robot[0] + c * to_robot[1]])
    table_z = table_top - float(frame.pose.position[2])
    return sample_grasps(frame.dims, local, table_z, n, cfg, rng, hand)
