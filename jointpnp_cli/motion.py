"""Motion planning of a pick and place (DESIGN §6 "Motion"): OMPL in the arm's 7-D joint space against the
*perceived* world of :class:`~jointpnp_cli.motion_checker.MotionChecker`.

``plan_pick_place(plan, scene, obs, q_home, cfg, seed)`` returns a :class:`~jointpnp_cli.sim.trajectory.
PickPlaceMotion` (home → pre-grasp free, straight approach, [close], straight lift with the object attached,
orientation-held transfer to the pre-place, straight descent, [open], straight retract) or a
:class:`MotionFailure` naming the stage and the reason. Every segment's first configuration is the previous one's
last. The straight segments are solved first (they are cheap and fail fast), the OMPL queries last.

* Free segments: RRTConnect (``motion.planner``) within the URDF limits, ``time_limit`` s per query (exact
  solutions only: OMPL's approximate ones are failures), path simplification, then waypoints ≤ ``WAYPOINT_STEP``
  rad apart and a **dense re-check** of the linear interpolation between them at ``recheck_step`` (no robot or
  carried point moves more than that between checked states, by the lever-arm bound of
  :meth:`MotionChecker.densify`). A path failing the re-check is planned once more at a finer OMPL resolution.
* Transfer: OMPL's ``ProjectedStateSpace`` with :class:`UprightConstraint` (co-dimension 2: the world vertical
  seen from the palm stays fixed; rotation about the vertical is free), its Jacobian analytic from PyBullet's.
  The manifold is that of the pre-place's vertical (the plan holds it within its upright tolerance of the
  grasp's), the start is projected onto it. The direct geodesic first, else ``CONSTRAINED_PLANNER`` sampling
  joints within start/goal ± ``CONSTRAINED_PAD``; searches see every obstacle grown by ``SEARCH_CLEARANCE``
  (their own motion checks are ``CONSTRAINED_DELTA`` rad apart). With ``constrained=False``, or when that fails,
  a free query whose validity also rejects tilts above ``orientation_tol`` runs instead. Every dense state of the
  result is checked for collisions and for tilt ≤ ``orientation_tol`` from the grasp's vertical.
* Straight segments: the palm along a Cartesian line, orientation held, damped least-squares IK at
  ``straight_step`` waypoints, each seeded from the previous one (computed outward from the grasp / place
  configuration, so the segment ends exactly there); a step whose joint-space interpolation takes the palm more
  than ``LINE_TOL`` off the line (a jump) is halved, up to ``LINE_REFINE`` times, before it counts as a failure.
  Lines that leave the reach (a placement at its edge) are tried turned toward the base (``STRAIGHT_TILTS``).
  Then a dense re-check with relaxations near the anchor (``ANCHOR_ZONE``): the approach may touch the pick
  object, the lift leaves its table, the descent and the retract may touch the placement table.

OMPL's RNG is seeded per query (``cfg.motion.seed + seed`` + the query's index), so the same inputs give the same
motion (unless a time limit cuts a query short).
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from jointpnp_cli.config import Config, MotionConfig
from jointpnp_cli.motion_checker import (
    ARM_LOWER,
    ARM_UPPER,
    STRICT,
    Allowance,
    JointVector,
    MotionChecker,
    table_name,
)
from jointpnp_cli.sim.trajectory import PickPlaceMotion, Segment

SEARCH_CLEARANCE = 0.01  # m: OMPL searches see the obstacles grown by this more (unless an end is then invalid)
WAYPOINT_STEP = 0.05  # rad: largest joint change between the waypoints of a free segment
LINE_TOL, TURN_TOL = 0.002, 0.01  # m, rad: a straight segment's palm stays this close to its line and orientation
LINE_SAMPLE = 0.02  # rad of joint motion between the checks of that along the interpolation of two waypoints
LINE_REFINE = 4  # times a straight segment's step may be halved where the palm would leave the line
STRAIGHT_TILTS = tuple(math.radians(d) for d in (0, 10, 20, 30))  # lift, descent, retract: lines tried (rad)
ANCHOR_ZONE = 0.03  # m from a straight segment's anchor (grasp / place) where its relaxation applies
TOUCH_EXTRA = 0.005  # m: near the place pose its surface may be penetrated by its inflation plus this
CONSTRAINED_DELTA = 0.1  # rad: step along the manifold of OMPL's projected state space (0.05: 1.5× slower)
CONSTRAINT_TOL = 1e-3  # |F| (≈ tilt, rad) at which a state counts as on the manifold (1e-4: 1.5-2× slower)
CONSTRAINED_PLANNER = "BKPIECE1"  # the search on the manifold (RRTConnect: 0.3-5 s where this takes 0.2-0.9 s)
CONSTRAINED_PAD = 1.0  # rad: the constrained search samples joints within start/goal ± this (and the limits)
PROJECTION_ITERS = 20  # Newton iterations of one projection onto the manifold
REASONS = ("no_plan", "start_in_collision", "no_ik_pregrasp", "no_motion_to_pregrasp", "approach_blocked",
           "lift_blocked", "no_ik_preplace", "descent_blocked", "no_motion_to_preplace", "retract_blocked")  # fmt: skip


@dataclass(frozen=True)
class MotionFailure:
    """Motion planning failed at ``stage`` (a segment name) for ``reason`` (one of ``REASONS``); ``detail`` is for
    people; ``time_s`` the motion planner's seconds until then, ``times`` per segment planned so far."""

    stage: str
    reason: str
    detail: str
    time_s: float = 0.0
    times: dict[str, float] = field(default_factory=dict)


class MotionError(Exception):
    """A query of :class:`MotionPlanner` failed for ``reason`` (one of ``REASONS``); ``detail`` for people."""

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason, self.detail = reason, detail


# ----------------------------------------------------------------------------- OMPL plumbing


def _space(lower: np.ndarray = ARM_LOWER, upper: np.ndarray = ARM_UPPER) -> ob.RealVectorStateSpace:
    """The 7-D joint space within ``lower`` … ``upper`` (7,) rad (default: the URDF limits)."""
    space = ob.RealVectorStateSpace(7)
    bounds = ob.RealVectorBounds(7)
    for i in range(7):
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


def _read(state: Any) -> list[float]:
    """A 7-D state's values (int indexing: works for real-vector and constrained states alike)."""
    return [state[i] for i in range(7)]


def _solution(ss: og.SimpleSetup, limit: float, simplify: float) -> np.ndarray | None:
    """Solve within ``limit`` s; the simplified exact path (N, 7), or None."""
    ss.solve(float(limit))
    if not ss.haveExactSolutionPath():
        return None
    if simplify > 0:
        ss.simplifySolution(float(simplify))
    path = ss.getSolutionPath()
    out = np.array([_read(s) for s in path.getStates()])
    del path
    return out


def _constrained_state(css: ob.ProjectedStateSpace, q: np.ndarray) -> Any:
    state = css.allocState()
    state.copy([float(v) for v in q])
    return state


def _geodesic(csi: ob.ConstrainedSpaceInformation, css: ob.ProjectedStateSpace, a: np.ndarray,
              b: np.ndarray) -> np.ndarray | None:  # fmt: skip
    """States (N, 7) of the manifold geodesic from ``a`` to ``b`` (both on it) if OMPL's constrained motion check
    passes along it, else None."""
    start, goal = _constrained_state(css, a), _constrained_state(css, b)
    if not csi.checkMotion(start, goal):
        return None
    path = og.PathGeometric(csi, start, goal)
    path.interpolate()
    out = np.array([_read(s) for s in path.getStates()])
    del path
    return out


def _waypoints(path: np.ndarray, step: float = WAYPOINT_STEP) -> np.ndarray:
    """``path`` (N, 7) linearly subdivided so that no joint changes more than ``step`` rad between rows."""
    rows = [path[:1]]
    for a, b in itertools.pairwise(path):
        n = max(1, math.ceil(float(np.abs(b - a).max()) / step))
        rows += [a + (np.arange(1, n) / n)[:, None] * (b - a), b[None]]  # ends exactly on b
    return np.concatenate(rows)


# ----------------------------------------------------------------------------- the orientation constraint


def tilt(checker: MotionChecker, q: JointVector, vertical: np.ndarray) -> float:
    """Angle (rad) between the world vertical seen from the palm at ``q`` and ``vertical`` (3,), palm frame."""
    return float(np.arccos(np.clip(checker.vertical_in_palm(q) @ vertical, -1.0, 1.0)))


class UprightConstraint(ob.Constraint):
    """F(q) = [a · u(q), b · u(q)] = 0 with u = R_palm(q)ᵀ e_z (the world vertical in the palm frame) and a, b
    an orthonormal basis of the plane ⊥ ``vertical`` (3,): the carried object keeps its tilt, free about the
    vertical. Jacobian: ∂(a·u)/∂q_i = (R a) · (e_z × ω_i), ω_i the joints' world axes."""

    def __init__(self, checker: MotionChecker, vertical: np.ndarray, tolerance: float = CONSTRAINT_TOL) -> None:
        super().__init__(7, 2, tolerance)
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
        w = self.checker.joint_axes(x)  # (3, 7) world angular columns ω_i
        ra = self.basis @ rot.T  # (2, 3): rows R a, R b
        out[0] = ra[0, 1] * w[0] - ra[0, 0] * w[1]  # (R a) · (e_z × ω_i), e_z × ω = (−ω_y, ω_x, 0)
        out[1] = ra[1, 1] * w[0] - ra[1, 0] * w[1]

    def project_q(self, q: JointVector) -> np.ndarray | None:
        """``q`` (7,) projected onto the manifold (Newton, in place on a copy), or None if it does not converge."""
        x = np.array(q, dtype=float)
        return x if self.project(x) else None


# ----------------------------------------------------------------------------- the planner


class MotionPlanner:
    """Joint-space queries against one :class:`MotionChecker`; every query raises :class:`MotionError` on failure."""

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
        """``SEARCH_CLEARANCE`` if both ends are still valid with the obstacles grown by it, else 0 (m)."""
        with self.checker.inflated(SEARCH_CLEARANCE):
            return SEARCH_CLEARANCE if all(ok(q) for q in ends) else 0.0

    def check_path(self, path: np.ndarray, allow: Callable[[float], Allowance], vertical: np.ndarray | None = None,
                   tol: float = math.inf) -> str | None:  # fmt: skip
        """Dense re-check of the linear interpolation of ``path`` (N, 7); ``allow`` maps the fractional waypoint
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
        """Waypoints (N, 7) from ``q0`` to ``q1`` (both included); with ``vertical``, tilts above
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
                raise MotionError(reason, f"no exact path within {cfg.time_limit:.1f} s")
            path = _waypoints(path)
            problem = self.check_path(path, lambda t: allow, vertical, tol) or ""
            if not problem:
                return path
        raise MotionError(reason, f"dense re-check failed twice ({problem})")

    def _solve_free(self, q0: np.ndarray, q1: np.ndarray, ok: Callable[[JointVector], bool],
                    resolution: float) -> np.ndarray | None:  # fmt: skip
        self._next_seed()
        space = _space()
        ss = og.SimpleSetup(space)
        ss.setStateValidityChecker(lambda s: bool(ok(s[0:7])))
        si = ss.getSpaceInformation()
        si.setStateValidityCheckingResolution(float(resolution))
        start, goal = space.allocState(), space.allocState()
        start[0:7] = [float(v) for v in q0]
        goal[0:7] = [float(v) for v in q1]
        ss.setStartAndGoalStates(start, goal)
        ss.setPlanner(self._planner(si))
        path = _solution(ss, self.cfg.time_limit, self.cfg.simplify_time)
        if path is not None:
            path[0], path[-1] = q0, q1
        return path

    def transfer(self, q0: np.ndarray, q1: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        """Waypoints (N, 7) from ``q0`` to ``q1`` keeping the world vertical in the palm frame at ``vertical``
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
        linear piece. Tried in turn: the direct geodesic, then a search (``CONSTRAINED_PLANNER``; once more if its
        path fails the dense re-check: collisions, tilt beyond ``orientation_tol`` from ``vertical``).
        Geodesics via both ends raised, or along projected joint-space lines, were tried and rarely helped."""
        cfg, ch = self.cfg, self.checker
        con, start, goal = self._manifold(q0, q1)
        lower = np.maximum(ARM_LOWER, np.minimum(start, goal) - CONSTRAINED_PAD)
        upper = np.minimum(ARM_UPPER, np.maximum(start, goal) + CONSTRAINED_PAD)
        css = ob.ProjectedStateSpace(_space(lower, upper), con)
        css.setDelta(CONSTRAINED_DELTA)
        csi = ob.ConstrainedSpaceInformation(css)
        csi.setStateValidityChecker(lambda s: bool(ch.valid(_read(s))))
        csi.setup()
        problem = "no path within the time limit"
        clearance = self._clearance((start, goal), ch.valid)
        for attempt in range(3):  # the geodesic, a search, a second search if the first one's path failed
            search = _geodesic if attempt == 0 else self._constrained_search
            with ch.inflated(clearance):
                found = search(csi, css, start, goal)
            if found is None:
                if attempt == 0:
                    continue
                break
            found = np.clip(found, ARM_LOWER, ARM_UPPER)  # OMPL's projections may overshoot a limit by ~1e-3 rad
            path = _waypoints(np.concatenate([q0[None], found, q1[None]]))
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
                            start: np.ndarray, goal: np.ndarray) -> np.ndarray | None:  # fmt: skip
        """``CONSTRAINED_PLANNER`` on the manifold from ``start`` to ``goal`` within ``constrained_time_limit``;
        the simplified path's states (N, 7), geodesically interpolated, or None."""
        self._next_seed()
        ss = og.SimpleSetup(csi)
        ss.setStartAndGoalStates(_constrained_state(css, start), _constrained_state(css, goal))
        ss.setPlanner(self._planner(csi, CONSTRAINED_PLANNER))
        ss.setup()
        ss.solve(float(self.cfg.constrained_time_limit))
        if not ss.haveExactSolutionPath():
            return None
        if self.cfg.simplify_time > 0:
            ss.simplifySolution(float(self.cfg.simplify_time))
        path = ss.getSolutionPath()
        path.interpolate()
        out = np.array([_read(s) for s in path.getStates()])
        del path
        return out

    # ------------------------------------------------------------------ straight segments

    def straight(self, q_anchor: np.ndarray, offset: np.ndarray, toward_anchor: bool, reasons: tuple[str, str],
                 allow: Callable[[float], Allowance], tilts: Sequence[float] = (0.0,)) -> np.ndarray:  # fmt: skip
        """The palm from its pose at ``q_anchor`` along ``offset`` (3,) m, world, orientation held: waypoints
        (N, 7) ending at ``q_anchor`` if ``toward_anchor`` else starting there. ``allow`` maps the palm's distance
        from the anchor (m) to the relaxation there; ``reasons`` = (no IK, blocked). Where the line fails, it is
        tried again turned by each of ``tilts`` (rad) toward the robot's base (a line from a placement at the edge
        of the reach leaves it: the arm cannot stretch further); the first failure's reason is raised."""
        failures: list[tuple[float, MotionError]] = []
        for angle in tilts:
            line = _tilted(offset, self.checker.palm_pose(q_anchor)[:3, 3], angle)
            if line is None:
                continue
            try:
                path = self._line(q_anchor, line, reasons, allow)
            except MotionError as exc:
                failures.append((angle, exc))
                continue
            return path[::-1].copy() if toward_anchor else path
        detail = "; ".join(f"{math.degrees(a):.0f}°: {e.detail}" for a, e in failures) if len(tilts) > 1 else ""
        raise MotionError(failures[0][1].reason, detail or failures[0][1].detail)

    def _line(self, q_anchor: np.ndarray, offset: np.ndarray, reasons: tuple[str, str],
              allow: Callable[[float], Allowance]) -> np.ndarray:  # fmt: skip
        """IK waypoints (N, 7) of the palm from the anchor along ``offset``, densely re-checked."""
        ch = self.checker
        length = float(np.linalg.norm(offset))
        anchor = ch.palm_pose(q_anchor)
        line = _Line(anchor[:3, 3], offset, anchor[:3, :3])
        n = max(1, math.ceil(length / self.cfg.straight_step))
        qs, ss = [np.asarray(q_anchor, dtype=float)], [0.0]
        for k in range(1, n + 1):
            for q, s in self._reach(line, qs[-1], ss[-1], k / n, LINE_REFINE, reasons[0]):
                qs.append(q)
                ss.append(s)
        path, at = np.array(qs), np.array(ss) * length
        problem = self.check_path(path, lambda t: allow(float(np.interp(t, np.arange(len(at)), at))))
        if problem:
            raise MotionError(reasons[1], problem)
        return path

    def _reach(self, line: _Line, q: np.ndarray, s0: float, s1: float, depth: int,
               reason: str) -> list[tuple[np.ndarray, float]]:  # fmt: skip
        """Waypoints from ``q`` (at fraction ``s0`` of ``line``) to fraction ``s1``: one IK step, halved (up to
        ``depth`` times) where the joint-space interpolation would take the palm off the line."""
        target = line.point(s1)
        nxt = self.checker.palm_ik(q, target, line.rot)
        if nxt is None:
            raise MotionError(reason, f"IK failed {s1 * line.length:.3f} m from the anchor")
        if line.followed(self.checker, q, nxt):
            return [(nxt, s1)]
        if depth == 0:
            raise MotionError(reason, f"joint jump near {s1 * line.length:.3f} m from the anchor (palm off the line)")
        mid = 0.5 * (s0 + s1)
        first = self._reach(line, q, s0, mid, depth - 1, reason)
        return first + self._reach(line, first[-1][0], mid, s1, depth - 1, reason)


class _Line:
    """A straight palm segment: from ``start`` (3,) along ``offset`` (3,) m, orientation ``rot`` (3, 3) held."""

    def __init__(self, start: np.ndarray, offset: np.ndarray, rot: np.ndarray) -> None:
        self.start, self.offset, self.rot = start, offset, rot
        self.length = float(np.linalg.norm(offset))
        self.dir = offset / self.length

    def point(self, s: float) -> np.ndarray:
        return self.start + s * self.offset

    def followed(self, ch: MotionChecker, qa: np.ndarray, qb: np.ndarray) -> bool:
        """Whether the palm stays within ``LINE_TOL`` m of the line and ``TURN_TOL`` rad of its orientation along
        the joint-space interpolation from ``qa`` to ``qb`` (sampled every ``LINE_SAMPLE`` rad of joint motion)."""
        m = max(1, math.ceil(float(np.abs(qb - qa).max()) / LINE_SAMPLE))
        for u in np.arange(1, m + 1) / (m + 1):
            pose = ch.palm_pose(qa + u * (qb - qa))
            rel = pose[:3, 3] - self.start
            off = rel - (rel @ self.dir) * self.dir
            cos_turn = 0.5 * (np.trace(self.rot.T @ pose[:3, :3]) - 1.0)
            if np.linalg.norm(off) > LINE_TOL or cos_turn < math.cos(TURN_TOL):
                return False
        return True


def _tilted(offset: np.ndarray, palm: np.ndarray, angle: float) -> np.ndarray | None:
    """``offset`` (3,) turned by ``angle`` rad toward the robot's base (the world z axis) from ``palm`` (3,), in
    the plane of the offset and the horizontal direction to the base; None if that plane is undefined."""
    if angle == 0.0:
        return offset
    length = float(np.linalg.norm(offset))
    along = offset / length
    to_base = np.array([-palm[0], -palm[1], 0.0])
    side = to_base - (to_base @ along) * along
    if np.linalg.norm(side) < 1e-6 or np.linalg.norm(to_base) < 1e-6:
        return None
    side /= np.linalg.norm(side)
    return length * (math.cos(angle) * along + math.sin(angle) * side)


# ----------------------------------------------------------------------------- the pick and place


def _zone(names: frozenset[str] = frozenset(), touch: dict[str, float] | None = None) -> Callable[[float], Allowance]:
    """Relaxation within ``ANCHOR_ZONE`` of the anchor (ignore ``names``, allow ``touch`` depths), strict beyond."""
    near = Allowance(names, touch or {})
    return lambda d: near if d <= ANCHOR_ZONE + 1e-9 else STRICT


class _Stages:
    """Runs the named stages of one pick and place, timing each; the first failure ends it."""

    def __init__(self) -> None:
        self.times: dict[str, float] = {}
        self.start = time.perf_counter()

    def run(self, stage: str, fn: Callable[[], np.ndarray]) -> np.ndarray:
        t = time.perf_counter()
        try:
            return fn()
        except MotionError as exc:
            self.times[stage] = time.perf_counter() - t
            raise _StageFailure(MotionFailure(stage, exc.reason, exc.detail, self.elapsed(), dict(self.times))) from exc
        finally:
            self.times.setdefault(stage, time.perf_counter() - t)

    def elapsed(self) -> float:
        return time.perf_counter() - self.start


class _StageFailure(Exception):
    def __init__(self, failure: MotionFailure) -> None:
        super().__init__(failure.detail)
        self.failure = failure


def plan_pick_place(plan: Any, scene: Any, obs: Any, q_home: JointVector, cfg: Config | MotionConfig,
                    seed: int = 0) -> PickPlaceMotion | MotionFailure:  # fmt: skip
    """Motion for a :class:`~jointpnp_cli.planning.plan.PickPlacePlan` in the world perceived as ``obs``
    (:class:`~jointpnp_cli.perception.Observation`) with the tables of ``scene`` (:class:`SceneSpec`), from
    ``q_home`` (7,) rad. ``times``: seconds per segment, ``checker`` (building the perceived world), ``total``."""
    mcfg = cfg.motion if isinstance(cfg, Config) else cfg
    stages = _Stages()
    needed = (plan.q_grasp, plan.q_place, plan.palm_in_object, plan.object_pick, plan.object_place)
    if any(v is None for v in needed):
        return MotionFailure("plan", "no_plan", f"the plan has no solution ({plan.status})", 0.0)
    t = time.perf_counter()
    objects = {name: cloud.points for name, cloud in obs.objects.items()}
    with MotionChecker.from_observation(scene.tables, objects, obs.pick, plan.object_pick, float(plan.preshape or 0.0),
                                        mcfg.margin) as checker:  # fmt: skip
        stages.times["checker"] = time.perf_counter() - t
        try:
            segments = _plan_segments(MotionPlanner(checker, mcfg, seed), plan, scene, obs, np.asarray(q_home), stages)
        except _StageFailure as exc:
            return exc.failure
    stages.times["total"] = stages.elapsed()
    return PickPlaceMotion(preshape=float(plan.preshape or 0.0), times=dict(stages.times), **segments)


def _plan_segments(mp: MotionPlanner, plan: Any, scene: Any, obs: Any, q_home: np.ndarray,
                   stages: _Stages) -> dict[str, Segment]:  # fmt: skip
    """The six segments, cheapest first; raises :class:`_StageFailure`."""
    ch, cfg, m = mp.checker, mp.cfg, mp.cfg.margin
    q_grasp, q_place = np.asarray(plan.q_grasp, dtype=float), np.asarray(plan.q_place, dtype=float)
    x_grasp, x_place = ch.palm_pose(q_grasp)[:3, 0], ch.palm_pose(q_place)[:3, 0]
    up = np.array([0.0, 0.0, 1.0])
    xy = (float(plan.object_pick[0, 3]), float(plan.object_pick[1, 3]))
    pick_table = frozenset(table_name(t.name) for t in scene.tables if t.contains(xy))  # under the sensed object
    place_touch = {table_name(scene.task.region): m + TOUCH_EXTRA}
    if not ch.valid(q_home):
        detail = f"home configuration invalid: {ch.collisions(q_home)[:3]}"
        raise _StageFailure(MotionFailure("to_pregrasp", "start_in_collision", detail, stages.elapsed()))
    approach = stages.run("approach", lambda: mp.straight(q_grasp, -cfg.pregrasp_offset * x_grasp, True,
                          ("no_ik_pregrasp", "approach_blocked"), _zone(frozenset({obs.pick}))))  # fmt: skip
    ch.detach(plan.object_place)
    retract_zone = _zone(frozenset({obs.pick}), place_touch)
    retract = stages.run("retract", lambda: mp.straight(q_place, -cfg.retract * x_place, False,
                         ("retract_blocked", "retract_blocked"), retract_zone, STRAIGHT_TILTS))  # fmt: skip
    ch.attach(q_grasp, plan.palm_in_object)
    lift = stages.run("lift", lambda: mp.straight(q_grasp, cfg.lift * up, False, ("lift_blocked", "lift_blocked"),
                      _zone(pick_table), STRAIGHT_TILTS))  # fmt: skip
    descend = stages.run("descend", lambda: mp.straight(q_place, cfg.preplace_offset * up, True,
                         ("no_ik_preplace", "descent_blocked"), _zone(touch=place_touch), STRAIGHT_TILTS))  # fmt: skip
    ch.detach()
    to_pregrasp = stages.run("to_pregrasp", lambda: mp.free(q_home, approach[0], "no_motion_to_pregrasp"))
    ch.attach(q_grasp, plan.palm_in_object)
    vertical = ch.vertical_in_palm(q_grasp)
    transfer = stages.run("transfer", lambda: mp.transfer(lift[-1], descend[0], vertical))
    ch.detach()
    return {
        "to_pregrasp": Segment("to_pregrasp", to_pregrasp),
        "approach": Segment("approach", approach, True, cfg.pregrasp_offset),
        "lift": Segment("lift", lift, True, cfg.lift),
        "transfer": Segment("transfer", transfer),
        "descend": Segment("descend", descend, True, cfg.preplace_offset),
        "retract": Segment("retract", retract, True, cfg.retract),
    }
