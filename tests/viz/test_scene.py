"""Pictures: the scene render (with and without clouds), voxel projections and the camera contact sheet."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.perception.sense import Observation, sense
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TargetSpec, TaskSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.viz.scene import render_camera, render_scene, save_frames_png, save_voxels_png, visible_pixels

pytestmark = pytest.mark.sim


def _small_cfg() -> Config:
    cfg = Config()
    cfg.sim.render.width, cfg.sim.render.height = 480, 360
    return cfg


@pytest.fixture(scope="module")
def world() -> Iterator[World]:
    tables = (
        TableSpec("pick_table", (0.55, -0.45), (0.6, 0.5), 0.0),
        TableSpec("place_table", (0.7, 0.45), (0.8, 0.6), 0.0),
    )
    objects = (
        ObjectSpec("pick", "ycb/cracker_box", "pick_table", (0.5, -0.4), 0.3, "pick"),
        ObjectSpec("c1", "ycb/chips_can", "place_table", (0.85, 0.55)),
    )
    task = TaskSpec(cost="target", region="place_table", target=TargetSpec((1.05, 0.7)))
    scene = SceneSpec("viz_test", "custom", 0, tables, objects, task)
    with World.build(scene, _small_cfg()) as w:
        yield w


@pytest.fixture(scope="module")
def obs(world: World) -> Observation:
    return sense(world, _small_cfg(), np.random.default_rng(0))


def _read(path: Path) -> np.ndarray:
    img = matplotlib.image.imread(path)
    return np.asarray(img[..., :3])


def test_render_scene_with_clouds(world: World, obs: Observation, tmp_path: Path) -> None:
    cfg = _small_cfg()
    plain = render_scene(world, cfg, tmp_path / "plain.png")
    clouds = render_scene(world, cfg, tmp_path / "sub" / "clouds.png", clouds=obs)
    assert clouds == tmp_path / "sub" / "clouds.png" and clouds.stat().st_size > 20_000
    a, b = _read(plain), _read(clouds)
    assert a.shape[:2] == b.shape[:2] and a.shape[0] > 360 and a.shape[1] == 480
    assert a.std() > 0.05  # not a blank picture
    changed = np.abs(a - b).max(-1) > 0.1
    assert changed.sum() > 300  # the clouds (and legend) are drawn over the picture


def test_cloud_points_are_drawn_where_the_render_sees_them(world: World, obs: Observation) -> None:
    from jointpnp_cli.sim.camera import capture

    frame = capture(world.client, render_camera(_small_cfg().sim.render))
    uv, vis = visible_pixels(frame, obs.Z_O.points)
    assert vis.mean() > 0.5  # most of the pick object's points face the render camera too
    pix = np.round(uv[vis]).astype(int)
    hits = frame.seg[pix[:, 1], pix[:, 0]] == world.body_ids["pick"]
    assert hits.mean() > 0.8  # and land on the pick object's pixels


def test_voxel_and_frame_pictures(obs: Observation, tmp_path: Path) -> None:
    vox = save_voxels_png(obs.voxels, tmp_path / "vox.png")
    img = _read(vox)
    assert img.shape[0] > 200 and img.shape[1] > 600 and (img.mean(-1) < 0.2).mean() > 0.01  # black voxels
    sheet = _read(save_frames_png(obs.frames, tmp_path / "frames.png"))
    assert sheet.shape[0] > 1.5 * sheet.shape[1] and sheet.std() > 0.05  # 6 cameras, one row each
