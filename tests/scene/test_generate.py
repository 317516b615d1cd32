"""Scene generators: determinism, the suites' protocols (DESIGN §8), physical validity, committed scenes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.scene.generate import (
    SUITES,
    generate_scene,
    generate_suite,
    quickstart_scene,
    write_suite,
)
from jointpnp_cli.scene.layout import footprint, gap
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, load_scene
from jointpnp_cli.sim.check import check_scene_physics
from jointpnp_cli.sim.world import World

SCENES = REPO_ROOT / "scenes"
COMMITTED = sorted(SCENES.rglob("*.yaml"))


@pytest.fixture(scope="module")
def cfg() -> Config:
    return compose()


def _poly(obj: ObjectSpec) -> np.ndarray:
    return footprint(resolve_model(obj.model), obj.xy, obj.yaw)


def _nearest_gap(obj: ObjectSpec, others: list[ObjectSpec]) -> float:
    return min(gap(_poly(obj), _poly(o)) for o in others if o.name != obj.name)


def _radius(obj: ObjectSpec) -> float:
    return math.hypot(*obj.xy)


# ----------------------------------------------------------------------------- determinism


def test_same_seed_same_scenes_and_other_seed_other_scenes(cfg: Config) -> None:
    for suite in SUITES:
        a = generate_suite(suite, 2, 11, cfg, check=None)
        b = generate_suite(suite, 2, 11, cfg, check=None)
        c = generate_suite(suite, 2, 12, cfg, check=None)
        assert [s.to_dict() for s in a] == [s.to_dict() for s in b]
        assert a[0].objects != c[0].objects


def test_scene_k_does_not_depend_on_n(cfg: Config) -> None:
    few = generate_suite("unreachable_target", 2, 3, cfg, check=None)
    more = generate_suite("unreachable_target", 5, 3, cfg, check=None)
    assert [s.to_dict() for s in few] == [s.to_dict() for s in more[:2]]
    assert generate_scene("clutter_pack", 4, 3, cfg, check=None) == generate_suite("clutter_pack", 5, 3, cfg, None)[4]


def test_unknown_suite_is_an_input_error(cfg: Config) -> None:
    with pytest.raises(InputError, match="unreachable_target"):
        generate_suite("shelf", 1, 0, cfg)


def test_written_scenes_load_back_unchanged(cfg: Config, tmp_path: Path) -> None:
    scenes = [*generate_suite("clutter_pack", 2, 5, cfg, check=None), quickstart_scene(cfg)]
    paths = write_suite(scenes, tmp_path)
    assert [load_scene(p).to_dict() for p in paths] == [s.to_dict() for s in scenes]


# ----------------------------------------------------------------------------- protocols


def test_unreachable_target_protocol(cfg: Config) -> None:
    sc = cfg.scenes.unreachable_target
    scenes = generate_suite("unreachable_target", None, cfg.scenes.seed, cfg, check=None)
    assert len(scenes) == 30
    combos = {(s.pick.model, s.level) for s in scenes}
    assert len(combos) == 30 and {lv for _, lv in combos} == set(sc.clutter_levels)
    for s in scenes:
        clutter = [o for o in s.objects if o.role == "clutter"]
        assert len(clutter) == s.level and all(o.on == "place_table" for o in clutter)
        assert s.pick.on == "pick_table" and sc.pick_radius[0] <= _radius(s.pick) <= sc.pick_radius[1]
        assert s.task.cost == "target" and s.task.target is not None and s.task.target.xy == (1.1, 0.75)
        assert math.hypot(*s.task.target.xy) > 1.3  # beyond reach
        for o in clutter:
            assert sc.clutter_band[0] <= _radius(o) <= sc.clutter_band[1]
            assert sc.clutter_gap[0] - 1e-9 <= _nearest_gap(o, clutter) <= sc.clutter_gap[1] + 1e-9


def test_clutter_pack_protocol(cfg: Config) -> None:
    sc = cfg.scenes.clutter_pack
    scenes = generate_suite("clutter_pack", None, cfg.scenes.seed, cfg, check=None)
    assert len(scenes) == 16
    for s in scenes:
        near = [o for o in s.objects if o.on == "pick_table" and o.role == "clutter"]
        cluster = [s.object(n) for n in s.task.extra["cluster"]]
        assert s.level == len(near) and sc.pick_neighbours[0] <= len(near) <= sc.pick_neighbours[1]
        assert sc.cluster_size[0] <= len(cluster) <= sc.cluster_size[1] and s.task.cost == "pack"
        for o in near:
            assert sc.neighbour_gap[0] - 1e-9 <= gap(_poly(o), _poly(s.pick)) <= sc.neighbour_gap[1] + 1e-9
        for o in cluster:
            assert sc.cluster_gap[0] - 1e-9 <= _nearest_gap(o, cluster) <= sc.cluster_gap[1] + 1e-9
        assert s.task.bounds is not None and s.task.region == "place_table"


def test_sequence_suites(cfg: Config) -> None:
    for inline in generate_suite("inline", None, cfg.scenes.seed, cfg, check=None):
        assert inline.task.cost == "inline" and len(inline.task.sequence) == 4
        assert all(resolve_model(o.model).category == "cup" for o in inline.pick_objects)
        line = inline.task.extra["line"]
        assert inline.table("place_table").contains(line["point"]) and isinstance(line["angle"], float)
    for stack in generate_suite("stack", None, cfg.scenes.seed, cfg, check=None):
        assert stack.task.cost == "stack" and len(stack.task.sequence) == 5
        assert all(resolve_model(o.model).category == "block" for o in stack.pick_objects)
        assert stack.table("place_table").contains(stack.task.extra["stack"]["xy"], margin=0.1)


def test_quickstart_is_easy(cfg: Config) -> None:
    scene = quickstart_scene(cfg)
    assert scene.task.cost == "target" and scene.task.target is not None
    assert 0.5 < _radius(scene.pick) < 0.6 and math.hypot(*scene.task.target.xy) < 0.8
    assert len(scene.objects) == 3 and "box" in scene.pick.model


# ----------------------------------------------------------------------------- physics


@pytest.mark.sim
@pytest.mark.parametrize("suite", SUITES)
def test_generated_scenes_rest_without_overlap(cfg: Config, suite: str) -> None:
    """Scenes of another seed, checked independently of check_scene_physics: 0.5 s more of physics."""
    for scene in generate_suite(suite, 2, 99, cfg, check_scene_physics):
        with World.build(scene, cfg, robot=False) as world:
            world.step(round(0.5 / cfg.sim.physics.time_step))
            assert world.interpenetrations() == [], scene.name
            for obj in scene.objects:
                pose = world.object_pose(obj.name)
                assert np.hypot(*(pose.position[:2] - obj.xy)) < 5e-3, (scene.name, obj.name)
                assert world.object_speed(obj.name) < cfg.sim.physics.rest_speed, (scene.name, obj.name)


@pytest.mark.sim
def test_check_scene_physics_reports_an_overlap(cfg: Config) -> None:
    scene = quickstart_scene(cfg)
    pick = scene.pick
    bad_obj = ObjectSpec("twin", pick.model, pick.on, (pick.xy[0] + 0.02, pick.xy[1]), pick.yaw)
    bad = SceneSpec(scene.name, scene.suite, 0, scene.tables, (*scene.objects, bad_obj), scene.task)
    assert check_scene_physics(scene, cfg) == []
    assert check_scene_physics(bad, cfg) != []


def test_every_suite_and_the_quickstart_are_committed() -> None:
    for suite, n in (("unreachable_target", 30), ("clutter_pack", 16), ("inline", 5), ("stack", 5)):
        assert len(list((SCENES / suite).glob("*.yaml"))) == n
    assert (SCENES / "examples" / "quickstart.yaml").is_file()


@pytest.mark.parametrize("path", COMMITTED, ids=[p.stem for p in COMMITTED])
def test_committed_scene_loads(path: Path) -> None:
    scene = load_scene(path)
    assert scene.name == path.stem


@pytest.mark.sim
@pytest.mark.slow
def test_committed_scenes_are_physically_valid_and_current(cfg: Config) -> None:
    """Every committed scene rests (check_scene_physics) and is what the generator makes today."""
    for path in COMMITTED:
        scene = load_scene(path)
        assert check_scene_physics(scene, cfg) == [], path
        if scene.suite in SUITES:
            fresh = generate_scene(scene.suite, scene.extra["index"], scene.seed, cfg, check_scene_physics)
            assert fresh.to_dict() == scene.to_dict(), f"{path} is stale: run write_committed()"
        else:
            assert quickstart_scene(cfg).to_dict() == scene.to_dict(), f"{path} is stale"
