"""Models from files: URDFs and meshes shipped in ``pybullet_data``, and user meshes (``.obj``/``.stl``).

A URDF is read once by PyBullet itself in a private DIRECT client (so ``package://`` paths, materials and
OBJ object groups mean what they mean to ``loadURDF``); its collision and visual shapes come back as
:class:`~jointpnp_cli.scene.library.Part` lists in the URDF's link frame. Only single-link URDFs are object
models. Meshes are read with trimesh.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet_data
import trimesh

from jointpnp_cli.geometry import Pose
from jointpnp_cli.scene.bullet import connect, pybullet, quiet_c_output
from jointpnp_cli.scene.library import Part

PYBULLET_DATA = Path(pybullet_data.getDataPath())
MESH_SUFFIXES = (".obj", ".stl")


class ModelFileError(ValueError):
    """A model file that exists but cannot be used; the message says what was expected."""


@dataclass(frozen=True)
class UrdfShapes:
    """What PyBullet read from a single-link URDF: mass (kg), parts in the link frame, the first colour."""

    mass: float
    collision: tuple[Part, ...]
    visual: tuple[Part, ...]
    rgba: tuple[float, float, float, float]


def pybullet_path(rel: str) -> Path | None:
    """The file that ``pybullet/<rel>`` names, or None.

    ``rel`` may be a URDF or mesh path inside pybullet_data, a folder holding ``<folder>/<name>.urdf``
    (``random_urdfs/123`` → ``random_urdfs/123/123.urdf``) or a URDF path without its suffix.
    """
    base = (PYBULLET_DATA / rel).resolve()
    if PYBULLET_DATA.resolve() not in base.parents:
        return None
    candidates = [base, base / f"{base.name}.urdf", base.with_name(base.name + ".urdf")]
    for path in candidates:
        if path.is_file() and (path.suffix.lower() == ".urdf" or path.suffix.lower() in MESH_SUFFIXES):
            return path
    return None


def user_mesh_path(model: str, base_dir: Path | None) -> Path:
    """A user mesh path: absolute, or relative to ``base_dir`` (the scene file's folder)."""
    path = Path(model).expanduser()
    if not path.is_absolute():
        path = (base_dir or Path.cwd()) / path
    return path


@functools.lru_cache(maxsize=256)
def load_mesh(path: str) -> trimesh.Trimesh:
    """A mesh file as one Trimesh (object groups concatenated), unprocessed. Do not modify the result."""
    try:
        mesh = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds
        raise ModelFileError(f"a readable mesh file ({type(exc).__name__}: {exc})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.vertices) < 4:
        raise ModelFileError("a mesh file with at least 4 vertices")
    return mesh


@functools.lru_cache(maxsize=256)
def read_urdf(path: str) -> UrdfShapes:
    """Read a single-link URDF with PyBullet; raise :class:`ModelFileError` if it cannot be an object."""
    client = connect()
    try:
        try:
            with quiet_c_output():
                body = client.loadURDF(path)
        except pybullet.error:
            raise ModelFileError("a URDF that PyBullet can load (loadURDF failed)") from None
        if client.getNumJoints(body) > 0:
            raise ModelFileError("a single-link object URDF (this one has joints)")
        info = client.getDynamicsInfo(body, -1)
        inertial = Pose(np.array(info[3]), np.array(info[4]))
        collision = tuple(_collision_part(inertial, d) for d in client.getCollisionShapeData(body, -1))
        visual_data = [d for d in client.getVisualShapeData(body) if d[1] == -1]
        visual = tuple(_part(d[2], d[3], d[4], d[5], d[6]) for d in visual_data)
        rgba = tuple(float(x) for x in visual_data[0][7]) if visual_data else (0.6, 0.6, 0.6, 1.0)
    finally:
        client.disconnect()
    if not collision:
        raise ModelFileError("a URDF whose link has collision geometry")
    return UrdfShapes(float(info[0]), collision, visual or collision, rgba)  # type: ignore[arg-type]


def _collision_part(inertial: Pose, data: tuple) -> Part:
    """A collision shape of getCollisionShapeData (posed in the inertial frame) in the link frame."""
    local = Pose(np.array(data[5]), np.array(data[6]))
    pose = inertial @ local
    return _part(data[2], data[3], data[4], tuple(pose.position), tuple(pose.quat))


def _part(geom: int, dims: tuple, file: bytes | str, pos: tuple, quat: tuple) -> Part:
    """A Part from PyBullet's shape data (type, dimensions, file name, local frame)."""
    pos3 = (float(pos[0]), float(pos[1]), float(pos[2]))
    q = (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3]))
    name = file.decode() if isinstance(file, bytes) else file
    if geom == pybullet.GEOM_BOX:
        return Part("box", (float(dims[0]), float(dims[1]), float(dims[2])), pos3, q)
    if geom == pybullet.GEOM_SPHERE:
        return Part("sphere", (float(dims[0]),), pos3, q)
    if geom == pybullet.GEOM_CYLINDER:
        return Part("cylinder", (float(dims[1]), float(dims[0])), pos3, q)
    if geom == pybullet.GEOM_CAPSULE:
        return Part("capsule", (float(dims[1]), float(dims[0])), pos3, q)
    if geom == pybullet.GEOM_MESH:
        return Part("mesh", (float(dims[0]), float(dims[1]), float(dims[2])), pos3, q, file=name)
    raise ModelFileError(f"a URDF made of boxes, spheres, cylinders, capsules and meshes (geometry type {geom})")


def default_mass(mesh: trimesh.Trimesh, scale: float, density: float) -> float:
    """Mass (kg) of a user mesh's convex hull at ``density`` kg/m³, clipped to [0.02, 2.0] kg."""
    volume = float(mesh.convex_hull.volume) * scale**3
    return float(np.clip(volume * density, 0.02, 2.0))
