"""Straight Cartesian segments of a pick and place (DESIGN §6 "Motion"): the approach, the lift, the descent and
the retract, the palm along a line with its orientation held.

This module owns the damped least-squares palm IK (:func:`palm_ik`), the line following of
:class:`StraightPlanner` and the relaxations near a segment's anchor (:func:`anchor_zone`):

* Damped least-squares IK at ``straight_step`` waypoints, each seeded from the previous one (computed outward from
  the grasp / place configuration, so the segment ends exactly there); a step whose joint-space interpolation
  takes the palm more than ``LINE_TOL`` off the line (a jump) is halved, up to ``LINE_REFINE`` times, before it
  counts as a failure.
* Lines that leave the reach (a placement at its edge) are tried turned toward the base (``STRAIGHT_TILTS``).
* Then a dense re-check with relaxations near the anchor (``ANCHOR_ZONE``): the approach may touch the pick
  object, the lift leaves its table, the descent and the retract may touch the placement table.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from jointpnp_cli.motion.checker import STRICT, Allowance, JointVector, MotionChecker
from jointpnp_cli.motion.free import FreePlanner, MotionError

LINE_TOL, TURN_TOL = 0.002, 0.01  # m, rad: a straight segment's palm stays this close to its line and orientation
LINE_SAMPLE = 0.02  # rad of joint motion between the checks of that along the interpolation of two waypoints
LINE_REFINE = 4  # times a straight segment's step may be halved where the palm would leave the line
STRAIGHT_TILTS = tuple(math.radians(d) for d in (0, 10, 20, 30))  # lift, descent, retract: lines tried (rad)
ANCHOR_ZONE = 0.03  # m from a straight segment's anchor (grasp / place) where its relaxation applies
IK_ITERS, IK_DAMPING, IK_POS_TOL, IK_ROT_TOL = 30, 0.01, 1e-4, 1e-3  # palm_ik: iterations, damping, tolerances
IK_NUDGE = 0.04  # rad: palm_ik's restarts from a stalled (singular) seed
# restart directions over the arm's joints (each pattern repeated to the arm's number of joints)
_NUDGES = ((0, 1, 0, 1, 0, 1, 0), (0, -1, 0, -1, 0, -1, 0), (1,), (-1, 1, -1, -1, 1, -1, 1))


# ----------------------------------------------------------------------------- palm IK


def palm_ik(checker: MotionChecker, q: JointVector, pos: np.ndarray, rot: np.ndarray) -> np.ndarray | None:
    """Damped least-squares palm IK from ``q`` (n_arm,) to position ``pos`` (3,) m and orientation ``rot`` (3, 3),
    world, within the joint limits; None unless within 0.1 mm and 1 mrad. Meant for small moves (a straight
    segment's next waypoint), so the solution stays on ``q``'s branch; where the iterations stall (a stretched,
    singular arm) they restart from ``q`` nudged by ``IK_NUDGE`` rad (fixed directions)."""
    start = np.asarray(q, dtype=float)
    for nudge in (np.zeros(len(start)), *(IK_NUDGE * np.resize(d, len(start)) for d in _NUDGES)):
        x = _dls(checker, np.clip(start + nudge, checker.lower, checker.upper), pos, rot)
        if x is not None:
            return x
    return None


def _dls(checker: MotionChecker, x: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> np.ndarray | None:
    for _ in range(IK_ITERS):
        pose = checker.palm_pose(x)
        d = rot @ pose[:3, :3].T
        err = np.r_[pos - pose[:3, 3], 0.5 * np.array([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]])]
        if np.linalg.norm(err[:3]) < IK_POS_TOL and np.linalg.norm(err[3:]) < IK_ROT_TOL:
            return x
        jac = checker.palm_jacobian(x)
        step = jac.T @ np.linalg.solve(jac @ jac.T + IK_DAMPING**2 * np.eye(6), err)
        x = np.clip(x + step, checker.lower, checker.upper)
    return None


# ----------------------------------------------------------------------------- lines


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


def anchor_zone(names: frozenset[str] = frozenset(),
                touch: dict[str, float] | None = None) -> Callable[[float], Allowance]:  # fmt: skip
    """Relaxation within ``ANCHOR_ZONE`` of the anchor (ignore ``names``, allow ``touch`` depths), strict beyond."""
    near = Allowance(names, touch or {})
    return lambda d: near if d <= ANCHOR_ZONE + 1e-9 else STRICT


# ----------------------------------------------------------------------------- the planner


class StraightPlanner(FreePlanner):
    """The straight-segment query of :class:`~jointpnp_cli.motion.pick_place.MotionPlanner` (module docstring)."""

    def straight(self, q_anchor: np.ndarray, offset: np.ndarray, toward_anchor: bool, reasons: tuple[str, str],
                 allow: Callable[[float], Allowance], tilts: Sequence[float] = (0.0,)) -> np.ndarray:  # fmt: skip
        """The palm from its pose at ``q_anchor`` along ``offset`` (3,) m, world, orientation held: waypoints
        (N, n_arm) ending at ``q_anchor`` if ``toward_anchor`` else starting there. ``allow`` maps the palm's distance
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
        nxt = palm_ik(self.checker, q, target, line.rot)
        if nxt is None:
            raise MotionError(reason, f"IK failed {s1 * line.length:.3f} m from the anchor")
        if line.followed(self.checker, q, nxt):
            return [(nxt, s1)]
        if depth == 0:
            raise MotionError(reason, f"joint jump near {s1 * line.length:.3f} m from the anchor (palm off the line)")
        mid = 0.5 * (s0 + s1)
        first = self._reach(line, q, s0, mid, depth - 1, reason)
        return first + self._reach(line, first[-1][0], mid, s1, depth - 1, reason)
