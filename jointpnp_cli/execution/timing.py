"""Time parametrisation of a planned segment for execution (DESIGN §6 "Execution").

This module owns how a :class:`~jointpnp_cli.motion.trajectory.Segment` (its waypoints ``q`` (N, dof) rad, joined by
straight lines in joint space) becomes joint targets per physics step: one min-jerk profile over the whole
segment. A free segment is parametrised by the largest joint change between waypoints, so its peak speed
(fastest joint) is ``execution.joint_speed``; a straight one by waypoint index (its IK waypoints are equally
spaced along the palm's line) and lasts ``length_m / straight_speed`` (the mean palm speed). Either is slowed where
a joint would pass its URDF velocity limit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from jointpnp_cli.config.schema.motion import ExecutionConfig
from jointpnp_cli.motion.trajectory import Segment
from jointpnp_cli.sim.hand import min_jerk

MIN_SEGMENT_S = 0.05  # s: the shortest segment duration (a single-waypoint segment takes no time)
MIN_JERK_PEAK = 1.875  # peak speed of a min-jerk profile / its mean speed


def segment_duration(seg: Segment, ex: ExecutionConfig, joint_speed: float | None = None) -> float:
    """Seconds to execute ``seg`` before the velocity-limit check (see the module docstring); 0 for one waypoint.
    ``joint_speed`` (rad/s) replaces ``ex.joint_speed`` for a free segment (e.g. the empty hand's)."""
    if len(seg.q) < 2:
        return 0.0
    if seg.straight and seg.length_m is not None:
        return max(seg.length_m / ex.straight_speed, MIN_SEGMENT_S)
    joint_len = float(np.abs(np.diff(seg.q, axis=0)).max(axis=1).sum())  # rad, the fastest joint's travel
    return max(MIN_JERK_PEAK * joint_len / (joint_speed or ex.joint_speed), MIN_SEGMENT_S)


def _path_parameter(seg: Segment) -> np.ndarray:
    """Normalised path parameter (N,) ∈ [0, 1] of the waypoints: index for straight segments, cumulative largest
    joint change for free ones."""
    steps = np.abs(np.diff(seg.q, axis=0)).max(axis=1)
    if seg.straight:
        steps = np.ones_like(steps)
    u = np.concatenate([[0.0], np.cumsum(steps)])
    return u / u[-1] if u[-1] > 0 else np.linspace(0.0, 1.0, len(u))


def sample_segment(
    seg: Segment, ex: ExecutionConfig, dt: float, velocity_limits: Sequence[float], joint_speed: float | None = None
) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Joint targets ``(n, dof)`` rad and velocities ``(n, dof)`` rad/s, one per physics step of ``dt`` s, of
    ``seg`` (the last target is the segment's end), within the arm's ``velocity_limits`` (rad/s). Empty arrays for
    a one-waypoint segment. ``joint_speed``: as in :func:`segment_duration`."""
    duration, dof = segment_duration(seg, ex, joint_speed), seg.q.shape[1]
    if duration == 0.0:
        return np.zeros((0, dof)), np.zeros((0, dof))
    u = _path_parameter(seg)
    keep = np.concatenate([[True], np.diff(u) > 1e-12])  # drop repeated waypoints (np.interp needs growth)
    u, q = u[keep], seg.q[keep]
    limits = np.asarray(velocity_limits)
    for _ in range(3):
        n = max(1, math.ceil(duration / dt))
        s = min_jerk(np.arange(1, n + 1) / n)
        targets = np.stack([np.interp(s, u, q[:, j]) for j in range(dof)], axis=1)
        velocities = np.gradient(np.vstack([seg.q[:1], targets]), dt, axis=0)[1:]
        velocities[-1] = 0.0
        ratio = float((np.abs(velocities).max(axis=0) / limits).max())
        if ratio <= 1.0:
            break
        duration *= ratio * 1.05
    return targets, velocities
