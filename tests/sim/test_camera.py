"""Simulated depth cameras: matrices, back-projection onto analytic surfaces, projection, placement, noise."""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator

import numpy as np
import pybullet
import pytest
from pybullet_utils.bullet_client import BulletClient

from jointpnp_cli.config import CameraConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.scene.spec import CameraSpec, ObjectSpec, SceneSpec, TableSpec, TaskSpec
from jointpnp_cli.sim.camera import (
    EGL_OFFSET,
    TINY_OFFSET,
    Camera,
    capture,
    default_cameras,
    egl_loaded,
    frame_points,
    load_egl,
    scene_cameras,
)

TABLE_HALF = (0.5, 0.4, 0.05)  # the test table: a box whose top is z = 0, centred at (0.6, 0)
BOX_HALF = (0.04, 0.03, 0.1)  # a box standing on it at (0.6, 0.1)
BOX_POS = (0.6, 0.1, 0.1)
CAMERAS = [
    Camera(eye=(1.4, 0.3, 0.8), target=(0.6, 0.0, 0.0)),
    Camera(eye=(0.2, -0.7, 0.6), target=(0.6, 0.1, 0.05), up=(0.3, 1.0, 0.2), width=200, height=150),
]


def _box(c: BulletClient, half: tuple[float, ...], pos: tuple[float, ...], mass: float = 0.0) -> int:
    col = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
    vis = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=half)
    return int(c.createMultiBody(mass, col, vis, basePosition=pos))


def _scene_client(egl: bool = False) -> tuple[BulletClient, int, int]:
    c = BulletClient(connection_mode=pybullet.DIRECT)
    if egl and not load_egl(c):
        c.disconnect()
        pytest.skip("EGL renderer plugin not available")
    table = _box(c, TABLE_HALF, (0.6, 0.0, -TABLE_HALF[2]))
    box = _box(c, BOX_HALF, BOX_POS)
    return c, table, box


@pytest.fixture(scope="module")
def sim() -> Iterator[tuple[BulletClient, int, int]]:
    c, table, box = _scene_client()
    yield c, table, box
    c.disconnect()


def test_matrices_match_pybullet() -> None:
    cam = CAMERAS[1]
    view = pybullet.computeViewMatrix(cam.eye, cam.target, cam.up)
    proj = pybullet.computeProjectionMatrixFOV(cam.fov_deg, cam.width / cam.height, cam.near, cam.far)
    np.testing.assert_allclose(cam.view_matrix(), np.reshape(view, (4, 4), order="F"), atol=1e-6)
    np.testing.assert_allclose(cam.projection_matrix(), np.reshape(proj, (4, 4), order="F"), atol=1e-6)
    k = cam.intrinsics()
    assert k[0, 0] == pytest.approx(k[1, 1]) and k[0, 2] == cam.width / 2 and k[1, 2] == cam.height / 2


def _inside_table(points: np.ndarray, margin: float = 0.005) -> np.ndarray:
    """Mask of points over the test table's top face, away from its edges (so not on its side faces)."""
    inside_x = np.abs(points[:, 0] - 0.6) < TABLE_HALF[0] - margin
    return inside_x & (np.abs(points[:, 1]) < TABLE_HALF[1] - margin)


def _top_and_side(points: np.ndarray, margin: float = 0.005) -> tuple[np.ndarray, np.ndarray]:
    """Points on the test box's top face (z = 0.2) and on its +x face (x = 0.64), away from the edges."""
    rel = points - np.array(BOX_POS)
    hx, hy, hz = BOX_HALF
    in_y = np.abs(rel[:, 1]) < hy - margin
    top = in_y & (np.abs(rel[:, 0]) < hx - margin) & (rel[:, 2] > hz - margin)
    side = in_y & (rel[:, 0] > hx - margin) & (np.abs(rel[:, 2]) < hz - margin)
    return points[top], points[side]


@pytest.mark.sim
@pytest.mark.parametrize("cam", CAMERAS, ids=["upright", "rolled"])
def test_depth_to_world_on_table_plane_and_box_faces(sim: tuple[BulletClient, int, int], cam: Camera) -> None:
    c, table, box = sim
    frame = capture(c, cam)
    assert frame.sample_offset == TINY_OFFSET
    assert frame.rgb.shape == (cam.height, cam.width, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth_m.dtype == np.float32 and frame.seg.dtype == np.int32
    assert set(np.unique(frame.seg)) == {-1, table, box}
    assert np.all(np.isinf(frame.depth_m[frame.seg == -1]))
    table_pts = frame_points(frame, frame.seg == table)
    on_top = table_pts[_inside_table(table_pts)]
    assert len(on_top) > 1000
    assert np.abs(on_top[:, 2]).max() < 1e-3
    top, side = _top_and_side(frame_points(frame, frame.seg == box))
    assert len(top) > 20
    assert np.abs(top[:, 2] - 2 * BOX_HALF[2]).max() < 1e-3
    if cam is CAMERAS[0]:  # the first camera sees the +x face
        assert len(side) > 20
        assert np.abs(side[:, 0] - (BOX_POS[0] + BOX_HALF[0])).max() < 1e-3


@pytest.mark.sim
def test_egl_renderer_back_projects_to_the_same_surfaces() -> None:
    c, table, _ = _scene_client(egl=True)
    try:
        frame = capture(c, CAMERAS[1], renderer="opengl")
        assert egl_loaded(c) and frame.sample_offset == EGL_OFFSET
        pts = frame_points(frame, frame.seg == table)
        on_top = pts[_inside_table(pts)]
        assert len(on_top) > 1000 and np.abs(on_top[:, 2]).max() < 1e-3
    finally:
        c.disconnect()


@pytest.mark.sim
def test_egl_is_not_loaded_into_a_client_with_bodies() -> None:
    fresh = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        _box(fresh, BOX_HALF, BOX_POS)
        with pytest.warns(RuntimeWarning, match="before any body"):
            frame = capture(fresh, CAMERAS[0], renderer="opengl")
        assert not egl_loaded(fresh) and frame.sample_offset == TINY_OFFSET
        assert np.any(frame.seg >= 0)  # still rendered (by TinyRenderer)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # warned once per client only
            capture(fresh, CAMERAS[0], renderer="opengl")
    finally:
        fresh.disconnect()


@pytest.mark.sim
def test_projection_round_trip_and_known_point(sim: tuple[BulletClient, int, int]) -> None:
    c, _, box = sim
    cam = CAMERAS[0]
    frame = capture(c, cam)
    hit = np.isfinite(frame.depth_m)
    pts = frame_points(frame)
    uv, depth = frame.pixel_coords(pts)
    rows, cols = np.nonzero(hit)
    np.testing.assert_allclose(uv, np.stack([cols, rows], 1), atol=1e-3)
    np.testing.assert_allclose(depth, frame.depth_m[hit], rtol=1e-5)
    top_centre = np.array([[BOX_POS[0], BOX_POS[1], 2 * BOX_HALF[2]]])
    u, v = frame.pixel_coords(top_centre)[0][0]
    assert frame.seg[round(v), round(u)] == box
    uv, _ = cam.project(np.array([cam.target]))
    assert tuple(uv[0]) == pytest.approx((cam.width / 2, cam.height / 2))


def _scene(cameras: tuple[CameraSpec, ...] | None = None) -> SceneSpec:
    tables = (
        TableSpec("pick_table", (0.55, -0.45), (0.6, 0.5), 0.0),
        TableSpec("place_table", (0.7, 0.45), (0.8, 0.6), 0.05),
    )
    obj = ObjectSpec("pick", "ycb/sugar_box", "pick_table", (0.5, -0.4), role="pick")
    task = TaskSpec(cost="pack", region="place_table")
    return SceneSpec("t", "custom", 0, tables, (obj,), task, cameras)


@pytest.mark.parametrize("per_table", [2, 3])
def test_default_cameras_look_at_their_table_from_the_far_side(per_table: int) -> None:
    cfg = CameraConfig(per_table=per_table)
    scene = _scene()
    cams = default_cameras(scene, cfg)
    assert len(cams) == per_table * len(scene.tables)
    for i, cam in enumerate(cams):
        table = scene.tables[i // per_table]
        centre = np.array([*table.center, table.top_z])
        assert cam.target == pytest.approx(tuple(centre))
        eye = np.array(cam.eye)
        assert np.hypot(*(eye[:2] - centre[:2])) == pytest.approx(cfg.distance)
        assert eye[2] == pytest.approx(table.top_z + cfg.height_above)
        uv, depth = cam.project(centre[None])
        assert tuple(uv[0]) == pytest.approx((cfg.width / 2, cfg.height / 2)) and depth[0] > 0
        to_robot = -centre[:2]  # the robot base is the world origin
        assert np.dot(eye[:2] - centre[:2], to_robot) < 0  # the camera is on the side away from the robot
        corners = np.array([[x, y, table.top_z] for x in table.bounds()[:2] for y in table.bounds()[2:]])
        uv, _ = cam.project(corners)
        assert np.all((uv >= 0) & (uv <= [cfg.width, cfg.height]))  # the whole table top is in view


def test_scene_cameras_explicit_or_default() -> None:
    spec = CameraSpec(eye=(1.5, 0.0, 1.0), target=(0.5, 0.0, 0.0), fov=40.0, width=64, height=48)
    cfg = Config()
    (cam,) = scene_cameras(_scene((spec,)), cfg)
    assert cam == Camera((1.5, 0.0, 1.0), (0.5, 0.0, 0.0), (0.0, 0.0, 1.0), 40.0, 64, 48, 0.05, 4.0)
    assert scene_cameras(_scene(), cfg) == default_cameras(_scene(), cfg.sim.camera)
    assert math.isclose(cam.intrinsics()[1, 1], 24 / math.tan(math.radians(20)))


@pytest.mark.sim
def test_depth_noise_has_the_configured_std(sim: tuple[BulletClient, int, int]) -> None:
    c, _, _ = sim
    cam = CAMERAS[0]
    clean = capture(c, cam)
    noisy = capture(c, cam, rng=np.random.default_rng(1), noise_std=0.004)
    again = capture(c, cam, rng=np.random.default_rng(1), noise_std=0.004)
    hit = np.isfinite(clean.depth_m)
    diff = noisy.depth_m[hit].astype(np.float64) - clean.depth_m[hit]
    assert diff.std() == pytest.approx(0.004, rel=0.03) and abs(diff.mean()) < 2e-4
    assert np.array_equal(np.isfinite(noisy.depth_m), hit)  # background stays background
    assert np.array_equal(noisy.depth_m, again.depth_m)  # same generator seed, same noise
    with pytest.raises(ValueError, match="Generator"):
        capture(c, cam, noise_std=0.004)
