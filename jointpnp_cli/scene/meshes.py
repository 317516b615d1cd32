"""Object models as trimesh surfaces (the built-ins' primitives, pybullet_data and user mesh files)."""

from __future__ import annotations

import functools

import numpy as np
import trimesh

from jointpnp_cli.geometry import make_transform
from jointpnp_cli.scene import external
from jointpnp_cli.scene.library import Part
from jointpnp_cli.scene.objects import ObjectModel

CYLINDER_SECTIONS = 48  # facets of a rendered / meshed cylinder


def model_mesh(model: ObjectModel, collision: bool = False) -> trimesh.Trimesh:
    """The model's surface in its body frame (m), a new mesh each call.

    Built-ins: the union of their primitives (cylinders with 48 facets), which is also what is rendered.
    Files: the visual meshes (``collision=True``: the collision meshes; a user mesh's convex hull).
    """
    return _model_mesh(model, collision).copy()


@functools.lru_cache(maxsize=256)
def _model_mesh(model: ObjectModel, collision: bool) -> trimesh.Trimesh:
    parts = model.collision if collision or model.kind == "builtin" else model.visual
    meshes = [part_mesh(p) for p in parts]
    if len(meshes) == 1:
        return meshes[0]
    if model.kind == "builtin":
        try:
            union = trimesh.boolean.union(meshes, engine="manifold")
            if isinstance(union, trimesh.Trimesh) and union.is_volume:
                return union
        except Exception:  # fall back to the overlapping parts
            pass
    joined = trimesh.util.concatenate(meshes)
    assert isinstance(joined, trimesh.Trimesh)
    return joined


def part_mesh(part: Part) -> trimesh.Trimesh:
    """One part as a trimesh in its parent frame (a hull part: the convex hull of its file)."""
    if part.shape == "box":
        mesh = trimesh.creation.box(extents=part.dims)
    elif part.shape == "sphere":
        mesh = trimesh.creation.icosphere(subdivisions=3, radius=part.dims[0])
    elif part.shape == "cylinder":
        mesh = trimesh.creation.cylinder(radius=part.dims[0], height=part.dims[1], sections=CYLINDER_SECTIONS)
    elif part.shape == "capsule":
        mesh = trimesh.creation.capsule(height=part.dims[1], radius=part.dims[0], count=[16, 16])
    else:
        source = external.load_mesh(part.file)
        mesh = (source.convex_hull if part.hull else source).copy()
        mesh.apply_scale(np.asarray(part.dims))
    mesh.apply_transform(make_transform(part.pos, part.quat))
    return mesh
