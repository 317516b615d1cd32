"""The grasp configuration θ_g: the palm pose in the object frame plus the preshape (DESIGN §3, §6).

Its 7-D vector form — palm (x, y, z) in m and palm (roll, pitch, yaw) in rad (fixed-axis XYZ) in the
object frame, then the preshape in rad — is what the grasp classifier and the MDN prior read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jointpnp_cli.geometry import Pose, euler_from_quat, quat_from_euler

GRASP_DIM = 7
PRESHAPE_MAX = float(np.pi / 2)


@dataclass(frozen=True)
class GraspConfig:
    """A grasp: ``palm_in_object`` (palm frame pose in the object frame) and ``preshape`` ∈ [0, π/2] rad."""

    palm_in_object: Pose
    preshape: float

    def vector(self) -> np.ndarray:
        """(7,) [x, y, z, roll, pitch, yaw, preshape]."""
        rpy = euler_from_quat(self.palm_in_object.quat)
        return np.concatenate([self.palm_in_object.position, rpy, [self.preshape]])

    @staticmethod
    def from_vector(v: np.ndarray) -> GraspConfig:
        v = np.asarray(v, dtype=float)
        return GraspConfig(Pose(v[:3].copy(), quat_from_euler(*v[3:6])), float(v[6]))

    def palm_in_world(self, object_in_world: Pose) -> Pose:
        return object_in_world @ self.palm_in_object
