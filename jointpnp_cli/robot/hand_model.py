"""The hand's planning geometry of a robot (:class:`~jointpnp_cli.robot.hand_geometry.HandGeometry`), by the
robot config's ``hand.geometry``:

* ``reflex``: the Reflex-like hand's model of :mod:`jointpnp_cli.robot.hand_geometry` (its swivel fingers
  move with the preshape), built from the constants its URDF is written from;
* ``urdf`` (any other hand, e.g. a parallel gripper): derived from the URDF's collision shapes. Palm points on
  every hand link that no closing joint moves; per closing joint, its finger links' points at positions from
  ``open_target`` to ``close_target`` (the swept closing volume; they do not move with a preshape); a wrist sphere
  around the last arm link (rigid with the palm; the links before it turn with the last joint, and a sphere about
  its axis that covered the Panda's offset link 6 would need a 0.14 m radius, which no placement in clutter
  clears: the motion checker collides them exactly); the reach — that sphere's centre's distance range from the
  shoulder (the second arm link's origin) — from the arm's forward kinematics over random configurations.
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
    sweeps = [_open_finger(spec, k, frames, to_palm, finger_spacing) for k in range(len(spec.hand.closing))]
    n = max(len(s) for s in sweeps)
    rest = np.stack([np.concatenate([s, np.repeat(s[-1:], n - len(s), 0)]) for s in sweeps])
    centres, radii = _wrist_spheres(spec, frames, to_palm, shell_spacing)
    shoulder, span = _reach(spec, centres[-1])
    control = spec.hand.control
    return {
        "palm": np.concatenate(palm), "pivots": np.zeros((len(sweeps), 3)), "axes": np.zeros((len(sweeps), 3)),
        "rest": rest, "sphere_centres": centres, "sphere_radii": radii,
        "sphere_names": (spec.arm_links[-1],), "sweep": (control.open_target, control.open_target),
        "shoulder": shoulder, "wrist_span": span,
    }  # fmt: skip


def _in(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    return points @ pose[:3, :3].T + pose[:3, 3]


def _open_finger(
    spec: RobotSpec, k: int, frames: dict[str, np.ndarray], to_palm: np.ndarray, spacing: float
) -> np.ndarray:
    """Closing joint ``k``'s finger links at ``open_target`` (palm frame)."""
    joint = spec.hand.closing[k].name
    kind, axis = urdf_motions(spec.urdf)[joint]
    child = urdf_tree(spec.urdf).child[joint]
    q, motion = spec.hand.control.open_target, np.eye(4)
    if kind == "prismatic":
        motion[:3, 3] = axis * q
    else:
        motion[:3, :3] = _rotation(axis, q)
    moved = frames[child] @ motion @ invert_transform(frames[child])
    return np.concatenate([_in(to_palm @ moved @ frames[link], link_collision_points(spec.urdf, link, spacing))
                           for link in spec.hand.fingers[k]])  # fmt: skip


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def _wrist_spheres(
    spec: RobotSpec, frames: dict[str, np.ndarray], to_palm: np.ndarray, spacing: float
) -> tuple[np.ndarray, np.ndarray]:
    """The sphere (palm frame) around the last arm link: centre ``(1, 3)``, radius ``(1,)``."""
    rigid = _in(to_palm @ frames[spec.arm_links[-1]], link_collision_points(spec.urdf, spec.arm_links[-1], spacing))
    centre = (rigid.min(0) + rigid.max(0)) / 2
    return centre[None], np.array([np.linalg.norm(rigid - centre, axis=1).max()])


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
