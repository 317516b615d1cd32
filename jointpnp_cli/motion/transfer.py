"""The orientation-held transfer of a carried object (DESIGN §6 "Motion"): from the end of the lift to the
pre-place with the object's tilt kept, free about the vertical.

This module owns :class:`UprightConstraint` and :class:`TransferPlanner` (constrained planning and its fallback):

* OMPL's ``ProjectedStateSpace`` with :class:`UprightConstraint` (co-dimension 2: the world vertical seen from the
  palm stays fixed; rotation about the vertical is free), its Jacobian analytic from PyBullet's. The manifold is
  that of the pre-place's vertical (the plan holds it within its upright tolerance of the grasp's), the start is
  projected onto it. The direct geodesic first, else ``motion.constrained_planner`` sampling joints within
  start/goal ± ``CONSTRAINED_PAD``; searches see every obstacle grown by ``motion.search_clearance`` (their own
  motion checks are ``motion.constrained_delta`` rad apart).
* With ``motion.constrained=False``, or when that fails, a free query whose validity also rejects tilts above
  ``orientation_tol`` runs instead. Every dense state of the result is checked for collisions and for tilt ≤
  ``orientation_tol`` from the grasp's vertical.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from jointpnp_cli.motion.checker import STRICT, JointVector, MotionChecker
from jointpnp_cli.motion.free import (
    CheckBudget,
    FreePlanner,
    MotionError,
    joint_space,
    path_states,
    read_state,
    solution,
    waypoints,
)

CONSTRAINT_TOL = 1e-3  # |F| (≈ tilt, rad) at which a state counts as on the manifold (1e-4: 1.5-2× slower)
CONSTRAINED_PAD = 1.0  # rad: the constrained search samples joints within start/goal ± this (and the limits)
PROJECTION_ITERS = 20  # Newton iterations of one projection onto the manifold


class UprightConstraint(ob.Constraint):
    """F(q) = [a · u(q), b · u(q)] = 0 with u = R_palm(q)ᵀ e_z (the world vertical in the palm frame) and a, b
    an orthonormal basis of the plane ⊥ ``vertical`` (3,): the carried object keeps its tilt, free about the
    vertical. Jacobian: ∂(a·u)/∂q_i = (R a) · (e_z × ω_i), ω_i the joints' world axes."""

    def __init__(self, checker: MotionChecker, vertical: np.ndarray, tolerance: float = CONSTRAINT_TOL) -> None:
        super().__init__(checker.spec.n_arm, 2, tolerance)
        self.checker = checker
        v = np.asarray(vertical, dtype=float) / np.linalg.norm(vertical)
        helper = np.eye(3)[int(np.argmin(np.abs(v)))]
        a = np.cross(v, helper)
        a /= np.linalg.norm(a)
        self.basis = np.stack([a, np.cross(v, a)])  # (2, 3)
        self._rot, self._at = np.eye(3), b""

    def function(self, x: np.ndarray, out: np.ndarray) -> None:
        self._rot = self.checker.palm_rotation(x)
        self._at = x.tobytes()
        out[:] = self.basis @ self._rot[2]

    def jacobian(self, x: np.ndarray, out: np.ndarray) -> None:
        rot = self._rot if x.tobytes() == self._at else self.checker.palm_rotation(x)  # Newton: J right after F
        w = self.checker.palm_jacobian(x)[3:]  # (3, n_arm) world angular columns ω_i: the joints' axes
        ra = self.basis @ rot.T  # (2, 3): rows R a, R b
        out[0] = ra[0, 1] * w[0] - ra[0, 0] * w[1]  # (R a) · (e_z × ω_i), e_z × ω = (−ω_y, ω_x, 0)
        out[1] = ra[1, 1] * w[0] - ra[1, 0] * w[1]

    def project_q(self, q: JointVector) -> np.ndarray | None:
        """``q`` (n_arm,) projected onto the manifold (Newton, in place on a copy), or None if it does not converge."""
        x = np.array(q, dtype=float)
        return x if self.project(x) else None


def _constrained_state(css: ob.ProjectedStateSpace, q: np.ndarray) -> Any:
    state = css.allocState()
    state.copy([float(v) for v in q])
    return state


def _geodesic(csi: ob.ConstrainedSpaceInformation, css: ob.ProjectedStateSpace, a: np.ndarray,
              b: np.ndarray) -> np.ndarray | None:  # fmt: skip
    """States (N, len(a)) of the manifold geodesic from ``a`` to ``b`` (both on it) if OMPL's constrained motion check
    passes along it, else None."""
    start, goal = _constrained_state(css, a), _constrained_state(css, b)
    if not csi.checkMotion(start, goal):
        return None
    path = og.PathGeometric(csi, start, goal)
    path.interpolate()
    return path_states(path, len(a))


class TransferPlanner(FreePlanner):
    """The transfer query of :class:`~jointpnp_cli.motion.pick_place.MotionPlanner` (see the module docstring)."""

    def transfer(self, q0: np.ndarray, q1: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        """Waypoints (N, n_arm) from ``q0`` to ``q1`` keeping the world vertical in the palm frame at ``vertical``
        (within ``orientation_tol``); constrained planning first (``cfg.constrained``), free planning with a tilt
        check if that fails."""
        note = "unconstrained by config"
        if self.cfg.constrained:
            try:
                return self._constrained(q0, q1, vertical)
            except MotionError as exc:
                note = f"constrained planning failed ({exc.detail})"
        try:
            return self.free(q0, q1, "no_motion_to_preplace", vertical=vertical)
        except MotionError as exc:
            raise MotionError(exc.reason, f"{note}; free with tilt check: {exc.detail}") from None

    def _constrained(self, q0: np.ndarray, q1: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        """On the manifold of one end's vertical (the goal's, which among clutter should stay exact, unless the start
        projected onto it is invalid; then the start's), the other end projected onto it and joined by a short
        linear piece. Tried in turn: the direct geodesic, then a search (``constrained_planner``; once more if its
        path fails the dense re-check: collisions, tilt beyond ``orientation_tol`` from ``vertical``).
        Geodesics via both ends raised, or along projected joint-space lines, were tried and rarely helped."""
        cfg, ch = self.cfg, self.checker
        con, start, goal = self._manifold(q0, q1)
        lower = np.maximum(ch.lower, np.minimum(start, goal) - CONSTRAINED_PAD)
        upper = np.minimum(ch.upper, np.maximum(start, goal) + CONSTRAINED_PAD)
        css = ob.ProjectedStateSpace(joint_space(lower, upper), con)
        css.setDelta(cfg.constrained_delta)
        csi = ob.ConstrainedSpaceInformation(css)
        budget = CheckBudget(cfg.constrained_max_checks, cfg.time_limit)
        csi.setStateValidityChecker(budget.counted(lambda s: ch.valid(read_state(s, ch.spec.n_arm))))
        csi.setup()
        problem = "no path within the time limit"
        clearance = self._clearance((start, goal), ch.valid)
        for attempt in range(3):  # the geodesic, a search, a second search if the first one's path failed
            with ch.inflated(clearance):
                if attempt == 0:
                    found = _geodesic(csi, css, start, goal)
                else:
                    found = self._constrained_search(csi, css, start, goal, budget)
            if found is None:
                if attempt == 0:
                    continue
                break
            found = np.clip(found, ch.lower, ch.upper)  # OMPL's projections may overshoot a limit by ~1e-3 rad
            path = waypoints(np.concatenate([q0[None], found, q1[None]]))
            problem = self.check_path(path, lambda t: STRICT, vertical, cfg.orientation_tol) or ""
            if not problem:
                return path
        raise MotionError("no_motion_to_preplace", f"constrained planning failed ({problem})")

    def _manifold(self, q0: np.ndarray, q1: np.ndarray) -> tuple[UprightConstraint, np.ndarray, np.ndarray]:
        """The constraint and the (start, goal) on its manifold; see :meth:`_constrained`."""
        ch, problems = self.checker, []
        for exact, other in ((q1, q0), (q0, q1)):
            con = UprightConstraint(ch, ch.vertical_in_palm(exact))
            con.setMaxIterations(PROJECTION_ITERS)
            moved = con.project_q(other)
            if moved is not None and ch.valid(moved):
                return (con, moved, exact) if exact is q1 else (con, exact, moved)
            problems.append("no projection" if moved is None else str(ch.collisions(moved)[:2]))
        raise MotionError("no_motion_to_preplace", f"ends projected onto the upright manifolds invalid: {problems}")

    def _constrained_search(self, csi: ob.ConstrainedSpaceInformation, css: ob.ProjectedStateSpace,
                            start: np.ndarray, goal: np.ndarray, budget: CheckBudget) -> np.ndarray | None:  # fmt: skip
        """``constrained_planner`` on the manifold from ``start`` to ``goal`` within ``constrained_max_checks``;
        the simplified path's states (N, n_arm), geodesically interpolated, or None."""
        self._next_seed()
        ss = og.SimpleSetup(csi)
        ss.setStartAndGoalStates(_constrained_state(css, start), _constrained_state(css, goal))
        ss.setPlanner(self._planner(csi, self.cfg.constrained_planner))
        ss.setup()
        budget.used = 0  # each search gets the whole budget
        return solution(ss, budget, self.cfg.simplify_checks, self.checker.spec.n_arm, interpolate=True)
