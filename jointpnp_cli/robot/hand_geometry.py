"""The hand's collision geometry R_G(θ_g) as points and spheres, for SDF constraints (paper Eq. 4, §IV-C).

Everything is in the ``palm`` frame (DESIGN §3: +x out of the palm, +z from the thumb toward the finger
pair), metres, built from the constants of ``robot.py`` so it always matches the URDF:

* palm: points on the surface of the hand shell box (denser on the palm face, which meets the object);
* fingers: each finger's *swept closing volume* — the fan its mid-plane covers while the proximal joint
  turns through ``sweep`` (default ``[0, π/2]``: from flat, pointing outward, to pointing along the approach)
  with the finger straight (proximal + distal length). Fingers 1 and 2 turn with the preshape φ about their
  swivel axes (parallel to palm x), so their points are ``pivot + Rot(axis, φ)·rest``; the thumb is fixed.
  ``∂p/∂φ = axis × (p − pivot)`` analytically; autograd gives the same;
* wrist spheres on the flange axis behind the palm (flange, mid link 7–6, joint 6), radii 0.06–0.08 m,
  covering the adapter and the last two arm links. Radii are metres, like the SDF: subtract them from the
  SDF value directly (the paper's code subtracted metres from millimetres, making them points).

``grasp_points`` carries the hand rigidly into the object frame and joins it to the object's points: the
augmented cloud Z_O⁺ = Z_O ∪ R_G(θ_g) that is moved to the place pose as one body.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import numpy as np
import torch

from jointpnp_cli.geometry import quat_from_euler, quat_to_matrix, transform_points_t
from jointpnp_cli.robot import iiwa7_reflex as robot

THUMB_RPY = (0.0, 0.0, math.pi)  # the thumb's mount in the shell frame (robot.hand_elements): points −shell x
FINGER_LENGTH = robot.PROXIMAL_SIZE[0] + robot.DISTAL_SIZE[0]  # 0.11 m, straight finger
# Wrist spheres: (name, distance behind the flange along the flange axis (m), radius (m)).
WRIST_SPHERES: tuple[tuple[str, float, float], ...] = (
    ("flange", 0.0, 0.06),  # adapter (r 0.035, 0.05 long) and link 7 (r 0.04, 0.045 long)
    ("link6", (robot.FLANGE_Z - robot.ARM_JOINT_Z[6] + robot.FLANGE_Z - robot.ARM_JOINT_Z[5]) / 2, 0.07),
    ("joint6", robot.FLANGE_Z - robot.ARM_JOINT_Z[5], 0.08),  # elbow sphere r 0.05 + the start of link 5
)
OBJECT, PALM, FINGER_1, FINGER_2, THUMB, SPHERE = range(6)  # point labels


@dataclass(frozen=True, eq=False)
class HandGeometry:
    """Point sets and spheres of the hand, palm frame (m). ``Ns`` points per finger sweep.

    ``palm`` ``(Np, 3)``; ``pivots`` ``(3, 3)`` swivel points of fingers 1, 2 and the thumb's axle;
    ``axes`` ``(3, 3)`` unit swivel axes (the thumb's is zero: preshape does not move it); ``rest``
    ``(3, Ns, 3)`` each finger's sweep points minus its pivot at preshape 0; ``sphere_centres`` ``(K, 3)``,
    ``sphere_radii`` ``(K,)``, ``sphere_names``; ``sweep`` the proximal range covered (rad).
    """

    palm: torch.Tensor
    pivots: torch.Tensor
    axes: torch.Tensor
    rest: torch.Tensor
    sphere_centres: torch.Tensor
    sphere_radii: torch.Tensor
    sphere_names: tuple[str, ...]
    sweep: tuple[float, float]
    shoulder: tuple[float, float, float] = robot.SHOULDER  # world (m): the wrist centre (last sphere) stays …
    wrist_span: tuple[float, float] = robot.WRIST_SPAN  # … within this distance range of it (m)

    @property
    def n_palm(self) -> int:
        return int(self.palm.shape[0])

    @property
    def n_finger(self) -> int:
        """Points per finger."""
        return int(self.rest.shape[1])

    @property
    def n_fingers(self) -> int:
        return int(self.rest.shape[0])

    @property
    def n_points(self) -> int:
        """Points of :func:`hand_points` (palm + every finger)."""
        return self.n_palm + self.n_fingers * self.n_finger


# ----------------------------------------------------------------------------- construction (numpy)


def _rot(axis: tuple[float, ...] | np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix about a unit ``axis`` by ``angle`` (rad)."""
    a = np.asarray(axis, dtype=float)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def _palm_from_shell() -> tuple[np.ndarray, np.ndarray]:
    """(R, t) of the palm frame in the shell frame: ``p_palm = Rᵀ (p_shell − t)``."""
    return quat_to_matrix(quat_from_euler(*robot.PALM_IN_SHELL_RPY)), np.asarray(robot.PALM_IN_SHELL_XYZ)


def _to_palm(p_shell: np.ndarray) -> np.ndarray:
    rot, t = _palm_from_shell()
    return (p_shell - t) @ rot


def shell_below_palm(pinch: bool) -> float:
    """How far (m) the shell reaches below the palm origin with the palm's z pointing down: for a pinch its
    finger-side end along palm z, for a power grasp its half-width across palm y."""
    if pinch:
        return robot.SHELL_CENTER[0] + robot.SHELL_SIZE[0] / 2 - robot.PALM_IN_SHELL_XYZ[0]
    return robot.SHELL_SIZE[1] / 2


def _face_grid(lo: np.ndarray, hi: np.ndarray, axis: int, side: int, spacing: float) -> np.ndarray:
    """Grid points on one face (``axis`` fixed at ``lo`` or ``hi``) of the box ``lo``…``hi``."""
    u, v = (d for d in range(3) if d != axis)
    nu, nv = (max(2, math.ceil((hi[d] - lo[d]) / spacing) + 1) for d in (u, v))
    gu, gv = np.meshgrid(np.linspace(lo[u], hi[u], nu), np.linspace(lo[v], hi[v], nv), indexing="ij")
    pts = np.empty((gu.size, 3))
    pts[:, u], pts[:, v], pts[:, axis] = gu.ravel(), gv.ravel(), (hi if side else lo)[axis]
    return pts


def palm_surface_points(palm_spacing: float, shell_spacing: float) -> np.ndarray:
    """Points ``(Np, 3)`` on the shell box surface, palm frame; the palm face (shell +z) at ``palm_spacing``."""
    lo = np.asarray(robot.SHELL_CENTER) - np.asarray(robot.SHELL_SIZE) / 2
    hi = lo + np.asarray(robot.SHELL_SIZE)
    faces = [_face_grid(lo, hi, axis, side, palm_spacing if (axis, side) == (2, 1) else shell_spacing)
             for axis in range(3) for side in (0, 1)]  # fmt: skip
    pts = np.unique(np.round(np.concatenate(faces), 9), axis=0)
    return _to_palm(pts)


def sweep_points(sweep: tuple[float, float], spacing: float) -> np.ndarray:
    """Mid-plane points ``(Ns, 3)`` of a straight finger turning through ``sweep`` (finger frame at its axle)."""
    out = []
    for r in np.linspace(FINGER_LENGTH, 0.0, max(2, math.ceil(FINGER_LENGTH / spacing)), endpoint=False)[::-1]:
        n = max(2, math.ceil(r * (sweep[1] - sweep[0]) / spacing) + 1)
        for theta in np.linspace(sweep[0], sweep[1], n):
            out.append(_rot(robot.FINGER_AXIS, float(theta)) @ np.array([r, 0.0, 0.0]))
    return np.asarray(out)


def _finger_mounts() -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Per finger (shell frame): pivot, swivel axis (zero for the thumb), axle origin, axle rotation."""
    mounts = []
    for xyz, axis in zip(robot.SWIVEL_XYZ, robot.SWIVEL_AXES, strict=True):
        pivot = np.asarray(xyz, dtype=float)
        mounts.append((pivot, np.asarray(axis, dtype=float), pivot + np.asarray(robot.PROXIMAL_IN_SWIVEL), np.eye(3)))
    thumb = np.asarray(robot.THUMB_XYZ, dtype=float)
    mounts.append((thumb, np.zeros(3), thumb, quat_to_matrix(quat_from_euler(*THUMB_RPY))))
    return mounts


def _wrist_spheres() -> tuple[np.ndarray, np.ndarray]:
    """Sphere centres ``(K, 3)`` (palm frame) on the flange axis and their radii ``(K,)``."""
    flange = np.array([0.0, 0.0, -robot.SHELL_IN_FLANGE_Z])  # the flange origin in the shell frame
    centres = [flange - np.array([0.0, 0.0, behind]) for _, behind, _ in WRIST_SPHERES]
    return _to_palm(np.asarray(centres)), np.array([r for _, _, r in WRIST_SPHERES])


def make_hand_geometry(
    palm_spacing: float = 0.02,
    shell_spacing: float = 0.035,
    finger_spacing: float = 0.015,
    sweep: tuple[float, float] = (0.0, math.pi / 2),
    device: torch.device | str = "cpu",
    dtype: torch.dtype = torch.float32,
) -> HandGeometry:
    """Sample the hand: spacings (m) of the palm face, the rest of the shell and the finger sweeps."""
    rot, _ = _palm_from_shell()
    fan = sweep_points(sweep, finger_spacing)
    pivots, axes, rest = [], [], []
    for pivot, axis, origin, mount in _finger_mounts():
        pivots.append(_to_palm(pivot[None])[0])
        axes.append(axis @ rot)
        rest.append((origin + fan @ mount.T - pivot) @ rot)
    centres, radii = _wrist_spheres()

    def t(a: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(np.asarray(a), dtype=dtype, device=device)

    return HandGeometry(
        palm=t(palm_surface_points(palm_spacing, shell_spacing)),
        pivots=t(np.asarray(pivots)),
        axes=t(np.asarray(axes)),
        rest=t(np.asarray(rest)),
        sphere_centres=t(centres),
        sphere_radii=t(radii),
        sphere_names=tuple(name for name, _, _ in WRIST_SPHERES),
        sweep=(float(sweep[0]), float(sweep[1])),
    )


@lru_cache(maxsize=8)
def _default(device: str, dtype: torch.dtype) -> HandGeometry:
    return make_hand_geometry(device=device, dtype=dtype)


def default_hand_geometry(device: torch.device | str = "cpu", dtype: torch.dtype = torch.float32) -> HandGeometry:
    """The default sampling (cached per device and dtype)."""
    return _default(str(torch.device(device)), dtype)


# ----------------------------------------------------------------------------- points as functions of preshape


def _preshape_tensor(preshape: torch.Tensor | float, geom: HandGeometry) -> torch.Tensor:
    return torch.as_tensor(preshape, dtype=geom.rest.dtype, device=geom.rest.device)


def _swivel_rotations(phi: torch.Tensor, axes: torch.Tensor) -> torch.Tensor:
    """Rodrigues rotations ``(..., K, 3, 3)``: per finger about ``axes[k]`` by ``phi`` (``(...)``)."""
    zero = torch.zeros_like(axes[:, 0])
    ax, ay, az = axes.unbind(-1)
    k = torch.stack([zero, -az, ay, az, zero, -ax, -ay, ax, zero], -1).view(-1, 3, 3)
    s, c = phi.sin().reshape(*phi.shape, 1, 1, 1), phi.cos().reshape(*phi.shape, 1, 1, 1)
    eye = torch.eye(3, dtype=axes.dtype, device=axes.device)
    return eye + s * k + (1 - c) * (k @ k)


def finger_points(preshape: torch.Tensor | float, geom: HandGeometry) -> torch.Tensor:
    """The fingers' sweep points ``(..., K·Ns, 3)`` (palm frame) for preshape ``(...)`` (rad).

    Order: finger 1, finger 2, thumb (the Reflex), or the closing joints' order. Differentiable in ``preshape``.
    """
    phi = _preshape_tensor(preshape, geom)
    rot = _swivel_rotations(phi, geom.axes)  # (..., 3, 3, 3)
    pts = geom.pivots[:, None, :] + torch.einsum("...kij,knj->...kni", rot, geom.rest)
    return pts.reshape(*phi.shape, -1, 3)


def finger_points_and_derivative(
    preshape: torch.Tensor | float, geom: HandGeometry
) -> tuple[torch.Tensor, torch.Tensor]:
    """Finger points ``(..., K·Ns, 3)`` and their analytic derivative ∂p/∂φ (same shape, m/rad)."""
    pts = finger_points(preshape, geom)
    lead = pts.shape[:-2]
    per = pts.reshape(*lead, geom.n_fingers, -1, 3)
    axes = geom.axes[:, None, :].expand_as(per)
    deriv = torch.linalg.cross(axes, per - geom.pivots[:, None, :], dim=-1)
    return pts, deriv.reshape(pts.shape)


def hand_points(preshape: torch.Tensor | float, geom: HandGeometry) -> torch.Tensor:
    """Palm then finger points ``(..., N, 3)``, palm frame, for preshape ``(...)``; labels: :func:`hand_labels`."""
    fingers = finger_points(preshape, geom)
    palm = geom.palm.expand(*fingers.shape[:-2], -1, 3)
    return torch.cat((palm, fingers), dim=-2)


def hand_labels(geom: HandGeometry) -> torch.Tensor:
    """``(N,)`` label per :func:`hand_points` point: ``PALM``, ``FINGER_1``, ``FINGER_2``, ``THUMB``."""
    parts = [torch.full((geom.n_palm,), PALM)]
    parts += [torch.full((geom.n_finger,), label) for label in (FINGER_1, FINGER_2, THUMB)[: geom.n_fingers]]
    return torch.cat(parts).to(geom.palm.device)


# ----------------------------------------------------------------------------- the augmented object cloud Z_O⁺


class GraspCloud(NamedTuple):
    """Z_O⁺ with wrist spheres, object frame: ``points`` ``(..., M, 3)``, ``radii`` ``(M,)`` (0 for surface
    points), ``labels`` ``(M,)`` (``OBJECT``, ``PALM``, ``FINGER_1``, ``FINGER_2``, ``THUMB``, ``SPHERE``).

    A collision constraint reads ``sdf(T·points) − radii ≥ ε``.
    """

    points: torch.Tensor
    radii: torch.Tensor
    labels: torch.Tensor


def grasp_points(
    object_points_obj: torch.Tensor | np.ndarray,
    palm_in_obj: torch.Tensor | np.ndarray,
    preshape: torch.Tensor | float,
    geom: HandGeometry,
) -> torch.Tensor:
    """Z_O⁺ = Z_O ∪ R_G(θ_g) in the object frame: ``(..., M + N, 3)``, object points first.

    ``object_points_obj`` ``(M, 3)``; ``palm_in_obj`` ``(..., 4, 4)`` object ← palm; ``preshape`` ``(...)``
    (rad). Computed in the geometry's dtype and device; differentiable in the pose and the preshape.
    """
    palm_in_obj = torch.as_tensor(palm_in_obj, dtype=geom.palm.dtype, device=geom.palm.device)
    hand = transform_points_t(palm_in_obj, hand_points(preshape, geom))
    obj = torch.as_tensor(object_points_obj, device=hand.device).to(hand.dtype).expand(*hand.shape[:-2], -1, 3)
    return torch.cat((obj, hand), dim=-2)


def grasp_cloud(
    object_points_obj: torch.Tensor | np.ndarray,
    palm_in_obj: torch.Tensor | np.ndarray,
    preshape: torch.Tensor | float,
    geom: HandGeometry,
) -> GraspCloud:
    """:func:`grasp_points` plus the wrist sphere centres (object frame), with per-point radii and labels."""
    pts = grasp_points(object_points_obj, palm_in_obj, preshape, geom)
    palm_in_obj = torch.as_tensor(palm_in_obj, dtype=pts.dtype, device=pts.device)
    centres = transform_points_t(palm_in_obj, geom.sphere_centres.to(pts.dtype))
    centres = centres.expand(*pts.shape[:-2], -1, 3)
    m, k = len(object_points_obj), len(geom.sphere_radii)
    radii = torch.cat((pts.new_zeros(m + geom.n_points), geom.sphere_radii.to(pts.dtype)))
    labels = torch.cat((torch.full((m,), OBJECT, device=pts.device), hand_labels(geom).to(pts.device),
                        torch.full((k,), SPHERE, device=pts.device)))  # fmt: skip
    return GraspCloud(torch.cat((pts, centres), dim=-2), radii, labels)


def wrist_span_violation(palm: torch.Tensor, geom: HandGeometry) -> torch.Tensor:
    """``(N, 2)`` (m), ≤ 0 where the wrist centre (the last wrist sphere) of palm poses ``(N, 4, 4)`` lies within
    ``geom.wrist_span`` of ``geom.shoulder``: a necessary condition for IK, differentiable."""
    wrist = transform_points_t(palm, geom.sphere_centres[-1:].to(palm))[:, 0]
    d = (wrist - palm.new_tensor(geom.shoulder)).norm(dim=-1)
    return torch.stack([geom.wrist_span[0] - d, d - geom.wrist_span[1]], dim=-1)
