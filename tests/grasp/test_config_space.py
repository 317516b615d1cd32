"""The 7-D grasp vector round-trips and composes with the object pose."""

from __future__ import annotations

import numpy as np

from jointpnp_cli.geometry import Pose, quat_from_euler
from jointpnp_cli.grasp.config_space import GraspConfig


def test_vector_round_trip() -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        v = np.concatenate([rng.uniform(-0.2, 0.2, 3), rng.uniform(-1.5, 1.5, 3), rng.uniform(0, 1.5, 1)])
        assert np.allclose(GraspConfig.from_vector(v).vector(), v, atol=1e-9)


def test_palm_in_world_composes() -> None:
    obj = Pose(np.array([0.5, -0.4, 0.1]), quat_from_euler(0.0, 0.0, np.pi / 2))
    grasp = GraspConfig(Pose(np.array([0.1, 0.0, 0.0]), quat_from_euler(0, 0, 0)), 0.3)
    assert np.allclose(grasp.palm_in_world(obj).position, [0.5, -0.3, 0.1])
