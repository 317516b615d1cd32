"""What every evaluation of a :class:`~jointpnp_cli.planning.problem.PickPlaceProblem` reuses, computed once per
problem on the scene's dtype and device: the pick pose's inverse, the hand's wrist spheres and per-point clearance
offsets, the release path's lift and retract steps, and the object box's bottom corners (m, palm/object frames)."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor

from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.geometry import invert_transform
from jointpnp_cli.robot.hand_geometry import FINGER_1, PALM, HandGeometry, hand_labels


@dataclass(frozen=True)
class ProblemConstants:
    """``object_inverse`` (4, 4): T_obj⁻¹; ``spheres`` (K, 3): wrist sphere centres (palm frame, m); ``lift``
    (4, 4): zeros but ``preplace`` (m) at the translation's z; ``retract_steps`` (1, S, 1, 3): the retract's S
    offsets along palm x (m); ``corners`` (4, 3): the box's bottom corners (object frame, m); ``offsets``: per hand
    point (palm, fingers, then wrist spheres) what each clearance needs, ``r + margin`` (m), with the index sets
    ``shell`` (palm shell + spheres) and ``fingers`` (long), ``palm``/``finger`` over those sets, and ``retract``
    (S·(N + K),) for the retract's points."""

    object_inverse: Tensor
    spheres: Tensor
    lift: Tensor
    retract_steps: Tensor
    corners: Tensor
    offsets: dict[str, Tensor]

    @classmethod
    def of(
        cls,
        object_pose: Tensor,
        object_dims: tuple[float, float, float],
        hand: HandGeometry,
        cfg: PlanningConfig,
        release: tuple[float, float, int],
    ) -> ProblemConstants:
        """The constants for the pick pose ``object_pose`` (4, 4), the box ``object_dims`` (m) and ``release`` =
        (preplace, retract, samples) of the release path (m, m, count)."""
        preplace, retract, samples = release
        lift = torch.zeros_like(object_pose)
        lift[2, 3] = preplace
        steps = torch.linspace(retract / samples, retract, samples, dtype=object_pose.dtype, device=object_pose.device)
        dx, dy, dz = object_dims
        corners = [[sx * dx / 2, sy * dy / 2, -dz / 2] for sx in (-1, 1) for sy in (-1, 1)]
        return cls(
            invert_transform(object_pose),
            hand.sphere_centres.to(object_pose),
            lift,
            steps[None, :, None, None] * object_pose.new_tensor([1.0, 0.0, 0.0]),
            object_pose.new_tensor(corners),
            _point_offsets(hand, cfg, samples, object_pose),
        )


def _point_offsets(hand: HandGeometry, cfg: PlanningConfig, samples: int, like: Tensor) -> dict[str, Tensor]:
    """Per hand point the amount ``r + margin`` (m) each clearance needs, and the shell and finger index sets."""
    labels = hand_labels(hand).to(like.device)
    k = len(hand.sphere_radii)
    radii = torch.cat([like.new_zeros(len(labels)), hand.sphere_radii.to(like.dtype)])
    shell = torch.cat([labels == PALM, torch.ones(k, dtype=torch.bool, device=like.device)])
    fingers = torch.cat([labels >= FINGER_1, torch.zeros(k, dtype=torch.bool, device=like.device)])
    return {
        "shell": shell.nonzero()[:, 0],
        "fingers": fingers.nonzero()[:, 0],
        "palm": (radii + cfg.palm_clearance)[shell],
        "finger": (radii + cfg.finger_clearance)[fingers],
        "table": torch.where(shell, radii + cfg.table_clearance, radii + cfg.finger_table_clearance),
        "clutter": radii + cfg.clutter_clearance,
        "hand": radii + cfg.hand_clearance,
        "retract": (radii + cfg.release_clearance).repeat(samples),
    }
