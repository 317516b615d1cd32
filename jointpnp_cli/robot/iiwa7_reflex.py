"""The robot description: a KUKA LBR iiwa 7 R800 with a Reflex-like hand, defined once.

Everything the rest of the project needs to know about the robot lives here as constants (SI units,
rad), and two URDFs are *generated* from them by plain string building, so the hand is written once
and used twice:

* ``ARM_URDF`` (``assets/iiwa7_reflex.urdf``): the arm with the hand on its flange; load it in
  PyBullet with ``useFixedBase=True`` (and ``URDF_USE_INERTIA_FROM_FILE``), and in
  pytorch-kinematics for the differentiable FK (``kinematics.py``).
* ``HAND_URDF`` (``assets/reflex_hand.urdf``): the same hand alone, rooted at its adapter (whose frame
  is the flange frame) for grasp-data generation; a fixed constraint moves it. Mind that PyBullet's
  base frame is the root's *inertial* frame: it sits ``ADAPTER_COM`` from the adapter frame.

Frames. Arm: at ``q = 0`` every link frame is aligned with the base (z up), link ``i``'s origin on
joint ``i``; the ``flange`` frame is at z = 1.266. Hand: the ``shell`` frame is the flange frame
moved ``SHELL_IN_FLANGE_Z`` along flange z (shell +z = approach, shell +x = from the thumb toward the
finger pair, which is flange +x). The ``palm`` frame (DESIGN §3) sits on the palm surface at the
power-grasp centre: palm +x = shell +z (out of the palm), palm +z = shell +x, palm +y = -shell y.

``python -m jointpnp_cli.robot.iiwa7_reflex`` rewrites both committed URDFs from these constants.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

Vec3 = tuple[float, float, float]

ASSET_DIR = Path(__file__).resolve().parents[1] / "assets"
ARM_URDF = ASSET_DIR / "iiwa7_reflex.urdf"
HAND_URDF = ASSET_DIR / "reflex_hand.urdf"

# ----------------------------------------------------------------------------- arm

ARM_JOINTS: tuple[str, ...] = tuple(f"iiwa_joint_{i}" for i in range(1, 8))
ARM_LINKS: tuple[str, ...] = tuple(f"iiwa_link_{i}" for i in range(8))  # iiwa_link_0 is the base
BASE_LINK = "iiwa_link_0"
FLANGE_LINK = "flange"
PALM_LINK = "palm"
ARM_LOWER: tuple[float, ...] = tuple(-math.radians(d) for d in (170, 120, 170, 120, 170, 120, 175))
ARM_UPPER: tuple[float, ...] = tuple(-v for v in ARM_LOWER)
ARM_VELOCITY_LIMITS: tuple[float, ...] = tuple(math.radians(d) for d in (98, 98, 100, 130, 140, 180, 180))
ARM_TORQUE_LIMITS: tuple[float, ...] = (176.0, 176.0, 110.0, 110.0, 110.0, 40.0, 40.0)  # N·m
HOME_Q: tuple[float, ...] = (0.0, 0.35, 0.0, -1.4, 0.0, 1.1, 0.0)  # palm about 17° off straight down

ARM_JOINT_Z: tuple[float, ...] = (0.15, 0.34, 0.55, 0.74, 0.95, 1.14, 1.221)  # world z at q = 0
FLANGE_Z = 1.266
ARM_JOINT_AXES: tuple[Vec3, ...] = (
    (0, 0, 1),
    (0, 1, 0),
    (0, 0, 1),
    (0, -1, 0),
    (0, 0, 1),
    (0, 1, 0),
    (0, 0, 1),
)
ARM_LINK_MASSES: tuple[float, ...] = (3.45, 3.48, 4.06, 3.48, 2.16, 2.35, 0.5)  # links 1..7, kg
ARM_LINK_RADII: tuple[float, ...] = (0.065, 0.065, 0.06, 0.06, 0.055, 0.05, 0.04)  # links 1..7, m
ELBOW_LINKS = frozenset({2, 4, 6})  # links on a pitch joint: a sphere (parent's radius) covers the bend
BASE_RADIUS, BASE_HEIGHT, BASE_MASS = 0.1, 0.15, 4.0
FRAME_MASS = 1e-4  # the geometry-free frames (flange, palm): kg, tiny but non-zero for PyBullet

# ----------------------------------------------------------------------------- hand

PRESHAPE_JOINTS: tuple[str, ...] = ("preshape_1", "preshape_2")
PROXIMAL_JOINTS: tuple[str, ...] = ("proximal_1", "proximal_2", "proximal_3")
DISTAL_JOINTS: tuple[str, ...] = ("distal_1", "distal_2", "distal_3")
HAND_JOINTS: tuple[str, ...] = PRESHAPE_JOINTS + PROXIMAL_JOINTS + DISTAL_JOINTS
ADAPTER_LINK, SHELL_LINK = "hand_adapter", "shell"
SWIVEL_LINKS: tuple[str, ...] = ("swivel_1", "swivel_2")
PROXIMAL_LINKS: tuple[str, ...] = ("proximal_link_1", "proximal_link_2", "proximal_link_3")
DISTAL_LINKS: tuple[str, ...] = ("distal_link_1", "distal_link_2", "distal_link_3")
HAND_LINKS: tuple[str, ...] = (
    ADAPTER_LINK,
    SHELL_LINK,
    PALM_LINK,
    *SWIVEL_LINKS,
    *PROXIMAL_LINKS,
    *DISTAL_LINKS,
)

ADAPTER_LENGTH, ADAPTER_RADIUS, ADAPTER_MASS = 0.05, 0.035, 0.14
ADAPTER_COM: Vec3 = (0.0, 0.0, ADAPTER_LENGTH / 2)  # in the adapter (= flange) frame
SHELL_SIZE: Vec3 = (0.138, 0.106, 0.09)
SHELL_CENTER: Vec3 = (0.010, 0.0, 0.030)  # box centre in the shell frame; spans z -0.015 .. 0.075
SHELL_MASS = 0.6
SHELL_IN_FLANGE_Z = ADAPTER_LENGTH + SHELL_SIZE[2] / 2 - SHELL_CENTER[2]  # 0.065: base face on the adapter
PALM_SURFACE_Z = SHELL_CENTER[2] + SHELL_SIZE[2] / 2  # 0.075 in the shell frame
PALM_IN_SHELL_XYZ: Vec3 = (0.015, 0.0, PALM_SURFACE_Z)  # power-grasp centre on the palm surface
PALM_IN_SHELL_RPY: Vec3 = (math.pi, -math.pi / 2, 0.0)  # columns: x_p = z_s, y_p = -y_s, z_p = x_s
SWIVEL_XYZ: tuple[Vec3, ...] = ((0.0504, 0.026, 0.063), (0.0504, -0.026, 0.063))  # fingers 1, 2
SWIVEL_AXES: tuple[Vec3, ...] = ((0, 0, 1), (0, 0, -1))  # the same angle opens both symmetrically
SWIVEL_MASS = 0.02
PROXIMAL_IN_SWIVEL: Vec3 = (0.01, 0.0, 0.0186)
THUMB_XYZ: Vec3 = (-0.03, 0.0, 0.0816)  # proximal_3 axle in the shell frame; the thumb points -x
FINGER_AXIS: Vec3 = (0, -1, 0)  # proximal and distal: positive curls the finger toward +z (over the palm)
PROXIMAL_SIZE: Vec3 = (0.07, 0.014, 0.022)
DISTAL_SIZE: Vec3 = (0.04, 0.014, 0.012)
PROXIMAL_MASS, DISTAL_MASS = 0.03, 0.01
PRESHAPE_RANGE = (0.0, math.pi / 2)  # 0: parallel fingers (power); pi/2: facing each other (pinch)
PROXIMAL_RANGE = (0.0, math.pi)  # 0: flat in the palm plane, pointing outward
DISTAL_RANGE = (0.0, math.pi / 3)  # passive (the sim drives it with a weak spring)
HAND_EFFORT = {"preshape": 5.0, "proximal": 2.0, "distal": 1.0}  # N·m
HAND_VELOCITY = {"preshape": 2.0, "proximal": 3.5, "distal": 3.5}  # rad/s

COLORS = {
    "kuka_orange": (1.0, 0.4, 0.0, 1.0),
    "kuka_grey": (0.72, 0.72, 0.74, 1.0),
    "hand_dark": (0.16, 0.16, 0.18, 1.0),
    "finger_black": (0.05, 0.05, 0.05, 1.0),
    "adapter_steel": (0.45, 0.45, 0.48, 1.0),
    "pad_rubber": (0.35, 0.38, 0.42, 1.0),
}

# Friction pads on the inner (+z) face of every finger link: PyBullet multiplies the pad's and the object's
# coefficients; these are the measured setting V4 of grasp-physics.md (the sim re-applies its config values).
PAD_THICKNESS = 0.003  # m, visual only: the pad is the inner face of the link's collision box
PAD_CONTACT = {"lateral_friction": 1.5, "spinning_friction": 0.03, "stiffness": 3.0e4, "damping": 100.0}

# ----------------------------------------------------------------------------- XML pieces

Shape = tuple[str, Vec3, str]  # (geometry element, its origin xyz in the link frame, colour name)


def _num(v: float) -> str:
    text = format(float(v), ".12g")
    return "0" if text == "-0" else text


def _vec(values: Sequence[float]) -> str:
    return " ".join(_num(v) for v in values)


def _origin(xyz: Sequence[float] = (0, 0, 0), rpy: Sequence[float] = (0, 0, 0)) -> str:
    return f'<origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>'


def box(size: Sequence[float]) -> str:
    return f'<box size="{_vec(size)}"/>'


def cylinder(radius: float, length: float) -> str:
    return f'<cylinder radius="{_num(radius)}" length="{_num(length)}"/>'


def sphere(radius: float) -> str:
    return f'<sphere radius="{_num(radius)}"/>'


def box_inertia(mass: float, size: Sequence[float]) -> Vec3:
    """Principal moments (kg m²) of a solid box about its centre."""
    x, y, z = size
    return (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)


def cylinder_inertia(mass: float, radius: float, length: float) -> Vec3:
    """Principal moments (kg m²) of a solid cylinder (axis z) about its centre."""
    side = mass * (3 * radius * radius + length * length) / 12
    return (side, side, mass * radius * radius / 2)


def _inertial(mass: float, com: Sequence[float], moments: Sequence[float]) -> str:
    ixx, iyy, izz = (_num(m) for m in moments)
    return (
        f'    <inertial>{_origin(com)}<mass value="{_num(mass)}"/>'
        f'<inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial>'
    )


def _shape_xml(shape: Shape, collide: bool) -> list[str]:
    geometry, xyz, color = shape
    rgba = _vec(COLORS[color])
    lines = [
        f"    <visual>{_origin(xyz)}<geometry>{geometry}</geometry>"
        f'<material name="{color}"><color rgba="{rgba}"/></material></visual>'
    ]
    if collide:
        lines.append(f"    <collision>{_origin(xyz)}<geometry>{geometry}</geometry></collision>")
    return lines


def link(
    name: str,
    mass: float,
    com: Sequence[float],
    moments: Sequence[float],
    shapes: Sequence[Shape] = (),
    collide: bool = True,
    contact: dict[str, float] | None = None,
    visuals: Sequence[Shape] = (),
) -> str:
    """A ``<link>`` with explicit inertia; each shape becomes a visual (and, if ``collide``, a collision).

    ``visuals`` are drawn only. ``contact`` adds PyBullet's ``<contact>`` element (lateral_friction,
    spinning_friction, stiffness, damping).
    """
    lines = [f'  <link name="{name}">', _inertial(mass, com, moments)]
    for shape in shapes:
        lines += _shape_xml(shape, collide)
    for shape in visuals:
        lines += _shape_xml(shape, collide=False)
    if contact:
        lines.append("    <contact>" + "".join(f'<{k} value="{_num(v)}"/>' for k, v in contact.items()) + "</contact>")
    return "\n".join([*lines, "  </link>"])


def joint(
    name: str,
    parent: str,
    child: str,
    xyz: Sequence[float],
    rpy: Sequence[float] = (0, 0, 0),
    axis: Sequence[float] | None = None,
    limit: tuple[float, float, float, float] | None = None,
) -> str:
    """A fixed joint, or (with ``axis`` and ``limit`` = lower, upper, effort, velocity) a revolute one."""
    kind = "fixed" if axis is None else "revolute"
    lines = [
        f'  <joint name="{name}" type="{kind}">',
        f'    <parent link="{parent}"/><child link="{child}"/>{_origin(xyz, rpy)}',
    ]
    if axis is not None and limit is not None:
        lo, hi, effort, velocity = (_num(v) for v in limit)
        lines.append(f'    <axis xyz="{_vec(axis)}"/>')
        lines.append(f'    <limit lower="{lo}" upper="{hi}" effort="{effort}" velocity="{velocity}"/>')
    return "\n".join([*lines, "  </joint>"])


# ----------------------------------------------------------------------------- arm parts


def _segment_length(i: int) -> float:
    """Length (m) of arm link ``i`` (1..7): from its joint to the next joint (or the flange)."""
    ends = (*ARM_JOINT_Z, FLANGE_Z)
    return ends[i] - ends[i - 1]


def _arm_link(i: int) -> str:
    """Arm link ``i`` (1..7): a cylinder along its z from joint i to joint i+1, a sphere on an elbow."""
    length, radius, mass = _segment_length(i), ARM_LINK_RADII[i - 1], ARM_LINK_MASSES[i - 1]
    color = "kuka_orange" if i in ELBOW_LINKS or i == 7 else "kuka_grey"
    shapes: list[Shape] = [(cylinder(radius, length), (0, 0, length / 2), color)]
    if i in ELBOW_LINKS:
        shapes.append((sphere(ARM_LINK_RADII[i - 2]), (0, 0, 0), color))  # as wide as the parent link
    com = (0.0, 0.0, length / 2)
    return link(ARM_LINKS[i], mass, com, cylinder_inertia(mass, radius, length), shapes)


def _base_link() -> str:
    com = (0.0, 0.0, BASE_HEIGHT / 2)
    shapes: list[Shape] = [(cylinder(BASE_RADIUS, BASE_HEIGHT), com, "kuka_grey")]
    return link(BASE_LINK, BASE_MASS, com, cylinder_inertia(BASE_MASS, BASE_RADIUS, BASE_HEIGHT), shapes)


def _arm_joint(i: int) -> str:
    """Revolute joint ``i`` (1..7) from link i-1 to link i, at ARM_JOINT_Z[i-1] (all frames parallel)."""
    z_parent = 0.0 if i == 1 else ARM_JOINT_Z[i - 2]
    limit = (ARM_LOWER[i - 1], ARM_UPPER[i - 1], ARM_TORQUE_LIMITS[i - 1], ARM_VELOCITY_LIMITS[i - 1])
    dz = ARM_JOINT_Z[i - 1] - z_parent
    return joint(ARM_JOINTS[i - 1], ARM_LINKS[i - 1], ARM_LINKS[i], (0, 0, dz), axis=ARM_JOINT_AXES[i - 1], limit=limit)


def _frame_link(name: str) -> str:
    """A geometry-free frame link with a tiny mass (PyBullet wants mass on every link)."""
    return link(name, FRAME_MASS, (0, 0, 0), (1e-9, 1e-9, 1e-9))


def arm_elements() -> list[str]:
    """Links and joints of the bare arm, base to ``flange``."""
    parts = [_base_link()]
    for i in range(1, 8):
        parts += [_arm_link(i), _arm_joint(i)]
    parts += [
        _frame_link(FLANGE_LINK),
        joint("iiwa_joint_ee", ARM_LINKS[7], FLANGE_LINK, (0, 0, _segment_length(7))),
    ]
    return parts


# ----------------------------------------------------------------------------- hand parts


def _finger_limit(kind: str, lo_hi: tuple[float, float]) -> tuple[float, float, float, float]:
    return (lo_hi[0], lo_hi[1], HAND_EFFORT[kind], HAND_VELOCITY[kind])


def _finger(k: int, parent: str, xyz: Sequence[float], rpy: Sequence[float] = (0, 0, 0)) -> list[str]:
    """Proximal + distal of finger ``k`` (0-based), the proximal axle at ``xyz`` in ``parent``.

    In the finger frame the finger points +x; both joints turn about ``FINGER_AXIS``.
    """
    px = PROXIMAL_SIZE[0]
    prox, dist = PROXIMAL_LINKS[k], DISTAL_LINKS[k]
    prox_limit, dist_limit = _finger_limit("proximal", PROXIMAL_RANGE), _finger_limit("distal", DISTAL_RANGE)
    prox_inertia, dist_inertia = box_inertia(PROXIMAL_MASS, PROXIMAL_SIZE), box_inertia(DISTAL_MASS, DISTAL_SIZE)
    return [
        _finger_link(prox, PROXIMAL_MASS, PROXIMAL_SIZE, prox_inertia),
        joint(PROXIMAL_JOINTS[k], parent, prox, xyz, rpy, FINGER_AXIS, prox_limit),
        _finger_link(dist, DISTAL_MASS, DISTAL_SIZE, dist_inertia),
        joint(DISTAL_JOINTS[k], prox, dist, (px, 0, 0), (0, 0, 0), FINGER_AXIS, dist_limit),
    ]


def _finger_link(name: str, mass: float, size: Vec3, inertia: Vec3) -> str:
    """A finger link: a box from its axle along +x, with a friction pad drawn on its inner (+z) face."""
    centre: Vec3 = (size[0] / 2, 0, 0)
    pad_size: Vec3 = (size[0] * 0.85, size[1], PAD_THICKNESS)
    pad: Shape = (box(pad_size), (size[0] / 2, 0, size[2] / 2 + PAD_THICKNESS / 2 - 0.001), "pad_rubber")
    return link(name, mass, centre, inertia, [(box(size), centre, "finger_black")], contact=PAD_CONTACT, visuals=[pad])


def _swivel_finger(k: int) -> list[str]:
    """Swivel (preshape joint ``k``) of finger ``k`` in {0, 1}, then its proximal and distal."""
    size = (0.03, 0.03, 0.012)
    shape: Shape = (box(size), (0.005, 0, 0.006), "hand_dark")
    swivel = link(SWIVEL_LINKS[k], SWIVEL_MASS, (0.005, 0, 0.006), box_inertia(SWIVEL_MASS, size), [shape], False)
    limit = _finger_limit("preshape", PRESHAPE_RANGE)
    preshape = joint(PRESHAPE_JOINTS[k], SHELL_LINK, SWIVEL_LINKS[k], SWIVEL_XYZ[k], (0, 0, 0), SWIVEL_AXES[k], limit)
    return [swivel, preshape, *_finger(k, SWIVEL_LINKS[k], PROXIMAL_IN_SWIVEL)]


def hand_elements(parent: str | None) -> list[str]:
    """Links and joints of the hand rooted at ``hand_adapter``, fixed to ``parent``'s origin if given."""
    adapter_shape: Shape = (cylinder(ADAPTER_RADIUS, ADAPTER_LENGTH), ADAPTER_COM, "adapter_steel")
    adapter_moments = cylinder_inertia(ADAPTER_MASS, ADAPTER_RADIUS, ADAPTER_LENGTH)
    shell_shape: Shape = (box(SHELL_SIZE), SHELL_CENTER, "hand_dark")
    parts = [] if parent is None else [joint("hand_mount", parent, ADAPTER_LINK, (0, 0, 0))]
    parts += [
        link(ADAPTER_LINK, ADAPTER_MASS, ADAPTER_COM, adapter_moments, [adapter_shape]),
        link(SHELL_LINK, SHELL_MASS, SHELL_CENTER, box_inertia(SHELL_MASS, SHELL_SIZE), [shell_shape]),
        joint("adapter_to_shell", ADAPTER_LINK, SHELL_LINK, (0, 0, SHELL_IN_FLANGE_Z)),
        _frame_link(PALM_LINK),
        joint("palm_joint", SHELL_LINK, PALM_LINK, PALM_IN_SHELL_XYZ, PALM_IN_SHELL_RPY),
    ]
    parts += _swivel_finger(0) + _swivel_finger(1)
    parts += _finger(2, SHELL_LINK, THUMB_XYZ, (0, 0, math.pi))
    return parts


# ----------------------------------------------------------------------------- documents


def _document(name: str, parts: Sequence[str]) -> str:
    header = (
        '<?xml version="1.0"?>\n'
        "<!-- Generated by `python -m jointpnp_cli.robot.iiwa7_reflex` from jointpnp_cli/robot.py; do not edit. -->\n"
    )
    return header + f'<robot name="{name}">\n' + "\n".join(parts) + "\n</robot>\n"


def arm_urdf() -> str:
    """URDF text of the iiwa 7 R800 with the Reflex-like hand on its flange."""
    return _document("iiwa7_reflex", arm_elements() + hand_elements(FLANGE_LINK))


def hand_urdf() -> str:
    """URDF text of the hand alone, rooted at ``hand_adapter`` (its frame = the flange frame)."""
    return _document("reflex_hand", hand_elements(None))


def write_urdfs() -> list[Path]:
    """(Re)write ``ARM_URDF`` and ``HAND_URDF`` from the constants; returns the paths written."""
    ASSET_DIR.mkdir(parents=True, exist_ok=True)
    ARM_URDF.write_text(arm_urdf())
    HAND_URDF.write_text(hand_urdf())
    return [ARM_URDF, HAND_URDF]


if __name__ == "__main__":
    for written in write_urdfs():
        print(f"wrote {written}")
