"""The heuristic grasp sampler for a hand other than the Reflex: the Panda's parallel gripper."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jointpnp_cli.config import GraspDataConfig
from jointpnp_cli.grasp.config_space import GraspConfig
from jointpnp_cli.grasp.sampler import REFLEX, gripper_of, sample_grasps
from jointpnp_cli.robot.spec import load_robot


def test_the_panda_gripper_is_measured_on_its_geometry() -> None:
    panda = gripper_of(load_robot("panda"))
    assert not panda.preshape and panda.reach == pytest.approx(0.046, abs=0.005)  # sampled hull: a bit short of the tip
    assert panda.below_power == pytest.approx(0.0316, abs=0.003)  # the hand body's half-width across palm y
    assert gripper_of(load_robot()) is REFLEX


def test_panda_grasps_close_across_palm_z_with_fingertips_as_deep_as_the_reflex() -> None:
    cfg, dims = GraspDataConfig(top_fraction=1.0), np.array([0.06, 0.1, 0.2])
    panda = gripper_of(load_robot("panda"))
    ours = sample_grasps(dims, np.array([-1.0, 0.0]), -0.1, 200, cfg, np.random.default_rng(0), panda)
    reflex = sample_grasps(dims, np.array([-1.0, 0.0]), -0.1, 200, cfg, np.random.default_rng(0))
    assert all(g.grasp.preshape == 0.0 and len(g.grasp.vector(0)) == 6 for g in ours)
    gap = lambda gs: np.array([g.grasp.palm_in_object.position[2] - dims[2] / 2 for g in gs])  # noqa: E731
    shift = panda.reach - cfg.short_reach  # the same fingertip depth: the gap shorter by the reach difference
    assert np.median(gap(ours)) == pytest.approx(np.median(gap(reflex)) + shift, abs=0.01)
    assert gap(ours).max() <= cfg.standoff_max + shift + 1e-9 and gap(ours).min() >= cfg.standoff_min - 1e-9
    closing = np.array([Rotation.from_quat(g.grasp.palm_in_object.quat).as_matrix()[:, 2] for g in ours])
    assert np.median(np.abs(closing[:, 2])) < 0.2  # horizontal but for the noise: across the object
    assert GraspConfig.from_vector(ours[0].grasp.vector(0)).preshape == 0.0
