"""URDF writing by plain string building: the arm with the hand, and the hand alone, from the constants of
:mod:`jointpnp_cli.robot.iiwa7_reflex` (``python -m jointpnp_cli.robot.urdf`` rewrites both committed files)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from jointpnp_cli.robot.iiwa7_reflex import (
    ADAPTER_COM,
    ADAPTER_LENGTH,
    ADAPTER_LINK,
    ADAPTER_MASS,
    ADAPTER_RADIUS,
    ARM_JOINT_AXES,
    ARM_JOINT_Z,
    ARM_JOINTS,
    ARM_LINK_MASSES,
    ARM_LINK_RADII,
    ARM_LINKS,
    ARM_LOWER,
    ARM_TORQUE_LIMITS,
    ARM_UPPER,
    ARM_URDF,
    ARM_VELOCITY_LIMITS,
    ASSET_DIR,
    BASE_HEIGHT,
    BASE_LINK,
    BASE_MASS,
    BASE_RADIUS,
    COLORS,
    DISTAL_JOINTS,
    DISTAL_LINKS,
    DISTAL_MASS,
    DISTAL_RANGE,
    DISTAL_SIZE,
    ELBOW_LINKS,
    FINGER_AXIS,
    FLANGE_LINK,
    FLANGE_Z,
    FRAME_MASS,
    HAND_EFFORT,
    HAND_URDF,
    HAND_VELOCITY,
    PAD_CONTACT,
    PAD_THICKNESS,
    PALM_IN_SHELL_RPY,
    PALM_IN_SHELL_XYZ,
    PALM_LINK,
    PRESHAPE_JOINTS,
    PRESHAPE_RANGE,
    PROXIMAL_IN_SWIVEL,
    PROXIMAL_JOINTS,
    PROXIMAL_LINKS,
    PROXIMAL_MASS,
    PROXIMAL_RANGE,
    PROXIMAL_SIZE,
    SHELL_CENTER,
    SHELL_IN_FLANGE_Z,
    SHELL_LINK,
    SHELL_MASS,
    SHELL_SIZE,
    SWIVEL_AXES,
    SWIVEL_LINKS,
    SWIVEL_MASS,
    SWIVEL_XYZ,
    THUMB_XYZ,
    Shape,
    Vec3,
)


def _num(v: float) -> str:
    text = format(float(v), ".12g")
    return "0" if text == "-0" else text


def _exact(v: float) -> str:
    """Every digit: a joint limit read back from the URDF (:mod:`.spec`) is the constant it was written from (the
    planner's bounds; 12 digits moved them by 3e-12 rad, which changed plans)."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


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
        lo, hi, effort, velocity = _exact(limit[0]), _exact(limit[1]), _num(limit[2]), _num(limit[3])
        lines.append(f'    <axis xyz="{_vec(axis)}"/>')
        lines.append(f'    <limit lower="{lo}" upper="{hi}" effort="{effort}" velocity="{velocity}"/>')
    return "\n".join([*lines, "  </joint>"])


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


def _document(name: str, parts: Sequence[str]) -> str:
    header = (
        '<?xml version="1.0"?>\n'
        "<!-- Generated by `python -m jointpnp_cli.robot.urdf` from jointpnp_cli/robot/iiwa7_reflex.py; "
        "do not edit. -->\n"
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
