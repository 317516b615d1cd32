"""Discrete SDF: accuracy against analytic shapes, gradients, posed grids, scenes, tables, config."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import torch

from jointpnp_cli.config import SDFConfig
from jointpnp_cli.config.check import check
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.distance import brushfire_sq_distance, edt_distance
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane, soft_min
from jointpnp_cli.mapping.sdf_grid import SDFGrid, build_object_sdf, close_occupancy, query

H = 0.004  # the default voxel
CFG = SDFConfig(device="cpu")
SMALL = dataclasses.replace(CFG, truncation=0.06, padding=0.06)  # faster grids where the band size is not the point


def _pose(xyz: tuple[float, float, float], yaw: float = 0.0) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    T[:3, 3] = xyz
    return T


def _grid2(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    u, v = np.meshgrid(a, b, indexing="ij")
    return u.ravel(), v.ravel()


def box_cloud(half: np.ndarray, step: float = 0.002) -> np.ndarray:
    """Object-frame points of a box (centre 0) seen from above and from −x, −y: top and two sides."""
    ax = [np.arange(-h, h + 1e-9, step) for h in half]
    out = []
    u, v = _grid2(ax[0], ax[1])
    out.append(np.stack([u, v, np.full_like(u, half[2])], 1))
    u, v = _grid2(ax[1], ax[2])
    out.append(np.stack([np.full_like(u, -half[0]), u, v], 1))
    u, v = _grid2(ax[0], ax[2])
    out.append(np.stack([u, np.full_like(u, -half[1]), v], 1))
    return np.concatenate(out)


def cylinder_cloud(radius: float, height: float, step: float = 0.001) -> np.ndarray:
    """Object-frame points (centre 0) of an upright cylinder: the top disc and the half side facing −x."""
    u, v = _grid2(np.arange(-radius, radius + 1e-9, step), np.arange(-radius, radius + 1e-9, step))
    disc = np.stack([u, v, np.full_like(u, height / 2)], 1)[u**2 + v**2 <= radius**2]
    ang, z = _grid2(np.arange(math.pi / 2, 1.5 * math.pi, step / radius), np.arange(-height / 2, height / 2, step))
    side = np.stack([radius * np.cos(ang), radius * np.sin(ang), z], 1)
    return np.concatenate([disc, side])


def ball_cloud(radius: float, step: float = 0.001) -> np.ndarray:
    """A solid ball (centre 0): its surface at ~``step`` spacing plus interior points every 4 mm."""
    n = int(4 * math.pi * radius**2 / step**2)
    k = np.arange(n) + 0.5
    polar, azimuth = np.arccos(1 - 2 * k / n), math.pi * (1 + 5**0.5) * k
    surface = radius * np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)], 1)
    a = np.arange(-radius, radius + 1e-9, H)
    lattice = np.stack(np.meshgrid(a, a, a, indexing="ij"), -1).reshape(-1, 3)
    return np.concatenate([surface, lattice[np.linalg.norm(lattice, axis=1) < radius]])


def prism_sdf(p: np.ndarray, half_xy: np.ndarray, top: float) -> np.ndarray:
    """SDF of {|x| ≤ hx, |y| ≤ hy, z ≤ top}: a box standing on a solid table, for points above the table."""
    q = np.concatenate([np.abs(p[:, :2]) - half_xy, p[:, 2:3] - top], 1)
    return np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(1), 0)


def upright_cylinder_sdf(p: np.ndarray, radius: float, top: float) -> np.ndarray:
    q = np.stack([np.linalg.norm(p[:, :2], axis=1) - radius, p[:, 2] - top], 1)
    return np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(1), 0)


def _samples(lo: np.ndarray, hi: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, 3))


def _check_against(grid: SDFGrid, pts: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
    """Max error inside the band (≤ one voxel expected) and the share of wrong signs beyond one voxel."""
    value, _ = query(grid, torch.tensor(pts, dtype=torch.float32))
    v = value.numpy()
    band = np.abs(ref) <= grid.truncation - H
    err = float(np.abs(v - ref)[band].max())
    wrong = float(np.mean((np.sign(v) != np.sign(ref))[np.abs(ref) > H]))
    return err, wrong


# ----------------------------------------------------------------------------- accuracy


@pytest.mark.parametrize("method", ["brushfire", "edt"])
def test_box_from_partial_view_matches_analytic_sdf(method: str) -> None:
    half, centre = np.array([0.05, 0.04, 0.1]), np.array([0.6, 0.3, 0.1])
    grid = build_object_sdf(box_cloud(half) + centre, _pose(tuple(centre)), dataclasses.replace(CFG, method=method))
    pts = _samples(centre - half - 0.15, centre + half + 0.15, 60_000)
    pts[:, 2] = np.abs(pts[:, 2])  # above the table top (z = 0)
    err, wrong = _check_against(grid, pts, prism_sdf(pts - centre, half[:2], half[2]))
    assert err <= H and wrong == 0.0


def test_cylinder_from_partial_view_matches_analytic_sdf() -> None:
    radius, height, centre = 0.04, 0.12, np.array([0.5, -0.2, 0.06])
    grid = build_object_sdf(cylinder_cloud(radius, height) + centre, _pose(tuple(centre)), SMALL)
    ext = np.array([radius, radius, height / 2]) + 0.06
    pts = _samples(centre - ext, centre + ext, 40_000, seed=1)
    pts[:, 2] = np.abs(pts[:, 2])
    err, wrong = _check_against(grid, pts, upright_cylinder_sdf(pts - centre, radius, height / 2))
    assert err <= H and wrong == 0.0


def test_floating_ball_matches_analytic_sdf() -> None:
    radius, centre = 0.05, np.array([0.4, 0.1, 0.3])
    grid = build_object_sdf(ball_cloud(radius) + centre, _pose(tuple(centre)), SMALL, table_z=None)
    pts = _samples(centre - 0.11, centre + 0.11, 40_000, seed=2)
    err, wrong = _check_against(grid, pts, np.linalg.norm(pts - centre, axis=1) - radius)
    assert err <= H and wrong == 0.0


def test_tilted_object_frame_extrudes_in_world_and_still_matches() -> None:
    half, centre = np.array([0.04, 0.05, 0.03]), np.array([0.5, 0.0, 0.05])
    rot = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # object z along world −y: not upright
    world_half = np.abs(rot) @ half
    pose = _pose(tuple(centre))
    pose[:3, :3] = rot
    cloud = box_cloud(world_half) + centre  # top and two sides as the camera sees them, in the world
    grid = build_object_sdf(cloud, pose, SMALL)
    pts = _samples(centre - world_half - 0.05, centre + world_half + 0.05, 30_000, seed=3)
    pts[:, 2] = np.abs(pts[:, 2])
    err, wrong = _check_against(grid, pts, prism_sdf(pts - centre, world_half[:2], world_half[2]))
    assert err <= H and wrong == 0.0


def test_unseen_fill_makes_the_inside_negative() -> None:
    half, centre = np.array([0.04, 0.04, 0.06]), np.array([0.5, 0.0, 0.06])
    top_only = box_cloud(half)[: len(np.arange(-0.04, 0.04 + 1e-9, 0.002)) ** 2] + centre
    inner = torch.tensor(centre[None], dtype=torch.float32)
    filled = build_object_sdf(top_only, _pose(tuple(centre)), SMALL)
    hollow = build_object_sdf(top_only, _pose(tuple(centre)), dataclasses.replace(SMALL, fill_unseen=False))
    assert float(query(filled, inner)[0]) == pytest.approx(-0.04, abs=H)  # depth to the nearest side
    assert float(query(hollow, inner)[0]) == pytest.approx(0.06, abs=H)  # just under a floating lid


def test_brushfire_is_the_exact_euclidean_transform_inside_the_band() -> None:
    rng = np.random.default_rng(4)
    occ = torch.from_numpy(rng.random((30, 41, 37)) < 0.002)
    occ[15, 20, 18] = True
    w = 9
    mine = brushfire_sq_distance(occ, w).double().sqrt()
    exact = edt_distance(occ).double()
    band = exact <= w
    assert torch.allclose(mine[band], exact[band], atol=1e-5)
    assert torch.all(mine[~band] > w)


def test_closing_fills_small_gaps_without_growing() -> None:
    occ = torch.zeros(20, 20, 20, dtype=torch.bool)
    occ[5:15, 5:15, 10] = True
    occ[9:11, 5:15, 10] = False  # a 2-voxel slit
    closed = close_occupancy(occ, 1)
    assert bool(closed[5:15, 5:15, 10].all()) and int(closed.sum()) == 100


def test_voxel_index_order_is_z_y_x() -> None:
    grid = build_object_sdf(box_cloud(np.array([0.03, 0.02, 0.05])) + [0.5, 0, 0.05], _pose((0.5, 0, 0.05)), SMALL)
    k, j, i = 7, 11, 13
    centre = grid.origin + H * torch.tensor([i, j, k], dtype=torch.float32)
    world = centre @ grid.pose[:3, :3].T + grid.pose[:3, 3]
    assert float(query(grid, world[None])[0]) == pytest.approx(float(grid.values[k, j, i]), abs=1e-6)


# ----------------------------------------------------------------------------- gradients


def _posed_box_grid() -> SDFGrid:
    half, centre = np.array([0.05, 0.03, 0.08]), np.array([0.7, 0.2, 0.08])
    pose = _pose(tuple(centre), yaw=0.5)
    cloud = box_cloud(half) @ pose[:3, :3].T + centre
    return build_object_sdf(cloud, pose, SMALL)


def test_stored_gradient_is_the_central_difference_of_queried_values() -> None:
    grid = _posed_box_grid()
    rng = np.random.default_rng(5)
    nx, ny, nz = grid.shape_xyz
    ijk = torch.tensor(rng.integers(1, [nx - 1, ny - 1, nz - 1], size=(200, 3)), dtype=torch.float32)
    centres = grid.origin + H * ijk
    rot, t = grid.pose[:3, :3], grid.pose[:3, 3]
    _, grad = query(grid, centres @ rot.T + t)
    grad_obj = grad @ rot  # back to object axes
    for axis in range(3):
        step = torch.zeros(3)
        step[axis] = H
        plus, _ = query(grid, (centres + step) @ rot.T + t)
        minus, _ = query(grid, (centres - step) @ rot.T + t)
        assert torch.allclose(grad_obj[:, axis], (plus - minus) / (2 * H), atol=1e-4)


def test_gradients_agree_with_finite_differences_and_the_analytic_normal() -> None:
    grid = _posed_box_grid()
    pts = torch.tensor(_samples(np.array([0.55, 0.05, 0.02]), np.array([0.85, 0.35, 0.2]), 3000, seed=6))
    value, grad = query(grid, pts)
    smooth = (value > 0.01) & (value < grid.truncation - 0.01)
    eps = 1e-3
    steps = torch.eye(3, dtype=pts.dtype) * eps
    fd = torch.stack([(query(grid, pts + e)[0] - query(grid, pts - e)[0]) / (2 * eps) for e in steps], 1)
    diff = (fd - grad)[smooth].norm(dim=1)
    assert float(diff.median()) < 0.05 and float(torch.quantile(diff, 0.95)) < 0.3
    assert float(grad[smooth].norm(dim=1).median()) == pytest.approx(1.0, abs=0.02)  # |∇d| = 1 off the surface


def test_autograd_through_the_value_matches_the_stored_gradient() -> None:
    grid = _posed_box_grid()
    pts = torch.tensor(_samples(np.array([0.55, 0.05, 0.02]), np.array([0.85, 0.35, 0.2]), 500, seed=7))
    pts.requires_grad_(True)
    value, grad = query(grid, pts)
    (auto,) = torch.autograd.grad(value.sum(), pts)
    assert auto.dtype == torch.float64 and torch.allclose(auto, grad)
    exact_value, _ = query(grid, pts, exact_autograd=True)
    (trilinear,) = torch.autograd.grad(exact_value.sum(), pts)
    inband = value.detach().abs() < grid.truncation - 0.01
    # the trilinear derivative differs from the interpolated central differences by the interpolation error
    assert float((trilinear - grad)[inband].norm(dim=1).median()) < 0.1


# ----------------------------------------------------------------------------- poses and scenes


def test_posed_grid_answers_like_a_grid_built_at_that_pose() -> None:
    half = np.array([0.04, 0.03, 0.06])
    pose_a, pose_b = _pose((0.5, -0.3, 0.06), yaw=0.2), _pose((0.9, 0.4, 0.06), yaw=-1.1)
    cloud = box_cloud(half)
    grid_a = build_object_sdf(cloud @ pose_a[:3, :3].T + pose_a[:3, 3], pose_a, SMALL)
    moved = grid_a.with_pose(pose_b)
    built = build_object_sdf(cloud @ pose_b[:3, :3].T + pose_b[:3, 3], pose_b, SMALL)
    assert moved.volume.data_ptr() == grid_a.volume.data_ptr()  # nothing recomputed
    pts = torch.tensor(_samples(np.array([0.75, 0.25, 0.0]), np.array([1.05, 0.55, 0.2]), 5000, seed=8))
    v_moved, g_moved = query(moved, pts)
    v_built, g_built = query(built, pts)
    assert torch.allclose(v_moved, v_built, atol=1e-5) and torch.allclose(g_moved, g_built, atol=1e-3)


def _scene_of_two() -> tuple[SceneSDF, SDFGrid]:
    box = box_cloud(np.array([0.03, 0.03, 0.05]))
    grid = build_object_sdf(box + [0.5, 0.0, 0.05], _pose((0.5, 0.0, 0.05)), SMALL)
    scene = SceneSDF([TablePlane((0.7, 0.0), (0.8, 0.6), 0.0)], truncation=SMALL.truncation)
    scene.add(grid, name="a")
    scene.add(grid, _pose((0.8, 0.15, 0.05)), name="b")
    return scene, grid


def test_adding_an_object_changes_only_what_it_should() -> None:
    scene, grid = _scene_of_two()
    pts = torch.tensor(_samples(np.array([0.3, -0.3, 0.0]), np.array([1.1, 0.3, 0.25]), 20_000, seed=9))
    before, _ = scene.query(pts)
    new_pose = _pose((0.75, -0.2, 0.05), yaw=0.7)
    scene.add(grid, new_pose, name="c")
    after, grad = scene.query(pts)
    own, own_grad = query(grid.with_pose(new_pose), pts)
    assert torch.allclose(after, torch.minimum(before, own))
    far = own >= SMALL.truncation
    assert far.any() and torch.equal(after[far], before[far])
    assert torch.equal(grad[(own < before)], own_grad[(own < before)])
    scene.remove("c")
    assert torch.equal(scene.query(pts)[0], before)


def test_scene_soft_min_is_a_smooth_lower_bound() -> None:
    scene, _ = _scene_of_two()
    pts = torch.tensor(_samples(np.array([0.4, -0.1, 0.0]), np.array([0.9, 0.25, 0.15]), 2000, seed=10))
    pts.requires_grad_(True)
    hard, _ = scene.query(pts)
    tau = 0.005
    soft, grad = scene.query(pts, temperature=tau)
    assert torch.all(soft <= hard + 1e-9) and torch.all(soft >= hard - tau * math.log(len(scene)) - 1e-9)
    (auto,) = torch.autograd.grad(soft.sum(), pts)
    assert torch.allclose(auto, grad, atol=1e-6)
    values = torch.tensor([[0.1, 0.2, 0.02]])
    assert float(soft_min(values, 1e-4)) == pytest.approx(0.02, abs=1e-6)


def test_points_outside_every_grid_get_the_truncation() -> None:
    scene, _ = _scene_of_two()
    far = torch.tensor([[3.0, 3.0, 1.0], [-2.0, 0.0, 0.5]])
    value, grad = scene.query(far)
    assert torch.all(value == SMALL.truncation) and torch.all(grad == 0)
    assert float(SceneSDF().query(far)[0][0]) == pytest.approx(0.15)


def test_table_plane_is_a_solid_prism_under_its_top() -> None:
    table = TablePlane((0.0, 0.0), (1.0, 0.6), 0.1)
    pts = torch.tensor(
        [[0.0, 0.0, 0.3], [0.0, 0.0, 0.05], [0.7, 0.0, 0.1], [0.7, 0.0, -0.5], [0.45, 0.0, 0.0], [0.8, 0.5, 0.5]],
        dtype=torch.float64,
        requires_grad=True,
    )
    value, grad = table.signed_distance(pts)
    expected = [0.2, -0.05, 0.2, 0.2, -0.05, math.sqrt(0.3**2 + 0.2**2 + 0.4**2)]
    assert torch.allclose(value.detach(), torch.tensor(expected, dtype=torch.float64))
    (auto,) = torch.autograd.grad(value.sum(), pts)
    assert torch.allclose(auto, grad)
    assert torch.allclose(grad[3], torch.tensor([1.0, 0.0, 0.0], dtype=torch.float64))


# ----------------------------------------------------------------------------- config and devices


def test_sdf_config_is_checked() -> None:
    problems = check(Config(sdf=SDFConfig(method="chamfer", truncation=0.001, device="gpu")))
    fields = {p.field for p in problems}
    assert {"sdf.method", "sdf.truncation", "sdf.device"} <= fields
    assert not [p for p in check(Config()) if p.field.startswith("sdf")]


def test_grid_moves_between_devices_and_reports_its_size() -> None:
    grid = build_object_sdf(box_cloud(np.array([0.02, 0.02, 0.02])) + [0.5, 0, 0.02], _pose((0.5, 0, 0.02)), SMALL)
    copy = grid.to("cpu")
    assert copy.nbytes == 4 * 4 * math.prod(grid.shape_xyz)
    assert torch.equal(copy.volume, grid.volume)
    corners = grid.corners_world()
    assert corners.shape == (8, 3) and float(corners[:, 2].min()) == pytest.approx(-2 * H, abs=1e-6)


def test_slice_picture_is_written(tmp_path: object) -> None:
    from pathlib import Path

    from jointpnp_cli.viz.sdf import save_sdf_slice_png

    scene, _ = _scene_of_two()
    hand = torch.tensor([[0.6, 0.0, 0.05], [0.5, 0.0, 0.05]])
    out = save_sdf_slice_png(scene, Path(str(tmp_path)) / "slice.png", z=0.05, hand_points_world=hand, step=0.005)
    assert out.exists() and out.stat().st_size > 10_000


def test_scene_from_clouds_extrudes_each_object_to_the_table_under_it() -> None:
    from jointpnp_cli.mapping.scene_sdf import build_scene_sdf

    box = box_cloud(np.array([0.03, 0.03, 0.05]))
    tables = [TablePlane((0.5, 0.0), (0.4, 0.4), 0.0), TablePlane((0.5, 1.0), (0.4, 0.4), 0.2)]
    objects = {
        "low": (box + [0.5, 0.0, 0.05], _pose((0.5, 0.0, 0.05))),
        "high": (box + [0.5, 1.0, 0.25], _pose((0.5, 1.0, 0.25))),
    }
    scene = build_scene_sdf(objects, tables, SMALL)
    assert set(scene.grids) == {"low", "high"} and len(scene) == 4
    inside = torch.tensor([[0.5, 0.0, 0.03], [0.5, 1.0, 0.23]])
    assert torch.all(scene.query(inside)[0] < -0.02)  # filled down to each one's own table


def test_points_under_the_table_are_dropped_not_stacked_on_the_border() -> None:
    half = np.array([0.03, 0.03, 0.04])
    cloud = np.concatenate([box_cloud(half) + [0.5, 0, 0.04], [[0.5, 0.0, -0.05]]])  # one stray point under the table
    grid = build_object_sdf(cloud, _pose((0.5, 0, 0.04)), SMALL)
    assert float(grid.values[0].min()) > 0.0  # the bottom layer (under the table) holds no occupancy
