"""The hand's planning geometry of a robot (:class:`~jointpnp_cli.robot.hand_geometry.HandGeometry`), by the
robot config's ``hand.geometry``:

* ``reflex``: the Reflex-like hand's model of :mod:`jointpnp_cli.robot.hand_geometry` (its swivel fingers
  move with the preshape), built from the constants its URDF is written from;
* ``urdf`` (any other hand, e.g. a parallel gripper): derived from the URDF's collision shapes. Palm points on
  every hand link that no closing joint moves; per closing joint, its finger links' points at positions from
  ``open_target`` to ``close_target`` (the swept closing volume; they do not move with a preshape); wrist spheres
  around the last arm link (rigid with the palm) and the one before it (turning about the last joint's axis, so
  the sphere is centred on that axis); the reach — the wrist centre's distance range from the shoulder (the second
  arm link's origin) — from the arm's forward kinematics over random configurations.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import torch

from jointpnp_cli.geometry import invert_transform
from jointpnp_cli.robot.collision_points import link_collision_points
from jointpnp_cli.robot.hand_geometry import HandGeometry, make_hand_geometry
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.robot.spec import RobotSpec, link_frames, urdf_motions, urdf_tree

REACH_SAMPLES = 4096  # random arm configurations the reach is measured over
REACH_MARGIN = 0.02  # m added on both sides of the measured range (it is a necessary condition)


def robot_hand_geometry(
    spec: RobotSpec,
    palm_spacing: float = 0.02,
    shell_spacing: float = 0.035,
    finger_spacing: float = 0.015,
    device: torch.device | str = "cpu",
    dtype: torch.dtype = torch.float32,
) -> HandGeometry:
    """The planning geometry of ``spec``'s hand at these spacings (m)."""
    if spec.hand.geometry == "reflex":
        return make_hand_geometry(palm_spacing, shell_spacing, finger_spacing, device=device, dtype=dtype)
    geom = _urdf_geometry(spec, palm_spacing, shell_spacing, finger_spacing)
    return HandGeometry(**{k: torch.as_tensor(v, dtype=dtype, device=device) if isinstance(v, np.ndarray) else v
                           for k, v in geom.items()})  # type: ignore[arg-type]  # fmt: skip


@lru_cache(maxsize=8)
def _urdf_geometry(spec: RobotSpec, palm_spacing: float, shell_spacing: float, finger_spacing: float) -> dict:
    frames = link_frames(spec.urdf)
    to_palm = invert_transform(frames[spec.grasp_link])
    fingers = set(spec.hand.finger_links)
    palm = [_in(to_palm @ frames[link], link_collision_points(spec.urdf, link, shell_spacing))
            for link in spec.hand.links if link not in fingers]  # fmt: skip
    sweeps = [_sweep(spec, k, frames, to_palm, finger_spacing) for k in range(len(spec.hand.closing))]
    n = max(len(s) for s in sweeps)
    rest = np.stack([np.concatenate([s, np.repeat(s[-1:], n - len(s), 0)]) for s in sweeps])
    centres, radii = _wrist_spheres(spec, frames, to_palm, shell_spacing)
    shoulder, span = _reach(spec, centres[-1])
    control = spec.hand.control
    return {
        "palm": np.concatenate(palm), "pivots": np.zeros((len(sweeps), 3)), "axes": np.zeros((len(sweeps), 3)),
        "rest": rest, "sphere_centres": centres, "sphere_radii": radii,
        "sphere_names": tuple(spec.arm_links[-2:][::-1]), "sweep": (control.open_target, control.close_target),
        "shoulder": shoulder, "wrist_span": span,
    }  # fmt: skip


def _in(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    return points @ pose[:3, :3].T + pose[:3, 3]


def _sweep(spec: RobotSpec, k: int, frames: dict[str, np.ndarray], to_palm: np.ndarray, spacing: float) -> np.ndarray:
    """Closing joint ``k``'s finger links at positions from open to closed (palm frame)."""
    joint = spec.hand.closing[k].name
    kind, axis = urdf_motions(spec.urdf)[joint]
    child = urdf_tree(spec.urdf).child[joint]
    local = {link: link_collision_points(spec.urdf, link, spacing) for link in spec.hand.fingers[k]}
    reach = max((np.linalg.norm(_in(invert_transform(frames[child]) @ frames[link], p), axis=1).max(initial=0.0)
                 for link, p in local.items()), default=0.0)  # fmt: skip
    lo, hi = spec.hand.control.open_target, spec.hand.control.close_target
    travel = abs(hi - lo) * (1.0 if kind == "prismatic" else reach)
    out = []
    for q in np.linspace(lo, hi, max(2, math.ceil(travel / spacing) + 1)):
        motion = np.eye(4)
        if kind == "prismatic":
            motion[:3, 3] = axis * q
        else:
            motion[:3, :3] = _rotation(axis, float(q))
        moved = frames[child] @ motion @ invert_transform(frames[child])
        out += [_in(to_palm @ moved @ frames[link], p) for link, p in local.items()]
    return np.concatenate(out)


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def _wrist_spheres(
    spec: RobotSpec, frames: dict[str, np.ndarray], to_palm: np.ndarray, spacing: float
) -> tuple[np.ndarray, np.ndarray]:
    """Spheres (palm frame) around the last arm link and, centred on the last joint's axis, the one before it."""
    last, before = spec.arm_links[-1], spec.arm_links[-2]
    rigid = _in(to_palm @ frames[last], link_collision_points(spec.urdf, last, spacing))
    centre_a = (rigid.min(0) + rigid.max(0)) / 2
    turning = _in(to_palm @ frames[before], link_collision_points(spec.urdf, before, spacing))
    axis_pose = to_palm @ frames[last]  # the last joint's frame (its child link's at q = 0)
    axis = urdf_motions(spec.urdf)[spec.arm[-1].name][1]
    direction, origin = axis_pose[:3, :3] @ axis, axis_pose[:3, 3]
    centre_b = origin + direction * float(np.mean((turning - origin) @ direction))
    centres = np.stack([centre_a, centre_b])
    radii = np.array([np.linalg.norm(rigid - centre_a, axis=1).max(), np.linalg.norm(turning - centre_b, axis=1).max()])
    return centres, radii


def _reach(spec: RobotSpec, wrist_in_palm: np.ndarray) -> tuple[tuple[float, float, float], tuple[float, float]]:
    """The shoulder (world) and the range of the wrist centre's distance from it over random configurations."""
    kin = ArmKinematics(spec)
    shoulder = link_frames(spec.urdf)[spec.arm_links[1]][:3, 3]
    q = kin.random_q(REACH_SAMPLES, torch.Generator().manual_seed(0))
    palm = kin.fk(q).numpy()
    wrist = np.einsum("nij,j->ni", palm[:, :3, :3], wrist_in_palm) + palm[:, :3, 3]
    d = np.linalg.norm(wrist - shoulder, axis=1)
    s = (float(shoulder[0]), float(shoulder[1]), float(shoulder[2]))
    return s, (max(float(d.min()) - REACH_MARGIN, 0.0), float(d.max()) + REACH_MARGIN)
