"""Free-space motion queries (DESIGN §6 "Motion"): OMPL in the arm's joint space against the *perceived*
world of :class:`~jointpnp_cli.motion.checker.MotionChecker`, and what every query of the motion planner shares.

This module owns the typed query failure (:class:`MotionError`, :class:`MotionFailureReason`), the OMPL plumbing
(joint space, seeding, exact solution paths, waypoints), the search clearance, the dense re-check of a path
(:meth:`FreePlanner.check_path`: collisions and, optionally, the palm's tilt) and the free query itself:

* RRTConnect (``motion.planner``) within the URDF limits, ``max_checks`` validity checks per query (exact solutions
  only: OMPL's approximate ones are failures), path simplification (``simplify_checks`` more), then waypoints
  ≤ ``WAYPOINT_STEP`` rad apart and a **dense re-check** of the linear interpolation between them at
  ``recheck_step`` (no robot or carried point moves more than that between checked states, by the lever-arm bound
  of :meth:`MotionChecker.densify`). A path failing the re-check is planned once more at a finer OMPL resolution.
* Searches see every obstacle grown by ``search_clearance`` (unless an end is then invalid): their own motion
  checks are coarser than the dense re-check.

OMPL's RNG is seeded per query (``motion.seed + seed`` + the query's index), and searches and simplification stop on
a budget of validity checks (:class:`CheckBudget`), never on the clock: the same inputs give the same motion on any
machine under any load (``time_limit`` is only a backstop against a hanging check).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from enum import StrEnum
from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from jointpnp_cli.config.schema.motion import MotionConfig
from jointpnp_cli.motion.checker import STRICT, Allowance, JointVector, MotionChecker

WAYPOINT_STEP = 0.05  # rad: largest joint change between the waypoints of a free segment


class MotionFailureReason(StrEnum):
    """Why a motion could not be planned (the ``failure_reason`` of a ``motion_failed`` trial)."""

    NO_PLAN = "no_plan"
    START_IN_COLLISION = "start_in_collision"
    NO_IK_PREGRASP = "no_ik_pregrasp"
    NO_MOTION_TO_PREGRASP = "no_motion_to_pregrasp"
    APPROACH_BLOCKED = "approach_blocked"
    LIFT_BLOCKED = "lift_blocked"
    NO_IK_PREPLACE = "no_ik_preplace"
    DESCENT_BLOCKED = "descent_blocked"
    NO_MOTION_TO_PREPLACE = "no_motion_to_preplace"
    RETRACT_BLOCKED = "retract_blocked"
    NO_MOTION_TO_HOME = "no_motion_to_home"


class MotionError(Exception):
    """A query of the motion planner failed for ``reason`` (a :class:`MotionFailureReason`); ``detail`` for people."""

    def __init__(self, reason: str, detail: str) -> None:
        reason = MotionFailureReason(reason)
        super().__init__(f"{reason}: {detail}")
        self.reason, self.detail = reason, detail


# ----------------------------------------------------------------------------- OMPL plumbing


def joint_space(lower: np.ndarray, upper: np.ndarray) -> ob.RealVectorStateSpace:
    """The arm's joint space within ``lower`` … ``upper`` (dof,) rad (the checker's: the URDF limits)."""
    space = ob.RealVectorStateSpace(len(lower))
    bounds = ob.RealVectorBounds(len(lower))
    for i in range(len(lower)):
        bounds.setLow(i, float(lower[i]))
        bounds.setHigh(i, float(upper[i]))
    space.setBounds(bounds)
    return space


def _seed_ompl(seed: int) -> None:
    """Seed OMPL's RNG (it logs an error once random numbers were drawn, yet the seed does take effect)."""
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed) % (2**31 - 1) + 1)
    ou.setLogLevel(level)


def read_state(state: Any, dim: int) -> list[float]:
    """A ``dim``-D state's values (int indexing: works for real-vector and constrained states alike)."""
    return [state[i] for i in range(dim)]


def path_states(path: og.PathGeometric, dim: int) -> np.ndarray:
    """The states (N, ``dim``) of an OMPL path in a ``dim``-D joint space."""
    return np.array([read_state(s, dim) for s in path.getStates()])


class CheckBudget:
    """Counts a query's state validity checks: the query's clock. OMPL stops a search or a simplification when
    its budget of checks is spent, so a query's result is one function of its inputs and seed, however fast or
    loaded the machine (a time limit made the same trial plan differently under load). ``safety_s`` is only a
    backstop for a check that hangs: a query it ends is reported as such."""

    def __init__(self, checks: int, safety_s: float) -> None:
        self.checks, self.safety_s, self.used = int(checks), float(safety_s), 0

    def counted(self, valid: Callable[[Any], bool]) -> Callable[[Any], bool]:
        """``valid`` counting its calls."""

        def check(state: Any) -> bool:
            self.used += 1
            return bool(valid(state))

        return check

    def until(self, more: int) -> ob.PlannerTerminationCondition:
        """A condition that holds once ``more`` further checks are spent (or ``safety_s`` have passed)."""
        stop = self.used + int(more)
        spent = ob.PlannerTerminationCondition(lambda: self.used >= stop)
        return ob.plannerOrTerminationCondition(spent, ob.timedPlannerTerminationCondition(self.safety_s))


def solution(
    ss: og.SimpleSetup, budget: CheckBudget, simplify_checks: int, dim: int, interpolate: bool = False
) -> np.ndarray | None:
    """Solve within ``budget.checks`` validity checks; the exact path's states (N, ``dim``), simplified with up to
    ``simplify_checks`` more (and, with ``interpolate``, interpolated by the space's own interpolation), or None."""
    ss.solve(budget.until(budget.checks))
    if not ss.haveExactSolutionPath():
        return None
    path = ss.getSolutionPath()
    if simplify_checks > 0:
        ss.getPathSimplifier().simplify(path, budget.until(simplify_checks))
    if interpolate:
        path.interpolate()
    return path_states(path, dim)


def waypoints(path: np.ndarray, step: float = WAYPOINT_STEP) -> np.ndarray:
    """``path`` (N, n_arm) linearly subdivided so that no joint changes more than ``step`` rad between rows."""
    rows = [path[:1]]
    for a, b in itertools.pairwise(path):
        n = max(1, math.ceil(float(np.abs(b - a).max()) / step))
        rows += [a + (np.arange(1, n) / n)[:, None] * (b - a), b[None]]  # ends exactly on b
    return np.concatenate(rows)


def tilt(checker: MotionChecker, q: JointVector, vertical: np.ndarray) -> float:
    """Angle (rad) between the world vertical seen from the palm at ``q`` and ``vertical`` (3,), palm frame."""
    return float(np.arccos(np.clip(checker.vertical_in_palm(q) @ vertical, -1.0, 1.0)))


# ----------------------------------------------------------------------------- the free planner


class FreePlanner:
    """Free joint-space queries against one :class:`MotionChecker`; every query raises :class:`MotionError` on
    failure. The base of :class:`~jointpnp_cli.motion.pick_place.MotionPlanner`."""

    def __init__(self, checker: MotionChecker, cfg: MotionConfig, seed: int = 0) -> None:
        self.checker, self.cfg = checker, cfg
        self.seed = int(cfg.seed) + int(seed)
        self.queries = 0

    def _next_seed(self) -> None:
        ou.setLogLevel(ou.LOG_ERROR)
        self.queries += 1
        _seed_ompl(self.seed * 1009 + self.queries)

    def _planner(self, si: ob.SpaceInformation, name: str | None = None) -> ob.Planner:
        """A new OMPL geometric planner ``name`` (default ``motion.planner``) on ``si``."""
        name = name or self.cfg.planner
        kind = getattr(og, name, None)
        if kind is None:
            raise ValueError(f"motion.planner: no OMPL geometric planner {name!r}")
        return kind(si)

    def _clearance(self, ends: Sequence[np.ndarray], ok: Callable[[JointVector], bool]) -> float:
        """``search_clearance`` if both ends are still valid with the obstacles grown by it, else 0 (m)."""
        clearance = self.cfg.search_clearance
        with self.checker.inflated(clearance):
            return clearance if all(ok(q) for q in ends) else 0.0

    def check_path(self, path: np.ndarray, allow: Callable[[float], Allowance], vertical: np.ndarray | None = None,
                   tol: float = math.inf) -> str | None:  # fmt: skip
        """Dense re-check of the linear interpolation of ``path`` (N, n_arm); ``allow`` maps the fractional waypoint
        index to the relaxation there. None if valid, else what was hit."""
        dense, ts = self.checker.densify(path, self.cfg.recheck_step)
        for q, t in zip(dense, ts, strict=True):
            if not self.checker.valid(q, allow(float(t))):
                return f"at waypoint {t:.2f}: {self.checker.collisions(q, allow(float(t)))[:3]}"
            if vertical is not None and tilt(self.checker, q, vertical) > tol:
                return f"at waypoint {t:.2f}: tilt {tilt(self.checker, q, vertical):.3f} rad > {tol:.3f}"
        return None

    def free(self, q0: np.ndarray, q1: np.ndarray, reason: str, allow: Allowance = STRICT,
             vertical: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
        """Waypoints (N, n_arm) from ``q0`` to ``q1`` (both included); with ``vertical``, tilts above
        ``orientation_tol`` are invalid too."""
        cfg, ch = self.cfg, self.checker
        tol = cfg.orientation_tol if vertical is not None else math.inf

        def ok(q: JointVector) -> bool:
            return ch.valid(q, allow) and (vertical is None or tilt(ch, q, vertical) <= tol)

        for end, what in ((q0, "start"), (q1, "goal")):
            if not ok(end):
                raise MotionError(reason, f"{what} invalid: {ch.collisions(end, allow)[:3]}")
        problem = "no path"
        clearance = self._clearance((q0, q1), ok)
        for resolution in (cfg.check_resolution, cfg.check_resolution / 4):
            with ch.inflated(clearance):
                path = self._solve_free(q0, q1, ok, resolution)
            if path is None:
                raise MotionError(reason, f"no exact path within {cfg.max_checks} validity checks")
            path = waypoints(path)
            problem = self.check_path(path, lambda t: allow, vertical, tol) or ""
            if not problem:
                return path
        raise MotionError(reason, f"dense re-check failed twice ({problem})")

    def _solve_free(self, q0: np.ndarray, q1: np.ndarray, ok: Callable[[JointVector], bool],
                    resolution: float) -> np.ndarray | None:  # fmt: skip
        self._next_seed()
        space = joint_space(self.checker.lower, self.checker.upper)
        ss = og.SimpleSetup(space)
        budget = CheckBudget(self.cfg.max_checks, self.cfg.time_limit)
        dim = self.checker.spec.n_arm
        ss.setStateValidityChecker(budget.counted(lambda s: ok(read_state(s, dim))))
        si = ss.getSpaceInformation()
        si.setStateValidityCheckingResolution(float(resolution))
        start, goal = space.allocState(), space.allocState()
        start[0:dim] = [float(v) for v in q0]
        goal[0:dim] = [float(v) for v in q1]
        ss.setStartAndGoalStates(start, goal)
        ss.setPlanner(self._planner(si))
        path = solution(ss, budget, self.cfg.simplify_checks, dim)
        if path is not None:
            path[0], path[-1] = q0, q1
        return path
