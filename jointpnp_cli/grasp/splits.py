"""The grasp-data objects and their train / validation / test split (by object, deterministic).

Object names:

* ``ycb/<name>`` — a built-in household shape (``scene/library.py``);
* ``pybullet/random_urdfs/<kkk>`` — one of pybullet_data's 1000 random blobs; dropped in a random
  orientation and sensed where it comes to rest (most tip over from their URDF orientation);
* ``prim/box_<k>``, ``prim/cyl_<k>`` — procedural boxes and cylinders with seeded, YCB-like sizes (even k:
  box, odd k: cylinder), written once as OBJ meshes (their convex hull is the shape) under ``<out>/meshes``.

The split (:func:`object_splits`):

* **test** (held out, the benchmark's objects): every built-in that a benchmark suite *picks*
  (``TARGET_PICKS`` ∪ ``PACK_PICKS``: cracker box, sugar box, chips can, coffee can, soup can, mustard,
  bleach, potted meat, gelatin box, mug), ``test_suite_urdfs`` of the suites' clutter blobs
  (``SUITE_RANDOM_URDFS``) and ``test_urdfs`` other random blobs;
* **val**: ``val_urdfs`` random blobs and ``val_primitives`` primitives;
* **train**: the built-ins that no suite picks (pudding box, wood block, foam brick, tuna can, pitcher,
  softball), ``train_urdfs`` random blobs and ``train_primitives`` primitives.

Never trained on, nor in any split: the suites' clutter blobs outside the test split, the cups and the toy
blocks (picked by the inline and stack suites). Random blobs are drawn from a permutation seeded by
``grasp.data.seed``, so the three splits are disjoint and the same on every machine.
"""

from __future__ import annotations

import os
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from jointpnp_cli.config import GraspDataConfig
from jointpnp_cli.scene.generate import BLOCKS, CUPS, PACK_PICKS, TARGET_PICKS
from jointpnp_cli.scene.library import BUILTINS, SUITE_RANDOM_URDFS

SPLITS = ("train", "val", "test")
N_RANDOM_URDFS = 1000
SUITE_PICKS: tuple[str, ...] = tuple(sorted({*TARGET_PICKS, *PACK_PICKS, *CUPS, *BLOCKS}))
TEST_BUILTINS: tuple[str, ...] = tuple(sorted({*TARGET_PICKS, *PACK_PICKS}))
TRAIN_BUILTINS: tuple[str, ...] = tuple(sorted(f"ycb/{n}" for n in BUILTINS if f"ycb/{n}" not in SUITE_PICKS))
PRIMITIVE_DENSITY = (150.0, 500.0)  # kg/m³, drawn per primitive
PRIMITIVE_MASS = (0.05, 0.8)  # kg, clipped
CYLINDER_SECTIONS = 32


@dataclass(frozen=True)
class GraspObject:
    """A grasp-data object: its ``name`` (module docstring), the ``model`` a scene names (a mesh path for a
    primitive), its ``mass`` (kg; None: the model's own) and how it is put down: ``upright`` (random yaw)
    or ``tumble`` (random orientation, then it settles)."""

    name: str
    model: str
    mass: float | None
    drop: str


def _urdf(k: int) -> str:
    return f"pybullet/random_urdfs/{k:03d}"


def _permutation(seed: int, tag: str, items: list[int]) -> list[int]:
    rng = np.random.default_rng([seed, zlib.crc32(tag.encode())])
    return [items[i] for i in rng.permutation(len(items))]


def object_splits(cfg: GraspDataConfig) -> dict[str, tuple[str, ...]]:
    """Object names of each split (``train``, ``val``, ``test``); disjoint, deterministic in ``cfg.seed``."""
    suite = set(SUITE_RANDOM_URDFS)
    blobs = _permutation(cfg.seed, "random_urdfs", [k for k in range(N_RANDOM_URDFS) if k not in suite])
    suite_blobs = _permutation(cfg.seed, "suite_urdfs", sorted(suite))
    n_test, n_val, n_train = cfg.test_urdfs, cfg.val_urdfs, cfg.train_urdfs
    test_blobs = blobs[:n_test]
    val_blobs = blobs[n_test : n_test + n_val]
    train_blobs = blobs[n_test + n_val : n_test + n_val + n_train]
    n_prim = cfg.train_primitives
    return {
        "train": (
            *TRAIN_BUILTINS,
            *(_urdf(k) for k in train_blobs),
            *(primitive_name(i) for i in range(n_prim)),
        ),
        "val": (*(_urdf(k) for k in val_blobs), *(primitive_name(n_prim + i) for i in range(cfg.val_primitives))),
        "test": (*TEST_BUILTINS, *(_urdf(k) for k in suite_blobs[: cfg.test_suite_urdfs]), *map(_urdf, test_blobs)),
    }


# ----------------------------------------------------------------------------- procedural primitives


def primitive_name(index: int) -> str:
    """``prim/box_<k>`` for even ``index``, ``prim/cyl_<k>`` for odd."""
    return f"prim/{'box' if index % 2 == 0 else 'cyl'}_{index:03d}"


def primitive_shape(name: str, seed: int) -> tuple[str, tuple[float, ...], float]:
    """(kind, size, mass kg) of primitive ``name``: a box (dx, dy, dz) with dx ≥ dy, or a cylinder
    (diameter, height); seeded by (``seed``, name)."""
    rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
    kind = name.split("/")[1].split("_")[0]
    if kind == "box":
        narrow = rng.uniform(0.035, 0.10)
        size: tuple[float, ...] = (float(rng.uniform(narrow, 0.17)), float(narrow), float(rng.uniform(0.04, 0.25)))
        volume = size[0] * size[1] * size[2]
    else:
        size = (float(rng.uniform(0.04, 0.11)), float(rng.uniform(0.04, 0.26)))
        volume = np.pi * size[0] ** 2 / 4 * size[1]
    mass = float(np.clip(volume * rng.uniform(*PRIMITIVE_DENSITY), *PRIMITIVE_MASS))
    return kind, size, mass


def primitive_mesh(kind: str, size: tuple[float, ...]) -> trimesh.Trimesh:
    """The primitive's surface (m), centred on its bounding box, z up."""
    if kind == "box":
        return trimesh.creation.box(extents=size)
    return trimesh.creation.cylinder(radius=size[0] / 2, height=size[1], sections=CYLINDER_SECTIONS)


def write_primitive(name: str, seed: int, mesh_dir: Path) -> tuple[Path, float]:
    """Write primitive ``name`` as an OBJ under ``mesh_dir`` (atomically, once); returns (path, mass kg)."""
    kind, size, mass = primitive_shape(name, seed)
    path = mesh_dir / f"{name.split('/')[1]}_s{seed}.obj"
    if not path.is_file():
        mesh_dir.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        tmp.write_text(str(primitive_mesh(kind, size).export(file_type="obj")))
        os.replace(tmp, path)
    return path, mass


def grasp_object(name: str, cfg: GraspDataConfig, mesh_dir: Path) -> GraspObject:
    """The :class:`GraspObject` of ``name`` (writing a primitive's mesh under ``mesh_dir`` if needed)."""
    if name.startswith("prim/"):
        path, mass = write_primitive(name, cfg.seed, mesh_dir)
        return GraspObject(name, str(path.resolve()), mass, "upright")
    if name.startswith("pybullet/random_urdfs/"):
        return GraspObject(name, name, None, "tumble")
    return GraspObject(name, name, None, "upright")


def object_slug(name: str) -> str:
    """A file-name-safe form of an object name (``/`` → ``-``)."""
    return name.replace("/", "-")
