"""SE(3) stacking (paper Eq. 9, §V-B): the stack problem's placement terms, their gradients in roll and pitch
against finite differences, the resting height of a block on each face, and the face-down place candidates."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
import torch
from planning_synthetic import DIMS, F64, make_hand, make_scene, make_scorer, planning_config, side_grasp_q

from jointpnp_cli.geometry import euler_to_matrix_t
from jointpnp_cli.mapping.scene_sdf import TablePlane
from jointpnp_cli.planning.costs import PlacementTask, task_cost
from jointpnp_cli.planning.init_stack import stack_candidates
from jointpnp_cli.planning.problem import PickPlaceProblem, PlanScene, resting_height
from jointpnp_cli.robot.kinematics import ArmKinematics

SUPPORT_XY, SUPPORT_TOP, TOL = (0.55, 0.40), 0.06, 0.01


def stack_scene() -> PlanScene:
    """The synthetic scene with a stack task: the support a 6 cm block at SUPPORT_XY (its top a table plane)."""
    base = make_scene()
    task = PlacementTask("stack", object_dims=DIMS, support_xy=SUPPORT_XY, support_top=SUPPORT_TOP)
    support = TablePlane(SUPPORT_XY, (0.06, 0.06), SUPPORT_TOP)
    x, y = SUPPORT_XY
    return replace(base, task=task, tables=(*base.tables, support), region=(x - TOL, x + TOL, y - TOL, y + TOL),
                   place_top=SUPPORT_TOP)  # fmt: skip


def stack_problem(kin: ArmKinematics) -> PickPlaceProblem:
    return PickPlaceProblem(stack_scene(), make_scorer(), kin, make_hand(), planning_config())


def pose(rpy: torch.Tensor, xyz: tuple[float, float, float]) -> torch.Tensor:
    """(1, 4, 4) object pose from fixed-axis XYZ angles (differentiable in ``rpy``)."""
    top = torch.cat([euler_to_matrix_t(rpy), torch.tensor(xyz, dtype=F64)[:, None]], dim=1)
    return torch.cat([top, torch.tensor([[0.0, 0.0, 0.0, 1.0]], dtype=F64)])[None]


@pytest.mark.parametrize("rpy", [(0.3, -0.2, 0.4), (math.pi / 2 - 0.15, 0.1, -1.0), (0.05, math.pi / 2 - 0.2, 2.0),
                                 (2.5, -0.7, 0.0)])  # fmt: skip
def test_stack_terms_have_correct_gradients_in_roll_and_pitch(kin: ArmKinematics, rpy: tuple[float, ...]) -> None:
    """Every stack placement term (cost H, region, resting height, flat) as a function of the object's roll,
    pitch and yaw: autograd equals central differences, and roll and pitch really move the terms."""
    prob, task = stack_problem(kin), stack_scene().task
    xyz = (SUPPORT_XY[0] + 0.004, SUPPORT_XY[1] - 0.003, SUPPORT_TOP + 0.04)

    def terms(angles: torch.Tensor) -> torch.Tensor:
        T = pose(angles, xyz)
        parts = prob._placement(T)
        return torch.cat([task_cost(task, T), *(v.reshape(-1) for v in parts.values())])

    angles = torch.tensor(rpy, dtype=F64, requires_grad=True)
    assert torch.autograd.gradcheck(terms, (angles,), eps=1e-6, atol=1e-7, rtol=1e-5)
    jac = torch.autograd.functional.jacobian(terms, angles.detach())
    assert jac[0, :2].abs().max() > 1e-3  # the cost turns with roll and pitch
    assert jac[:, :2].abs().sum(0).min() > 1e-3  # so do the constraints


def test_stack_has_no_upright_constraint_and_measures_the_face_it_rests_on(kin: ArmKinematics) -> None:
    """SE(3): a block laid on its side is feasible (flat), its resting height is half its vertical dim; a block
    tilted 30° is not flat; the centre must lie within the support's tolerance."""
    prob = stack_problem(kin)
    lying = torch.tensor([math.pi / 2, 0.0, 0.3], dtype=F64)  # object y axis vertical
    z = SUPPORT_TOP + DIMS[1] / 2 + 0.005
    terms = prob._placement(pose(lying, (*SUPPORT_XY, z)))
    assert set(terms) == {"place_region", "place_height", "place_flat"}
    assert float(terms["place_flat"].max()) <= 0.0
    assert float(terms["place_region"].max()) == pytest.approx(-TOL)
    rest = SUPPORT_TOP + float(resting_height(pose(lying, (0, 0, 0)), DIMS)[0])
    assert rest == pytest.approx(SUPPORT_TOP + DIMS[1] / 2, abs=0.4e-3)  # the smoothed |·| adds eps·(dx + dz)/2
    assert float(terms["place_height"].max()) <= 0.0
    tilted = prob._placement(pose(torch.tensor([math.radians(30), 0.0, 0.0], dtype=F64), (*SUPPORT_XY, z)))
    assert float(tilted["place_flat"][0, 0]) > 0.0
    off = prob._placement(pose(lying, (SUPPORT_XY[0] + 0.02, SUPPORT_XY[1], z)))
    assert float(off["place_region"].max()) == pytest.approx(0.01)


def test_stack_candidates_put_every_face_down_on_the_support(kin: ArmKinematics) -> None:
    """Candidates are centred on the support, flat, resting on their lowest face + half the rest band, ordered by
    the task cost — the lowest stack (smallest dim vertical) first — and cover more than one face."""
    scene, cfg = stack_scene(), planning_config()
    palm_in_object = torch.linalg.inv(scene.object_pose) @ kin.fk(side_grasp_q(kin))
    cand = stack_candidates(scene, make_hand(), palm_in_object, cfg, limit=48)
    assert len(cand) > 8
    assert torch.allclose(cand.poses[:, :2, 3], torch.tensor(SUPPORT_XY, dtype=F64).expand(len(cand), 2))
    vertical = cand.poses[:, 2, :3].abs()
    assert torch.allclose(vertical.amax(1), torch.ones(len(cand), dtype=F64), atol=1e-9)
    half = 0.5 * (vertical * torch.tensor(DIMS, dtype=F64)).sum(1)
    assert torch.allclose(cand.poses[:, 2, 3], SUPPORT_TOP + half + cfg.rest_band / 2, atol=1e-9)
    assert torch.all(cand.cost[1:] >= cand.cost[:-1])
    assert float(half[0]) == pytest.approx(min(DIMS) / 2)
    assert len({int(v) for v in vertical.argmax(1)}) >= 2
