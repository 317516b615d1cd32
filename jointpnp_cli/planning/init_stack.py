"""Initial placements on a stack (SE(3), paper Eq. 9): the object on each of its faces, centred on the support.

Unlike the SE(2) place prior of :mod:`jointpnp_cli.planning.init` there is no occupancy to correlate: the
stack's region is the support's top (its centre ± ``planning.stack_tol``), so the candidates are the six faces
down × ``planning.yaws`` headings at the support's centre, ranked by the task cost and cut by the wrist-reach
test; IK is checked by :func:`~jointpnp_cli.planning.init.reachable_places` as for any placement.
"""

from __future__ import annotations

import math

import torch
from torch import Tensor

from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.geometry import euler_to_matrix_t
from jointpnp_cli.planning.costs import task_cost
from jointpnp_cli.planning.init import PlaceCandidates
from jointpnp_cli.planning.init_grasps import wrist_reachable
from jointpnp_cli.planning.problem import PlanScene
from jointpnp_cli.robot.hand_geometry import HandGeometry

FACES = ((0.0, 0.0), (math.pi, 0.0), (math.pi / 2, 0.0), (-math.pi / 2, 0.0), (0.0, math.pi / 2), (0.0, -math.pi / 2))
"""(roll, pitch) that put each of the box's six faces down (stack placements, SE(3))."""


def stack_candidates(
    scene: PlanScene, hand: HandGeometry, palm_in_object: Tensor, cfg: PlanningConfig, limit: int
) -> PlaceCandidates:
    """Up to ``limit`` SE(3) placements on the stack for one grasp: the object on each of its six faces at
    ``cfg.yaws`` headings, centred on the support (the region's centre) at the resting height of that face
    (+ half the rest band), wrist-reachable, ranked by the task cost (which prefers the lowest stack)."""
    x0, x1, y0, y1 = scene.region
    like = scene.object_pose
    rows = [(r, p, -math.pi + 2 * math.pi * k / cfg.yaws) for r, p in FACES for k in range(cfg.yaws)]
    rot = euler_to_matrix_t(like.new_tensor(rows))  # (C, 3, 3) = Rz(yaw)·Ry(pitch)·Rx(roll)
    poses = torch.eye(4, dtype=like.dtype, device=like.device).repeat(len(rows), 1, 1)
    poses[:, :3, :3] = rot
    half = 0.5 * (rot[:, 2, :].abs() * like.new_tensor(scene.object_dims)).sum(-1)
    poses[:, 0, 3], poses[:, 1, 3] = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    poses[:, 2, 3] = scene.place_top + half + cfg.rest_band / 2
    poses = poses[wrist_reachable(poses @ palm_in_object, hand)]
    with torch.no_grad():
        cost = task_cost(scene.task, poses) if len(poses) else poses.new_zeros(0)
    order = torch.argsort(cost)[:limit]
    return PlaceCandidates(poses[order], cost[order])
