"""MDN grasp samples for the initialisation (paper §IV-D, DESIGN §6): draws from the object-conditioned MDN
(palms inside the object box, under the table or out of the arm's reach rejected), IK for their palm poses,
ranked by the grasp cost; the modes interleaved."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import Tensor

from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.geometry import euler_to_matrix_t, invert_transform
from jointpnp_cli.grasp.config_space import POSE_DIM
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.problem import PlanScene, grasp_vector
from jointpnp_cli.robot.hand_geometry import HandGeometry, wrist_span_violation
from jointpnp_cli.robot.kinematics import ArmKinematics


@dataclass(frozen=True)
class GraspSamples:
    """IK-feasible grasps: ``q`` (G, n_arm) rad, ``preshape`` (G,), ``palm_in_object`` (G, 4, 4) (from FK(q), so
    exactly consistent with q), ``vectors`` (G, D) model grasps, ``cost`` (G,) grasp cost, ``mode`` (G,) the MDN
    component each was drawn from."""

    q: Tensor
    preshape: Tensor
    palm_in_object: Tensor
    vectors: Tensor
    cost: Tensor
    mode: Tensor

    def __len__(self) -> int:
        return int(self.q.shape[0])

    def take(self, index: Tensor | slice) -> GraspSamples:
        return GraspSamples(*(t[index] for t in _fields(self)))


def wrist_reachable(palm: Tensor, hand: HandGeometry, slack: float = 0.005) -> Tensor:
    """Bool ``(N,)``: the wrist centre (joint 6) of palm poses ``(N, 4, 4)`` lies 0.4 … 0.8 m from the shoulder,
    a necessary condition for IK (the shoulder–elbow–wrist triangle of the iiwa, elbow within ±120°)."""
    return (wrist_span_violation(palm, hand) <= -slack).all(-1)


def _draw(scorer: GraspScorer, scene: PlanScene, n: int, component: int, generator: torch.Generator) -> Tensor:
    """``(≤n, D)`` grasps of one MDN component, outside the object box and above the table (D = 6, or 7 with
    the preshape, clamped to [0, π/2])."""
    g = scorer.mixture.sample(n, generator, component=component)[0].to(scene.object_pose)
    if g.shape[1] > POSE_DIM:
        g[:, POSE_DIM] = g[:, POSE_DIM].clamp(0.0, math.pi / 2)
    half = scene.object_pose.new_tensor(scene.object_dims) / 2
    inside = (g[:, :3].abs() < half).all(-1)
    return g[~inside & (g[:, 2] > -scene.rest_height)]


def sample_grasps(
    scorer: GraspScorer,
    scene: PlanScene,
    kin: ArmKinematics,
    hand: HandGeometry,
    cfg: PlanningConfig,
    wanted: int,
    generator: torch.Generator,
    rounds: int = 4,
) -> GraspSamples:
    """Up to ``wanted`` IK-feasible MDN grasps, ``cfg.grasp_samples`` draws per round shared by the components (the
    top and side modes). Each mode's grasps are ranked by grasp cost and the modes interleaved (best of each, then
    the second of each, …), as the authors alternate the modes: the best grasp alone may not suit the placement.
    IK keeps, of its solutions, the one nearest the robot's home (so the arm reaches in its usual posture, and
    :func:`~jointpnp_cli.planning.init.reachable_places` keeps it for the placement)."""
    k_modes = int(scorer.mixture.log_weights.shape[-1])
    kept: list[list[tuple[Tensor, Tensor]]] = [[] for _ in range(k_modes)]
    for _ in range(rounds):
        for k in range(k_modes):
            g = _draw(scorer, scene, max(1, cfg.grasp_samples // k_modes), k, generator)
            palm = scene.object_pose @ _palm_matrices(g)
            ok = wrist_reachable(palm, hand)
            if ok.any():
                home = palm.new_tensor(kin.spec.home).expand(int(ok.sum()), -1)
                ik = kin.ik(palm[ok], n_seeds=cfg.ik_seeds, generator=generator, q_seed=home)
                kept[k].append((ik.q[ik.success], _preshape_of(g[ok][ik.success])))
        if sum(len(q) for mode in kept for q, _ in mode) >= wanted:
            break
    like = scene.object_pose
    q_of = [torch.cat([q for q, _ in m] or [like.new_zeros(0, kin.n)]) for m in kept]
    pre_of = [torch.cat([p for _, p in m] or [like.new_zeros(0)]) for m in kept]
    modes = [rank_grasps(scorer, scene, kin, q_of[k], pre_of[k], k) for k in range(k_modes)]
    order = [(rank, k) for k, m in enumerate(modes) for rank in range(len(m))]
    parts = [modes[k].take(slice(rank, rank + 1)) for rank, k in sorted(order)[:wanted]]
    if not parts:
        return modes[0]
    return GraspSamples(*(torch.cat(t) for t in zip(*(_fields(p) for p in parts), strict=True)))


def _preshape_of(g: Tensor) -> Tensor:
    """The preshape ``(N,)`` of grasps ``(N, D)`` (zeros for 6-D grasps: a hand without one)."""
    return g[:, POSE_DIM] if g.shape[1] > POSE_DIM else g.new_zeros(len(g))


def _palm_matrices(g: Tensor) -> Tensor:
    """Palm-in-object transforms ``(N, 4, 4)`` of grasps ``(N, D)``."""
    out = torch.eye(4, dtype=g.dtype, device=g.device).repeat(len(g), 1, 1)
    out[:, :3, :3], out[:, :3, 3] = euler_to_matrix_t(g[:, 3:6]), g[:, :3]
    return out


def _fields(s: GraspSamples) -> tuple[Tensor, ...]:
    return s.q, s.preshape, s.palm_in_object, s.vectors, s.cost, s.mode


def rank_grasps(
    scorer: GraspScorer, scene: PlanScene, kin: ArmKinematics, q: Tensor, preshape: Tensor, mode: int = 0
) -> GraspSamples:
    """:class:`GraspSamples` of arm configurations ``q (G, n_arm)`` and ``preshape (G,)``, lowest grasp cost first."""
    with torch.no_grad():
        palm_obj = invert_transform(scene.object_pose) @ kin.fk(q) if len(q) else q.new_zeros(0, 4, 4)
        n_pre = kin.spec.hand.n_preshape
        vec = grasp_vector(palm_obj, preshape, n_pre) if len(q) else q.new_zeros(0, 6 + n_pre)
        cost = scorer.cost(vec) if len(q) else q.new_zeros(0)
    order = torch.argsort(cost)
    modes = torch.full((len(q),), mode, dtype=torch.long, device=q.device)
    return GraspSamples(q[order], preshape[order], palm_obj[order], vec[order], cost[order], modes)
