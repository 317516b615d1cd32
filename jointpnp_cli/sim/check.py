"""Physical validity of a scene: built in a PyBullet world and settled, does everything rest where asked?"""

from __future__ import annotations

import math

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import tilt_angle
from jointpnp_cli.scene.objects import resolve_model
from jointpnp_cli.scene.spec import SceneSpec

MAX_PENETRATION = 1e-3  # m: deeper overlap between any two bodies is a problem
MAX_SHIFT = 4e-3  # m: largest horizontal drift from the requested xy while settling
MAX_TILT = math.radians(3.0)  # largest tilt of an upright object after settling
MAX_SINK = 3e-3  # m: largest distance of the resting height from the nominal one


def check_scene_physics(scene: SceneSpec, cfg: Config) -> list[str]:
    """Problems found after building ``scene`` (no robot) and settling it; empty when the scene is valid.

    Checked: no two bodies interpenetrate by more than 1 mm; every object is at rest (speed below
    ``physics.rest_speed``), within 4 mm of its requested xy, at its nominal resting height (±3 mm) and,
    unless its model has no preferred up, tilted less than 3°.
    """
    from jointpnp_cli.sim.world import World

    problems: list[str] = []
    with World.build(scene, cfg, robot=False) as world:
        for a, b, depth in world.interpenetrations(MAX_PENETRATION):
            problems.append(f"{a} and {b} interpenetrate by {depth * 1000:.1f} mm")
        for obj in scene.objects:
            model = resolve_model(obj.model, obj.scale, obj.mass, scene.base_dir)
            pose = world.object_pose(obj.name)
            speed = world.object_speed(obj.name)
            shift = float(np.hypot(pose.position[0] - obj.xy[0], pose.position[1] - obj.xy[1]))
            height = pose.position[2] - scene.table(obj.on).top_z - model.rest_offset_z
            if speed >= cfg.sim.physics.rest_speed:
                problems.append(f"{obj.name} is still moving at {speed:.3f} m/s")
            if shift > MAX_SHIFT:
                problems.append(f"{obj.name} moved {shift * 1000:.1f} mm from its xy while settling")
            if model.upright and tilt_angle(pose.quat) > MAX_TILT:
                problems.append(f"{obj.name} tilted by {math.degrees(tilt_angle(pose.quat)):.1f}° (not upright)")
            elif model.upright and abs(height) > MAX_SINK:
                problems.append(f"{obj.name} rests {height * 1000:+.1f} mm off its table top")
    return problems
