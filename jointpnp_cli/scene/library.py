"""The catalogue of built-in household shapes (``ycb/<name>``), sized after the YCB objects.

Each entry is a set of primitives (boxes, cylinders, spheres) in a *build frame*: z up, z = 0 at the
object's bottom, the main body's axis on the z axis. :mod:`jointpnp_cli.scene.objects` moves the parts
into the body frame (origin at the centre of their bounding box) and builds them in PyBullet.

Sizes and masses are approximate YCB values (reference/reflex-iiwa-grasp-facts.md §5, grasp-physics.md
§1.2), in m and kg. Boxes are ``dx × dy × dz`` with the long horizontal side along x. Cups, the mug and
the pitcher are *hollow*: a bottom disc and a ring of overlapping wall boxes (walls 8–10 mm thick, so that
PyBullet's soft contacts — 5–13 mm penetration in grasps — cannot push a finger through them; 15 walls for
cups, 12 for the mug and pitcher, whose handles take 3 more). PyBullet keeps at most ``MAX_PARTS`` shapes
of a compound (``createCollisionShapeArray`` silently drops the rest), so no entry has more.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from jointpnp_cli.geometry import quat_from_euler

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
IDENTITY: Quat = (0.0, 0.0, 0.0, 1.0)
MAX_PARTS = 16  # shapes PyBullet keeps in one compound collision shape


@dataclass(frozen=True)
class Part:
    """One primitive of a body, posed (``pos`` m, ``quat`` x, y, z, w) in its body (or build) frame.

    ``shape`` and ``dims``: ``box`` — full side lengths (dx, dy, dz); ``cylinder`` — (radius, length), axis
    along the part's z; ``sphere`` — (radius,); ``mesh`` — the scale (sx, sy, sz) of ``file``. A mesh part with
    ``hull`` is one convex hull of all the file's vertices; without, PyBullet's own reading of the file (one
    convex hull per object group of an OBJ, as ``loadURDF`` does).
    """

    shape: str
    dims: tuple[float, ...]
    pos: Vec3 = (0.0, 0.0, 0.0)
    quat: Quat = IDENTITY
    file: str = ""
    hull: bool = False


@dataclass(frozen=True)
class Builtin:
    """A catalogue entry. ``footprint`` is ``circle`` for round bodies, else ``rect`` (the bounding box);
    ``upright`` is False for a body without a preferred up (a ball); ``rolling_friction`` is per object."""

    category: str
    mass: float
    rgba: tuple[float, float, float, float]
    parts: tuple[Part, ...]
    footprint: str = "rect"
    upright: bool = True
    rolling_friction: float = 0.0


# ----------------------------------------------------------------------------- part builders


def box(dx: float, dy: float, dz: float, x: float = 0.0, y: float = 0.0, z0: float = 0.0) -> Part:
    """A box standing with its bottom at height ``z0``, centred on (x, y)."""
    return Part("box", (dx, dy, dz), (x, y, z0 + dz / 2))


def cylinder(d: float, h: float, x: float = 0.0, y: float = 0.0, z0: float = 0.0) -> Part:
    """An upright cylinder of diameter ``d`` and height ``h`` with its bottom at ``z0``."""
    return Part("cylinder", (d / 2, h), (x, y, z0 + h / 2))


def stadium(dx: float, dy: float, h: float, x: float = 0.0, z0: float = 0.0) -> tuple[Part, ...]:
    """A prism with a stadium cross-section (a dx × dy rectangle with round ends of diameter dy)."""
    core = dx - dy
    return (
        box(core, dy, h, x, 0.0, z0),
        cylinder(dy, h, x - core / 2, 0.0, z0),
        cylinder(dy, h, x + core / 2, 0.0, z0),
    )


def shell(d_bottom: float, d_top: float, h: float, wall: float, n: int = 15) -> tuple[Part, ...]:
    """A hollow, open-topped cup: a bottom disc and ``n`` overlapping wall boxes (outer diameters given).

    The walls lean outward by the taper angle and start 0.5 mm above the disc's bottom, so the cup stands
    on its flat bottom.
    """
    r_b, r_t = d_bottom / 2, d_top / 2
    lean = math.atan2(r_t - r_b, h)
    lift = 0.0005
    length = (h - lift - wall * math.sin(lean)) / math.cos(lean)  # vertical extent of a wall = h - lift
    r_centre = (r_b + r_t) / 2 - wall / (2 * math.cos(lean))  # outer face through the mean radius
    width = 2 * max(r_b, r_t) * math.tan(math.pi / n) * 1.05  # neighbours overlap
    parts = [cylinder(d_bottom - wall, wall)]
    for i in range(n):
        phi = 2 * math.pi * i / n
        q = quat_from_euler(0.0, lean, phi)
        quat = (float(q[0]), float(q[1]), float(q[2]), float(q[3]))
        pos = (r_centre * math.cos(phi), r_centre * math.sin(phi), (h + lift) / 2)
        parts.append(Part("box", (wall, width, length), pos, quat))
    return tuple(parts)


def handle(r_body: float, reach: float, z_lo: float, z_hi: float, t: float = 0.012) -> tuple[Part, ...]:
    """A C-shaped handle on the +x side of a round body of outer radius ``r_body``; ``reach`` beyond it."""
    x_in = r_body - t  # arms start inside the wall so they overlap it
    arm = reach + t
    x_bar = r_body + reach - t / 2
    return (
        box(arm, t, t, x_in + arm / 2, 0.0, z_lo),
        box(arm, t, t, x_in + arm / 2, 0.0, z_hi - t),
        box(t, t, z_hi - z_lo, x_bar, 0.0, z_lo),
    )


# ----------------------------------------------------------------------------- the catalogue


def _rgb(r: float, g: float, b: float) -> tuple[float, float, float, float]:
    return (r, g, b, 1.0)


def _boxes() -> dict[str, Builtin]:
    return {
        "cracker_box": Builtin("box", 0.411, _rgb(0.80, 0.18, 0.14), (box(0.16, 0.06, 0.21),)),
        "sugar_box": Builtin("box", 0.514, _rgb(0.96, 0.90, 0.55), (box(0.09, 0.04, 0.175),)),
        "potted_meat_can": Builtin("box", 0.370, _rgb(0.30, 0.42, 0.85), stadium(0.097, 0.05, 0.082)),
        "gelatin_box": Builtin("box", 0.097, _rgb(0.93, 0.35, 0.55), (box(0.085, 0.028, 0.073),)),
        "pudding_box": Builtin("box", 0.187, _rgb(0.55, 0.33, 0.18), (box(0.11, 0.035, 0.089),)),
        "wood_block": Builtin("box", 0.729, _rgb(0.80, 0.62, 0.38), (box(0.085, 0.085, 0.20),)),
        "foam_brick": Builtin("box", 0.028, _rgb(0.90, 0.20, 0.20), (box(0.075, 0.05, 0.05),)),
    }


def _cans() -> dict[str, Builtin]:
    return {
        "chips_can": Builtin("can", 0.205, _rgb(0.95, 0.50, 0.10), (cylinder(0.075, 0.25),), "circle"),
        "coffee_can": Builtin("can", 0.414, _rgb(0.12, 0.28, 0.62), (cylinder(0.10, 0.14),), "circle"),
        "soup_can": Builtin("can", 0.349, _rgb(0.70, 0.08, 0.10), (cylinder(0.066, 0.10),), "circle"),
        "tuna_can": Builtin("can", 0.171, _rgb(0.60, 0.65, 0.70), (cylinder(0.085, 0.033),), "circle"),
    }


def _bottles() -> dict[str, Builtin]:
    """Bottles: a stadium body, a shoulder, a neck and a cap (off the axis, like the real ones)."""
    mustard = (
        *stadium(0.095, 0.058, 0.14),
        *stadium(0.075, 0.045, 0.015, x=0.005, z0=0.14),
        cylinder(0.030, 0.020, x=0.012, z0=0.155),
        cylinder(0.022, 0.015, x=0.012, z0=0.175),
    )
    bleach = (
        *stadium(0.10, 0.065, 0.19),
        box(0.06, 0.05, 0.03, x=0.015, z0=0.19),
        cylinder(0.035, 0.03, x=0.025, z0=0.22),
    )
    return {
        "mustard_bottle": Builtin("bottle", 0.603, _rgb(0.98, 0.82, 0.05), mustard),
        "bleach_cleanser": Builtin("bottle", 1.131, _rgb(0.88, 0.92, 0.98), bleach),
    }


def _vessels() -> dict[str, Builtin]:
    """Hollow cups (tapered), a tumbler, a mug and a pitcher with handles."""
    mug = (*shell(0.08, 0.08, 0.082, 0.008, n=12), *handle(0.04, 0.035, 0.015, 0.070))
    pitcher = (*shell(0.108, 0.108, 0.235, 0.010, n=12), *handle(0.054, 0.045, 0.05, 0.20, t=0.014))
    return {
        "cup_small": Builtin("cup", 0.025, _rgb(0.20, 0.70, 0.30), shell(0.05, 0.065, 0.075, 0.008), "circle"),
        "cup_medium": Builtin("cup", 0.030, _rgb(0.98, 0.60, 0.20), shell(0.058, 0.075, 0.085, 0.008), "circle"),
        "cup_large": Builtin("cup", 0.035, _rgb(0.25, 0.55, 0.90), shell(0.065, 0.085, 0.095, 0.008), "circle"),
        "tumbler": Builtin("cup", 0.050, _rgb(0.55, 0.85, 0.85), shell(0.07, 0.07, 0.11, 0.008), "circle"),
        "mug": Builtin("mug", 0.118, _rgb(0.55, 0.25, 0.65), mug),
        "pitcher": Builtin("pitcher", 0.178, _rgb(0.45, 0.72, 0.95), pitcher),
    }


def _toys() -> dict[str, Builtin]:
    """A softball and wooden toy blocks (≈ 600 kg/m³)."""
    ball = Part("sphere", (0.048,), (0.0, 0.0, 0.048))
    return {
        "softball": Builtin("ball", 0.191, _rgb(0.85, 0.95, 0.30), (ball,), "circle", False, 0.002),
        "block_cube": Builtin("block", 0.075, _rgb(0.90, 0.10, 0.45), (box(0.05, 0.05, 0.05),)),
        "block_cube_large": Builtin("block", 0.130, _rgb(0.10, 0.60, 0.20), (box(0.06, 0.06, 0.06),)),
        "block_cube_small": Builtin("block", 0.055, _rgb(0.20, 0.20, 0.85), (box(0.045, 0.045, 0.045),)),
        "block_brick": Builtin("block", 0.150, _rgb(0.95, 0.75, 0.00), (box(0.10, 0.05, 0.05),)),
        "block_tall": Builtin("block", 0.150, _rgb(0.00, 0.75, 0.80), (box(0.05, 0.05, 0.10),)),
    }


BUILTINS: dict[str, Builtin] = {**_boxes(), **_cans(), **_bottles(), **_vessels(), **_toys()}
"""Every built-in shape, by the name after ``ycb/``."""

# Nominal sizes (dx, dy, dz) in m that the built-ins must match (tests hold them to a few mm).
NOMINAL_EXTENTS: dict[str, Vec3] = {
    "cracker_box": (0.16, 0.06, 0.21),
    "sugar_box": (0.09, 0.04, 0.175),
    "chips_can": (0.075, 0.075, 0.25),
    "coffee_can": (0.10, 0.10, 0.14),
    "soup_can": (0.066, 0.066, 0.10),
    "mustard_bottle": (0.095, 0.058, 0.19),
    "bleach_cleanser": (0.10, 0.065, 0.25),
    "softball": (0.096, 0.096, 0.096),
    "potted_meat_can": (0.097, 0.05, 0.082),
    "mug": (0.115, 0.08, 0.082),
    "pitcher": (0.153, 0.108, 0.235),
    "block_cube": (0.05, 0.05, 0.05),
}

# pybullet_data random_urdfs that stand still in their URDF orientation (drift < 0.1 mm, tilt < 0.1° after
# 4 s at 6 yaws; PyBullet 3.2.7) and are at least 0.09 m tall; chosen from a screen of all 1000. The suites
# use them as clutter, so grasp training should leave them out (the benchmark's held-out objects).
SUITE_RANDOM_URDFS: tuple[int, ...] = (67, 72, 198, 236, 258, 347, 668, 740, 745, 792, 960, 984)
