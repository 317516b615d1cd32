"""Seeded scene generators for the benchmark suites (DESIGN §8) and the quickstart scene.

Layout (world frame, m; robot base at the origin, table tops at z = 0): the pick table is centred at
(0.55, −0.45), 0.60 × 0.50; the place table at (0.70, 0.45), 0.80 × 0.60, its far corner (1.10, 0.75) is
1.33 m from the base — beyond reach (top grasps reach ≈ 0.81 m, side grasps ≈ 1.03 m).

Scene ``k`` of a suite draws every random choice from its own generator, seeded by (suite seed, suite
name, k), so it does not depend on how many scenes are generated: ``--n 100`` extends the committed 30.
A layout is drawn by rejection sampling of footprints (:mod:`jointpnp_cli.scene.layout`); with ``check``,
the scene is then built in PyBullet, settled and checked (:func:`check_scene_physics`); a layout that fails
is redrawn from the same generator.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.scene.layout import Placed, in_band, next_to, place, within
from jointpnp_cli.scene.library import SUITE_RANDOM_URDFS
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec, TableSpec, TargetSpec, TaskSpec, save_scene

__all__ = [
    "SUITES",
    "generate_scene",
    "generate_suite",
    "quickstart_scene",
    "write_suite",
]

SUITES = ("unreachable_target", "clutter_pack", "inline", "stack")
# Inline's G = exp(−α·d⊥²) on the scale of its success rule (a cup within 2 cm of the line, LINE_TOL): α = 2500
# 1/m² gives G = e⁻¹ at 2 cm and 0.78 at 1 cm (α = 1 gave 0.99 at 10 cm: no pull toward the line at all).
INLINE_ALPHA = 2500.0
PICK_TABLE = TableSpec("pick_table", (0.55, -0.45), (0.60, 0.50))
PLACE_TABLE = TableSpec("place_table", (0.70, 0.45), (0.80, 0.60))
TABLES = (PICK_TABLE, PLACE_TABLE)
PhysicsCheck = Callable[[SceneSpec, Config], list[str]]  # problems of a built scene; empty when valid
MAX_ATTEMPTS = 50  # layouts drawn per scene before giving up


def _ycb(names: str) -> tuple[str, ...]:
    return tuple(f"ycb/{n}" for n in names.split())


# Pick objects: every one is at most 0.10 m wide in some horizontal direction (Reflex aperture ≈ 0.11 m).
TARGET_PICKS = _ycb(
    "cracker_box sugar_box chips_can coffee_can soup_can mustard_bottle bleach_cleanser potted_meat_can gelatin_box mug"
)
PACK_PICKS = _ycb("sugar_box mustard_bottle soup_can cracker_box chips_can bleach_cleanser mug potted_meat_can")
HOUSEHOLD = _ycb(
    "cracker_box sugar_box chips_can coffee_can soup_can mustard_bottle bleach_cleanser potted_meat_can "
    "pudding_box wood_block mug pitcher tumbler gelatin_box"
)
BLOBS = tuple(f"pybullet/random_urdfs/{k:03d}" for k in SUITE_RANDOM_URDFS)
TARGET_CLUTTER = (*HOUSEHOLD, "ycb/softball", *BLOBS)
PACK_CLUTTER = (*HOUSEHOLD, *BLOBS)  # no ball: it would roll away when nudged
CUPS = _ycb("cup_small cup_medium cup_large tumbler")
BLOCKS = _ycb("block_cube_large block_brick block_cube block_cube_small block_tall")  # stacked in this order

CORNER_SECTOR = 0.45  # rad: clutter for the unreachable target stands within this of the corner's bearing
FRONTIER_DEPTH = 0.20  # m: ... and grows from an object this close to the band's outer edge
FRONTIER_SECTOR = 0.25  # rad: ... and this close to the corner's bearing (where the best placements are)
PACK_PICK_RADIUS = (0.50, 0.62)  # m: a picked-from-clutter object reachable by top and side grasps
CLUSTER_RADIUS = (0.60, 0.80)  # m: where the first object of a packing cluster stands
CLUSTER_MARGIN = 0.20  # m: the packing region = the cluster's bounding box grown by this (on the table)
SEQUENCE_RADIUS = (0.42, 0.72)  # m: cups and blocks to pick in sequence
SEQUENCE_CLEARANCE = 0.08  # m: between the cups or blocks on the pick table
STACK_RADIUS = (0.55, 0.68)  # m: the stack's base from the robot
STACK_HALF = 0.10  # m: half size of the stack's placement bounds

Builder = Callable[[np.random.Generator, int, int, Config], SceneSpec | None]


# ----------------------------------------------------------------------------- public API


def scene_rng(suite: str, seed: int, k: int) -> np.random.Generator:
    """The generator of scene ``k`` of ``suite`` under suite seed ``seed``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(zlib.crc32(suite.encode()), k)))


def generate_suite(
    suite: str, n: int | None, seed: int, cfg: Config, check: PhysicsCheck | None = None
) -> list[SceneSpec]:
    """Scenes 0 … n−1 of ``suite`` (``n`` None: the suite's ``n_scenes`` in ``cfg.scenes``); ``check``: see
    :func:`generate_scene`."""
    if suite not in SUITES:
        raise InputError.single("--suite", "suite", "one of " + ", ".join(SUITES), suite)
    count = getattr(cfg.scenes, suite).n_scenes if n is None else n
    return [generate_scene(suite, k, seed, cfg, check) for k in range(count)]


def generate_scene(suite: str, k: int, seed: int, cfg: Config, check: PhysicsCheck | None = None) -> SceneSpec:
    """Scene ``k`` of ``suite``; with ``check`` (the simulator's physical validity check, e.g.
    :func:`jointpnp_cli.sim.check.check_scene_physics`), only a layout for which it finds no problem."""
    rng = scene_rng(suite, seed, k)
    build = _BUILDERS[suite]
    for _ in range(MAX_ATTEMPTS):
        scene = build(rng, k, seed, cfg)
        if scene is not None and not (check is not None and check(scene, cfg)):
            return scene
    raise RuntimeError(f"no valid layout for scene {k} of {suite} in {MAX_ATTEMPTS} attempts")


def write_suite(scenes: Sequence[SceneSpec], out_dir: str | Path) -> list[Path]:
    """Write each scene to ``out_dir/<name>.yaml``; returns the paths."""
    paths = [Path(out_dir) / f"{scene.name}.yaml" for scene in scenes]
    for scene, path in zip(scenes, paths, strict=True):
        save_scene(scene, path)
    return paths


def quickstart_scene(cfg: Config) -> SceneSpec:
    """One easy scene for smoke tests: a sugar box 0.55 m from the base; place near a reachable target
    0.75 m away on the place table, which holds two objects well clear of it."""
    objects = (
        ObjectSpec("pick", "ycb/sugar_box", PICK_TABLE.name, (0.45, -0.32), 0.0, "pick"),
        ObjectSpec("c1", "ycb/soup_can", PLACE_TABLE.name, (0.90, 0.60), 0.0),
        ObjectSpec("c2", "ycb/cracker_box", PLACE_TABLE.name, (0.45, 0.62), 0.0),
    )
    task = TaskSpec(cost="target", region=PLACE_TABLE.name, target=TargetSpec((0.62, 0.42), 0.0))
    return SceneSpec("quickstart", "examples", cfg.scenes.seed, TABLES, objects, task)


# ----------------------------------------------------------------------------- suites


def _unreachable_target(rng: np.random.Generator, k: int, seed: int, cfg: Config) -> SceneSpec | None:
    """One object alone on the pick table; ``level`` clutter objects in the band toward the far corner.

    The clutter grows from an object near the outer edge of the band, on the corner's bearing — next to
    the reachable placements nearest the target — each next one 0.08–0.20 m from the group.
    """
    sc = cfg.scenes.unreachable_target
    level = sc.clutter_levels[k % len(sc.clutter_levels)]
    pick_name = TARGET_PICKS[(k // len(sc.clutter_levels)) % len(TARGET_PICKS)]
    pick = place(rng, "pick", resolve_model(pick_name), PICK_TABLE, in_band(PICK_TABLE, _pair(sc.pick_radius)), [], 0.0)
    corner = _far_corner(PLACE_TABLE)
    bearing = math.atan2(corner[1], corner[0])
    models = _draw(rng, [m for m in TARGET_CLUTTER if m != pick_name], level)
    band, gaps = _pair(sc.clutter_band), _pair(sc.clutter_gap)
    first = in_band(PLACE_TABLE, (band[1] - FRONTIER_DEPTH, band[1]), bearing, FRONTIER_SECTOR)
    region = within(band, bearing, CORNER_SECTOR)
    clutter = _cluster(rng, models, "c", first, region, gaps, gaps[0])
    if pick is None or clutter is None:
        return None
    objects = [_spec(pick, PICK_TABLE, "pick"), *(_spec(c, PLACE_TABLE) for c in clutter)]
    task = TaskSpec(cost="target", region=PLACE_TABLE.name, target=TargetSpec(corner, 0.0))
    return _scene("unreachable_target", k, seed, objects, task, level)


def _clutter_pack(rng: np.random.Generator, k: int, seed: int, cfg: Config) -> SceneSpec | None:
    """The pick object among 3–5 close neighbours; a tightly packed cluster of 3–6 on the place table."""
    sc = cfg.scenes.clutter_pack
    pick_name = PACK_PICKS[k % len(PACK_PICKS)]
    n_near = int(rng.integers(sc.pick_neighbours[0], sc.pick_neighbours[1] + 1))
    n_cluster = int(rng.integers(sc.cluster_size[0], sc.cluster_size[1] + 1))
    models = _draw(rng, [m for m in PACK_CLUTTER if m != pick_name], n_near + n_cluster)
    pick = place(rng, "pick", resolve_model(pick_name), PICK_TABLE, in_band(PICK_TABLE, PACK_PICK_RADIUS), [], 0.0)
    if pick is None:
        return None
    near = _neighbours(rng, pick, models[:n_near], _pair(sc.neighbour_gap), _pair(sc.cluster_gap)[0])
    first = in_band(PLACE_TABLE, CLUSTER_RADIUS)
    gaps = _pair(sc.cluster_gap)
    cluster = _cluster(rng, models[n_near:], "p", first, None, gaps, gaps[0], table=PLACE_TABLE)
    if near is None or cluster is None:
        return None
    objects = [_spec(pick, PICK_TABLE, "pick"), *(_spec(o, PICK_TABLE) for o in near)]
    objects += [_spec(o, PLACE_TABLE) for o in cluster]
    task = TaskSpec(
        cost="pack",
        region=PLACE_TABLE.name,
        bounds=_grown_bounds(cluster, CLUSTER_MARGIN, PLACE_TABLE),
        extra={"cluster": [o.name for o in cluster]},
    )
    return _scene("clutter_pack", k, seed, objects, task, n_near)


def _inline(rng: np.random.Generator, k: int, seed: int, cfg: Config) -> SceneSpec | None:
    """Cups on the pick table, to be placed one after another in a row along a line on the place table."""
    n = cfg.scenes.inline.n_objects
    cups = _spread(rng, [CUPS[i % len(CUPS)] for i in range(n)], "cup")
    if cups is None:
        return None
    x0, _, y0, _ = PLACE_TABLE.bounds()
    point = (round(float(rng.uniform(x0 + 0.15, x0 + 0.28)), 4), round(y0 + 0.12, 4))
    angle = round(math.pi / 2 + float(rng.uniform(-0.15, 0.15)), 4)
    order = [cups[i].name for i in rng.permutation(len(cups))]
    task = TaskSpec(
        cost="inline",
        alpha=INLINE_ALPHA,
        region=PLACE_TABLE.name,
        sequence=tuple(order),
        extra={"line": {"point": list(point), "angle": angle}},
    )
    return _scene("inline", k, seed, [_spec(c, PICK_TABLE, "pick") for c in cups], task, None)


def _stack(rng: np.random.Generator, k: int, seed: int, cfg: Config) -> SceneSpec | None:
    """Toy blocks on the pick table, to be stacked (SE(3) placements) at one spot of the place table."""
    n = cfg.scenes.stack.n_objects
    blocks = _spread(rng, [BLOCKS[i % len(BLOCKS)] for i in range(n)], "block")
    if blocks is None:
        return None
    x, y = _spot(rng, PLACE_TABLE, STACK_RADIUS, STACK_HALF)
    task = TaskSpec(
        cost="stack",
        region=PLACE_TABLE.name,
        bounds=(x - STACK_HALF, x + STACK_HALF, y - STACK_HALF, y + STACK_HALF),
        sequence=tuple(b.name for b in blocks),  # bottom to top
        extra={"stack": {"xy": [x, y]}},
    )
    return _scene("stack", k, seed, [_spec(b, PICK_TABLE, "pick") for b in blocks], task, None)


_BUILDERS: dict[str, Builder] = {
    "unreachable_target": _unreachable_target,
    "clutter_pack": _clutter_pack,
    "inline": _inline,
    "stack": _stack,
}


# ----------------------------------------------------------------------------- helpers


def _pair(values: Sequence[float]) -> tuple[float, float]:
    return float(values[0]), float(values[1])


def _draw(rng: np.random.Generator, pool: Sequence[str], n: int) -> list[str]:
    """``n`` different model names from ``pool``, in random order."""
    return [pool[i] for i in rng.choice(len(pool), size=n, replace=False)]


def _far_corner(table: TableSpec) -> tuple[float, float]:
    """The corner of ``table`` farthest from the robot base."""
    x0, x1, y0, y1 = table.bounds()
    corners = [(x, y) for x in (x0, x1) for y in (y0, y1)]
    return max(corners, key=lambda c: math.hypot(*c))


def _cluster(
    rng: np.random.Generator,
    models: Sequence[str],
    prefix: str,
    first: Any,
    region: Callable[[np.ndarray], bool] | None,
    gaps: tuple[float, float],
    clearance: float,
    table: TableSpec = PLACE_TABLE,
) -> list[Placed] | None:
    """Objects grown into a group: the first from ``first``, each next one beside the group, its nearest
    gap in ``gaps``, at least ``clearance`` from all, its xy passing ``region``."""
    placed: list[Placed] = []
    for i, name in enumerate(models):
        model = resolve_model(name)
        propose = first if not placed else next_to(placed, model, gaps)
        near = (placed, gaps[0], gaps[1]) if placed else None
        obj = place(rng, f"{prefix}{i + 1}", model, table, propose, placed, clearance, near, region)
        if obj is None:
            return None
        placed.append(obj)
    return placed


def _neighbours(
    rng: np.random.Generator, pick: Placed, models: Sequence[str], gaps: tuple[float, float], clearance: float
) -> list[Placed] | None:
    """Objects around ``pick``, each ``gaps`` from it and ``clearance`` from one another."""
    placed = [pick]
    for i, name in enumerate(models):
        model = resolve_model(name)
        obj = place(
            rng, f"n{i + 1}", model, PICK_TABLE, next_to([pick], model, gaps), placed, clearance, ([pick], *gaps)
        )
        if obj is None:
            return None
        placed.append(obj)
    return placed[1:]


def _spread(rng: np.random.Generator, models: Sequence[str], prefix: str) -> list[Placed] | None:
    """Objects apart on the pick table (``SEQUENCE_CLEARANCE``), each ``SEQUENCE_RADIUS`` from the base."""
    placed: list[Placed] = []
    for i, name in enumerate(models):
        propose = in_band(PICK_TABLE, SEQUENCE_RADIUS)
        obj = place(rng, f"{prefix}{i + 1}", resolve_model(name), PICK_TABLE, propose, placed, SEQUENCE_CLEARANCE)
        if obj is None:
            return None
        placed.append(obj)
    return placed


def _spot(
    rng: np.random.Generator, table: TableSpec, r_range: tuple[float, float], margin: float
) -> tuple[float, float]:
    """A point on ``table`` at least ``margin`` inside its edges, ``r_range`` from the base (rounded to 0.1 mm)."""
    propose = in_band(table, r_range)
    for _ in range(1000):
        xy, _ = propose(rng)
        if table.contains((float(xy[0]), float(xy[1])), margin):
            return round(float(xy[0]), 4), round(float(xy[1]), 4)
    raise ValueError(f"no point on {table.name} {r_range} m from the base and {margin} m inside its edges")


def _grown_bounds(objs: Sequence[Placed], margin: float, table: TableSpec) -> tuple[float, float, float, float]:
    """The objects' footprint bounding box grown by ``margin``, clipped to ``table`` (x0, x1, y0, y1)."""
    pts = np.concatenate([o.poly for o in objs])
    x0, x1, y0, y1 = table.bounds()
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    return (
        round(max(float(lo[0]), x0), 4),
        round(min(float(hi[0]), x1), 4),
        round(max(float(lo[1]), y0), 4),
        round(min(float(hi[1]), y1), 4),
    )


def _spec(obj: Placed, table: TableSpec, role: str = "clutter") -> ObjectSpec:
    return ObjectSpec(obj.name, obj.model.name, table.name, obj.xy, obj.yaw, role)


def _scene(suite: str, k: int, seed: int, objects: list[ObjectSpec], task: TaskSpec, level: int | None) -> SceneSpec:
    return SceneSpec(
        name=f"{suite}_{k:03d}",
        suite=suite,
        seed=seed,
        tables=TABLES,
        objects=tuple(objects),
        task=task,
        level=level,
        extra={"index": k},
    )
