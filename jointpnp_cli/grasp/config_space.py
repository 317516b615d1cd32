"""The grasp configuration θ_g: the palm pose in the object frame plus the preshape (DESIGN §3, §6).

Its vector form — palm (x, y, z) in m and palm (roll, pitch, yaw) in rad (fixed-axis XYZ) in the object frame,
then the preshape in rad for a hand that has one (7-D, the Reflex) or nothing more (6-D, a parallel gripper) — is
what the grasp classifier and the MDN prior read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jointpnp_cli.geometry import Pose, euler_from_quat, quat_from_euler

POSE_DIM = 6
GRASP_DIM = 7  # the Reflex-like hand's: pose + preshape


def grasp_dim(n_preshape: int) -> int:
    """Size of the grasp vector of a hand with ``n_preshape`` (0 or 1) preshape entries."""
    return POSE_DIM + n_preshape


PRESHAPE_MAX = float(np.pi / 2)


@dataclass(frozen=True)
class GraspConfig:
    """A grasp: ``palm_in_object`` (palm frame pose in the object frame) and ``preshape`` ∈ [0, π/2] rad (0 for a
    hand without one)."""

    palm_in_object: Pose
    preshape: float

    def vector(self, n_preshape: int = 1) -> np.ndarray:
        """(6 + n_preshape,) [x, y, z, roll, pitch, yaw(, preshape)]."""
        rpy = euler_from_quat(self.palm_in_object.quat)
        return np.concatenate([self.palm_in_object.position, rpy, [self.preshape] * n_preshape])

    @staticmethod
    def from_vector(v: np.ndarray) -> GraspConfig:
        """The grasp of a 6-D (no preshape: 0) or 7-D vector."""
        v = np.asarray(v, dtype=float)
        return GraspConfig(Pose(v[:3].copy(), quat_from_euler(*v[3:6])), float(v[6]) if len(v) > POSE_DIM else 0.0)

    def palm_in_world(self, object_in_world: Pose) -> Pose:
        return object_in_world @ self.palm_in_object
