"""The object library: model names → :class:`ObjectModel` → PyBullet bodies and trimesh surfaces.

Model names (DESIGN §5):

- ``ycb/<name>`` — a built-in household shape of :mod:`jointpnp_cli.scene.library` (primitives).
- ``pybullet/<path>`` — a URDF or mesh shipped in ``pybullet_data`` (``pybullet/random_urdfs/123`` means
  ``random_urdfs/123/123.urdf``). Collision is what ``loadURDF`` makes of the URDF (an OBJ becomes one convex
  hull per object group). Random URDFs are ≈ 0.1 m blobs of 0.1 kg; ``toys/concave_box.urdf`` does not load.
- a path to a ``.obj``/``.stl`` file (absolute, or relative to the scene file's folder). Collision is the
  *convex hull* of the mesh; mass, unless given, is that hull's volume × 400 kg/m³ (clipped to 0.02–2 kg).

**Body frame** of every model: z up with the object upright, origin at the centre of the axis-aligned
bounding box of its collision geometry, so the body-frame AABB is ``±extents / 2`` and the lowest point is
``extents[2] / 2`` below the origin (:attr:`ObjectModel.rest_offset_z` adds the collision margin of hull
shapes, 1 mm). PyBullet's base (inertial) frame *is* this frame: the centre of mass is placed at the bounding
box centre (for URDFs too), so ``getBasePositionAndOrientation`` returns the body pose. ``scale`` scales the
geometry; mass scales with scale³ unless ``mass`` is given. Models are resolved (and files read) once per
process and cached.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from jointpnp_cli.errors import InputError
from jointpnp_cli.geometry import quat_to_matrix
from jointpnp_cli.scene import external
from jointpnp_cli.scene.library import BUILTINS, MAX_PARTS, Part, Vec3

__all__ = [
    "BUILTINS",
    "ObjectModel",
    "check_model",
    "resolve_model",
]

HULL_MARGIN = 0.001  # m: PyBullet's collision margin around convex-hull (mesh) shapes
USER_MESH_DENSITY = 400.0  # kg/m³
RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class ObjectModel:
    """A resolved object model; every pose and size is in its body frame (module docstring), in m / kg.

    ``collision`` parts make the PyBullet collision shape, ``visual`` parts the rendered one (for built-ins
    the same primitives, rendered as the tessellated :func:`model_mesh`). ``friction`` None means
    ``physics.object_friction``. ``footprint`` is ``circle`` (round bodies) or ``rect`` (the bounding box);
    ``upright`` False marks a body with no preferred up (a ball).
    """

    name: str
    kind: str  # builtin | pybullet | mesh
    mass: float
    collision: tuple[Part, ...]
    visual: tuple[Part, ...]
    extents: Vec3
    rgba: RGBA
    category: str = "object"
    footprint: str = "rect"
    upright: bool = True
    friction: float | None = None
    rolling_friction: float = 0.0
    margin: float = 0.0
    scale: float = 1.0
    source: str = ""  # the URDF or mesh file, if any

    @property
    def rest_offset_z(self) -> float:
        """Height (m) of the body origin above the surface the upright object rests on."""
        return self.extents[2] / 2 + self.margin

    def rest_offset(self, quat: Any) -> float:
        """Height (m) of the body origin above the surface the object rests on in orientation ``quat``
        (x, y, z, w): the depth of the lowest point of its collision shape so turned, plus the hull margin."""
        turn = Rotation.from_quat(np.asarray(quat, dtype=float))
        return self.margin - min(float(part_aabb(_turned(p, turn))[0, 2]) for p in self.collision)

    def rest_pose(self, xy: Any, quat: Any, top_z: float) -> tuple[np.ndarray, np.ndarray]:
        """(position, quat) that rests the object in orientation ``quat`` on a surface at ``top_z``, its body
        origin above ``xy``."""
        return np.array([xy[0], xy[1], top_z + self.rest_offset(quat)]), np.asarray(quat, dtype=float)


# ----------------------------------------------------------------------------- names


def expected_model() -> str:
    """What a model name may be, in words (for error messages)."""
    names = ", ".join(sorted(BUILTINS))
    return (
        f"a built-in model ycb/<name> (one of: {names}), pybullet/<path to a URDF or mesh in pybullet_data>, "
        "or a path to a .obj/.stl file"
    )


def check_model(model: str, base_dir: Path) -> str | None:
    """None when ``model`` resolves to a usable model; otherwise what was expected, in words."""
    try:
        resolve_model(model, base_dir=base_dir)
    except InputError as exc:
        return exc.problems[0].expected
    return None


def resolve_model(
    model: str, scale: float = 1.0, mass: float | None = None, base_dir: Path | None = None
) -> ObjectModel:
    """The :class:`ObjectModel` a scene's ``model`` names; raises :class:`InputError` if it names none."""
    return _resolve(model, float(scale), None if mass is None else float(mass), base_dir)


@functools.lru_cache(maxsize=1024)
def _resolve(model: str, scale: float, mass: float | None, base_dir: Path | None) -> ObjectModel:
    try:
        if model.startswith("ycb/"):
            base = _builtin(model)
        elif model.startswith("pybullet/"):
            base = _pybullet(model)
        elif Path(model).suffix.lower() in external.MESH_SUFFIXES:
            base = _user_mesh(model, base_dir)
        else:
            raise external.ModelFileError(expected_model())
    except external.ModelFileError as exc:
        raise InputError.single(str(base_dir or "scene"), "model", str(exc), model) from None
    return _scaled(base, scale, mass)


def _builtin(model: str) -> ObjectModel:
    entry = BUILTINS.get(model[len("ycb/") :])
    if entry is None:
        raise external.ModelFileError(expected_model())
    parts, extents = _centred(entry.parts)
    return ObjectModel(
        name=model,
        kind="builtin",
        mass=entry.mass,
        collision=parts,
        visual=parts,
        extents=extents,
        rgba=entry.rgba,
        category=entry.category,
        footprint=entry.footprint,
        upright=entry.upright,
        rolling_friction=entry.rolling_friction,
    )


def _pybullet(model: str) -> ObjectModel:
    path = external.pybullet_path(model[len("pybullet/") :])
    if path is None:
        raise external.ModelFileError(
            "pybullet/<path> naming a URDF or .obj/.stl in pybullet_data (e.g. pybullet/random_urdfs/123)"
        )
    if path.suffix.lower() in external.MESH_SUFFIXES:
        return replace(_mesh_model(model, path), kind="pybullet")
    shapes = external.read_urdf(str(path))
    if len(shapes.collision) > MAX_PARTS or len(shapes.visual) > MAX_PARTS:
        raise external.ModelFileError(f"a URDF with at most {MAX_PARTS} collision and visual shapes")
    lo, hi = _parts_aabb(shapes.collision)
    centre = (lo + hi) / 2
    return ObjectModel(
        name=model,
        kind="pybullet",
        mass=shapes.mass,
        collision=_shifted(shapes.collision, -centre),
        visual=_shifted(shapes.visual, -centre),
        extents=_vec3(hi - lo),
        rgba=shapes.rgba,
        category="urdf",
        margin=HULL_MARGIN if any(p.shape == "mesh" for p in shapes.collision) else 0.0,
        source=str(path),
    )


def _user_mesh(model: str, base_dir: Path | None) -> ObjectModel:
    path = external.user_mesh_path(model, base_dir)
    if not path.is_file():
        raise external.ModelFileError(f"an existing .obj/.stl file (looked for {path})")
    return _mesh_model(model, path)


def _mesh_model(model: str, path: Path) -> ObjectModel:
    """A mesh file as an object: collision = its convex hull, visual = the mesh, both centred."""
    mesh = external.load_mesh(str(path))
    lo, hi = mesh.bounds
    centre = (lo + hi) / 2
    pos = _vec3(-centre)
    hull = Part("mesh", (1.0, 1.0, 1.0), pos, file=str(path), hull=True)
    visual = Part("mesh", (1.0, 1.0, 1.0), pos, file=str(path))
    return ObjectModel(
        name=model,
        kind="mesh",
        mass=external.default_mass(mesh, 1.0, USER_MESH_DENSITY),
        collision=(hull,),
        visual=(visual,),
        extents=_vec3(hi - lo),
        rgba=(0.65, 0.65, 0.68, 1.0),
        category="mesh",
        margin=HULL_MARGIN,
        source=str(path),
    )


def _scaled(model: ObjectModel, scale: float, mass: float | None) -> ObjectModel:
    if scale == 1.0 and mass is None:
        return model
    if mass is None and model.collision[0].hull:  # a mesh: hull volume × density at this scale
        mass = external.default_mass(external.load_mesh(model.source), scale, USER_MESH_DENSITY)
    return replace(
        model,
        mass=mass if mass is not None else model.mass * scale**3,
        collision=tuple(_scale_part(p, scale) for p in model.collision),
        visual=tuple(_scale_part(p, scale) for p in model.visual),
        extents=_vec3(np.multiply(model.extents, scale)),
        scale=model.scale * scale,
    )


def _scale_part(part: Part, s: float) -> Part:
    return replace(part, dims=tuple(d * s for d in part.dims), pos=_vec3(np.multiply(part.pos, s)))


# ----------------------------------------------------------------------------- geometry of parts


def _vec3(v: Any) -> Vec3:
    return (float(v[0]), float(v[1]), float(v[2]))


def _centred(parts: tuple[Part, ...]) -> tuple[tuple[Part, ...], Vec3]:
    lo, hi = _parts_aabb(parts)
    return _shifted(parts, -(lo + hi) / 2), _vec3(hi - lo)


def _turned(part: Part, turn: Rotation) -> Part:
    """``part`` with its parent frame turned by ``turn`` about the origin."""
    quat = (turn * Rotation.from_quat(part.quat)).as_quat()
    return replace(part, pos=_vec3(turn.apply(part.pos)), quat=(quat[0], quat[1], quat[2], quat[3]))


def _shifted(parts: tuple[Part, ...], offset: np.ndarray) -> tuple[Part, ...]:
    return tuple(replace(p, pos=_vec3(np.add(p.pos, offset))) for p in parts)


def _parts_aabb(parts: tuple[Part, ...]) -> tuple[np.ndarray, np.ndarray]:
    boxes = np.array([part_aabb(p) for p in parts])
    return boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)


def part_aabb(part: Part) -> np.ndarray:
    """(2, 3) exact axis-aligned bounds [lo, hi] of a part in its parent frame (m)."""
    rot = quat_to_matrix(part.quat)
    if part.shape == "box":
        half = np.abs(rot) @ (np.asarray(part.dims) / 2)
    elif part.shape == "sphere":
        half = np.full(3, part.dims[0])
    elif part.shape == "cylinder":
        radius, length = part.dims
        axis = rot[:, 2]
        half = np.abs(axis) * length / 2 + radius * np.sqrt(np.clip(1 - axis**2, 0, 1))
    elif part.shape == "capsule":
        radius, length = part.dims
        half = np.abs(rot[:, 2]) * length / 2 + radius
    else:
        pts = external.load_mesh(part.file).vertices * np.asarray(part.dims)
        pts = pts @ rot.T + np.asarray(part.pos)
        return np.array([pts.min(axis=0), pts.max(axis=0)])
    return np.array([np.asarray(part.pos) - half, np.asarray(part.pos) + half])
