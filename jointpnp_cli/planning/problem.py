"""The pick-and-place problem (paper Eq. 5, DESIGN §6) as named, batched, differentiable torch terms.

Decision vector ``x = [q_place (n_arm) | q_grasp (n_arm) | preshape (0 or 1)]`` (rad; 7 + 7 + 1 for the iiwa).
The palm at grasp is ``FK(q_grasp)``; the grasp θ_g is the palm in the *object frame* at pick,
``ᵒT_g = T_obj⁻¹·FK(q_grasp)``, with the preshape; the rigid grasp carries the object to
``T_place = FK(q_place)·(ᵒT_g)⁻¹`` (the coupling). World frame, m, rad.

Cost (``cost_terms``, each ``(B,)``): ``grasp_success = −w_G·log F(θ_g)``, ``grasp_prior = −w_G·w_prior·log
p_MDN(θ_g)`` (chart-independent and faded at the Euler gimbal: :meth:`GraspScorer.faded_log_prior`),
``placement = w_P·α·H(T_place)`` (+ ``joint_reg = w_r‖q_place − q_grasp‖²`` when w_r > 0).
Constraints (``constraint_terms``, g ≤ 0, each ``(B, m)``), clearances as a soft-min over points of
``sd(p) − r_p − margin_p`` (``smooth.softmin``, so every point near a surface gets gradient):

* at grasp: ``grasp_palm`` (palm shell + wrist spheres ≥ palm_clearance from the pick object),
  ``grasp_fingers`` (finger sweeps not inside it), ``grasp_table`` (hand above every table top),
  ``grasp_clutter`` (hand vs the other objects, when any stand on the pick table);
* at place: ``place_region`` (the footprint's corners inside the region), ``place_height`` (centre at the rest
  height … + rest_band over the place table), ``place_upright`` (SE(2): object z within upright_tol of world z),
  ``place_object`` (the carried object's points ≥ object_clearance from the place scene), ``place_hand`` (hand +
  wrist spheres ≥ hand_clearance), ``place_table``;
* the release (:class:`ReleasePath`): ``place_retract`` (the open hand — the finger sweeps reach from the grasp
  closure to flat open — and the wrist spheres, moved back along palm −x at points of the retract, ≥
  release_clearance from the place scene), ``place_preplace`` (the descent's start, ``preplace`` above the palm at
  place, has its wrist centre within the arm's reach: a necessary condition for its IK).

Joint limits are the L-BFGS-B bounds. Stages: ``joint`` (all of x), ``grasp`` (x = [q_grasp, preshape]: grasp
terms only), ``place`` (x = q_place with the grasp fixed: place terms only). Rows of x are independent.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol

import numpy as np
import torch
from torch import Tensor

from jointpnp_cli.config.schema.motion import MotionConfig
from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.geometry import invert_transform, matrix_to_euler_t, transform_points_t
from jointpnp_cli.mapping.scene_sdf import TablePlane
from jointpnp_cli.planning.costs import PlacementTask, task_cost
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.problem_constants import ProblemConstants
from jointpnp_cli.planning.smooth import softmin, softmin_violation
from jointpnp_cli.robot.hand_geometry import (
    HandGeometry,
    hand_points,
    wrist_span_violation,
)
from jointpnp_cli.robot.kinematics import ArmKinematics

Terms = dict[str, Tensor]


class Stage(StrEnum):
    """Which variables are free: all, the grasp alone, or the placement with the grasp fixed."""

    JOINT = "joint"
    GRASP = "grasp"
    PLACE = "place"


class Field(Protocol):
    """A signed distance field: ``query(points (..., 3), temperature) -> (value (...), gradient (..., 3))``."""

    def query(self, points: Tensor, temperature: float | None = None) -> tuple[Tensor, Tensor]: ...


class TablesField:
    """The union of table tops as one :class:`Field`: per table the signed distance of the prism under its top
    (as :class:`~jointpnp_cli.mapping.scene_sdf.TablePlane`), all tables in one batched expression; the union is the min
    (or the soft-min with a temperature). The returned gradient is zeros (autograd gives the true one)."""

    def __init__(self, tables: Sequence[TablePlane], like: Tensor) -> None:
        self.centre = like.new_tensor([t.center for t in tables])  # (T, 2)
        self.half = like.new_tensor([t.size for t in tables]) / 2
        self.top = like.new_tensor([t.top_z for t in tables])  # (T,)

    def query(self, points: Tensor, temperature: float | None = None) -> tuple[Tensor, Tensor]:
        flat = points.reshape(1, -1, 3)
        lateral = (flat[..., :2] - self.centre[:, None]).abs() - self.half[:, None]
        q = torch.cat([lateral, flat[..., 2:] - self.top[:, None, None]], dim=-1)  # (T, N, 3)
        inner = q.amax(-1)
        outside = q.clamp_min(0.0).square().sum(-1).clamp_min(1e-18).sqrt()
        values = torch.where(inner > 0, outside, inner)
        value = values.amin(0) if temperature is None else softmin(values, temperature, dim=0)
        return value.reshape(points.shape[:-1]), torch.zeros_like(points)


@dataclass(frozen=True)
class ReleasePath:
    """Where the hand goes around the placement (m): the descent starts ``preplace`` above the palm at place;
    after opening, the hand retracts ``retract`` back along palm −x, its clearance checked at ``samples`` points."""

    preplace: float
    retract: float
    samples: int

    @classmethod
    def of(cls, motion: MotionConfig, planning: PlanningConfig) -> ReleasePath:
        return cls(motion.preplace_offset, motion.retract, planning.release_samples)


@dataclass(frozen=True, eq=False)
class PlanScene:
    """What the problem knows of the scene (sensed, except the tables and the task). Tensors float64, one device.

    ``object_pose`` (4, 4) world ← object frame at pick (upright, DESIGN §3); ``object_dims`` its box (dx, dy, dz);
    ``object_points`` (M, 3) surface points of the pick object in its frame; ``rest_height``: the frame origin's
    height over its support at pick (m); ``pick_field``: SDF of the pick object (world); ``env_field``: SDF of
    every other sensed object (world; None: none); ``tables``; ``region`` (x_min, x_max, y_min, y_max) and
    ``place_top`` (z) of the placement surface; ``clutter_at_pick``: other objects stand on the pick table.
    """

    object_pose: Tensor
    object_dims: tuple[float, float, float]
    object_points: Tensor
    rest_height: float
    pick_field: Field
    env_field: Field | None
    tables: tuple[TablePlane, ...]
    region: tuple[float, float, float, float]
    place_top: float
    clutter_at_pick: bool
    task: PlacementTask


# ----------------------------------------------------------------------------- frames and the grasp vector


def grasp_vector(palm_in_object: Tensor, preshape: Tensor, n_preshape: int = 1) -> Tensor:
    """The model's grasps ``(B, 6 + n_preshape)`` [x, y, z, roll, pitch, yaw (, preshape)] from ``(B, 4, 4)`` and
    ``(B,)``: a hand without a preshape (``n_preshape`` 0) has 6-D grasps."""
    pose = [palm_in_object[:, :3, 3], matrix_to_euler_t(palm_in_object[:, :3, :3])]
    return torch.cat([*pose, preshape[:, None]] if n_preshape else pose, -1)


def fixed_grasp_of(x: np.ndarray, n: int, n_preshape: int) -> tuple[np.ndarray, float]:
    """(q_grasp, preshape) of a whole decision vector ``x`` of an ``n``-dof arm (preshape 0 without one)."""
    return x[n : 2 * n], float(x[2 * n]) if n_preshape else 0.0


def grasp_columns(q_grasp: Tensor, preshape: Tensor, n_preshape: int) -> Tensor:
    """Decision-vector rows ``[q_grasp | preshape]`` ``(G, dof + n_preshape)`` of ``(G, dof)`` and ``(G,)``."""
    return torch.cat([q_grasp, preshape[:, None]], 1) if n_preshape else q_grasp


def object_at_place(palm_place: Tensor, palm_grasp: Tensor, object_pose: Tensor) -> Tensor:
    """The coupling: object pose ``(B, 4, 4)`` = FK(q_place)·(T_obj⁻¹·FK(q_grasp))⁻¹ (rigid grasp)."""
    return palm_place @ invert_transform(palm_grasp) @ object_pose


@dataclass(frozen=True)
class _State:
    """Kinematics of one batch: palms ``(B, 4, 4)`` (None where the stage has no such config), preshape ``(B,)``,
    palm in object ``(B, 4, 4)``, object at place ``(B, 4, 4)`` or None, hand points ``(B, N + K, 3)`` palm frame."""

    palm_grasp: Tensor
    palm_place: Tensor | None
    preshape: Tensor
    palm_in_object: Tensor
    object_place: Tensor | None
    hand: Tensor


class PickPlaceProblem:
    """The solver :class:`~jointpnp_cli.planning.solver.Problem` of one pick and place (module docstring)."""

    def __init__(
        self,
        scene: PlanScene,
        grasp: GraspScorer,
        kin: ArmKinematics,
        hand: HandGeometry,
        cfg: PlanningConfig,
        stage: Stage = Stage.JOINT,
        fixed_grasp: tuple[np.ndarray, float] | None = None,
        place_bounds: tuple[np.ndarray, np.ndarray] | None = None,
        release: ReleasePath | None = None,
    ) -> None:
        if stage is Stage.PLACE and fixed_grasp is None:
            raise ValueError("the place stage needs fixed_grasp = (q_grasp (dof,), preshape)")
        self.scene, self.grasp, self.kin, self.hand, self.cfg, self.stage = scene, grasp, kin, hand, cfg, stage
        self.dtype, self.device = scene.object_pose.dtype, scene.object_pose.device
        n_pre = kin.spec.hand.n_preshape
        self._fixed = (
            None if fixed_grasp is None
            else scene.object_pose.new_tensor(np.r_[fixed_grasp[0], [fixed_grasp[1]] * n_pre])
        )  # fmt: skip
        self._place_bounds = place_bounds
        self.release = release or ReleasePath.of(MotionConfig(), cfg)
        rel = self.release
        self._const = ProblemConstants.of(scene.object_pose, scene.object_dims, hand, cfg,
                                          (rel.preplace, rel.retract, rel.samples))  # fmt: skip
        self._offsets = self._const.offsets
        self._tables = TablesField(scene.tables, scene.object_pose)
        self._cache: tuple[Tensor, _State, int] | None = None

    # ------------------------------------------------------------------ variables

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        m, robot = self.cfg.joint_margin, self.kin.spec
        arm = (np.asarray(robot.lower) + m, np.asarray(robot.upper) - m)
        if self.stage is Stage.PLACE:
            return self._place_bounds or arm
        preshape = [robot.hand.preshape_range] * robot.hand.n_preshape
        lo, hi = np.r_[arm[0], [p[0] for p in preshape]], np.r_[arm[1], [p[1] for p in preshape]]
        return (lo, hi) if self.stage is Stage.GRASP else (np.r_[arm[0], lo], np.r_[arm[1], hi])

    def full(self, x: np.ndarray) -> np.ndarray:
        """The whole decision vector (q_place, q_grasp, preshape: ``kin.spec.n_x``) of this stage's ``x (n,)`` (the
        grasp stage has no q_place: NaN)."""
        x = np.asarray(x, dtype=np.float64)
        if self.stage is Stage.PLACE:
            assert self._fixed is not None
            return np.r_[x, self._fixed.cpu().numpy()]
        return np.r_[np.full(self.kin.n, np.nan), x] if self.stage is Stage.GRASP else x.copy()

    def _split(self, x: Tensor) -> tuple[Tensor | None, Tensor, Tensor]:
        """(q_place or None, q_grasp, preshape) of a batch ``x (B, n)``."""
        n = self.kin.n
        if self.stage is Stage.JOINT:
            return x[:, :n], x[:, n : 2 * n], self._preshape(x, 2 * n)
        if self.stage is Stage.GRASP:
            return None, x[:, :n], self._preshape(x, n)
        assert self._fixed is not None
        fixed = self._fixed.to(x).expand(x.shape[0], -1)
        return x, fixed[:, :n], self._preshape(fixed, n)

    def _preshape(self, x: Tensor, column: int) -> Tensor:
        """The preshape ``(B,)`` in ``column`` of ``x``, or zeros for a hand without one."""
        return x[:, column] if self.kin.spec.hand.n_preshape else x.new_zeros(x.shape[0])

    def state(self, x: Tensor) -> _State:
        """Kinematics of ``x (B, n)``, cached for the last batch (the solver asks for costs, then constraints, of
        the same tensor; the key is the tensor object and its version counter)."""
        if self._cache is not None and self._cache[0] is x and self._cache[2] == x._version:
            return self._cache[1]
        q_place, q_grasp, preshape = self._split(x)
        n_grasp = 1 if self.stage is Stage.PLACE else len(x)  # place stage: the grasp is one constant FK row
        palms = self.kin.fk(q_grasp[:n_grasp] if q_place is None else torch.cat([q_grasp[:n_grasp], q_place]))
        palm_grasp = palms[:n_grasp].expand(len(x), 4, 4)
        palm_place = None if q_place is None else palms[n_grasp:]
        palm_in_obj = self._const.object_inverse @ palm_grasp
        obj = None if palm_place is None else object_at_place(palm_place, palm_grasp, self.scene.object_pose)
        spheres = self._const.spheres.expand(len(x), -1, 3)
        pts = torch.cat([hand_points(preshape, self.hand), spheres], dim=1)
        st = _State(palm_grasp, palm_place, preshape, palm_in_obj, obj, pts)
        self._cache = (x, st, x._version)
        return st

    # ------------------------------------------------------------------ costs

    def cost_terms(self, x: Tensor) -> Terms:
        st, cfg, out = self.state(x), self.cfg, {}
        if self.stage is not Stage.PLACE and cfg.w_grasp > 0:
            g = grasp_vector(st.palm_in_object, st.preshape, self.kin.spec.hand.n_preshape)
            out["grasp_success"] = -cfg.w_grasp * self.grasp.log_success(g)
            out["grasp_prior"] = -cfg.w_grasp * self.grasp.w_prior * self.grasp.faded_log_prior(g)
        if st.object_place is not None and cfg.w_place > 0:
            out["placement"] = cfg.w_place * self.scene.task.alpha * task_cost(self.scene.task, st.object_place)
        if self.stage is not Stage.GRASP and cfg.w_joint_reg > 0:  # place: against the fixed grasp's q
            q_place, q_grasp, _ = self._split(x)
            assert q_place is not None
            out["joint_reg"] = cfg.w_joint_reg * (q_place - q_grasp).square().sum(1)
        return out

    # ------------------------------------------------------------------ constraints

    def constraint_terms(self, x: Tensor) -> Terms:
        st, sc = self.state(x), self.scene
        at_grasp = None if self.stage is Stage.PLACE else transform_points_t(st.palm_grasp, st.hand)
        at_place = None if st.palm_place is None else transform_points_t(st.palm_place, st.hand)
        out: Terms = {} if at_grasp is None else self._hand_object(at_grasp)
        hands = {"grasp_table": at_grasp, "place_table": at_place}
        out |= self._clearances(self._tables, {k: (v, self._offsets["table"]) for k, v in hands.items()})
        if st.object_place is not None:
            out |= self._placement(st.object_place)
        if st.palm_place is not None:
            out["place_preplace"] = wrist_span_violation(self._lifted(st.palm_place), self.hand)
        if sc.env_field is not None:
            env: dict[str, tuple[Tensor | None, Tensor | float]] = {}
            if sc.clutter_at_pick:
                env["grasp_clutter"] = (at_grasp, self._offsets["clutter"])
            if st.object_place is not None:
                obj = transform_points_t(st.object_place, sc.object_points)
                env["place_object"] = (obj, self.cfg.object_clearance)
                env["place_hand"] = (at_place, self._offsets["hand"])
            if st.palm_place is not None:
                env["place_retract"] = self._retract(st.palm_place, st.hand)
            out |= self._clearances(sc.env_field, env)
        return out

    def equality_terms(self, x: Tensor) -> Terms:
        return {}

    def _lifted(self, palm: Tensor) -> Tensor:
        """The palm poses ``(B, 4, 4)`` raised by the release path's ``preplace`` (the descent's start)."""
        return palm + self._const.lift

    def _retract(self, palm: Tensor, hand: Tensor) -> tuple[Tensor, Tensor]:
        """The hand points ``(B, S·N, 3)`` (world) at ``S`` points of the retract back along palm −x, and their
        offsets (radius + release_clearance)."""
        back = hand[:, None] - self._const.retract_steps
        points = transform_points_t(palm, back.reshape(len(hand), -1, 3))
        return points, self._offsets["retract"]

    def _clearances(self, field: Field, parts: dict[str, tuple[Tensor | None, Tensor | float]]) -> Terms:
        """One query of ``field`` for several point sets ``name: (points (B, N_k, 3) or None, offset (N_k,) or a
        number)``; each gives ``(B, 1)``: g = −softmin_i(sd(p_i) − offset_i) ≤ 0, i.e. every point clears its
        offset (conservatively: the soft-min is below the min)."""
        live = {k: v for k, v in parts.items() if v[0] is not None}
        if not live:
            return {}
        tau = self.cfg.temperature
        pts = [p for p, _ in live.values() if p is not None]
        value, _ = field.query(torch.cat(pts, dim=1), tau)
        per_set = value.split([p.shape[1] for p in pts], dim=1)
        offsets = [offset for _, offset in live.values()]
        triples = zip(live, per_set, offsets, strict=True)
        return {name: softmin_violation(v - off, tau, dim=1) for name, v, off in triples}

    def _hand_object(self, hand: Tensor) -> Terms:
        """At grasp: palm shell + wrist spheres ≥ palm_clearance from the pick object, fingers not inside it."""
        off, tau = self._offsets, self.cfg.temperature
        value, _ = self.scene.pick_field.query(hand, tau)
        return {
            "grasp_palm": softmin_violation(value.index_select(1, off["shell"]) - off["palm"], tau, dim=1),
            "grasp_fingers": softmin_violation(value.index_select(1, off["fingers"]) - off["finger"], tau, dim=1),
        }

    def _placement(self, obj: Tensor) -> Terms:
        """Region, resting height and orientation of the object at place: SE(2) tasks stand it upright (its z
        within upright_tol of world z); stack (SE(3)) lets it lie on any face — some object axis within
        upright_tol of world z (``place_flat``) — with its centre over the support and the resting height of
        that orientation."""
        if self.scene.task.kind == "stack":
            flat = 1.0 - obj[:, 2, :3].pow(4).sum(-1) - 0.5 * math.sin(2 * math.radians(self.cfg.upright_tol_deg)) ** 2
            return {"place_region": self._centre_region(obj), "place_height": self._height(obj, resting_height(obj,
                    self.scene.object_dims)), "place_flat": flat[:, None]}  # fmt: skip
        tilt = 1.0 - obj[:, 2, 2] - (1.0 - math.cos(math.radians(self.cfg.upright_tol_deg)))
        rest = obj.new_full((len(obj),), self.scene.rest_height)
        return {"place_region": self._region(obj), "place_height": self._height(obj, rest),
                "place_upright": tilt[:, None]}  # fmt: skip

    def _region(self, obj: Tensor) -> Tensor:
        """``(B, 16)``: the 4 bottom corners of the object box inside the region, g = bound violations (m)."""
        return self._inside_region(transform_points_t(obj, self._const.corners)[..., :2]).reshape(len(obj), -1)

    def _centre_region(self, obj: Tensor) -> Tensor:
        """``(B, 4)``: the object's centre inside the region (for a stack: the support's centre ± its tolerance)."""
        return self._inside_region(obj[:, :2, 3])

    def _inside_region(self, xy: Tensor) -> Tensor:
        """Bound violations ``(..., 4)`` (m) of points ``(..., 2)`` against the region."""
        (x0, x1, y0, y1), (x, y) = self.scene.region, xy.unbind(-1)
        return torch.stack([x0 - x, x - x1, y0 - y, y - y1], dim=-1)

    def _height(self, obj: Tensor, rest: Tensor) -> Tensor:
        """``(B, 2)``: rest ≤ z − place_top ≤ rest + rest_band, ``rest (B,)`` the centre's resting height (m)."""
        z = obj[:, 2, 3] - self.scene.place_top
        return torch.stack([rest - z, z - (rest + self.cfg.rest_band)], dim=-1)


def resting_height(obj: Tensor, dims: tuple[float, float, float], eps: float = 0.003) -> Tensor:
    """Height ``(B,)`` (m) of the centre of a box ``dims`` at poses ``obj (B, 4, 4)`` over the face it rests on:
    ½·Σ_j |R_zj|·d_j, with |·| smoothed as sqrt(·² + eps²) so that roll and pitch have gradients at axis-aligned
    poses (there it is ½·eps·(sum of the two horizontal dims) too high: 0.15 mm for 5 cm sides)."""
    r = obj[:, 2, :3]
    return 0.5 * (torch.sqrt(r * r + eps * eps) * obj.new_tensor(dims)).sum(-1)
