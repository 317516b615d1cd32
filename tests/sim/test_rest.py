"""Objects at rest in any orientation: given by ``rpy`` they rest as given; with ``settle: true`` they are dropped
and come to rest the same way every time; a heavy ball's soft contact sinks in by its weight and is accepted."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import tilt_angle
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import SceneSpec, parse_scene, read_yaml
from jointpnp_cli.sim.check import check_scene_physics, contact_sink, rested_scene, settle_scene, tilt_between
from jointpnp_cli.sim.world import REST_SPIN, World

QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"
BASE: dict[str, Any] = read_yaml(QUICKSTART.read_text())

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose()


def _quickstart_with(**pick: Any) -> SceneSpec:
    """The quickstart with its pick object's fields replaced (a value None removes the field)."""
    data = copy.deepcopy(BASE)
    obj = data["objects"][0]
    for key, value in pick.items():
        obj.pop(key, None)
        if value is not None:
            obj[key] = value
    return parse_scene(data, "rest.yaml", QUICKSTART)


def _still_after(world: World, name: str, seconds: float) -> float:
    """How far (m) ``name`` moves in ``seconds`` more of simulation."""
    before = world.object_pose(name).position
    world.step(round(seconds / world.cfg.sim.physics.time_step))
    return float(np.linalg.norm(world.object_pose(name).position - before))


@pytest.mark.parametrize(
    ("model", "rpy"),
    [("ycb/sugar_box", [math.pi / 2, 0.0, 0.3]), ("ycb/cracker_box", [0.0, -math.pi / 2, 2.0]),
     ("ycb/pudding_box", [math.pi, 0.0, -0.7])],
    ids=["sugar-on-its-side", "cracker-on-its-end", "pudding-upside-down"],
)  # fmt: skip
def test_an_object_given_by_rpy_rests_as_given(cfg: Config, model: str, rpy: list[float]) -> None:
    scene = _quickstart_with(model=model, yaw=None, rpy=rpy)
    obj = scene.pick
    with World.build(scene, cfg, robot=False, settle=False) as world:
        world.step(round(1.5 / cfg.sim.physics.time_step))  # no early stop: slow tipping shows
        pose = world.object_pose(obj.name)
        assert math.degrees(tilt_between(obj.quat, pose.quat)) <= 1.0
        assert np.hypot(*(pose.position[:2] - obj.xy)) < 1e-3
        # its lowest point (the turned collision shape's) lies on the table top
        assert pose.position[2] == pytest.approx(resolve_model(model).rest_offset(obj.quat), abs=1e-3)
        assert world.object_speed(obj.name) < cfg.sim.physics.rest_speed
    assert check_scene_physics(scene, cfg) == []


def test_tilt_is_measured_from_the_given_rpy(cfg: Config) -> None:
    """A box given upright by rpy checks clean; the duck given upright by rpy (without settle) tips over and is
    reported as tilted from its rpy."""
    scene = _quickstart_with(model="ycb/sugar_box", yaw=None, rpy=[0.0, 0.0, 0.3])
    assert check_scene_physics(scene, cfg) == []
    tipping = _quickstart_with(model="pybullet/duck_vhacd.urdf", yaw=None, rpy=[0.0, 0.0, 0.3])
    assert any("tilted" in p and "from its rpy" in p for p in check_scene_physics(tipping, cfg))


def test_settle_drops_the_duck_to_rest_the_same_way_every_time(cfg: Config) -> None:
    """pybullet_data's duck does not stand upright: dropped (settle: true) it rolls onto its rest and stays there;
    two builds (robot included) give bit-identical poses."""
    scene = _quickstart_with(model="pybullet/duck_vhacd.urdf", settle=True)
    poses = []
    for _ in range(2):
        with World.build(scene, cfg) as world:
            pose = world.object_pose("pick")
            poses.append(np.concatenate([pose.position, pose.quat]))
            _, spin = world.client.getBaseVelocity(world.body_ids["pick"])
            assert world.object_speed("pick") < cfg.sim.physics.rest_speed and np.linalg.norm(spin) < REST_SPIN
            assert _still_after(world, "pick", 1.0) < 5e-4
    assert np.array_equal(poses[0], poses[1])
    assert math.degrees(tilt_angle(poses[0][3:])) > 10.0  # it fell from upright onto its rest
    problems, rests = settle_scene(scene, cfg)
    assert problems == [] and rests[0].speed < cfg.sim.physics.rest_speed


def test_a_rested_pose_written_back_rests_as_given(cfg: Config) -> None:
    """What `pnp scenes check --settle --write` writes: every object dropped, its rest taken as its xy + rpy."""
    scene = _quickstart_with(model="pybullet/teddy_vhacd.urdf")
    problems, rests = settle_scene(scene, cfg, drop_all=True)
    assert problems == []
    rested = rested_scene(scene, rests)
    assert rested.pick.rpy is not None and not rested.pick.settle
    assert all(o.rpy is None for o in rested.objects[1:])  # upright ones keep a plain yaw
    problems, again = settle_scene(rested, cfg)
    assert problems == []
    assert math.degrees(again[0].tilt) <= 1.0 and again[0].shift < 2e-3


def test_a_heavy_ball_sinks_by_its_weight_on_one_contact_and_is_accepted(cfg: Config) -> None:
    """pybullet_data's soccer ball (10 kg, r = 0.5 m) rests on one soft contact point, pressed m·g/k ≈ 3.3 mm into
    its table: that is what :func:`contact_sink` allows, and it is what PyBullet does."""
    scene = _quickstart_with(model="pybullet/soccerball.urdf")
    problems, rests = settle_scene(scene, cfg)
    assert problems == []
    sink = contact_sink(resolve_model("pybullet/soccerball.urdf"), cfg.sim.physics)
    assert sink == pytest.approx(3.27e-3, abs=0.01e-3)
    assert -rests[0].height == pytest.approx(sink, abs=0.5e-3)


@pytest.mark.parametrize("sleeping", [False, True])
def test_a_resting_object_sleeps_only_when_allowed(sleeping: bool) -> None:
    """``sim.physics.sleeping`` (the default): after 3 s at rest the quickstart's box is asleep (not solved: exactly
    still); without it it is solved every step (its resting contact leaves a jitter of ~1e-7 m/s)."""
    world = World.build(_quickstart_with(), compose([f"sim.physics.sleeping={str(sleeping).lower()}"]))
    try:
        for _ in range(720):
            world.client.stepSimulation()
        lin, ang = world.client.getBaseVelocity(world.body_ids["pick"])
        still = not any(lin) and not any(ang)
        assert still == sleeping and max(map(abs, (*lin, *ang))) < 1e-4
    finally:
        world.close()


@pytest.mark.parametrize("speed", [0.015, 0.05])
def test_sleeping_does_not_freeze_an_object_that_moves(speed: float) -> None:
    """With ``sim.physics.sleeping`` only rest sleeps: the quickstart's box, frictionless on a frictionless table and
    pushed at ``speed`` (m/s, above ``physics.rest_speed``), is still sliding 3 s later and has covered the distance
    that speed gives (at Bullet's own sleep threshold it froze after 2 s)."""
    cfg = compose(["sim.physics.object_friction=0.0", "sim.physics.table_friction=0.0", "sim.physics.sleeping=true"])
    assert speed > cfg.sim.physics.rest_speed
    world = World.build(_quickstart_with(), cfg)
    try:
        body = world.body_ids["pick"]
        x0 = world.client.getBasePositionAndOrientation(body)[0][0]
        world.client.resetBaseVelocity(body, [speed, 0.0, 0.0], [0.0, 0.0, 0.0])
        for _ in range(720):
            world.client.stepSimulation()
        x1 = world.client.getBasePositionAndOrientation(body)[0][0]
        assert world.client.getBaseVelocity(body)[0][0] > 0.5 * speed
        assert x1 - x0 == pytest.approx(3.0 * speed, rel=0.35)
    finally:
        world.close()
