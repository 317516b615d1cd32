"""Building an :class:`~jointpnp_cli.scene.objects.ObjectModel` as a PyBullet body, and as a trimesh surface.

The body's base frame is the model's body frame (origin at its bounding-box centre, which is also the centre
of mass). Built-ins collide as exact primitives and are rendered as their tessellated union
(:func:`model_mesh`), so a rendered depth image lies on ``model_mesh(model)`` to < 0.2 mm.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

import numpy as np

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.scene import external
from jointpnp_cli.scene.bullet import pybullet
from jointpnp_cli.scene.library import Part
from jointpnp_cli.scene.meshes import model_mesh

if TYPE_CHECKING:
    from jointpnp_cli.scene.objects import ObjectModel

_GEOM = {
    "box": pybullet.GEOM_BOX,
    "sphere": pybullet.GEOM_SPHERE,
    "cylinder": pybullet.GEOM_CYLINDER,
    "capsule": pybullet.GEOM_CAPSULE,
    "mesh": pybullet.GEOM_MESH,
}


# ----------------------------------------------------------------------------- PyBullet


def spawn_object(client: Any, model: ObjectModel, position: Any, quat: Any, physics: PhysicsConfig) -> int:
    """Create ``model`` in ``client`` (a BulletClient) with its body frame at ``position`` (m), ``quat``
    (x, y, z, w); set friction, contact stiffness and damping on every link (grasp-physics.md V4)."""
    col = _collision_shape(client, model.collision)
    vis = _visual_shape(client, model)
    body = client.createMultiBody(
        baseMass=model.mass,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=vis,
        basePosition=[float(x) for x in position],
        baseOrientation=[float(x) for x in quat],
    )
    if body < 0:
        raise RuntimeError(f"PyBullet could not create a body for {model.name}")
    client.changeVisualShape(body, -1, rgbaColor=list(model.rgba))
    apply_dynamics(client, body, model, physics)
    return int(body)


def apply_dynamics(client: Any, body: int, model: ObjectModel, physics: PhysicsConfig) -> None:
    """Contact settings of an object body (all links): lateral friction (the model's, else the config's),
    spinning and rolling friction, contact stiffness (N/m) and damping; with ``physics.sleeping`` it may sleep."""
    friction = physics.object_friction if model.friction is None else model.friction
    for link in range(-1, client.getNumJoints(body)):
        client.changeDynamics(
            body,
            link,
            lateralFriction=friction,
            spinningFriction=physics.spinning_friction,
            rollingFriction=model.rolling_friction,
            contactStiffness=physics.contact_stiffness,
            contactDamping=physics.contact_damping,
        )
    if physics.sleeping:  # Bullet's multibodies sleep after 2 s below 0.22 m/s (v² + ω² < 0.05) unless told
        client.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_ENABLE_SLEEPING,
                              sleepThreshold=physics.rest_speed**2)  # fmt: skip


def _collision_shape(client: Any, parts: tuple[Part, ...]) -> int:
    if len(parts) == 1 and parts[0].hull:
        part = parts[0]
        verts = _hull_vertices(part.file) * np.asarray(part.dims)
        shape = client.createCollisionShape(
            pybullet.GEOM_MESH, vertices=verts.tolist(), collisionFramePosition=list(part.pos),
            collisionFrameOrientation=list(part.quat),
        )  # fmt: skip
    else:
        args = _shape_arrays(parts)
        shape = client.createCollisionShapeArray(
            collisionFramePositions=args.pop("positions"), collisionFrameOrientations=args.pop("orientations"), **args
        )
    if shape < 0:
        raise RuntimeError("PyBullet could not create a collision shape")
    return int(shape)


def _visual_shape(client: Any, model: ObjectModel) -> int:
    if model.kind == "builtin":
        mesh = model_mesh(model)
        return int(
            client.createVisualShape(
                pybullet.GEOM_MESH,
                vertices=mesh.vertices.tolist(),
                indices=mesh.faces.ravel().tolist(),
                normals=mesh.vertex_normals.tolist(),
                rgbaColor=list(model.rgba),
            )
        )
    args = _shape_arrays(model.visual)
    return int(
        client.createVisualShapeArray(
            visualFramePositions=args.pop("positions"), visualFrameOrientations=args.pop("orientations"), **args
        )
    )


def _shape_arrays(parts: tuple[Part, ...]) -> dict[str, list]:
    """Keyword lists of createCollisionShapeArray / createVisualShapeArray for ``parts``."""
    out: dict[str, list] = {k: [] for k in ("shapeTypes", "halfExtents", "radii", "lengths", "fileNames")}
    out.update(meshScales=[], positions=[], orientations=[])
    for p in parts:
        out["shapeTypes"].append(_GEOM[p.shape])
        out["halfExtents"].append([d / 2 for d in p.dims] if p.shape == "box" else [0.0, 0.0, 0.0])
        out["radii"].append(p.dims[0] if p.shape in ("sphere", "cylinder", "capsule") else 0.0)
        out["lengths"].append(p.dims[1] if p.shape in ("cylinder", "capsule") else 0.0)
        out["fileNames"].append(p.file if p.shape == "mesh" else "")
        out["meshScales"].append(list(p.dims) if p.shape == "mesh" else [1.0, 1.0, 1.0])
        out["positions"].append(list(p.pos))
        out["orientations"].append(list(p.quat))
    return out


@functools.lru_cache(maxsize=128)
def _hull_vertices(path: str) -> np.ndarray:
    return np.asarray(external.load_mesh(path).convex_hull.vertices)


# ----------------------------------------------------------------------------- trimesh
