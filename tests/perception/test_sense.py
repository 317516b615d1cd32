"""Perception: object frame, voxel grid and down-sampling on synthetic clouds; sensing a real World."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from jointpnp_cli.config import PerceptionConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose, yaw_quat
from jointpnp_cli.perception.cloud import PointCloud, SensingError, clean_points, voxel_downsample
from jointpnp_cli.perception.object_frame import ObjectFrame, footprint_yaw, object_frame
from jointpnp_cli.perception.sense import Observation, sense
from jointpnp_cli.perception.voxels import voxelize
from jointpnp_cli.scene.meshes import model_mesh
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TargetSpec, TaskSpec
from jointpnp_cli.sim.world import World


def box_surface(dims: tuple[float, ...], centre: np.ndarray, yaw: float, n: int, seed: int = 0) -> np.ndarray:
    """Points (n, 3) uniformly on the five visible faces (not the bottom) of a yawed box standing upright."""
    rng = np.random.default_rng(seed)
    half = np.asarray(dims) / 2
    pts = rng.uniform(-half, half, size=(n, 3))
    face = rng.integers(0, 5, size=n)  # 0..3: ±x, ±y sides; 4: top
    axis = np.where(face < 2, 0, np.where(face < 4, 1, 2))
    sign = np.where((face % 2 == 0) | (face == 4), 1.0, -1.0)
    pts[np.arange(n), axis] = sign * half[axis]
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return pts @ rot.T + centre


# ----------------------------------------------------------------------------- synthetic clouds


@pytest.mark.parametrize("yaw", [0.0, 0.3, -0.7, 1.2, math.pi / 2 + 0.1, 3.0])
def test_object_frame_of_a_yawed_box(yaw: float) -> None:
    dims = (0.16, 0.06, 0.21)
    centre = np.array([0.5, -0.4, 0.105])
    frame = object_frame(PointCloud(box_surface(dims, centre, yaw, 4000)))
    assert -math.pi / 4 <= frame.yaw < math.pi / 4
    np.testing.assert_allclose(frame.pose.position, centre, atol=1e-3)
    # the box axes are relabelled by the nearest world axes: a yaw beyond ±45° swaps dx and dy
    wrapped = (yaw + math.pi / 4) % (math.pi / 2) - math.pi / 4
    swapped = round((yaw - wrapped) / (math.pi / 2)) % 2 == 1
    expect = (dims[1], dims[0], dims[2]) if swapped else dims
    np.testing.assert_allclose(frame.dims, expect, atol=1e-3)
    assert frame.yaw == pytest.approx(wrapped, abs=1e-3)


def test_world_aligned_frame_is_the_aabb() -> None:
    pts = box_surface((0.16, 0.06, 0.21), np.array([0.5, -0.4, 0.105]), 0.3, 4000)
    frame = object_frame(pts, "world")
    assert frame.yaw == 0.0
    np.testing.assert_allclose(frame.dims, np.ptp(pts, axis=0))
    np.testing.assert_allclose(frame.pose.position, (pts.min(0) + pts.max(0)) / 2)
    with pytest.raises(ValueError, match="frame_yaw"):
        object_frame(pts, "pca")
    with pytest.raises(SensingError):
        object_frame(np.zeros((0, 3)))


def test_footprint_yaw_degenerate_inputs() -> None:
    assert footprint_yaw(np.zeros((2, 2))) == 0.0
    assert footprint_yaw(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])) == 0.0  # collinear


def test_frame_round_trip() -> None:
    frame = ObjectFrame(Pose(np.array([0.3, 0.2, 0.1]), yaw_quat(0.4)), np.array([0.1, 0.05, 0.2]))
    pts = np.random.default_rng(0).normal(size=(10, 3))
    np.testing.assert_allclose(frame.to_world(frame.to_object(pts)), pts, atol=1e-12)
    assert frame.yaw == pytest.approx(0.4)


@pytest.mark.parametrize("dims", [(0.16, 0.06, 0.21), (0.075, 0.075, 0.25), (0.2, 0.1, 0.05)])
def test_voxel_grid_fills_the_central_block(dims: tuple[float, float, float]) -> None:
    per = PerceptionConfig()
    pts = box_surface(dims, np.array([0.6, 0.1, dims[2] / 2]), 0.2, 20000)
    frame = object_frame(pts)
    grid = voxelize(PointCloud(pts), frame, per)
    assert grid.occupancy.shape == (32, 32, 32) and grid.occupancy.dtype == bool
    assert grid.voxel_size == pytest.approx(max(frame.dims) / 26)
    idx = np.argwhere(grid.occupancy)
    lo, hi = idx.min(0), idx.max(0)
    spans = hi - lo + 1
    big = int(np.argmax(frame.dims))
    assert spans[big] == 26 and lo[big] == 3 and hi[big] == 28
    extent = np.asarray(frame.dims) / grid.voxel_size  # in voxels; unaligned, it touches up to ceil + 1 cells
    assert np.all((spans >= np.floor(extent)) & (spans <= np.ceil(extent) + 1))
    np.testing.assert_allclose((lo + hi + 1) / 2, 16, atol=0.51)  # centred in the grid (±half a voxel)
    centres = grid.voxel_centers()
    assert len(centres) == grid.occupancy.sum()
    assert np.all(np.abs(centres) <= np.asarray(frame.dims) / 2 + grid.voxel_size)
    np.testing.assert_allclose(grid.origin, -16 * grid.voxel_size)
    # every surface point lies in an occupied voxel: world → index → centre is within half a voxel
    near = np.abs(frame.to_object(pts)[:, None, :] - centres[None, ::7, :]).max(-1).min(1)
    assert near.min() <= grid.voxel_size / 2 + 1e-12
    world = grid.voxel_centers(world=True)
    np.testing.assert_allclose(frame.to_object(world), centres, atol=1e-12)


def test_voxelize_drops_points_outside_the_block() -> None:
    frame = ObjectFrame(Pose(np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])), np.array([0.26, 0.1, 0.1]))
    pts = np.array([[0.0, 0.0, 0.0], [0.13, 0.0, 0.0], [-0.13, 0.0, 0.0], [0.2, 0.0, 0.0]])
    grid = voxelize(pts, frame, PerceptionConfig())
    assert grid.occupancy.sum() == 3  # the box extremes are kept (clipped), the far point dropped
    assert grid.occupancy[16, 16, 16] and grid.occupancy[28, 16, 16] and grid.occupancy[3, 16, 16]


def test_outlier_removal_drops_stray_points() -> None:
    surface = box_surface((0.1, 0.1, 0.1), np.zeros(3), 0.0, 3000)
    stray = np.array([[0.3, 0.0, 0.0], [0.0, -0.4, 0.2]])
    per = PerceptionConfig(downsample=0.0, outlier_std_ratio=2.0)
    kept = clean_points(np.concatenate([surface, stray]), per)
    assert len(kept) > 0.9 * len(surface) and np.abs(kept).max() <= 0.05 + 1e-9


def test_voxel_downsample() -> None:
    rng = np.random.default_rng(0)
    pts = rng.uniform(0.0, 0.03, size=(5000, 3))
    out = voxel_downsample(pts, 0.01)
    assert out.shape == (27, 3)  # a 3 × 3 × 3 lattice of 1 cm cells, each the mean of its points
    np.testing.assert_allclose(np.sort(np.unique(np.floor(out / 0.01), axis=0), axis=0).max(0), [2, 2, 2])
    assert voxel_downsample(pts, 0.0) is pts
    assert voxel_downsample(np.zeros((0, 3)), 0.01).shape == (0, 3)


# ----------------------------------------------------------------------------- sensing a World

SCENE_OBJECTS = (
    ("pick", "ycb/sugar_box", "pick_table", (0.52, -0.42), 0.3, "pick"),
    ("can", "ycb/soup_can", "pick_table", (0.68, -0.33), 0.0, "clutter"),
    ("chips", "ycb/chips_can", "place_table", (0.85, 0.55), 0.0, "clutter"),
    ("mug", "ycb/mug", "place_table", (0.6, 0.35), 1.0, "clutter"),
    ("blob", "pybullet/random_urdfs/123", "place_table", (0.75, 0.6), 0.5, "clutter"),
)


def _scene() -> SceneSpec:
    tables = (
        TableSpec("pick_table", (0.55, -0.45), (0.6, 0.5), 0.0),
        TableSpec("place_table", (0.7, 0.45), (0.8, 0.6), 0.0),
    )
    objects = tuple(ObjectSpec(n, m, on, xy, yaw, role) for n, m, on, xy, yaw, role in SCENE_OBJECTS)
    task = TaskSpec(cost="target", region="place_table", target=TargetSpec((1.0, 0.7)))
    return SceneSpec("perception_test", "custom", 0, tables, objects, task)


@pytest.fixture(scope="module")
def world() -> Iterator[World]:
    with World.build(_scene(), Config()) as w:
        yield w


@pytest.fixture(scope="module")
def obs(world: World) -> Observation:
    return sense(world, Config(), np.random.default_rng(0))


def _surface(world: World, name: str) -> trimesh.Trimesh:
    spec = world.scene.object(name)
    mesh = model_mesh(resolve_model(spec.model, spec.scale, spec.mass, world.scene.base_dir))
    mesh.apply_transform(world.object_pose(name).matrix())
    return mesh


def _distance(mesh: trimesh.Trimesh, points: np.ndarray) -> np.ndarray:
    """Unsigned distance (N,) m from points (N, 3) to the surface."""
    return np.asarray(mesh.nearest.on_surface(points)[1])


@pytest.mark.sim
def test_clouds_lie_on_the_true_surfaces_and_only_their_own(world: World, obs: Observation) -> None:
    surfaces = {name: _surface(world, name) for name in world.body_ids}
    samples = {n: cKDTree(trimesh.sample.sample_surface(m, 40000, seed=0)[0]) for n, m in surfaces.items()}
    assert set(obs.objects) == set(world.body_ids)
    for name, cloud in obs.objects.items():
        assert len(cloud) > 300 and cloud.source == name
        own = _distance(surfaces[name], cloud.points[:: max(1, len(cloud) // 600)])
        assert np.median(own) < 1e-3 and np.percentile(own, 99) < 2e-3  # (3 mm down-sampling rounds edges)
        for other, tree in samples.items():
            if other != name:  # no point is near another object (the nearest pair is 13 mm apart)
                assert tree.query(cloud.points)[0].min() > 7e-3  # surface samples are ≤ 2 mm apart


@pytest.mark.sim
def test_z_o_z_e_and_no_table_robot_or_floor_points(world: World, obs: Observation) -> None:
    assert obs.pick == "pick" and obs.Z_O is obs.objects["pick"]
    others = [obs.objects[n] for n in obs.objects if n != "pick"]
    assert len(obs.Z_E) == sum(len(c) for c in others)  # every other object, on either table
    assert obs.Z_E.points[:, 2].min() > 0.0 and obs.Z_O.points[:, 2].min() > 0.0  # nothing of the table tops
    assert len(obs.frames) == 6
    for frame in obs.frames:
        assert world.robot_id not in frame.seg  # the robot was out of view
        assert world.floor_id not in frame.seg  # the floor was hidden
    assert 0.0 < obs.time_s < 5.0


@pytest.mark.sim
def test_sensing_leaves_the_world_as_it_was(world: World) -> None:
    before = {n: world.object_pose(n).position for n in world.body_ids}
    q = world.arm_q()
    base = world.client.getBasePositionAndOrientation(world.robot_id)
    floor = world.client.getVisualShapeData(world.floor_id)
    sense(world, Config(), np.random.default_rng(0))
    assert all(np.allclose(world.object_pose(n).position, p) for n, p in before.items())
    np.testing.assert_allclose(world.arm_q(), q)
    assert world.client.getBasePositionAndOrientation(world.robot_id) == base
    assert world.client.getVisualShapeData(world.floor_id) == floor


@pytest.mark.sim
def test_object_frame_matches_the_upright_box(world: World, obs: Observation) -> None:
    true = world.object_pose("pick")
    extents = np.asarray(resolve_model("ycb/sugar_box").extents)
    frame = obs.object_frame
    # The cameras see the top and the sides down to the table (the hidden bottom face is at the table top), so
    # the partial view bounds the box to well under a millimetre here; 2 mm is the honest tolerance for
    # 320 × 240 views of flat-faced objects (a round or irregular object's box can be off by more).
    np.testing.assert_allclose(frame.pose.position, true.position, atol=2e-3)
    np.testing.assert_allclose(frame.dims, extents, atol=2e-3)
    assert frame.yaw == pytest.approx(0.3, abs=0.02)


@pytest.mark.sim
def test_voxel_grid_of_the_pick_object(obs: Observation) -> None:
    grid = obs.voxels
    assert grid.occupancy.shape == (32, 32, 32) and grid.frame is obs.object_frame
    idx = np.argwhere(grid.occupancy)
    big = int(np.argmax(grid.dims))
    assert idx[:, big].min() == 3 and idx[:, big].max() == 28
    np.testing.assert_allclose((idx.min(0) + idx.max(0) + 1) / 2, 16, atol=1.01)
    assert grid.voxel_size == pytest.approx(max(grid.dims) / 26)


@pytest.mark.sim
def test_depth_noise_and_seeding(world: World) -> None:
    cfg = Config()
    cfg.sim.camera.depth_noise_std = 0.002
    a = sense(world, cfg, np.random.default_rng(5))
    b = sense(world, cfg, np.random.default_rng(5))
    np.testing.assert_array_equal(a.Z_O.points, b.Z_O.points)  # same seed, same observation
    err = _distance(_surface(world, "pick"), a.Z_O.points)
    assert 2e-4 < np.median(err) < 3e-3
    cfg.perception.min_points = 10**6
    with pytest.raises(SensingError, match="pick"):
        sense(world, cfg, np.random.default_rng(5))
