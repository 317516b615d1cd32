"""Simulated grasp data: the heuristic sampler, one grasp trial, shards and their loader, the object split."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jointpnp_cli.config import GraspDataConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.geometry import Pose, quat_to_matrix
from jointpnp_cli.grasp.config_space import GraspConfig
from jointpnp_cli.grasp.data import Unit, generate, load_dataset, shard_path, unit_rng
from jointpnp_cli.grasp.data_physics import PHYSICS_FILE, check_physics
from jointpnp_cli.grasp.sampler import SIDE_FACES, grasp_centre_offset, robot_faces, sample_grasps
from jointpnp_cli.grasp.splits import SUITE_PICKS, TEST_BUILTINS, grasp_object, object_splits
from jointpnp_cli.grasp.trial import GraspBench, build_bench, run_trial
from jointpnp_cli.scene.library import SUITE_RANDOM_URDFS


def noiseless() -> GraspDataConfig:
    """The sampler without noise: gaps exactly at their means, faces exactly along the box."""
    return replace(
        GraspDataConfig(), standoff_std=0.0, short_std=0.0, position_noise=0.0, roll_noise=0.0, tilt_noise=0.0
    )


def axes(g: GraspConfig) -> np.ndarray:
    return quat_to_matrix(g.palm_in_object.quat)


# ----------------------------------------------------------------------------- sampler


def test_grasps_lie_on_the_declared_faces_at_the_stated_standoffs() -> None:
    cfg = noiseless()
    dims = np.array([0.09, 0.05, 0.20])
    robot_dir = np.array([-0.8, 0.6])
    grasps = sample_grasps(dims, robot_dir, -0.10, 200, cfg, np.random.default_rng(0))
    assert {g.face for g in grasps} == {"top", *robot_faces(robot_dir)} == {"top", "-x", "+y"}
    for g in grasps:
        rot, p = axes(g.grasp), g.grasp.palm_in_object.position
        centre = p + grasp_centre_offset(g.grasp.preshape) * rot[:, 2]  # the point between the fingers
        if g.top:
            np.testing.assert_allclose(rot[:, 0], [0, 0, -1], atol=1e-9)
            assert centre[2] == pytest.approx(dims[2] / 2 + cfg.standoff_top)
        else:
            normal = np.array([*SIDE_FACES[g.face], 0.0])
            np.testing.assert_allclose(rot[:, 0], -normal, atol=1e-9)
            axis = int(np.argmax(np.abs(normal)))
            assert abs(centre[axis]) - dims[axis] / 2 == pytest.approx(cfg.standoff_side)
            assert p[2] >= -0.10 + 0.053  # the shell's half-width above the table


def test_palm_approaches_the_object_and_stays_above_the_table() -> None:
    cfg = GraspDataConfig()
    for seed, dims in enumerate([(0.09, 0.04, 0.175), (0.12, 0.10, 0.05), (0.066, 0.066, 0.10)]):
        d = np.asarray(dims)
        for g in sample_grasps(d, np.array([0.0, 1.0]), -d[2] / 2, 100, cfg, np.random.default_rng(seed)):
            p = g.grasp.palm_in_object.position
            assert np.dot(axes(g.grasp)[:, 0], -p) > 0  # palm +x points toward the object
            assert p[2] >= -d[2] / 2 + cfg.table_margin
            assert 0.0 <= g.grasp.preshape <= np.pi / 2


def test_short_objects_get_top_grasps_with_the_fingertip_gap() -> None:
    cfg = noiseless()
    dims = np.array([0.10, 0.08, 0.04])
    grasps = sample_grasps(dims, np.array([1.0, 0.0]), -0.02, 50, cfg, np.random.default_rng(1))
    assert all(g.top for g in grasps)
    for g in grasps:
        centre = g.grasp.palm_in_object.position + grasp_centre_offset(g.grasp.preshape) * axes(g.grasp)[:, 2]
        assert centre[2] - dims[2] / 2 == pytest.approx(cfg.short_reach - dims[2])


def test_sampler_is_deterministic_for_a_seed() -> None:
    cfg, dims, d = GraspDataConfig(), np.array([0.1, 0.06, 0.2]), np.array([0.0, -1.0])
    a = [g.grasp.vector() for g in sample_grasps(dims, d, -0.1, 30, cfg, np.random.default_rng(5))]
    b = [g.grasp.vector() for g in sample_grasps(dims, d, -0.1, 30, cfg, np.random.default_rng(5))]
    c = [g.grasp.vector() for g in sample_grasps(dims, d, -0.1, 30, cfg, np.random.default_rng(6))]
    np.testing.assert_array_equal(np.array(a), np.array(b))
    assert not np.allclose(np.array(a), np.array(c))


# ----------------------------------------------------------------------------- splits


def test_splits_are_disjoint_deterministic_and_keep_the_suites_out_of_training() -> None:
    cfg = GraspDataConfig()
    splits = object_splits(cfg)
    assert splits == object_splits(GraspDataConfig())
    train, val, test = (set(splits[k]) for k in ("train", "val", "test"))
    assert not (train & val or train & test or val & test)
    assert len(train) >= 50 and len(splits["train"]) == len(train)
    suite_blobs = {f"pybullet/random_urdfs/{k:03d}" for k in SUITE_RANDOM_URDFS}
    assert not (train | val) & (suite_blobs | set(SUITE_PICKS))
    assert set(TEST_BUILTINS) <= test and test & suite_blobs
    assert any(n.startswith("pybullet/random_urdfs/") and n not in suite_blobs for n in test)
    assert {n.split("/")[0] for n in train} == {"ycb", "pybullet", "prim"}
    assert object_splits(replace(cfg, seed=1))["train"] != splits["train"]


# ----------------------------------------------------------------------------- trials


@pytest.fixture(scope="module")
def sugar_bench(tmp_path_factory: pytest.TempPathFactory) -> Iterator[GraspBench]:
    cfg = Config()
    obj = grasp_object("ycb/sugar_box", cfg.grasp.data, tmp_path_factory.mktemp("meshes"))
    bench = build_bench(obj, cfg, np.random.default_rng(3))
    assert bench is not None
    yield bench
    bench.close()


def top_grasp_of(bench: GraspBench, gap: float, closing: int) -> GraspConfig:
    """A top grasp over the sensed box centre, closing along object axis ``closing`` (0: x, 1: y)."""
    dims = bench.observation.object_frame.dims
    z_p = np.eye(3)[closing]
    x_p = np.array([0.0, 0.0, -1.0])
    rot = np.column_stack([x_p, np.cross(z_p, x_p), z_p])
    return GraspConfig(Pose(np.array([0.0, 0.0, dims[2] / 2 + gap]), Rotation.from_matrix(rot).as_quat()), 0.0)


@pytest.mark.sim
def test_a_trial_that_should_hold_holds_and_restores_state(sugar_bench: GraspBench) -> None:
    dims = sugar_bench.observation.object_frame.dims
    narrow = int(np.argmin(dims[:2]))
    first = run_trial(sugar_bench, top_grasp_of(sugar_bench, 0.03, narrow))
    again = run_trial(sugar_bench, top_grasp_of(sugar_bench, 0.03, narrow))
    assert first.success and first.failure_phase == "" and first.lifted_m > 0.12
    assert first.n_finger_contacts >= 2 and first.sim_time_s > 2.5
    # restoreState between grasps: the same grasp, the same outcome (up to PyBullet's contact warm-start cache,
    # which restoreState does not reset: sub-millimetre differences)
    assert (again.success, again.failure_phase, again.n_finger_contacts) == (True, "", first.n_finger_contacts)
    assert again.lifted_m == pytest.approx(first.lifted_m, abs=0.005)


@pytest.mark.sim
@pytest.mark.parametrize(("gap", "phase"), [(0.13, "close"), (-0.04, "approach"), (-0.15, "pregrasp")])
def test_trials_that_cannot_hold_fail_in_their_phase(sugar_bench: GraspBench, gap: float, phase: str) -> None:
    """Too far above the top for the fingers to reach; the palm driven into the box; a pre-grasp inside it."""
    out = run_trial(sugar_bench, top_grasp_of(sugar_bench, gap, 1))
    assert not out.success and out.failure_phase == phase and out.lifted_m < 0.05


@pytest.mark.sim
def test_a_low_friction_trial_slips() -> None:
    cfg = Config()
    cfg = replace(cfg, sim=replace(cfg.sim, physics=replace(cfg.sim.physics, hand_friction=0.3, object_friction=0.3)))
    bench = build_bench(grasp_object("ycb/coffee_can", cfg.grasp.data, Path(".")), cfg, np.random.default_rng(0))
    assert bench is not None
    try:
        grasp = top_grasp_of(bench, 0.03, 1)
        out = run_trial(bench, GraspConfig(grasp.palm_in_object, np.pi / 3))
        assert not out.success and out.failure_phase in ("close", "lift")
    finally:
        bench.close()


# ----------------------------------------------------------------------------- generation and shards


def tiny(tmp_path: Path) -> Config:
    cfg = Config()
    data = replace(cfg.grasp.data, out_dir=str(tmp_path), poses=1, grasps_per_pose=4)
    return replace(cfg, grasp=replace(cfg.grasp, data=data))


def test_grasp_data_of_other_physics_is_refused_not_resumed(tmp_path: Path) -> None:
    """The data root records the physics its grasps were simulated with; the same settings pass, a changed hand
    friction or squeeze is an input error naming the file and the settings (not a resume onto stale labels)."""
    cfg = tiny(tmp_path)
    check_physics(cfg, tmp_path)
    assert not (tmp_path / PHYSICS_FILE).exists()  # only generation records it
    check_physics(cfg, tmp_path, record=True)
    assert (tmp_path / PHYSICS_FILE).is_file()
    check_physics(cfg, tmp_path)
    physics = replace(cfg.sim.physics, hand_friction=1.0)
    with pytest.raises(InputError, match=r"physics\.json: sim\.physics\.hand_friction: expected .* \(got .*1\.5"):
        check_physics(replace(cfg, sim=replace(cfg.sim, physics=physics)), tmp_path)
    robot = replace(cfg.robot, hand=replace(cfg.robot.hand, control=replace(cfg.robot.hand.control, close_force=1.0)))
    with pytest.raises(InputError, match=r"robot\.hand\.control\.close_force"):
        generate(replace(cfg, robot=robot), splits=("train",), workers=1, progress=False, objects=[])


@pytest.mark.sim
@pytest.mark.slow
def test_tiny_generation_writes_a_shard_that_loads_and_a_rerun_skips(tmp_path: Path) -> None:
    cfg = tiny(tmp_path)
    name = "ycb/foam_brick"
    out = generate(cfg, splits=("train",), workers=1, progress=False, objects=[name])
    assert out["units"] == 1 and out["trials"] == 4 and out["skipped"] == 0
    path = shard_path(tmp_path, Unit("train", name, 0))
    with np.load(path) as z:
        assert z["voxels"].shape == (32, 32, 32) and z["voxels"].dtype == np.uint8 and z["voxels"].any()
        assert z["dims"].shape == (3,) and z["dims"].dtype == np.float32
        assert z["grasps"].shape == (4, 7) and z["grasps"].dtype == np.float32
        for key, dtype in (("labels", np.uint8), ("top", np.uint8), ("lifted", np.float32)):
            assert z[key].shape == (4,) and z[key].dtype == dtype
        assert str(z["object"]) == name and int(z["pose_index"]) == 0 and int(z["seed"]) == 0
        assert set(z["labels"].tolist()) <= {0, 1}
    ds = load_dataset(tmp_path / "train")
    assert (len(ds), ds.n_views, ds.split) == (4, 1, "train")
    assert ds.voxels.shape == (1, 32, 32, 32) and ds.grasps.shape == (4, 7)
    np.testing.assert_array_equal(ds.view_of_grasp, [0, 0, 0, 0])
    assert list(ds.objects) == [name]
    again = generate(cfg, splits=("train",), workers=1, progress=False, objects=[name])
    assert again["units"] == 0 and again["skipped_existing"] == 1 and again["trials"] == 0
    assert len(load_dataset(tmp_path, "train")) == 4
    assert len(load_dataset(tmp_path, "val")) == 0


@pytest.mark.sim
@pytest.mark.slow
def test_a_unit_is_the_same_with_two_workers(tmp_path: Path) -> None:
    """Determinism per (seed, object, pose): in-process and in a 2-process pool give the same shard."""
    names = ["ycb/foam_brick", "ycb/tuna_can"]
    one, two = tiny(tmp_path / "one"), tiny(tmp_path / "two")
    generate(one, splits=("train",), workers=1, progress=False, objects=names)
    generate(two, splits=("train",), workers=2, progress=False, objects=names)
    for name in names:
        unit = Unit("train", name, 0)
        with np.load(shard_path(tmp_path / "one", unit)) as a, np.load(shard_path(tmp_path / "two", unit)) as b:
            for key in ("voxels", "dims", "grasps", "labels", "lifted"):
                np.testing.assert_array_equal(a[key], b[key])
    assert unit_rng(0, names[0], 0).random() == unit_rng(0, names[0], 0).random()


@pytest.mark.sim
def test_the_transport_label_fails_a_grasp_that_turns_in_the_hand(sugar_bench: GraspBench) -> None:
    """A fingertip grasp high on the tall box, the palm 14° off vertical (the quickstart's old joint plan, in the
    object frame): held through the lift and shake, but turned 12° in the hand by the transport, past the 10°
    limit; with no limit the same trial is a success, and a straight-down grasp keeps the box still."""
    tilted = GraspConfig.from_vector(np.array([-0.0035, -0.0019, 0.1542, -0.370, 1.329, 0.241, 0.821]))
    data = sugar_bench.cfg.grasp.data
    out = run_trial(sugar_bench, tilted, data)
    assert not out.success and out.failure_phase == "transport" and out.lifted_m > 0.1
    assert run_trial(sugar_bench, tilted, replace(data, transport_tilt_deg=180.0)).success
    narrow = int(np.argmin(sugar_bench.observation.object_frame.dims[:2]))
    assert run_trial(sugar_bench, top_grasp_of(sugar_bench, 0.03, narrow), data).success


def _fake_shard(path: Path, name: str, pose: int) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, voxels=np.ones((32, 32, 32), np.uint8), dims=np.ones(3, np.float32), object=name,
             pose_index=pose, grasps=np.zeros((2, 7), np.float32), labels=np.array([0, 1], np.uint8),
             top=np.zeros(2, np.uint8), lifted=np.zeros(2, np.float32))  # fmt: skip


def test_training_reads_only_the_configured_splits_shards(tmp_path: Path) -> None:
    """A data folder may hold shards that another split configuration wrote (an object that moved from val to
    train when the training primitives grew): they are not read, so no object is in two splits."""
    from jointpnp_cli.config import compose
    from jointpnp_cli.grasp.command import load_splits

    cfg = compose([f"grasp.data.out_dir={tmp_path}"])
    names = object_splits(cfg.grasp.data)
    for split in ("train", "val"):
        _fake_shard(shard_path(tmp_path, Unit(split, names[split][0], 0)), names[split][0], 0)
    stale = names["train"][0]  # as if a former configuration had it in val
    _fake_shard(shard_path(tmp_path, Unit("val", stale, 0)), stale, 0)
    _fake_shard(shard_path(tmp_path, Unit("train", names["train"][0], cfg.grasp.data.poses)), stale, 99)
    sets = load_splits(cfg)
    assert list(sets["train"].objects) == [names["train"][0]] and list(sets["val"].objects) == [names["val"][0]]
    assert len(load_dataset(tmp_path, "val")) == 4  # unfiltered, the folder's every shard
