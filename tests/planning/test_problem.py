"""The pick-and-place problem: every cost and constraint gradient against finite differences (float64), the
rigid-grasp coupling, the grasp vector's Euler convention, the wrapped MDN prior, tables, stages and bounds."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import torch
from planning_synthetic import (
    DIMS,
    F64,
    PICK_TABLE,
    PLACE_TABLE,
    SphereField,
    make_hand,
    make_scene,
    make_scorer,
    object_pose,
    planning_config,
    side_grasp_q,
)
from scipy.spatial.transform import Rotation

from jointpnp_cli.geometry import euler_to_matrix_t, invert_transform, matrix_to_euler_t
from jointpnp_cli.grasp.config_space import GraspConfig
from jointpnp_cli.planning.problem import (
    PickPlaceProblem,
    ReleasePath,
    Stage,
    TablesField,
    grasp_vector,
    object_at_place,
)
from jointpnp_cli.robot.hand_geometry import hand_points
from jointpnp_cli.robot.kinematics import ArmKinematics


@pytest.fixture(scope="module")
def x0(kin: ArmKinematics) -> torch.Tensor:
    """Two decision vectors: a side grasp (perturbed), and place configurations near the place table."""
    q_grasp = side_grasp_q(kin)
    rng = np.random.default_rng(3)
    rows = []
    for k in range(2):
        q_place = torch.tensor([0.75 + 0.1 * k, 0.6, 0.0, -1.0, 0.1, 0.9, 0.3 * k], dtype=F64)
        q_g = q_grasp + torch.as_tensor(rng.normal(0, 0.02, 7))
        rows.append(torch.cat([q_place, q_g, torch.tensor([0.3 + 0.4 * k], dtype=F64)]))
    return torch.stack(rows)


def problem(kin: ArmKinematics, stage: Stage = Stage.JOINT, **kw: object) -> PickPlaceProblem:
    cfg = planning_config(w_joint_reg=0.1)
    return PickPlaceProblem(make_scene(), make_scorer(), kin, make_hand(), cfg, stage, **kw)  # type: ignore[arg-type]


def _check_terms(prob: PickPlaceProblem, x: torch.Tensor, kind: str) -> list[str]:
    """gradcheck every term of ``kind`` (costs or constraints); returns the names whose gradient is non-zero."""
    fn = prob.cost_terms if kind == "costs" else prob.constraint_terms
    names, moving = list(fn(x.clone())), []
    for name in names:
        xg = x.clone().requires_grad_(True)

        def term(v: torch.Tensor, name: str = name) -> torch.Tensor:
            return fn(v.clone())[name]

        assert torch.autograd.gradcheck(term, (xg,), eps=1e-6, atol=1e-6, rtol=1e-4), name
        value = term(xg)
        weights = torch.rand(value.shape, generator=torch.Generator().manual_seed(0), dtype=F64)
        (grad,) = torch.autograd.grad((value * weights).sum(), xg)  # a plain sum can cancel (region, height)
        if grad.abs().max() > 1e-8:
            moving.append(name)
    return moving


def test_every_cost_gradient_matches_finite_differences(kin: ArmKinematics, x0: torch.Tensor) -> None:
    prob = problem(kin)
    moving = _check_terms(prob, x0, "costs")
    assert set(moving) == {"grasp_success", "grasp_prior", "placement", "joint_reg"}


def test_every_constraint_gradient_matches_finite_differences(kin: ArmKinematics, x0: torch.Tensor) -> None:
    prob = problem(kin)
    names = set(prob.constraint_terms(x0.clone()))
    expected = {"grasp_palm", "grasp_fingers", "grasp_table", "grasp_clutter", "place_region", "place_height",
                "place_upright", "place_object", "place_hand", "place_table", "place_retract",
                "place_preplace"}  # fmt: skip
    assert names == expected
    assert set(_check_terms(prob, x0, "constraints")) == expected  # every term reaches x


@pytest.mark.parametrize("stage", [Stage.GRASP, Stage.PLACE])
def test_stage_gradients_match_finite_differences(kin: ArmKinematics, x0: torch.Tensor, stage: Stage) -> None:
    row = x0[0].numpy()
    if stage is Stage.GRASP:
        prob, x = problem(kin, stage), x0[:, 7:]
        assert set(prob.cost_terms(x.clone())) == {"grasp_success", "grasp_prior"}
        assert all(n.startswith("grasp_") for n in prob.constraint_terms(x.clone()))
    else:
        prob, x = problem(kin, stage, fixed_grasp=(row[7:14], float(row[14]))), x0[:, :7]
        assert set(prob.cost_terms(x.clone())) == {"placement", "joint_reg"}  # against the fixed grasp's q
        assert all(n.startswith("place_") for n in prob.constraint_terms(x.clone()))
    _check_terms(prob, x, "costs")
    _check_terms(prob, x, "constraints")


def test_stage_terms_equal_the_joint_terms(kin: ArmKinematics, x0: torch.Tensor) -> None:
    joint, row = problem(kin), x0[0].numpy()
    full = joint.constraint_terms(x0[:1].clone())
    place = problem(kin, Stage.PLACE, fixed_grasp=(row[7:14], float(row[14])))
    grasp = problem(kin, Stage.GRASP)
    for name, value in place.constraint_terms(x0[:1, :7].clone()).items():
        assert torch.allclose(value, full[name], atol=1e-12), name
    costs = joint.cost_terms(x0[:1].clone())
    for name, value in place.cost_terms(x0[:1, :7].clone()).items():  # placement and joint_reg
        assert torch.allclose(value, costs[name], atol=1e-12), name
    for name, value in grasp.constraint_terms(x0[:1, 7:].clone()).items():
        assert torch.allclose(value, full[name], atol=1e-12), name
    assert np.allclose(place.full(row[:7]), row) and np.allclose(grasp.full(row[7:])[7:], row[7:])


def test_bounds_are_the_joint_limits_shrunk_and_the_preshape_range(kin: ArmKinematics) -> None:
    lo, hi = problem(kin).bounds
    assert lo.shape == hi.shape == (kin.spec.n_x,) == (15,)
    assert np.allclose(hi[:7], np.radians([170, 120, 170, 120, 170, 120, 175]) - 0.05)
    assert np.allclose(hi[7:14], hi[:7]) and (lo[14], hi[14]) == (0.0, pytest.approx(math.pi / 2))
    assert problem(kin, Stage.GRASP).bounds[0].shape == (8,)


# ----------------------------------------------------------------------------- the coupling


def test_coupling_carries_the_object_rigidly_with_the_palm(kin: ArmKinematics, x0: torch.Tensor) -> None:
    """T_place = FK(q_place)·(T_obj⁻¹·FK(q_grasp))⁻¹: the palm keeps its pose in the object frame, and placing
    with the grasp configuration leaves the object where it was picked."""
    prob = problem(kin)
    st = prob.state(x0.clone())
    assert st.object_place is not None and st.palm_place is not None
    palm_in_obj = invert_transform(object_pose()) @ kin.fk(x0[:, 7:14])
    assert torch.allclose(st.palm_in_object, palm_in_obj, atol=1e-12)
    assert torch.allclose(invert_transform(st.object_place) @ st.palm_place, palm_in_obj, atol=1e-12)
    assert torch.allclose(st.object_place, kin.fk(x0[:, :7]) @ invert_transform(palm_in_obj), atol=1e-12)
    same = object_at_place(kin.fk(x0[:, 7:14]), kin.fk(x0[:, 7:14]), object_pose())
    assert torch.allclose(same, object_pose().expand(2, 4, 4), atol=1e-12)


def test_region_height_and_upright_measure_the_placed_box(kin: ArmKinematics) -> None:
    """At an object pose we choose, the placement terms have their closed-form values."""
    prob = problem(kin)
    yaw, xy, z = 0.5, (0.5, 0.3), DIMS[2] / 2 + 0.005
    T = torch.eye(4, dtype=F64)[None].clone()
    T[0, :3, :3] = euler_to_matrix_t(torch.tensor([0.0, 0.0, yaw], dtype=F64))
    T[0, :2, 3], T[0, 2, 3] = torch.tensor(xy), z
    terms = prob._placement(T)
    ex = abs(math.cos(yaw)) * DIMS[0] / 2 + abs(math.sin(yaw)) * DIMS[1] / 2
    assert float(terms["place_region"][0, 0::4].max()) == pytest.approx(0.3 - (xy[0] - ex), abs=1e-12)
    assert terms["place_height"][0].tolist() == pytest.approx([-0.005, 0.005 - 0.02])
    assert float(terms["place_upright"][0, 0]) == pytest.approx(-(1 - math.cos(math.radians(2.0))))
    T[0, :3, :3] = euler_to_matrix_t(torch.tensor([0.2, 0.0, yaw], dtype=F64))
    assert float(prob._placement(T)["place_upright"][0, 0]) > 0.0


# ----------------------------------------------------------------------------- grasp vector and prior


def test_matrix_to_euler_is_the_grasp_data_convention() -> None:
    """The inverse of euler_to_matrix_t on the pitch ∈ [−π/2, π/2] branch, = GraspConfig.vector (scipy), also for
    top grasps near pitch π/2 (palm x pointing down)."""
    rng = np.random.default_rng(0)
    rpy = np.column_stack([rng.uniform(-3, 3, 50), rng.uniform(-1.5, 1.5, 50), rng.uniform(-3, 3, 50)])
    rpy[:5, 1] = math.pi / 2 - np.array([1e-3, 1e-2, 0.05, 0.1, 0.2])
    out = matrix_to_euler_t(euler_to_matrix_t(torch.tensor(rpy)))
    assert torch.allclose(out, torch.tensor(rpy), atol=1e-6)
    for row in rpy[:8]:
        quat = Rotation.from_euler("xyz", row).as_quat()
        palm = np.eye(4)
        palm[:3, :3] = Rotation.from_quat(quat).as_matrix()
        vec = grasp_vector(torch.tensor(palm[None]), torch.tensor([0.4], dtype=F64))[0].numpy()
        from jointpnp_cli.geometry import Pose

        assert np.allclose(vec, GraspConfig(Pose.from_matrix(palm), 0.4).vector(), atol=1e-6)


def _prior_along(rotations: torch.Tensor, faded: bool = False) -> torch.Tensor:
    scorer = make_scorer()
    g = torch.cat([torch.tensor([[0.0, 0.0, 0.12]], dtype=F64).expand(len(rotations), 3), matrix_to_euler_t(rotations),
                   torch.full((len(rotations), 1), 0.7, dtype=F64)], dim=1)  # fmt: skip
    return scorer.faded_log_prior(g) if faded else scorer.log_prior(g)


def test_prior_is_the_mixture_plus_its_other_chart_images() -> None:
    """Summing the 2π images and the second Euler representation only adds mass to the MDN density."""
    scorer = make_scorer()
    means = scorer.mixture.component_means()[0]
    g = means[:1].repeat(4, 1) + torch.tensor([[0.0] * 7, [0.01] * 7, [-0.02] * 7, [0.03] * 7], dtype=F64)
    base = scorer.mixture.log_prob(g)
    assert bool((scorer.log_prior(g) >= base - 1e-12).all())
    flipped = g.clone()
    flipped[:, 3], flipped[:, 4], flipped[:, 5] = g[:, 3] + math.pi, math.pi - g[:, 4], g[:, 5] + math.pi
    images = []
    for rep in (g, flipped):
        for kr in range(-2, 3):
            for ky in range(-2, 3):
                shifted = rep.clone()
                shifted[:, 3] += 2 * math.pi * kr
                shifted[:, 5] += 2 * math.pi * ky
                images.append(scorer.mixture.log_prob(shifted))
    assert torch.allclose(scorer.log_prior(g), torch.logsumexp(torch.stack(images), 0), atol=1e-9)


def test_prior_is_continuous_across_the_roll_seam_and_the_gimbal() -> None:
    """Raw Euler angles jump by 2π at roll = ±π and by π (roll and yaw) when a palm turns through straight down;
    the chart-independent prior does not."""
    steps = torch.linspace(-0.2, 0.2, 401, dtype=F64)
    seam = euler_to_matrix_t(torch.stack([math.pi + steps, 0.5 + 0 * steps, -0.8 + 0 * steps], -1))
    assert float(matrix_to_euler_t(seam)[:, 0].diff().abs().max()) > 6.0  # the chart does jump …
    assert float(_prior_along(seam).diff().abs().max()) < 0.05  # … the prior does not
    through = torch.stack([torch.zeros_like(steps), math.pi / 2 + steps, torch.zeros_like(steps)], -1)
    gimbal = euler_to_matrix_t(torch.tensor([0.0, 0.0, 0.7], dtype=F64)) @ euler_to_matrix_t(through)
    gimbal = gimbal @ euler_to_matrix_t(torch.tensor([0.4, 0.0, 0.0], dtype=F64))
    assert float(matrix_to_euler_t(gimbal)[:, 0].diff().abs().max()) > 3.0
    assert float(_prior_along(gimbal, faded=True).diff().abs().max()) < 0.05


def test_tables_field_equals_the_table_planes() -> None:
    pts = torch.tensor(np.random.default_rng(1).uniform([-0.2, -1.0, -0.3], [1.4, 1.0, 0.5], (500, 3)))
    field = TablesField((PICK_TABLE, PLACE_TABLE), pts)
    exact = torch.minimum(PICK_TABLE.signed_distance(pts)[0], PLACE_TABLE.signed_distance(pts)[0])
    assert torch.allclose(field.query(pts)[0], exact, atol=1e-12)
    assert bool((field.query(pts, 0.003)[0] <= exact + 1e-12).all())  # the soft-min is conservative


def _retract_scene(kin: ArmKinematics, x: torch.Tensor, lateral: float) -> tuple[PickPlaceProblem, torch.Tensor]:
    """A 1 cm ball 6 cm behind the open hand's outermost finger point at place (palm frame), pushed ``lateral`` m
    farther out from the palm axis: the problem of that scene and its constraint terms at ``x (1, 15)``."""
    hand = make_hand()
    points = hand_points(x[0, 14], hand)
    tip = points[(points[:, 1:].norm(dim=-1)).argmax()]
    out = tip[1:] / tip[1:].norm()
    ball = torch.cat([tip[:1] - 0.06, tip[1:] + lateral * out])
    palm_place = kin.fk(x[:, :7])[0]
    centre = (palm_place[:3, :3] @ ball + palm_place[:3, 3]).tolist()
    scene = replace(make_scene(clutter=False), env_field=SphereField(((*centre, 0.01),)))
    prob = PickPlaceProblem(scene, make_scorer(), kin, hand, planning_config(), Stage.JOINT)
    return prob, x


def test_the_retract_of_the_open_hand_must_clear_a_neighbour(kin: ArmKinematics, x0: torch.Tensor) -> None:
    """A neighbour just behind the open fingers: the hand at place clears it (place_hand), its retract back along
    palm −x does not (place_retract > 0); the same neighbour 5 cm farther out leaves room (place_retract ≤ 0)."""
    blocked, x = _retract_scene(kin, x0[:1], 0.0)
    terms = blocked.constraint_terms(x.clone())
    assert terms["place_hand"].max() <= 0 < terms["place_retract"].max()
    room, x = _retract_scene(kin, x0[:1], 0.05)
    assert room.constraint_terms(x.clone())["place_retract"].max() <= 0
    xg = x.clone().requires_grad_(True)
    assert torch.autograd.gradcheck(lambda v: blocked.constraint_terms(v.clone())["place_retract"], (xg,),
                                    eps=1e-6, atol=1e-6, rtol=1e-4)  # fmt: skip


def test_the_descent_must_start_within_reach(kin: ArmKinematics, x0: torch.Tensor) -> None:
    """place_preplace is the wrist-span test of the palm raised by ``preplace``: within reach for the test's
    placements at 10 cm, out of reach when the descent would start 1 m above them."""
    cfg = planning_config()
    for height, feasible in ((0.10, True), (1.0, False)):
        release = ReleasePath(preplace=height, retract=0.1, samples=2)
        prob = PickPlaceProblem(make_scene(), make_scorer(), kin, make_hand(), cfg, Stage.JOINT, release=release)
        g = prob.constraint_terms(x0.clone())["place_preplace"]
        assert bool((g <= 0).all()) is feasible, (height, g)


def test_invert_transform_numpy_and_torch_batches() -> None:
    """The rigid inverse of one numpy transform and of a torch batch (both the inverse, the same numbers)."""
    rng = np.random.default_rng(3)
    T = np.zeros((5, 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = Rotation.random(5, random_state=3).as_matrix(), rng.normal(size=(5, 3)), 1
    inv = invert_transform(torch.as_tensor(T))
    assert inv.shape == (5, 4, 4) and torch.allclose(inv @ torch.as_tensor(T), torch.eye(4, dtype=inv.dtype))
    one = invert_transform(T[2])
    assert one.shape == (4, 4) and one.flags.writeable and np.array_equal(one, inv[2].numpy())
