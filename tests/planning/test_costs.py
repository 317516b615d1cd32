"""Placement costs H (Eq. 7–10) and G = exp(−αH): gradients vs finite differences, known minima, ranges, scenes."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from jointpnp_cli.geometry import euler_to_matrix_t
from jointpnp_cli.planning.costs import PlacementTask, from_request, likelihood, task_cost
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.smooth import softmax, softmin, softmin_violation
from jointpnp_cli.planning.solver import FunctionProblem, solve
from jointpnp_cli.scene.spec import load_scene

SCENES = Path(__file__).resolve().parents[2] / "scenes"
F64 = torch.float64

TASKS = {
    "target": PlacementTask("target", object_dims=(0.16, 0.06, 0.21), target_xy=(1.1, 0.75), target_yaw=0.3),
    "pack": PlacementTask(
        "pack", object_dims=(0.09, 0.04, 0.175), cluster_xy=((0.4, 0.3), (0.6, 0.25), (0.55, 0.55)), smooth=0.01
    ),
    "stack": PlacementTask("stack", object_dims=(0.03, 0.05, 0.09), support_xy=(0.6, 0.4), support_top=0.05),
    "inline": PlacementTask("inline", object_dims=(0.07, 0.07, 0.1), line_point=(0.47, 0.27), line_angle=1.6),
}


def pose_matrix(p: torch.Tensor) -> torch.Tensor:
    """(B, 4, 4) transforms from (B, 6) = (x, y, z, roll, pitch, yaw) (fixed-axis XYZ, DESIGN §3)."""
    T = torch.zeros(p.shape[0], 4, 4, dtype=p.dtype)
    T[:, :3, :3] = euler_to_matrix_t(p[:, 3:])
    T[:, :3, 3] = p[:, :3]
    T[:, 3, 3] = 1.0
    return T


def random_poses(n: int, tilt: float, seed: int = 0) -> torch.Tensor:
    """(n, 6) poses over the place table; roll/pitch in ±tilt, yaw in ±π (away from the axis-aligned kinks)."""
    rng = np.random.default_rng(seed)
    p = np.column_stack(
        [rng.uniform(0.3, 1.1, n), rng.uniform(0.15, 0.75, n), rng.uniform(0.0, 0.2, n)]
        + [rng.uniform(0.05, tilt, n) * rng.choice([-1, 1], n) for _ in range(2)]
        + [rng.uniform(-math.pi, math.pi, n)]
    )
    return torch.tensor(p, dtype=F64)


@pytest.mark.parametrize("kind", list(TASKS))
@pytest.mark.parametrize("tilt", [0.3, 1.4])
def test_gradient_matches_finite_differences(kind: str, tilt: float) -> None:
    """d H / d(x, y, z, roll, pitch, yaw) by autograd equals central differences (float64), tilted poses too."""
    task = TASKS[kind]
    p = random_poses(6, tilt, seed=hash(kind) % 1000).requires_grad_(True)
    assert torch.autograd.gradcheck(lambda q: task_cost(task, pose_matrix(q)), (p,), eps=1e-6, atol=1e-6, rtol=1e-4)


def test_stack_gradient_in_roll_and_pitch_near_the_minimum() -> None:
    """Near the block-on-its-side minimum the roll/pitch gradient still matches and points back toward it."""
    task = TASKS["stack"]
    for roll, pitch in [(math.pi / 2 + 0.004, 0.003), (math.pi / 2 - 0.01, -0.006), (math.pi / 2 + 0.2, 0.15)]:
        p = torch.tensor([[0.601, 0.398, 0.05 + 0.025, roll, pitch, 0.0]], dtype=F64, requires_grad=True)
        assert torch.autograd.gradcheck(lambda q: task_cost(task, pose_matrix(q)), (p,), eps=1e-7, atol=1e-6)
        (grad,) = torch.autograd.grad(task_cost(task, pose_matrix(p)).sum(), p)
        assert grad[0, 3] * (roll - math.pi / 2) > 0 and grad[0, 4] * pitch > 0


def test_target_zero_at_target_and_heading_symmetric() -> None:
    task = TASKS["target"]
    x, y, yaw = *task.target_xy, task.target_yaw
    poses = torch.tensor([[x, y, 0.1, 0, 0, yaw], [x, y, 0.3, 0, 0, yaw + math.pi], [x, y, 0.1, 0, 0, yaw + 1.0]])
    h = task_cost(task, pose_matrix(poses.to(F64)))
    assert h[0].abs() < 1e-12 and h[1].abs() < 1e-12  # the box frame turned by π is the same box; z is free
    assert h[2] > 1e-4
    far = pose_matrix(torch.tensor([[x - 0.3, y - 0.4, 0.1, 0, 0, yaw]], dtype=F64))
    assert float(task_cost(task, far)) == pytest.approx(0.5 * 0.25, rel=1e-9)  # ½‖Δxy‖², Δ = 0.5 m


def test_inline_zero_on_the_line_and_squared_distance_off_it() -> None:
    task = TASKS["inline"]
    (px, py), th = task.line_point, task.line_angle
    u, n = np.array([math.cos(th), math.sin(th)]), np.array([-math.sin(th), math.cos(th)])
    on = [np.array([px, py]) + s * u for s in (-0.2, 0.0, 0.35)]
    off = [np.array([px, py]) + 0.3 * u + 0.1 * n]
    poses = torch.tensor([[*q, 0.05, 0.0, 0.0, 0.7] for q in on + off], dtype=F64)
    h = task_cost(task, pose_matrix(poses))
    assert torch.all(h[:3].abs() < 1e-12) and float(h[3]) == pytest.approx(0.01, rel=1e-9)
    pulled = dataclasses.replace(task, along_target=0.35, along_weight=1.0)
    h2 = task_cost(pulled, pose_matrix(poses))
    assert h2[2].abs() < 1e-12 and float(h2[1]) == pytest.approx(0.35**2, rel=1e-9)


def test_stack_zero_on_its_side_centred_at_rest_on_the_support() -> None:
    task = TASKS["stack"]  # dims (0.03, 0.05, 0.09): lying with its long z axis along world y, 0.03 up
    cx, cy = task.support_xy
    best = torch.tensor([[cx, cy, task.support_top + 0.015, 0.0, math.pi / 2, math.pi / 2]], dtype=F64)
    R = euler_to_matrix_t(best[:, 3:])[0]
    assert torch.allclose(R[:, 2].abs(), torch.tensor([0.0, 1.0, 0.0], dtype=F64), atol=1e-12)  # long axis ∥ y
    assert float(task_cost(task, pose_matrix(best))) == pytest.approx(0.0, abs=1e-12)
    upright = torch.tensor([[cx, cy, task.support_top + 0.045, 0.0, 0.0, 0.0]], dtype=F64)
    e_min = math.sqrt(0.05**2 + 10 * 0.03**2)  # the smallest dim vertical (weight 10), the next along x
    assert float(task_cost(task, pose_matrix(upright))) == pytest.approx(math.sqrt(0.03**2 + 10 * 0.09**2) - e_min)
    thin_along_x = torch.tensor([[cx, cy, task.support_top + 0.025, math.pi / 2, 0.0, 0.0]], dtype=F64)
    assert float(task_cost(task, pose_matrix(thin_along_x))) > 0.02  # lying, but 5 cm high instead of 3 cm
    for delta in ([0.01, 0, 0, 0, 0, 0], [0, 0, 0.01, 0, 0, 0], [0, 0, 0, 0.2, 0, 0], [0, 0, 0, 0, 0.2, 0]):
        assert float(task_cost(task, pose_matrix(best + torch.tensor([delta], dtype=F64)))) > 1e-4


def test_stack_descent_lays_a_standing_block_on_its_side() -> None:
    """Minimising H over the 6 pose parameters from an upright, off-centre block reaches H ≈ 0: the roll/pitch
    gradients are right (the block is laid down with its long axis horizontal along y) and it sits on the top."""
    task = TASKS["stack"]
    problem = FunctionProblem(
        np.array([0.4, 0.2, 0.0, -math.pi, -math.pi, -math.pi]),
        np.array([0.8, 0.6, 0.3, math.pi, math.pi, math.pi]),
        lambda q: {"stack": task_cost(task, pose_matrix(q))},
    )
    res = solve(problem, np.array([[0.63, 0.38, 0.1, 0.35, 0.25, 0.4]]))
    assert res.f < 1e-4, res
    R = euler_to_matrix_t(torch.tensor(res.x[3:], dtype=F64))
    assert abs(float(R[1, 2])) > 0.999  # the long (object z) axis along world y
    assert res.x[:2] == pytest.approx(task.support_xy, abs=2e-3)
    assert res.x[2] == pytest.approx(task.support_top + 0.015, abs=2e-3)


def test_pack_is_the_two_box_areas() -> None:
    """Hard max/min (smooth = 0): cluster box [0,1]², object 0.2 × 0.1 upright at (1.2, 0.5), reference (0, 0):
    L_E·W_E = 1.3 × 1 and the box of object ∪ r = 1.3 × 0.55."""
    task = PlacementTask("pack", object_dims=(0.2, 0.1, 0.1), cluster_xy=((0, 0), (1, 1)), smooth=0.0)
    T = pose_matrix(torch.tensor([[1.2, 0.5, 0.05, 0, 0, 0]], dtype=F64))
    assert float(task_cost(task, T)) == pytest.approx(1.3 + 1.3 * 0.55, rel=1e-12)
    inside_near_ref = pose_matrix(torch.tensor([[0.1, 0.05, 0.05, 0, 0, 0]], dtype=F64))
    assert float(task_cost(task, inside_near_ref)) == pytest.approx(1.0 + 0.2 * 0.1, rel=1e-12)


def test_pack_prefers_tight_placements() -> None:
    task = TASKS["pack"]
    # reference = the cluster box's min corner (0.4, 0.25): near it inside the box, the middle, outside, far away
    xs = torch.tensor([[0.45, 0.3], [0.5, 0.4], [0.7, 0.4], [1.1, 0.7]], dtype=F64)
    poses = torch.cat([xs, torch.tensor([[0.09, 0, 0, 0.2]], dtype=F64).expand(4, 4)], 1)
    h = task_cost(task, pose_matrix(poses))
    assert torch.all(h[1:] > h[:-1])  # further from the reference corner and the cluster: worse


@pytest.mark.parametrize("kind", list(TASKS))
def test_likelihood_in_unit_interval(kind: str) -> None:
    task = dataclasses.replace(TASKS[kind], alpha=3.0)
    T = pose_matrix(random_poses(200, 3.0, seed=5))
    g, h = likelihood(task, T), task_cost(task, T)
    assert torch.all(g > 0) and torch.all(g <= 1) and torch.all(h >= 0)
    assert torch.allclose(g, torch.exp(-3.0 * h))
    assert likelihood(task, T[0]).shape == ()


def test_task_validation() -> None:
    with pytest.raises(ValueError, match="kind"):
        PlacementTask("corner")
    with pytest.raises(ValueError, match="cluster"):
        PlacementTask("pack")
    with pytest.raises(ValueError):
        PlacementTask("target", object_dims=(0.1, 0.0, 0.1))


def test_from_request_reads_every_task_kind() -> None:
    """A request's task gives the cost's parameters; a pack's cluster comes only from the (sensed) footprint
    points passed in: the request holds none."""
    dims = (0.07, 0.07, 0.1)
    inline = from_request(PlanRequest.from_scene(load_scene(SCENES / "inline/inline_000.yaml")), dims)
    assert inline.kind == "inline" and inline.line_point == (0.4743, 0.27) and inline.line_angle == 1.6176
    stack_scene = load_scene(SCENES / "stack/stack_000.yaml")
    stack = from_request(PlanRequest.from_scene(stack_scene), dims, support_top=0.04)
    assert stack.support_xy == tuple(stack_scene.task.extra["stack"]["xy"]) and stack.support_top == 0.04
    pack_req = PlanRequest.from_scene(load_scene(SCENES / "clutter_pack/clutter_pack_000.yaml"))
    assert pack_req.task.cluster == ("p1", "p2", "p3", "p4", "p5", "p6")
    footprint = ((0.5, 0.2), (0.6, 0.2), (0.5, 0.3), (0.6, 0.3))
    assert from_request(pack_req, dims, cluster_xy=footprint).cluster_xy == footprint
    with pytest.raises(ValueError, match="cluster_xy"):
        from_request(pack_req, dims)
    target_scene = load_scene(SCENES / "unreachable_target/unreachable_target_000.yaml")
    target = from_request(PlanRequest.from_scene(target_scene), dims)
    assert target_scene.task.target is not None
    assert target.target_xy == tuple(target_scene.task.target.xy) and target.alpha == target_scene.task.alpha
    no_line = dataclasses.replace(target_scene, task=dataclasses.replace(target_scene.task, cost="inline"))
    with pytest.raises(ValueError, match=r"inline task lacks task\.line"):
        PlanRequest.from_scene(no_line)


def test_smooth_helpers_bound_the_hard_ones() -> None:
    v = torch.tensor([[0.03, 0.01, 0.02, 0.01]], dtype=F64)
    tau = 0.005
    assert float(v.min()) - tau * math.log(4) <= float(softmin(v, tau)) <= float(v.min())
    assert float(v.max()) <= float(softmax(v, tau)) <= float(v.max()) + tau * math.log(4)
    assert float(softmin(v, 0.0)) == 0.01 and float(softmax(v, 0.0)) == 0.03
    vv = v.clone().requires_grad_(True)
    (w,) = torch.autograd.grad(softmin(vv, tau).sum(), vv)
    assert float(w.sum()) == pytest.approx(1.0) and int((w > 0.1).sum()) >= 2  # the gradient reaches several points


@pytest.mark.parametrize("tau", [0.0, 0.005])
def test_softmin_violation_is_the_negated_softmin_bit_for_bit(tau: float) -> None:
    v = torch.tensor([[0.03, -0.01, 0.02, 0.01], [0.2, 0.1, -0.3, 0.0]], dtype=F64, requires_grad=True)
    g = softmin_violation(v, tau, dim=1)
    ref = -softmin(v, tau, dim=1)[:, None]
    assert g.shape == (2, 1) and torch.equal(g, ref)
    w = torch.tensor([[1.3], [-0.7]], dtype=F64)
    (dg,) = torch.autograd.grad((g * w).sum(), v)
    (dref,) = torch.autograd.grad((ref * w).sum(), v)
    assert torch.equal(dg, dref)
