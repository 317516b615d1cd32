"""SDF performance (issue #3): build and query times and memory, against a dense-EDT baseline in the same run.

Scene: the place table of ``scenes/unreachable_target/unreachable_target_029.yaml`` (7 clutter objects) sensed
by the simulated cameras (``perception.sense``); ``--synthetic`` (or a failing sensor stack) uses boxes and
cylinders sampled as partial surfaces (top and camera-facing sides, 3 mm spacing) instead.

* ours: one grid per object (``sdf.build_object_sdf``, default ``SDFConfig``) + the table plane;
* baseline: scipy's EDT over one dense grid of the whole place table (footprint × [table − 2 voxels,
  tallest object + truncation]) at the same voxel size, same rasterisation and unseen fill, signed
  (outside EDT − inside EDT, as a dense SDF needs); the outside-only time is printed as well;
* queries: 100k world points with gradients (value + stored gradient + autograd backward), on one grid
  (points in its box) and on the scene (points over the table volume; hard min and soft-min);
* memory: peak RSS growth (``VmHWM``, reset first) of a child process that builds the scene and runs the
  queries (and of one that builds the dense baseline), plus the exact tensor bytes.

Usage: ``.venv/bin/python benchmarks/perf_sdf.py [--synthetic] [--reps N] [--threads N]`` (threads: default the
planner's ``planning.threads``, the count its targets hold at; issue 16). The last line is
``sdf: build_ms=<mean per object> query_us_per_1k=<one grid, 100k points with gradients> ratio_vs_dense_edt=
<dense signed / ours, scene build> peak_mb=<ours>``; the scene query (all 7 grids + table) is in the table.
Times are medians after a warm-up; on a shared 2-core machine they move with the neighbours' load.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
from scipy import ndimage

from jointpnp_cli.config import SDFConfig
from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane
from jointpnp_cli.mapping.sdf_grid import SDFGrid, build_object_sdf, query

REPO = Path(__file__).resolve().parents[1]
SCENE = REPO / "scenes" / "unreachable_target" / "unreachable_target_029.yaml"
TABLE = TablePlane((0.7, 0.45), (0.8, 0.6), 0.0)
N_QUERY = 100_000
N_SMALL = 2_000  # a planner-sized batch: a few initialisations × (object + hand points)
Cloud = tuple[np.ndarray, np.ndarray]  # (points (N, 3) world, pose (4, 4) world ← object)


# ----------------------------------------------------------------------------- clouds


def sensed_clouds(path: Path) -> tuple[list[Cloud], TablePlane]:
    """Per-object clouds and frames of the place table's objects, from the simulated cameras."""
    from jointpnp_cli.config.schema.root import Config
    from jointpnp_cli.perception.object_frame import object_frame
    from jointpnp_cli.perception.sense import sense
    from jointpnp_cli.scene.spec import load_scene
    from jointpnp_cli.sim.world import World

    scene = load_scene(path)
    table = next(t for t in scene.tables if t.name == scene.task.region)
    with World.build(scene, Config()) as world:
        obs = sense(world, Config(), np.random.default_rng(0))
    names = [o.name for o in scene.objects if o.on == table.name]
    clouds = [(obs.objects[n].points, object_frame(obs.objects[n]).matrix()) for n in names if len(obs.objects[n])]
    return clouds, TablePlane(table.center, table.size, table.top_z)


def _yaw_pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    pose = np.eye(4)
    pose[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    pose[:3, 3] = (x, y, z)
    return pose


def _box_surface(dims: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Points and outward normals on the top and the four sides of a box centred at 0."""
    pts, normals = [], []
    for axis, sign in [(2, 1), (0, 1), (0, -1), (1, 1), (1, -1)]:
        u, v = (d for d in range(3) if d != axis)
        a = np.arange(-dims[u] / 2, dims[u] / 2 + 1e-9, step)
        b = np.arange(-dims[v] / 2, dims[v] / 2 + 1e-9, step)
        gu, gv = np.meshgrid(a, b, indexing="ij")
        p = np.zeros((gu.size, 3))
        p[:, u], p[:, v], p[:, axis] = gu.ravel(), gv.ravel(), sign * dims[axis] / 2
        n = np.zeros_like(p)
        n[:, axis] = sign
        pts.append(p)
        normals.append(n)
    return np.concatenate(pts), np.concatenate(normals)


def _cylinder_surface(radius: float, height: float, step: float) -> tuple[np.ndarray, np.ndarray]:
    a = np.arange(-radius, radius + 1e-9, step)
    gu, gv = np.meshgrid(a, a, indexing="ij")
    keep = gu**2 + gv**2 <= radius**2
    top = np.stack([gu[keep], gv[keep], np.full(keep.sum(), height / 2)], 1)
    ang, z = np.meshgrid(np.arange(0, 2 * math.pi, step / radius), np.arange(-height / 2, height / 2, step))
    side_n = np.stack([np.cos(ang.ravel()), np.sin(ang.ravel()), np.zeros(ang.size)], 1)
    side = side_n * radius + np.stack([np.zeros(ang.size), np.zeros(ang.size), z.ravel()], 1)
    return np.concatenate([top, side]), np.concatenate([np.tile([0.0, 0, 1], (len(top), 1)), side_n])


BOXES = [
    (0.45, 0.30, 0.3, (0.16, 0.06, 0.21)),
    (0.62, 0.55, -0.5, (0.09, 0.04, 0.175)),
    (0.82, 0.68, 1.0, (0.095, 0.058, 0.19)),
    (1.00, 0.28, 0.6, (0.085, 0.085, 0.2)),
]  # x, y, yaw, dims
CYLINDERS = [(0.80, 0.30, 0.0375, 0.25), (0.95, 0.55, 0.05, 0.14), (0.55, 0.68, 0.033, 0.10)]  # x, y, r, h


def _seen(pts: np.ndarray, normals: np.ndarray, pose: np.ndarray) -> Cloud:
    """The object's surface points (object frame) that face one of two cameras, in the world."""
    cams = np.array([[0.2, 0.0, 0.75], [0.2, 0.9, 0.75]])
    world = pts @ pose[:3, :3].T + pose[:3, 3]
    normals = normals @ pose[:3, :3].T
    seen = np.zeros(len(world), dtype=bool)
    for cam in cams:
        seen |= np.einsum("ij,ij->i", normals, cam - world) > 0
    return world[seen], pose


def synthetic_clouds() -> tuple[list[Cloud], TablePlane]:
    """7 boxes/cylinders on the place table, seen from two cameras in front of it (no occlusion), 3 mm apart."""
    clouds = []
    for x, y, yaw, dims in BOXES:
        clouds.append(_seen(*_box_surface(np.array(dims), 0.003), _yaw_pose(x, y, dims[2] / 2, yaw)))
    for x, y, radius, height in CYLINDERS:
        clouds.append(_seen(*_cylinder_surface(radius, height, 0.003), _yaw_pose(x, y, height / 2, 0.0)))
    return clouds, TABLE


# ----------------------------------------------------------------------------- timing helpers


def timed(fn: Callable[[], object], reps: int) -> float:
    """Median wall time (s) of ``fn`` over ``reps`` runs after one warm-up run."""
    fn()
    times = []
    for _ in range(reps):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def build_scene(clouds: list[Cloud], table: TablePlane, cfg: SDFConfig) -> SceneSDF:
    scene = SceneSDF([table], cfg.truncation)
    for i, (pts, pose) in enumerate(clouds):
        scene.add(build_object_sdf(pts, pose, cfg, table_z=table.top_z), name=f"c{i}")
    return scene


def dense_edt(clouds: list[Cloud], table: TablePlane, cfg: SDFConfig, signed: bool = True) -> np.ndarray:
    """The baseline: one dense table-wide grid, same rasterisation and fill, scipy EDT (signed: two EDTs)."""
    h = cfg.resolution
    pts = np.concatenate([p for p, _ in clouds])
    lo = np.array([table.center[0] - table.size[0] / 2, table.center[1] - table.size[1] / 2, table.top_z - 2 * h])
    hi = np.array([table.center[0] + table.size[0] / 2, table.center[1] + table.size[1] / 2, 0.0])
    hi[2] = pts[:, 2].max() + cfg.truncation
    shape = (np.floor((hi - lo) / h).astype(int) + 1)[::-1]  # (Z, Y, X)
    idx = np.clip(np.round((pts - lo) / h).astype(int), 0, shape[::-1] - 1)
    occ = np.zeros(shape, dtype=bool)
    occ[idx[:, 2], idx[:, 1], idx[:, 0]] = True
    occ[2:] |= np.flip(np.logical_or.accumulate(np.flip(occ[2:], 0), 0), 0)  # extrude down to the table
    outside = ndimage.distance_transform_edt(~occ) * h
    if not signed:
        return outside
    return np.minimum(outside - ndimage.distance_transform_edt(occ) * h + h, cfg.truncation)


def _scene_points(table: TablePlane, n: int, seed: int) -> torch.Tensor:
    rng = np.random.default_rng(seed)
    lo = [table.center[0] - table.size[0] / 2, table.center[1] - table.size[1] / 2, table.top_z]
    hi = [table.center[0] + table.size[0] / 2, table.center[1] + table.size[1] / 2, table.top_z + 0.35]
    return torch.tensor(rng.uniform(lo, hi, size=(n, 3)), dtype=torch.float32)


def _grid_points(grid: SDFGrid, n: int, seed: int) -> torch.Tensor:
    rng = np.random.default_rng(seed)
    local = rng.uniform(grid.origin.numpy(), grid.upper.numpy(), size=(n, 3))
    return torch.tensor(local, dtype=torch.float32) @ grid.pose[:3, :3].T + grid.pose[:3, 3]


def _with_backward(fn: Callable[[torch.Tensor], tuple[torch.Tensor, torch.Tensor]], pts: torch.Tensor) -> None:
    p = pts.clone().requires_grad_(True)
    value, _ = fn(p)
    value.sum().backward()


# ----------------------------------------------------------------------------- memory (child processes)


def _status_mb(field: str) -> float:
    """``VmRSS`` / ``VmHWM`` (peak) of this process from ``/proc/self/status``, in MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) / 1024
    raise KeyError(field)


def memory_child(npz: str, what: str) -> None:
    """Print the peak RSS growth (MB) of building (and querying) ``what`` = ours | dense."""
    data = np.load(npz)
    n = int(data["n"])
    clouds = [(data[f"p{i}"], data[f"T{i}"]) for i in range(n)]
    table = TablePlane(
        (float(data["tc"][0]), float(data["tc"][1])), (float(data["ts"][0]), float(data["ts"][1])), float(data["tz"])
    )
    cfg = SDFConfig(device="cpu")
    pts = _scene_points(table, N_QUERY, 1)
    base = _status_mb("VmRSS")
    Path("/proc/self/clear_refs").write_text("5")  # reset the peak (VmHWM) to the current RSS
    if what == "ours":
        scene = build_scene(clouds, table, cfg)
        _with_backward(scene.query, pts)
    else:
        dense_edt(clouds, table, cfg)
    print(f"{max(_status_mb('VmHWM') - base, 0.0):.1f}")


def peak_mb(clouds: list[Cloud], table: TablePlane, what: str) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        npz = str(Path(tmp) / "clouds.npz")
        arrays: dict[str, Any] = {"n": len(clouds), "tc": table.center, "ts": table.size, "tz": table.top_z}
        for i, (points, pose) in enumerate(clouds):
            arrays[f"p{i}"], arrays[f"T{i}"] = points, pose
        np.savez(npz, **arrays)
        out = subprocess.run(
            [sys.executable, __file__, "--memory-child", npz, what], capture_output=True, text=True, check=True
        )
    return float(out.stdout.strip().splitlines()[-1])


# ----------------------------------------------------------------------------- main


def span_grid_ms(cfg: SDFConfig, reps: int) -> tuple[float, tuple[int, int, int]]:
    """Build time of one object's grid spanning 0.3 m per axis (a 0.08 m cube, 0.11 m padding, no clip)."""
    pts, _ = _box_surface(np.array([0.08, 0.08, 0.08]), 0.003)
    pose = _yaw_pose(0.6, 0.3, 0.04, 0.0)
    cfg = dataclasses.replace(cfg, padding=0.11, clip_at_table=False)
    world = pts[pts[:, 2] > -0.039] + pose[:3, 3]  # no bottom face: the camera does not see it
    grid = build_object_sdf(world, pose, cfg, table_z=0.0)
    return timed(lambda: build_object_sdf(world, pose, cfg, table_z=0.0), reps) * 1e3, grid.shape_xyz


Row = tuple[str, str, str]


def measure_builds(
    clouds: list[Cloud], table: TablePlane, cfg: SDFConfig, reps: int
) -> tuple[list[Row], dict[str, Any]]:
    """Build timings (ours, per object and per scene; scipy EDT per object; the dense baseline)."""
    first = time.perf_counter()
    build_object_sdf(clouds[0][0], clouds[0][1], cfg, table_z=table.top_z)
    first_ms = (time.perf_counter() - first) * 1e3

    def build_one(cloud: Cloud, c: SDFConfig = cfg) -> Callable[[], object]:
        return lambda: build_object_sdf(cloud[0], cloud[1], c, table_z=table.top_z)

    per_obj = [timed(build_one(c), reps) * 1e3 for c in clouds]
    scene = build_scene(clouds, table, cfg)
    grids = list(scene.grids.values())
    voxels = statistics.mean(math.prod(g.shape_xyz) for g in grids) / 1e6
    grid_mb = sum(g.nbytes for g in grids) / 2**20
    scene_ms = timed(lambda: build_scene(clouds, table, cfg), max(3, reps // 2)) * 1e3
    span_ms, span_shape = span_grid_ms(cfg, reps)
    edt_ms = timed(build_one(clouds[0], dataclasses.replace(cfg, method="edt")), reps) * 1e3
    dense = dense_edt(clouds, table, cfg)
    dense_ms = timed(lambda: dense_edt(clouds, table, cfg), max(3, reps // 2)) * 1e3
    outside_ms = timed(lambda: dense_edt(clouds, table, cfg, signed=False), max(3, reps // 2)) * 1e3
    mean = statistics.mean(per_obj)
    spread = f"min {min(per_obj):.1f}, max {max(per_obj):.1f}; first call {first_ms:.0f} ms"
    rows = [
        ("per-object build (mean over objects)", f"{mean:.1f} ms", spread),
        ("grid voxels per object (mean)", f"{voxels:.2f} M", f"{len(grids)} grids, {grid_mb:.0f} MB float32"),
        ("one grid spanning 0.3 m (target ≤ 30 ms)", f"{span_ms:.1f} ms", f"{span_shape} voxels"),
        ("first object, method=edt (scipy)", f"{edt_ms:.1f} ms", f"brushfire: {per_obj[0]:.1f} ms"),
        ("scene build (7 grids + table)", f"{scene_ms:.1f} ms", ""),
        ("dense EDT baseline, signed", f"{dense_ms:.1f} ms", f"{dense.shape} = {dense.size / 1e6:.1f} M voxels"),
        ("dense EDT baseline, outside only", f"{outside_ms:.1f} ms", f"ratio {outside_ms / scene_ms:.1f}×"),
        ("scene build speed-up (target ≥ 5×)", f"{dense_ms / scene_ms:.1f}×", "dense signed / ours"),
    ]
    return rows, {"build_ms": mean, "ratio": dense_ms / scene_ms, "scene": scene}


def measure_queries(scene: SceneSDF, table: TablePlane, reps: int) -> tuple[list[Row], float]:
    """Query timings: one grid and the whole scene, 100k points, with gradients; a solver-sized batch."""
    grid = next(iter(scene.grids.values()))
    gpts, spts = _grid_points(grid, N_QUERY, 0), _scene_points(table, N_QUERY, 1)
    q_grid = timed(lambda: query(grid, gpts), reps) * 1e3
    q_grid_bw = timed(lambda: _with_backward(lambda p: query(grid, p), gpts), reps) * 1e3
    q_scene = timed(lambda: scene.query(spts), reps) * 1e3
    q_scene_bw = timed(lambda: _with_backward(scene.query, spts), reps) * 1e3
    q_soft_bw = timed(lambda: _with_backward(lambda p: scene.query(p, temperature=0.005), spts), reps) * 1e3
    small = spts[:N_SMALL]
    q_small = timed(lambda: _with_backward(lambda p: scene.query(p, temperature=0.005), small), 5 * reps) * 1e3
    rows = [
        ("1 grid: 100k points, value+grad", f"{q_grid:.1f} ms", "no autograd"),
        ("1 grid: 100k points + backward (target ≤ 15 ms)", f"{q_grid_bw:.1f} ms", ""),
        ("scene: 100k points, value+grad", f"{q_scene:.1f} ms", "hard min over 7 grids + table"),
        ("scene: 100k points + backward", f"{q_scene_bw:.1f} ms", f"soft-min τ=5 mm + backward {q_soft_bw:.1f} ms"),
        (f"scene: {N_SMALL} points + backward (one solver step)", f"{q_small:.2f} ms", "soft-min; per-call latency"),
    ]
    return rows, q_grid_bw


def _clouds(synthetic: bool) -> tuple[list[Cloud], TablePlane, str]:
    if synthetic:
        return (*synthetic_clouds(), "synthetic")
    try:
        return (*sensed_clouds(SCENE), SCENE.name)
    except Exception as exc:  # the sensing stack is someone else's module: fall back, and say so
        print(f"(sensing failed: {exc!r}; using synthetic clouds)")
        return (*synthetic_clouds(), "synthetic")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--synthetic", action="store_true", help="synthetic boxes/cylinders, not sensed clouds")
    parser.add_argument("--reps", type=int, default=7)
    parser.add_argument(
        "--threads",
        type=int,
        default=PlanningConfig().threads,
        help="torch threads (default: the planner's, planning.threads; 0: torch's default)",
    )
    parser.add_argument("--memory-child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.memory_child:
        memory_child(*args.memory_child)
        return
    if args.threads:
        torch.set_num_threads(args.threads)
    clouds, table, source = _clouds(args.synthetic)
    cfg = SDFConfig(device="cpu")
    head = f"SDF benchmark — {len(clouds)} objects ({source}), voxel {cfg.resolution * 1e3:.0f} mm, "
    print(
        head
        + f"truncation {cfg.truncation} m, {cfg.method}, {torch.get_num_threads()} torch threads, median of {args.reps}"
    )
    build_rows, built = measure_builds(clouds, table, cfg, args.reps)
    query_rows, q_grid_bw = measure_queries(built["scene"], table, args.reps)
    ours_mb, dense_mb = peak_mb(clouds, table, "ours"), peak_mb(clouds, table, "dense")
    rows = [
        *build_rows,
        *query_rows,
        ("peak RSS growth: build + query", f"{ours_mb:.0f} MB", f"dense baseline {dense_mb:.0f} MB"),
    ]
    width = max(len(r[0]) for r in rows)
    for name, value, note in rows:
        print(f"  {name:<{width}}  {value:>10}  {note}")
    print(
        f"sdf: build_ms={built['build_ms']:.1f} query_us_per_1k={q_grid_bw / (N_QUERY / 1000) * 1e3:.0f} "
        f"ratio_vs_dense_edt={built['ratio']:.1f} peak_mb={ours_mb:.0f}"
    )


if __name__ == "__main__":
    main()
