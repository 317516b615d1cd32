"""Object library: built-in sizes, name resolution, PyBullet bodies that rest upright, ground-truth meshes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet
import pytest
import trimesh
from pybullet_utils.bullet_client import BulletClient

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import quat_from_euler, tilt_angle, yaw_quat
from jointpnp_cli.scene.library import BUILTINS, MAX_PARTS, NOMINAL_EXTENTS, SUITE_RANDOM_URDFS
from jointpnp_cli.scene.meshes import model_mesh
from jointpnp_cli.scene.objects import check_model, resolve_model
from jointpnp_cli.scene.spec import parse_scene
from jointpnp_cli.sim.bodies import spawn_object
from jointpnp_cli.sim.world import World

PYBULLET_MODELS = ["pybullet/random_urdfs/123", "pybullet/duck_vhacd.urdf", "pybullet/objects/mug.urdf"]


# ----------------------------------------------------------------------------- catalogue


def test_at_least_14_builtins_with_distinct_colours() -> None:
    assert len(BUILTINS) >= 14
    colours = [b.rgba for b in BUILTINS.values()]
    assert len(set(colours)) == len(colours)


@pytest.mark.parametrize("name", sorted(NOMINAL_EXTENTS))
def test_builtin_extents_match_ycb_sizes(name: str) -> None:
    model = resolve_model(f"ycb/{name}")
    assert np.allclose(model.extents, NOMINAL_EXTENTS[name], atol=0.003), model.extents


@pytest.mark.parametrize("name", sorted(BUILTINS))
def test_builtin_body_frame_is_its_bounding_box_centre(name: str) -> None:
    model = resolve_model(f"ycb/{name}")
    mesh = model_mesh(model)
    lo, hi = mesh.bounds
    assert np.allclose(lo, -np.asarray(model.extents) / 2, atol=5e-4)
    assert np.allclose(hi, np.asarray(model.extents) / 2, atol=5e-4)
    assert mesh.is_volume and 0.01 < model.mass < 2.0 and len(model.collision) <= MAX_PARTS
    assert model.rest_offset_z == pytest.approx(model.extents[2] / 2)


def test_graspable_picks_are_narrow_somewhere() -> None:
    from jointpnp_cli.scene.generate import PACK_PICKS, TARGET_PICKS

    for name in {*TARGET_PICKS, *PACK_PICKS}:
        assert min(resolve_model(name).extents[:2]) <= 0.11, name


def test_scale_and_mass_override() -> None:
    base = resolve_model("ycb/soup_can")
    big = resolve_model("ycb/soup_can", scale=2.0)
    heavy = resolve_model("ycb/soup_can", mass=1.5)
    assert np.allclose(big.extents, np.multiply(base.extents, 2.0))
    assert big.mass == pytest.approx(base.mass * 8) and heavy.mass == 1.5


# ----------------------------------------------------------------------------- names


@pytest.mark.parametrize("model", ["ycb/sugar_box", "ycb/mug", *PYBULLET_MODELS, "pybullet/cube_small.urdf"])
def test_check_model_accepts(model: str) -> None:
    assert check_model(model, Path.cwd()) is None


@pytest.mark.parametrize(
    ("model", "phrase"),
    [
        ("ycb/unicorn", "ycb/<name> (one of: bleach_cleanser"),
        ("unicorn", "pybullet/<path"),
        ("pybullet/no/such/thing", "pybullet_data"),
        ("pybullet/toys/concave_box.urdf", "loadURDF failed"),
        ("meshes/missing.obj", "an existing .obj/.stl file"),
    ],
)
def test_check_model_rejects_with_what_was_expected(model: str, phrase: str) -> None:
    expected = check_model(model, Path.cwd())
    assert expected is not None and phrase in expected


def _write_mesh(folder: Path, suffix: str) -> Path:
    path = folder / f"thing{suffix}"
    box = trimesh.creation.box(extents=(0.08, 0.05, 0.12))
    box.apply_translation((1.0, 2.0, 3.0))  # off-centre on purpose: the body frame is re-centred
    box.export(path)
    return path


@pytest.mark.parametrize("suffix", [".obj", ".stl"])
def test_user_mesh_resolves_relative_to_the_scene_folder(tmp_path: Path, suffix: str) -> None:
    _write_mesh(tmp_path, suffix)
    assert check_model(f"thing{suffix}", tmp_path) is None
    model = resolve_model(f"thing{suffix}", base_dir=tmp_path)
    assert np.allclose(model.extents, (0.08, 0.05, 0.12), atol=1e-6)
    assert model.kind == "mesh" and model.collision[0].hull
    assert model.mass == pytest.approx(0.08 * 0.05 * 0.12 * 400.0)
    scaled = resolve_model(f"thing{suffix}", scale=0.5, mass=0.2, base_dir=tmp_path)
    assert np.allclose(scaled.extents, (0.04, 0.025, 0.06), atol=1e-6) and scaled.mass == 0.2
    assert np.allclose(model_mesh(model, collision=True).bounds, [[-0.04, -0.025, -0.06], [0.04, 0.025, 0.06]])


# ----------------------------------------------------------------------------- PyBullet


def _one_table_scene(models: list[str], spacing: float = 0.3) -> object:
    objects = [
        {"name": f"o{i}", "model": m, "on": "t", "xy": [0.2 + spacing * (i % 6), -0.8 + spacing * (i // 6)],
         "yaw": 0.4 * i, "role": "pick" if i == 0 else "clutter"}
        for i, m in enumerate(models)
    ]  # fmt: skip
    data = {
        "name": "library",
        "tables": [{"name": "t", "center": [1.0, 0.4], "size": [2.2, 2.8]}],
        "objects": objects,
        "task": {"cost": "target", "target": {"xy": [0.0, 0.0]}, "region": "t"},
    }
    return parse_scene(data)


@pytest.mark.sim
def test_every_builtin_and_file_model_rests_upright_where_placed(tmp_path: Path) -> None:
    _write_mesh(tmp_path, ".obj")
    suite_blobs = [f"pybullet/random_urdfs/{k:03d}" for k in SUITE_RANDOM_URDFS]
    models = [f"ycb/{n}" for n in BUILTINS] + suite_blobs + [str(tmp_path / "thing.obj"), "pybullet/objects/mug.urdf"]
    scene = _one_table_scene(models)
    cfg = compose()
    with World.build(scene, cfg, robot=False, settle=False) as world:
        world.step(round(1.5 / cfg.sim.physics.time_step))  # no early stop: slow tipping shows
        assert world.interpenetrations() == []
        for obj in scene.objects:  # type: ignore[attr-defined]
            model = resolve_model(obj.model)
            pose = world.object_pose(obj.name)
            assert np.hypot(*(pose.position[:2] - obj.xy)) < 1e-3, obj.model
            assert math.degrees(tilt_angle(pose.quat)) < 1.0, obj.model
            assert pose.position[2] == pytest.approx(model.rest_offset_z, abs=1e-3), obj.model
            assert world.object_speed(obj.name) < cfg.sim.physics.rest_speed, obj.model


@pytest.mark.sim
@pytest.mark.parametrize("model_name", [*PYBULLET_MODELS, "ycb/mustard_bottle", "ycb/mug"])
def test_spawned_body_frame_and_dynamics(model_name: str) -> None:
    physics = PhysicsConfig()
    model = resolve_model(model_name)
    client = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        body = spawn_object(client, model, (0.3, 0.2, 0.5), (0.0, 0.0, 0.0, 1.0), physics)
        pos, _ = client.getBasePositionAndOrientation(body)
        lo, hi = client.getAABB(body)
        assert np.allclose(pos, (0.3, 0.2, 0.5), atol=1e-9)  # base frame = body frame
        assert np.allclose((np.add(lo, hi)) / 2, pos, atol=2e-3)  # … = the bounding-box centre
        assert np.allclose(np.subtract(hi, lo), model.extents, atol=6e-3)  # AABB pads meshes a little
        info = client.getDynamicsInfo(body, -1)
        assert info[0] == pytest.approx(model.mass) and info[1] == pytest.approx(physics.object_friction)
        assert info[8] == pytest.approx(physics.contact_damping) and info[9] == pytest.approx(physics.contact_stiffness)
        if model.kind == "builtin":  # no part dropped (a mesh file becomes one shape per object group)
            assert len(client.getCollisionShapeData(body, -1)) == len(model.collision)
    finally:
        client.disconnect()


@pytest.mark.sim
@pytest.mark.parametrize("name", ["cracker_box", "mustard_bottle", "mug", "cup_small", "softball", "chips_can"])
def test_rendered_and_collision_surfaces_lie_on_model_mesh(name: str) -> None:
    """Ground truth: rendered depth points and ray hits on the collision shape lie on model_mesh."""
    model = resolve_model(f"ycb/{name}")
    mesh = model_mesh(model)
    client = BulletClient(connection_mode=pybullet.DIRECT)
    try:
        body = spawn_object(client, model, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), PhysicsConfig())
        rendered = _rendered_points(client, body, eye=(0.35, -0.25, 0.3))
        rng = np.random.default_rng(0)
        dirs = rng.normal(size=(300, 3))
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        hits = client.rayTestBatch((dirs * 0.5).tolist(), (-dirs * 0.5).tolist())
        ray_points = np.array([h[3] for h in hits if h[0] == body])
    finally:
        client.disconnect()
    assert len(rendered) > 500 and len(ray_points) > 200
    # Bullet's ray test against cylinders is ≈ 1 mm approximate; rendering is exact to the facets
    for points, tol in ((rendered, 1e-3), (ray_points, 1.2e-3)):
        _, dist, _ = trimesh.proximity.closest_point(mesh, points)
        assert np.percentile(dist, 99) < tol, (name, np.percentile(dist, 99))


def _rendered_points(client: BulletClient, body: int, eye: tuple[float, float, float]) -> np.ndarray:
    """World points of the pixels of ``body`` in a TinyRenderer depth image looking at the origin."""
    w, h, near, far = 320, 240, 0.05, 2.0
    view = client.computeViewMatrix(eye, (0, 0, 0), (0, 0, 1))
    proj = client.computeProjectionMatrixFOV(50.0, w / h, near, far)
    _, _, _, depth, seg = client.getCameraImage(w, h, view, proj, renderer=pybullet.ER_TINY_RENDERER)
    depth, seg = np.reshape(depth, (h, w)), np.reshape(seg, (h, w))
    v, u = np.nonzero(seg == body)
    # TinyRenderer samples pixel (u, v) at its corner (u, v + 1) (see sim/camera.py)
    ndc = np.stack([2 * u / w - 1, 1 - 2 * (v + 1) / h, 2 * depth[v, u] - 1, np.ones_like(u, dtype=float)], 1)
    clip_to_world = np.linalg.inv(np.reshape(proj, (4, 4)).T @ np.reshape(view, (4, 4)).T)
    world = ndc @ clip_to_world.T
    return world[:, :3] / world[:, 3:]


@pytest.mark.parametrize("name", [*(f"ycb/{n}" for n in BUILTINS), *PYBULLET_MODELS, "pybullet/soccerball.urdf"])
def test_rest_offset_is_the_depth_of_the_turned_shape(name: str) -> None:
    """Upright (any yaw) it is half the height plus the hull margin; turned, the lowest point of the turned
    collision shape: for a model turned upside down the same, on its side half its y extent (bounding box)."""
    model = resolve_model(name)
    for yaw in (0.0, 0.7, -2.5):
        assert model.rest_offset(yaw_quat(yaw)) == pytest.approx(model.rest_offset_z, abs=1e-9)
    assert model.rest_offset(quat_from_euler(math.pi, 0.0, 0.4)) == pytest.approx(model.rest_offset_z, abs=1e-9)
    on_side = model.rest_offset(quat_from_euler(math.pi / 2, 0.0, 0.0))
    assert on_side == pytest.approx(model.extents[1] / 2 + model.margin, abs=1e-9)


def test_rest_offset_of_a_tilted_box_and_ball() -> None:
    box = resolve_model("ycb/cracker_box")  # one box part
    dx, _, dz = box.extents
    tilt = 0.3  # about y: the lowest corner is at depth (dx sin + dz cos) / 2
    expected = (dx * math.sin(tilt) + dz * math.cos(tilt)) / 2
    assert box.rest_offset(quat_from_euler(0.0, tilt, 1.1)) == pytest.approx(expected, abs=1e-9)
    ball = resolve_model("pybullet/soccerball.urdf")
    assert ball.rest_offset(quat_from_euler(0.3, -1.2, 2.0)) == pytest.approx(0.5, abs=1e-9)
