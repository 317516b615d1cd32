"""Physical validity of a scene: built in a PyBullet world and settled, does everything rest where asked?

:func:`settle_scene` builds a scene (no robot), lets it come to rest and measures every object against the pose
its file gives (:class:`Rest`); :func:`check_scene_physics` lists what is wrong. With ``drop_all`` every object is
dropped (``settle: true``) and only has to come to rest on its table; :func:`rested_scene` then writes the rested
poses back as ``xy`` + ``rpy`` (``yaw`` for an object that stands upright), a scene that rests as given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from jointpnp_cli.config import PhysicsConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import Pose, euler_from_quat, quat_to_matrix, tilt_angle
from jointpnp_cli.scene.objects import ObjectModel, resolve_model
from jointpnp_cli.scene.spec import ObjectSpec, SceneSpec

if TYPE_CHECKING:
    from jointpnp_cli.sim.world import World

MAX_PENETRATION = 1e-3  # m: deeper overlap between any two bodies is a problem
MAX_SHIFT = 4e-3  # m: largest horizontal drift from the requested xy while settling
MAX_TILT = math.radians(3.0)  # largest tilt of an object from its requested orientation after settling
MAX_SINK = 3e-3  # m: largest distance of the resting height from the nominal one (beyond the contact's sink)
UPRIGHT_WRITE = 1e-3  # rad: a rested object tilted less than this is written back upright (yaw, no rpy)


@dataclass(frozen=True)
class Rest:
    """Where an object came to rest, measured against the pose its scene gives."""

    name: str
    pose: Pose  # the rested body pose (world)
    shift: float  # m: horizontal distance of the body origin from the given xy
    tilt: float  # rad: how far its up direction turned from the given orientation's
    height: float  # m: its lowest point above its table top (negative: sunk in)
    speed: float  # m/s


def check_scene_physics(scene: SceneSpec, cfg: Config) -> list[str]:
    """Problems found after building ``scene`` (no robot) and settling it; empty when the scene is valid.

    Checked: no two bodies interpenetrate by more than 1 mm; every object is at rest (speed below
    ``physics.rest_speed``) on its table (its lowest point within 3 mm of the table top) and, unless it is dropped
    (``settle: true``), within 4 mm of its requested xy and — unless its model has no preferred up — tilted less
    than 3° from its requested orientation. An object's soft contact with its table may sink in by
    :func:`contact_sink` more than these tolerances.
    """
    return settle_scene(scene, cfg)[0]


def settle_scene(scene: SceneSpec, cfg: Config, drop_all: bool = False) -> tuple[list[str], list[Rest]]:
    """Build ``scene`` (no robot; with ``drop_all`` every object dropped), settle it and measure every object:
    the problems (as :func:`check_scene_physics`) and each object's :class:`Rest`, in scene order."""
    from jointpnp_cli.sim.world import World

    built = dropped(scene) if drop_all else scene
    with World.build(built, cfg, robot=False) as world:
        models = {o.name: resolve_model(o.model, o.scale, o.mass, scene.base_dir) for o in built.objects}
        rests = [_rest(world, o, models[o.name]) for o in built.objects]
        problems = _overlaps(world, built, models, cfg.sim.physics)
    for obj, rest in zip(built.objects, rests, strict=True):
        problems += _rest_problems(obj, rest, models[obj.name], cfg.sim.physics)
    return problems, rests


def dropped(scene: SceneSpec) -> SceneSpec:
    """``scene`` with every object dropped and left to rest (``settle: true``)."""
    return replace(scene, objects=tuple(replace(o, settle=True) for o in scene.objects))


def rested_scene(scene: SceneSpec, rests: list[Rest]) -> SceneSpec:
    """``scene`` with every object at its rested pose (``xy`` + ``rpy``, no ``settle``): a scene at rest as given."""
    by_name = {r.name: r for r in rests}
    return replace(scene, objects=tuple(_at_rest(o, by_name[o.name].pose) for o in scene.objects))


def _at_rest(obj: ObjectSpec, pose: Pose) -> ObjectSpec:
    """``obj`` at ``pose``: ``rpy``, or only ``yaw`` when it stands upright to within :data:`UPRIGHT_WRITE`."""
    roll, pitch, yaw = (float(a) for a in euler_from_quat(pose.quat))
    xy = (float(pose.position[0]), float(pose.position[1]))
    rpy = None if tilt_angle(pose.quat) < UPRIGHT_WRITE else (roll, pitch, yaw)
    return replace(obj, xy=xy, yaw=yaw, rpy=rpy, settle=False)


def contact_sink(model: ObjectModel, physics: PhysicsConfig) -> float:
    """How far (m) an object may sink into its table at rest: its weight on one soft contact, m·g / k.

    Every object's contact is soft (``contactStiffness`` k, grasp-physics.md V4): a spring that at rest carries
    the object's weight, shared by its contact points — four or more under a face or a rim, one under a sphere.
    On one point it is pressed m·g/k into the table: 3.3 mm for pybullet_data's 10 kg soccer ball at
    k = 3·10⁴ N/m, under 0.2 mm for the built-ins (≤ 0.5 kg). That is physics resting as configured, not an
    object off its table, so the rest checks allow it beyond their geometric tolerances.
    """
    return model.mass * abs(physics.gravity) / physics.contact_stiffness


def _rest(world: World, obj: ObjectSpec, model: ObjectModel) -> Rest:
    pose = world.object_pose(obj.name)
    return Rest(
        name=obj.name,
        pose=pose,
        shift=float(np.hypot(pose.position[0] - obj.xy[0], pose.position[1] - obj.xy[1])),
        tilt=tilt_between(obj.quat, pose.quat),
        height=float(pose.position[2] - world.scene.table(obj.on).top_z - model.rest_offset(pose.quat)),
        speed=world.object_speed(obj.name),
    )


def tilt_between(given: np.ndarray, now: np.ndarray) -> float:
    """Angle (rad) by which the body's up direction at ``given`` (world z in that body frame) is turned away from
    world z at ``now`` (quats x, y, z, w); turns about world z do not count."""
    up_in_body = quat_to_matrix(given).T @ np.array([0.0, 0.0, 1.0])
    up_now = quat_to_matrix(now) @ up_in_body
    return float(np.arccos(np.clip(up_now[2], -1.0, 1.0)))


def _overlaps(world: World, scene: SceneSpec, models: dict[str, ObjectModel], physics: PhysicsConfig) -> list[str]:
    """Interpenetrations deeper than 1 mm — between an object and its own table, 1 mm beyond its contact sink."""
    found = []
    for a, b, depth in world.interpenetrations(MAX_PENETRATION):
        obj = next((o for o in scene.objects if {a, b} == {o.name, f"table:{o.on}"}), None)
        if obj is None or depth > MAX_PENETRATION + contact_sink(models[obj.name], physics):
            found.append(f"{a} and {b} interpenetrate by {depth * 1000:.1f} mm")
    return found


def _rest_problems(obj: ObjectSpec, rest: Rest, model: ObjectModel, physics: PhysicsConfig) -> list[str]:
    problems = []
    if rest.speed >= physics.rest_speed:
        problems.append(f"{obj.name} is still moving at {rest.speed:.3f} m/s")
    if not obj.settle and rest.shift > MAX_SHIFT:
        problems.append(f"{obj.name} moved {rest.shift * 1000:.1f} mm from its xy while settling")
    if not obj.settle and model.upright and rest.tilt > MAX_TILT:
        what = "from its rpy" if obj.rpy is not None else "(not upright)"
        problems.append(f"{obj.name} tilted by {math.degrees(rest.tilt):.1f}° {what}")
    if not -MAX_SINK - contact_sink(model, physics) <= rest.height <= MAX_SINK:
        problems.append(f"{obj.name} rests {rest.height * 1000:+.1f} mm off its table top")
    return problems
