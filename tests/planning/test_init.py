"""Initialisation: FFT correlation = direct correlation, footprint kernels, the layered occupancy, place candidates
(free, inside the region, ranked by the task cost, wrist-reachable) and IK-consistent MDN grasp samples."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from planning_synthetic import DIMS, F64, make_hand, make_scene, make_scorer, planning_config, side_grasp_q

from jointpnp_cli.geometry import invert_transform as invert
from jointpnp_cli.planning.costs import task_cost
from jointpnp_cli.planning.init import (
    LAYER_HEIGHT,
    PlaceCandidates,
    collision_counts,
    direct_correlate,
    fft_correlate,
    kernel,
    place_candidates,
    reachable_places,
    region_occupancy,
    thin,
)
from jointpnp_cli.planning.init_grasps import rank_grasps, sample_grasps, wrist_reachable
from jointpnp_cli.planning.problem import transform_points_t
from jointpnp_cli.robot.hand_geometry import hand_points
from jointpnp_cli.robot.kinematics import ArmKinematics


def test_fft_correlation_equals_direct_correlation() -> None:
    """Σ_layers Σ_u K[u]·Occ[c + u] by FFT (one spectrum of the map, any kernel) = by shifting, outside free."""
    scene, cfg = make_scene(), planning_config()
    occ = region_occupancy(scene, cfg)
    rng = np.random.default_rng(0)
    n_layers, side = occ.object.shape[0], 2 * occ.radius + 1
    kernels = (rng.random((n_layers, side, side)) < 0.02).astype(float) * rng.integers(1, 4, (n_layers, side, side))
    for spectrum, occ_map in zip(occ.spectra, (occ.object, occ.hand), strict=True):
        fast = fft_correlate(spectrum, kernels, occ)
        assert fast.shape == occ_map.shape[1:]
        assert np.allclose(fast, direct_correlate(occ_map.astype(float), kernels), atol=1e-8)
    # a single cell kernel at offset (+2, −1) reads the map shifted by that offset
    k = np.zeros((n_layers, side, side))
    k[0, occ.radius + 2, occ.radius - 1] = 1.0
    shifted = np.zeros(occ.object.shape[1:])
    shifted[:-2, 1:] = occ.object[0, 2:, :-1]
    assert np.allclose(fft_correlate(occ.spectra[0], k, occ), shifted, atol=1e-8)


def test_fft_correlation_does_not_wrap_at_the_kernel_reach() -> None:
    """The transform size leaves no circular wrap: kernel cells R away read outside the map (free) even on a full
    map; object and hand counts in one inverse transform are the sum of the two."""
    scene, cfg = make_scene(), planning_config()
    occ = region_occupancy(scene, cfg)
    n_layers, side = occ.object.shape[0], 2 * occ.radius + 1
    assert occ.shape[0] >= occ.object.shape[1] + occ.radius and occ.shape[1] >= occ.object.shape[2] + occ.radius
    k = np.zeros((n_layers, side, side))
    k[-1, [0, 0, -1, -1], [0, -1, 0, -1]] = 1.0  # the four corners: offsets (±R, ±R)
    full = np.ones(occ.object.shape)
    fast = fft_correlate(np.fft.rfft2(full, occ.shape), k, occ)
    assert np.allclose(fast, direct_correlate(full, k), atol=1e-8)
    assert fast[0, 0] == pytest.approx(1.0) and fast.max() == pytest.approx(4.0)  # a corner cell: only (+R, +R)
    rng = np.random.default_rng(1)
    k_obj, k_hand = ((rng.random((n_layers, side, side)) < 0.02).astype(float) for _ in range(2))
    k_obj[1:] = 0.0  # empty layers are skipped
    both = fft_correlate(occ.spectra[0], k_obj, occ) + fft_correlate(occ.spectra[1], k_hand, occ)
    assert np.allclose(collision_counts(k_obj, k_hand, occ), both, atol=1e-8)
    assert np.allclose(both, direct_correlate(occ.object.astype(float), k_obj)
                       + direct_correlate(occ.hand.astype(float), k_hand), atol=1e-8)  # fmt: skip


def test_thinning_keeps_the_first_of_each_neighbourhood_per_yaw() -> None:
    """In rank order: a candidate within the separation of a kept one of the same yaw is skipped; another yaw, or
    the separation apart, is kept; at most ``limit``."""
    xy = np.array([[0.0, 0.0], [0.02, 0.0], [0.02, 0.0], [0.03, 0.0], [0.0, 0.01], [0.5, 0.5]])
    yaw = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    order = np.array([1, 0, 2, 3, 4, 5])
    assert thin(order, xy, yaw, 0.03, 10) == [1, 2, 5]  # 0, 3, 4 lie within 3 cm of candidate 1 (same yaw)
    assert thin(np.arange(6), xy, yaw, 0.03, 10) == [0, 2, 3, 5]  # 3 is exactly 3 cm from 0: kept
    assert thin(np.arange(6), xy, yaw, 0.03, 2) == [0, 2]
    assert thin(np.zeros(0, dtype=int), xy[:0], yaw[:0], 0.03, 5) == []


def test_occupancy_marks_obstacle_columns_by_layer() -> None:
    scene, cfg = make_scene(), planning_config()
    occ = region_occupancy(scene, cfg)
    xs, ys = occ.centres()
    i, j = np.argmin(abs(xs - 0.75)), np.argmin(abs(ys - 0.45))  # the sphere at (0.75, 0.45, 0.08), r 0.06
    assert occ.object[0, i, j] and occ.hand[0, i, j]
    assert not occ.object[3, i, j]  # 0.3–0.4 m: above it
    far = np.argmin(abs(xs - 1.05)), np.argmin(abs(ys - 0.2))
    assert not occ.object[:, far[0], far[1]].any()
    # the hand map is the object map grown by the larger clearance
    assert occ.hand.sum() > occ.object.sum() and bool((occ.hand >= occ.object).all())


def test_kernel_bins_points_by_cell_layer_and_yaw() -> None:
    occ = region_occupancy(make_scene(), planning_config())
    r, cell = occ.radius, occ.cell
    pts = np.array([[0.05, 0.0, 0.0], [0.0, 0.0, 0.25]])
    k0 = kernel(pts, 0.0, occ, z0=0.02)
    assert k0[0, r + 5, r] == 1 and k0[2, r, r] == 1 and k0.sum() == 2
    k90 = kernel(pts, math.pi / 2, occ, z0=0.02)  # +x turned to +y
    assert k90[0, r, r + 5] == 1
    disc = kernel(np.array([[0.0, 0.0, 0.0]]), 0.0, occ, z0=LAYER_HEIGHT * 1.5, radii=np.array([0.06]))
    assert disc[1].sum() == pytest.approx(math.pi * (0.06 / cell) ** 2, rel=0.15) and disc[3].sum() == 0
    assert disc[0].sum() > 0 and disc[2].sum() > 0  # the sphere reaches the layers below and above


def _top_grasp() -> tuple[torch.Tensor, torch.Tensor]:
    """A top grasp (palm 5 cm over the object, approach down) in the object frame, and its preshape."""
    palm = torch.eye(4, dtype=F64)
    palm[:3, :3] = torch.tensor([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]], dtype=F64)
    palm[2, 3] = DIMS[2] / 2 + 0.05
    return palm, torch.tensor(0.5, dtype=F64)


def test_candidates_are_free_inside_the_region_and_ranked_by_task_cost() -> None:
    scene, cfg = make_scene(), planning_config()
    occ, hand = region_occupancy(scene, cfg), make_hand()
    palm_obj, preshape = _top_grasp()
    cands = place_candidates(occ, scene, hand, palm_obj, preshape, cfg, limit=40)
    assert len(cands) == 40
    assert bool((cands.cost[1:] >= cands.cost[:-1] - 1e-12).all())
    assert torch.allclose(cands.cost, task_cost(scene.task, cands.poses))
    x0, x1, y0, y1 = scene.region
    corners = torch.tensor([[sx * DIMS[0] / 2, sy * DIMS[1] / 2, 0.0] for sx in (-1, 1) for sy in (-1, 1)], dtype=F64)
    xy = transform_points_t(cands.poses, corners)[..., :2]
    assert bool(((xy[..., 0] >= x0) & (xy[..., 0] <= x1) & (xy[..., 1] >= y0) & (xy[..., 1] <= y1)).all())
    slack = cfg.prior_cell  # cell quantisation of the footprint
    obj_sd = scene.env_field.query(transform_points_t(cands.poses, scene.object_points))[0]  # type: ignore[union-attr]
    assert float(obj_sd.min()) >= cfg.object_clearance - slack
    palms = cands.poses @ palm_obj
    hand_sd = scene.env_field.query(transform_points_t(palms, hand_points(preshape, hand)))[0]  # type: ignore[union-attr]
    assert float(hand_sd.min()) >= cfg.hand_clearance - slack
    spheres = scene.env_field.query(transform_points_t(palms, hand.sphere_centres))[0]  # type: ignore[union-attr]
    assert float((spheres - hand.sphere_radii).min()) >= cfg.hand_clearance - slack
    assert bool(wrist_reachable(palms, hand).all())
    yaw = torch.atan2(cands.poses[:, 1, 0], cands.poses[:, 0, 0])
    for a in range(len(cands)):
        for b in range(a):
            same = abs(float(yaw[a] - yaw[b])) < 1e-6
            gap = float(torch.hypot(*(cands.poses[a, :2, 3] - cands.poses[b, :2, 3])))
            assert not same or gap >= cfg.prior_separation - 1e-9


def test_candidates_avoid_an_obstacle_at_the_best_spot() -> None:
    """An obstacle on the would-be best placement moves every candidate away from it."""
    cfg, hand = planning_config(), make_hand()
    palm_obj, preshape = _top_grasp()
    free = make_scene(obstacles=((0.3, 0.2, 0.05, 0.02),))
    best = place_candidates(region_occupancy(free, cfg), free, hand, palm_obj, preshape, cfg, limit=1).poses[0]
    bx, by = float(best[0, 3]), float(best[1, 3])
    blocked = make_scene(obstacles=((bx, by, 0.08, 0.05),))
    cands = place_candidates(region_occupancy(blocked, cfg), blocked, hand, palm_obj, preshape, cfg, limit=20)
    d = torch.hypot(cands.poses[:, 0, 3] - bx, cands.poses[:, 1, 3] - by)
    assert float(d.min()) >= 0.05 + cfg.object_clearance + min(DIMS[:2]) / 2 - cfg.prior_cell


def test_grasp_samples_are_ik_consistent_outside_the_box_and_ranked(kin: ArmKinematics) -> None:
    scene, cfg, hand, scorer = make_scene(), planning_config(grasp_samples=48), make_hand(), make_scorer()
    gen = torch.Generator().manual_seed(0)
    samples = sample_grasps(scorer, scene, kin, hand, cfg, wanted=5, generator=gen, rounds=6)
    assert 0 < len(samples) <= 5
    palm_obj = invert(scene.object_pose) @ kin.fk(samples.q)
    assert torch.allclose(palm_obj, samples.palm_in_object, atol=1e-10)
    assert torch.allclose(samples.cost, scorer.cost(samples.vectors))
    # the MDN modes interleaved (0, 1, 0, 1, … while both have grasps), each in grasp-cost order
    modes = samples.mode.tolist()
    assert modes[:2] in ([0, 1], [1, 0]) or len(set(modes)) == 1
    for k in set(modes):
        c = samples.cost[samples.mode == k]
        assert bool((c[1:] >= c[:-1]).all())
    # a solved grasp turned into samples again is the same grasp
    q = side_grasp_q(kin)[None]
    again = rank_grasps(scorer, scene, kin, q, q.new_tensor([0.3]))
    assert torch.allclose(again.q, q) and len(again) == 1


def test_reachable_places_have_ik_for_the_grasp(kin: ArmKinematics) -> None:
    scene, cfg, hand, scorer = make_scene(), planning_config(), make_hand(), make_scorer()
    q = side_grasp_q(kin)[None]
    grasps = rank_grasps(scorer, scene, kin, q, q.new_tensor([0.3]))
    occ = region_occupancy(scene, cfg)
    cands = place_candidates(occ, scene, hand, grasps.palm_in_object[0], grasps.preshape[0], cfg, limit=24)
    places = reachable_places([cands], grasps, kin, cfg, torch.Generator().manual_seed(0), per_grasp=3)[0]
    assert len(places) >= 1
    palm = kin.fk(places.q)
    target = places.poses @ grasps.palm_in_object[0]
    assert float((palm[:, :3, 3] - target[:, :3, 3]).norm(dim=-1).max()) < 2e-3


def test_a_placement_turned_about_the_base_keeps_the_grasps_arm_posture(kin: ArmKinematics) -> None:
    """Place IK starts from the grasp's q turned by the azimuth change: for a palm at place that is the grasp's palm
    turned about the base's vertical, the place q is the grasp's q with only the first joint turned (mod 2π within
    its limits; from the grasp's q itself IK ends on another branch for a turn of 1 rad, 4.2 rad away)."""
    scene, cfg, scorer = make_scene(), planning_config(), make_scorer()
    q = side_grasp_q(kin)[None]
    grasps = rank_grasps(scorer, scene, kin, q, q.new_tensor([0.3]))
    for turn in (-2.0, -1.0, 1.0):
        rz = torch.eye(4, dtype=F64)
        rz[:2, :2] = torch.tensor([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]], dtype=F64)
        obj_place = rz @ scene.object_pose  # the object (and with it the grasp's palm) turned about the base
        cands = PlaceCandidates(obj_place[None], obj_place.new_zeros(1))
        places = reachable_places([cands], grasps, kin, cfg, torch.Generator().manual_seed(0), per_grasp=1)[0]
        assert len(places) == 1
        change = places.q[0] - q[0]
        base = math.remainder(float(change[0]) - turn, 2 * math.pi)
        assert abs(base) < 1e-6 and float(change[1:].abs().max()) < 1e-6, (turn, change)


def test_grasp_ik_prefers_the_robots_home_posture(kin: ArmKinematics) -> None:
    """Grasp IK keeps, among its solutions, the one nearest the robot's home: over 20 sampled grasps their
    configurations are much nearer home than those the same palms get from random starts alone."""
    scene, cfg, hand, scorer = make_scene(), planning_config(grasp_samples=48), make_hand(), make_scorer()
    ours, random_starts = [], []
    for seed in range(4):
        gen = torch.Generator().manual_seed(seed)
        samples = sample_grasps(scorer, scene, kin, hand, cfg, wanted=5, generator=gen)
        again = kin.ik(kin.fk(samples.q), n_seeds=cfg.ik_seeds, generator=torch.Generator().manual_seed(100 + seed))
        assert bool(again.success.all())
        ours.append(samples.q)
        random_starts.append(again.q)
    home = ours[0].new_tensor(kin.spec.home)
    near, far = ((torch.cat(q) - home).norm(dim=-1) for q in (ours, random_starts))
    assert len(near) == 20 and float(near.mean()) < 0.75 * float(far.mean())
