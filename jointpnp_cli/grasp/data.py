"""Simulated grasp data: generation over worker processes, shards on disk, and the dataset loader.

A *unit* is one (split, object, pose index). It is fully determined by (``grasp.data.seed``, object, pose):
its random generator is seeded from them, it runs in a fresh PyBullet world of its own, so the result is the
same whatever the number of workers or the order of the run. Each unit writes one shard::

    <out_dir>/<split>/shard_<object slug>_<pose>.npz        (written to a temp file, then renamed)
      voxels  uint8   (32, 32, 32)  occupancy of the sensed partial cloud in the object frame (perception)
      dims    float32 (3,)          object box (dx, dy, dz), m
      grasps  float32 (G, 6 or 7)   GraspConfig.vector(): palm x, y, z, roll, pitch, yaw in the object frame,
                                    preshape (a hand that has one)
      labels  uint8   (G,)          1 = success (raised ≥ success_lift, held by ≥ 2 finger links,
                                    turned < 10° in the hand)
      top     uint8   (G,)          1 = top-face grasp
      lifted  float32 (G,)          rise of the object's centre when the trial ended, m
      contacts uint8  (G,)          finger links on the object when the trial ended
      phase   str     (G,)          "" on success, else pregrasp | approach | close | lift | shake | transport
      face    str     (G,)          top | +x | -x | +y | -y
      sim_time float32 (G,)         simulated seconds of each trial
      object, model, split str; pose_index, seed int; frame float32 (7,) object frame in the world
                                    (position, quat x y z w); voxel_size float, m

A unit that cannot be set up (no resting pose, sensing failed, an error) leaves ``shard_<…>.skip`` (JSON with
the reason) instead, so a later run skips it too. A later run skips every unit with a shard or a skip file
and only adds the missing ones (more poses or objects extend the dataset). ``<out_dir>/physics.json`` records the
settings the shards were simulated with (``sim.physics``, ``robot.hand.control``): a run with others stops with an
input error instead of adding to them, and so does training on them (:mod:`~jointpnp_cli.grasp.data_physics`).
"""

from __future__ import annotations

import json
import os
import sys
import time
import zlib
from collections.abc import Callable, Collection, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.grasp.config_space import grasp_dim
from jointpnp_cli.grasp.data_physics import check_physics
from jointpnp_cli.grasp.sampler import gripper_of, sample_for_frame
from jointpnp_cli.grasp.splits import SPLITS, grasp_object, object_slug, object_splits
from jointpnp_cli.grasp.trial import GraspBench, build_bench, run_trial
from jointpnp_cli.robot.spec import robot_spec
from jointpnp_cli.scene.generate import PICK_TABLE


@dataclass(frozen=True)
class Unit:
    """One object pose of one split."""

    split: str
    name: str
    pose: int


@dataclass(frozen=True)
class GraspDataset:
    """Shards of one split concatenated. V views (object poses), N grasps.

    ``voxels`` (V, 32, 32, 32) uint8, ``dims`` (V, 3) float32 m, ``objects`` (V,) str, ``pose_index`` (V,);
    ``view_of_grasp`` (N,) int64 index into the views; ``grasps`` (N, 7) float32 (GraspConfig.vector, object
    frame); ``labels`` (N,) uint8; ``top`` (N,) uint8; ``lifted`` (N,) float32 m.
    """

    voxels: np.ndarray
    dims: np.ndarray
    view_of_grasp: np.ndarray
    grasps: np.ndarray
    labels: np.ndarray
    top: np.ndarray
    lifted: np.ndarray
    objects: np.ndarray
    pose_index: np.ndarray
    split: str

    def __len__(self) -> int:
        return int(self.grasps.shape[0])

    @property
    def n_views(self) -> int:
        return int(self.voxels.shape[0])


# ----------------------------------------------------------------------------- paths and seeds


def data_root(cfg: Config) -> Path:
    """``grasp.data.out_dir``, relative to the repository root unless absolute."""
    out = Path(cfg.grasp.data.out_dir).expanduser()
    return out if out.is_absolute() else REPO_ROOT / out


def shard_path(root: Path, unit: Unit, suffix: str = ".npz") -> Path:
    return root / unit.split / f"shard_{object_slug(unit.name)}_{unit.pose}{suffix}"


def unit_rng(seed: int, name: str, pose: int) -> np.random.Generator:
    """The random generator of a unit: a function of (seed, object, pose) only."""
    return np.random.default_rng([seed, zlib.crc32(name.encode()), pose])


def all_units(cfg: Config, splits: Sequence[str]) -> list[Unit]:
    """Every unit of ``splits`` (``poses`` per training object, ``eval_poses`` per validation / test object),
    pose-major (pose 0 of every object first), so that a partial run covers every object."""
    data = cfg.grasp.data
    names = object_splits(data)
    poses = {s: data.poses if s == "train" else data.eval_poses for s in splits}
    top = max(poses.values(), default=0)
    return [Unit(s, n, p) for p in range(top) for s in splits if p < poses[s] for n in names[s]]


def is_done(root: Path, unit: Unit) -> bool:
    return shard_path(root, unit).is_file() or shard_path(root, unit, ".skip").is_file()


# ----------------------------------------------------------------------------- one unit (in a worker)


def _write_atomic(path: Path, write: Callable[[Any], None], mode: str = "wb") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, mode) as fh:
        write(fh)
    os.replace(tmp, path)


def _skip(root: Path, unit: Unit, reason: str) -> dict[str, Any]:
    text = json.dumps({"object": unit.name, "pose_index": unit.pose, "reason": reason})
    _write_atomic(shard_path(root, unit, ".skip"), lambda fh: fh.write(text), "w")
    return {"unit": unit, "status": "skipped", "reason": reason, "trials": 0, "positives": 0}


def _trials(bench: GraspBench, cfg: Config, rng: np.random.Generator) -> dict[str, Any]:
    """Sample and run the unit's grasps; the per-grasp arrays of its shard."""
    data, spec = cfg.grasp.data, robot_spec(cfg.robot)
    n_pre = spec.hand.n_preshape
    grasps = sample_for_frame(bench.observation.object_frame, PICK_TABLE.top_z, data.grasps_per_pose, data, rng,
                              hand=gripper_of(spec))  # fmt: skip
    outcomes = [run_trial(bench, g.grasp, data) for g in grasps]
    return {
        "grasps": np.array([g.grasp.vector(n_pre) for g in grasps], dtype=np.float32).reshape(-1, grasp_dim(n_pre)),
        "labels": np.array([o.success for o in outcomes], dtype=np.uint8),
        "top": np.array([g.top for g in grasps], dtype=np.uint8),
        "lifted": np.array([o.lifted_m for o in outcomes], dtype=np.float32),
        "contacts": np.array([o.n_finger_contacts for o in outcomes], dtype=np.uint8),
        "phase": np.array([o.failure_phase for o in outcomes], dtype="<U10"),
        "face": np.array([g.face for g in grasps], dtype="<U3"),
        "sim_time": np.array([o.sim_time_s for o in outcomes], dtype=np.float32),
    }


def run_unit(unit: Unit, cfg: Config, root: Path) -> dict[str, Any]:
    """Generate one unit and write its shard (or its skip file); returns counts for the driver."""
    start = time.perf_counter()
    data = cfg.grasp.data
    rng = unit_rng(data.seed, unit.name, unit.pose)
    try:
        obj = grasp_object(unit.name, data, root / "meshes")
        bench = build_bench(obj, cfg, rng)
        if bench is None:
            return _skip(root, unit, "no resting pose that could be sensed")
        try:
            arrays = _trials(bench, cfg, rng)
        finally:
            bench.close()
    except Exception as exc:  # one bad object must not stop a long run
        return _skip(root, unit, f"{type(exc).__name__}: {exc}")
    frame = bench.observation.object_frame
    arrays |= {
        "voxels": bench.observation.voxels.occupancy.astype(np.uint8),
        "dims": frame.dims.astype(np.float32),
        "frame": np.concatenate([frame.pose.position, frame.pose.quat]).astype(np.float32),
        "voxel_size": np.float64(bench.observation.voxels.voxel_size),
        "object": np.str_(unit.name),
        "model": np.str_(obj.model),
        "split": np.str_(unit.split),
        "pose_index": np.int64(unit.pose),
        "seed": np.int64(data.seed),
    }
    _write_atomic(shard_path(root, unit), lambda fh: np.savez(fh, **arrays))
    n, pos = len(arrays["labels"]), int(arrays["labels"].sum())
    return {"unit": unit, "status": "ok", "trials": n, "positives": pos, "wall_s": time.perf_counter() - start}


def _init_worker() -> None:
    import torch

    torch.set_num_threads(1)


def _work(unit: Unit, cfg: Config, root: Path) -> dict[str, Any]:
    return run_unit(unit, cfg, root)


# ----------------------------------------------------------------------------- the driver


class _Reporter:
    """A rich progress bar on a terminal; elsewhere (a log file) a plain line every ``every`` units."""

    def __init__(self, total: int, enabled: bool, every: int = 20):
        self.total, self.enabled, self.every = total, enabled, every
        self.done = self.trials = self.positives = 0
        self.start = time.perf_counter()
        self._bar: Any = None
        if enabled and sys.stdout.isatty():
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

            cols = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
            self._bar = Progress(*cols)
            self._bar.start()
            self._task = self._bar.add_task("grasp data", total=total)

    def update(self, result: dict[str, Any]) -> None:
        self.done += 1
        self.trials += result["trials"]
        self.positives += result["positives"]
        rate = self.trials / max(time.perf_counter() - self.start, 1e-9)
        text = f"{self.trials} trials, {self.positives / max(self.trials, 1):.0%} success, {rate:.1f}/s"
        if self._bar is not None:
            self._bar.update(self._task, advance=1, description=text)
        elif self.enabled and (self.done % self.every == 0 or self.done == self.total):
            print(f"[grasp data] {self.done}/{self.total} units, {text}", flush=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.stop()


def _results(units: list[Unit], cfg: Config, root: Path, workers: int) -> Iterable[dict[str, Any]]:
    if workers <= 1:
        yield from (run_unit(u, cfg, root) for u in units)
        return
    ctx = get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker) as pool:
        futures = [pool.submit(_work, u, cfg, root) for u in units]
        for fut in as_completed(futures):
            yield fut.result()


def generate(
    cfg: Config,
    splits: Sequence[str] = SPLITS,
    workers: int | None = None,
    progress: bool = True,
    objects: Sequence[str] | None = None,
) -> dict[str, Any]:
    """Generate every missing unit of ``splits`` (only of ``objects`` if given) into ``data_root(cfg)``.

    ``workers`` defaults to ``grasp.data.workers``; 1 runs in this process. Returns counts and timings:
    ``units`` (run now), ``skipped_existing`` (already there), ``trials``, ``positives``, ``skipped`` (units
    that could not be set up), ``wall_s``, ``trials_per_s``, ``workers`` and ``per_split`` {split: {units,
    trials, positives}}.
    """
    root = data_root(cfg)
    check_physics(cfg, root, record=True)
    workers = cfg.grasp.data.workers if workers is None else workers
    units = [u for u in all_units(cfg, splits) if objects is None or u.name in objects]
    todo = [u for u in units if not is_done(root, u)]
    report = _Reporter(len(todo), progress)
    per_split = {s: {"units": 0, "trials": 0, "positives": 0} for s in splits}
    skipped = 0
    start = time.perf_counter()
    try:
        for result in _results(todo, cfg, root, workers):
            report.update(result)
            row = per_split[result["unit"].split]
            row["units"] += 1
            row["trials"] += result["trials"]
            row["positives"] += result["positives"]
            skipped += result["status"] != "ok"
    finally:
        report.close()
    wall = time.perf_counter() - start
    trials = sum(r["trials"] for r in per_split.values())
    positives = sum(r["positives"] for r in per_split.values())
    return {
        "root": str(root),
        "units": len(todo),
        "skipped_existing": len(units) - len(todo),
        "skipped": skipped,
        "trials": trials,
        "positives": positives,
        "wall_s": wall,
        "trials_per_s": trials / wall if wall > 0 else 0.0,
        "workers": workers,
        "per_split": per_split,
    }


# ----------------------------------------------------------------------------- reading


def _shard_files(directory: Path, split: str | None, only: Collection[Path] | None) -> tuple[list[Path], str]:
    folder = directory / split if split else directory
    files = sorted(folder.glob("shard_*.npz"))
    return [f for f in files if only is None or f in only], split or folder.name


def _empty(name: str) -> GraspDataset:
    return GraspDataset(
        voxels=np.zeros((0, 32, 32, 32), np.uint8),
        dims=np.zeros((0, 3), np.float32),
        view_of_grasp=np.zeros(0, np.int64),
        grasps=np.zeros((0, 7), np.float32),
        labels=np.zeros(0, np.uint8),
        top=np.zeros(0, np.uint8),
        lifted=np.zeros(0, np.float32),
        objects=np.zeros(0, dtype="<U1"),
        pose_index=np.zeros(0, np.int64),
        split=name,
    )


def load_dataset(directory: str | Path, split: str | None = None, only: Collection[Path] | None = None) -> GraspDataset:
    """Concatenate the shards of ``directory`` (a split folder, or the data root with ``split``), in file-name
    order; with ``only``, just those of these paths (the units of the configured splits: a folder may hold shards
    of objects that a different split configuration put there). Skip files are ignored."""
    files, name = _shard_files(Path(directory), split, only)
    if not files:
        return _empty(name)
    views: dict[str, list[Any]] = {k: [] for k in ("voxels", "dims", "objects", "pose_index")}
    per_grasp: dict[str, list[np.ndarray]] = {k: [] for k in ("grasps", "labels", "top", "lifted", "view")}
    for v, path in enumerate(files):
        with np.load(path) as z:
            views["voxels"].append(z["voxels"])
            views["dims"].append(z["dims"])
            views["objects"].append(str(z["object"]))
            views["pose_index"].append(int(z["pose_index"]))
            for key in ("grasps", "labels", "top", "lifted"):
                per_grasp[key].append(z[key])
            per_grasp["view"].append(np.full(len(z["labels"]), v, dtype=np.int64))
    return GraspDataset(
        voxels=np.stack(views["voxels"]).astype(np.uint8),
        dims=np.stack(views["dims"]).astype(np.float32),
        view_of_grasp=np.concatenate(per_grasp["view"]),
        grasps=np.concatenate(per_grasp["grasps"]).astype(np.float32),
        labels=np.concatenate(per_grasp["labels"]).astype(np.uint8),
        top=np.concatenate(per_grasp["top"]).astype(np.uint8),
        lifted=np.concatenate(per_grasp["lifted"]).astype(np.float32),
        objects=np.array(views["objects"]),
        pose_index=np.array(views["pose_index"], dtype=np.int64),
        split=name,
    )


def main(argv: Sequence[str] | None = None) -> None:
    """``python -m jointpnp_cli.grasp.data [hydra overrides]``: generate (or resume) every split, print a summary."""
    from jointpnp_cli.config.compose import compose

    cfg = compose(list(sys.argv[1:] if argv is None else argv))
    try:
        summary = generate(cfg, progress=True)
    except InputError as exc:
        print(exc, file=sys.stderr)
        raise SystemExit(2) from None
    print(json.dumps(summary, indent=1, default=str), flush=True)


if __name__ == "__main__":
    main()
