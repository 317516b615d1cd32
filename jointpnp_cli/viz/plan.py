"""Pictures of a plan: the robot at the planned grasp and at the placement, the object carried rigidly."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.planning.result import PickPlacePlan


def render_plan(world: Any, plan: PickPlacePlan, cfg: Config, out_dir: Path) -> list[Path]:
    """``grasp.png`` (arm at q_grasp, hand at the preshape, fingers open) and ``place.png`` (arm at q_place, the
    pick object carried rigidly from its true pose by FK(q_place)·FK(q_grasp)⁻¹). The world is restored."""
    from jointpnp_cli.geometry import Pose
    from jointpnp_cli.viz.scene import render_scene

    if plan.q_grasp is None or plan.q_place is None or plan.palm_grasp is None or plan.palm_place is None:
        return []
    pick = plan.pick or world.scene.pick.name
    state, body = world.save_state(), world.body_ids[pick]
    pick_pose = world.object_pose(pick).matrix()
    try:
        set_hand(world, float(plan.preshape or 0.0))
        world.set_arm(plan.q_grasp)
        paths = [render_scene(world, cfg, out_dir / "grasp.png")]
        carried = Pose.from_matrix(plan.palm_place @ np.linalg.inv(plan.palm_grasp) @ pick_pose)
        world.client.resetBasePositionAndOrientation(body, carried.position.tolist(), carried.quat.tolist())
        world.set_arm(plan.q_place)
        paths.append(render_scene(world, cfg, out_dir / "place.png"))
    finally:
        world.restore_state(state)
    return paths


def set_hand(world: Any, preshape: float) -> None:
    """Teleport the hand open: its preshape joints at ``preshape``, the closing and passive joints at 0."""
    hand = world.robot_spec.hand
    for name in hand.joints:
        value = preshape if name in hand.names("preshape") else 0.0
        world.client.resetJointState(world.robot_id, world.joint_index[name], value)
