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

``python -m jointpnp_cli.robot.urdf`` rewrites both committed URDFs from these constants (:mod:`.urdf`).
"""

from __future__ import annotations

import math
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

ARM_JOINT_Z: tuple[float, ...] = (0.15, 0.34, 0.55, 0.74, 0.95, 1.14, 1.221)  # world z at q = 0
SHOULDER = (0.0, 0.0, ARM_JOINT_Z[1])  # joint 2; the wrist centre (joint 6) stays 0.4 … 0.8 m from it
WRIST_SPAN = (0.4, 0.8)  # m: the shoulder–elbow–wrist triangle of the iiwa, elbow within ±120°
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


# ----------------------------------------------------------------------------- arm parts


# ----------------------------------------------------------------------------- hand parts


# ----------------------------------------------------------------------------- documents
