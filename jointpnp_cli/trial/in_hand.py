"""The check of the carried object before the descent: sense it in the hand, and re-plan the release when it
would land off the plan's placement.

A grasp can turn or slip in the hand during the lift and the transfer (the speed run at 3a39fc4: in-hand turn
median 14°, up to 65°); a placement planned for the grasp as closed then lands tilted or shifted, and an object
released tilted falls over or is let go loudly. After the transfer, :func:`in_hand_adjuster`'s callback:

1. senses the object with every scene camera, the robot left where it is (:func:`~jointpnp_cli.perception.sense.
   sense_held`: the fingers hide part of it);
2. registers the pick-time cloud to it (:func:`~jointpnp_cli.mapping.tracking.register`) by ICP from the guess
   that the object moved with the palm since the close (the palm's poses come from the arm's joints, never from the
   simulator's object); of the object frames equivalent under the half turns of its box, the one nearest the guess
   is its pose now (a box turned by a half turn fits its cloud as well); that gives the palm's pose in it;
3. computes where the planned release would put it (the plan's palm at place with the sensed grasp) and, when that
   is more than ``pipeline.in_hand_tol_deg`` or ``in_hand_tol_m`` from the plan's ``object_place`` (or, with
   ``motion.release_level``, tilted more than ``in_hand_tilt_tol_deg`` from level), plans a release that puts it
   there (with ``motion.release_level``: stood level where it can)
   (:func:`~jointpnp_cli.motion.pick_place.plan_release`); where none of that release's landings can be reached or
   released and the landing is off by more than the turn or shift (``pipeline.in_hand_replace``; not on a stack),
   the placement is planned again for the grasp as sensed (:func:`~jointpnp_cli.planning.plan.replan_place`: the
   placement problem alone, on the scene sensed at the pick) and the release planned to it.

Anything short of a registered pose and a full re-planned release keeps the motion's own release. After a re-planned
release's ``adjust`` move the check runs again at the new pre-place (up to ``pipeline.in_hand_checks`` in all): the
object may have turned further on the way. What happened is an :class:`InHandCheck` per check (``outcome.json``'s
``in_hand_checks``).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import Adjust
from jointpnp_cli.geometry import Pose, invert_transform, tilt_from_level
from jointpnp_cli.mapping.tracking import register
from jointpnp_cli.motion.pick_place import MotionFailure, plan_release
from jointpnp_cli.motion.trajectory import ReleaseMotion
from jointpnp_cli.perception.sense import Observation, sense_held
from jointpnp_cli.planning.plan import replan_place
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.result import PickPlacePlan
from jointpnp_cli.sim.world import World


@dataclass(frozen=True)
class InHandCheck:
    """What a check before the descent found and did. ``n_points``: the object's points seen in the hand;
    ``fitness``: of the registration; ``landing_deg``/``landing_m``: how far the release about to run (the plan's,
    or the last re-planned one) would put the object from where it was planned to (turn, shift of its centre) with
    the grasp as sensed; ``adjusted``: the release was re-planned; else ``reason`` why not (``within_tolerance``,
    ``not_registered`` or the motion failure's reason); ``time_s``: sensing, registration and re-planning;
    ``shift_m``: how much nearer the robot's base than planned the re-planned release lands it (a placement at the
    reach's edge, see :func:`plan_release`); ``landing_tilt_deg``: how far from level
    (:func:`~jointpnp_cli.geometry.tilt_from_level`) it would land; ``replaced_place``: where the plan's placement
    had no release for the grasp as sensed, the object pose (4 × 4, row-major) of the placement planned again for
    it (:func:`~jointpnp_cli.planning.plan.replan_place`) that this release lands it at."""

    n_points: int
    fitness: float
    landing_deg: float
    landing_m: float
    adjusted: bool
    reason: str
    time_s: float
    shift_m: float = 0.0
    landing_tilt_deg: float = math.nan
    replaced_place: tuple[float, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in asdict(self).items()}


def landing_error(palm_in_object_planned: np.ndarray, palm_in_object_now: np.ndarray) -> tuple[float, float]:
    """``(deg, m)``: the turn and centre shift of where the planned release puts an object grasped at
    ``palm_in_object_now`` (4, 4) instead of the planned grasp: E = A_planned · A_now⁻¹ in the object frame."""
    err = palm_in_object_planned @ invert_transform(palm_in_object_now)
    cos = (np.trace(err[:3, :3]) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))), float(np.linalg.norm(err[:3, 3]))


def landing_tilt(landing: np.ndarray, palm_in_object_planned: np.ndarray, palm_in_object_now: np.ndarray) -> float:
    """Degrees from level (:func:`~jointpnp_cli.geometry.tilt_from_level`) at which a release planned to land the
    object at ``landing`` (4, 4, world) puts it when it is grasped at ``palm_in_object_now`` instead of as planned:
    at ``landing`` · E."""
    return tilt_from_level((landing @ palm_in_object_planned @ invert_transform(palm_in_object_now))[:3, :3])


HALF_TURNS = tuple(np.diag(d) for d in ((1, 1, 1, 1), (1, -1, -1, 1), (-1, 1, -1, 1), (-1, -1, 1, 1)))


def nearest_equivalent(pose: np.ndarray, guess: np.ndarray) -> np.ndarray:
    """Of ``pose`` (4, 4) and its box's half turns about its own axes, the one whose rotation is nearest ``guess``'s."""
    options = [pose @ h for h in HALF_TURNS]
    return min(options, key=lambda p: -np.trace(guess[:3, :3].T @ p[:3, :3]))


def in_hand_adjuster(world: World, obs: Observation, plan: PickPlacePlan, request: PlanRequest, cfg: Config,
                     seed: int, stack: tuple[str, ...], log: list[InHandCheck]) -> Adjust:  # fmt: skip
    """The execution's ``adjust`` callback for ``plan`` (see the module docstring); appends each check to ``log``.
    It checks at most ``pipeline.in_hand_checks`` times: after a re-planned release's move to its pre-place the
    object is sensed again (it may have turned further on the way) against the grasp that release was planned for."""
    pipe = cfg.pipeline
    assert plan.object_pick is not None and plan.palm_in_object is not None and plan.object_place is not None
    expected = [np.asarray(plan.palm_in_object)]  # the grasp the release about to run was planned for
    current = [plan]  # the plan it lands the object for (a placement planned again for the grasp as sensed)
    landings = [np.asarray(plan.object_place)]  # where it lands the object (the plan's placement, or stood level)
    n_checks = len(log)

    def release_for(palm_in_object: np.ndarray, q_now: np.ndarray,
                    off: bool) -> tuple[ReleaseMotion | MotionFailure, bool]:  # fmt: skip
        """The release for the grasp as sensed (to the current plan's placement, else, where the landing is ``off``
        by more than the turn or shift tolerated, to one planned again for it); True where the placement was
        planned again."""
        release = plan_release(current[-1], request, obs, q_now, palm_in_object, cfg, seed, stack)
        if isinstance(release, ReleaseMotion) or not (off and pipe.in_hand_replace) or request.task.cost == "stack":
            return release, False
        moved = replan_place(request, obs, plan, palm_in_object, cfg, seed)
        if not moved.feasible:
            return release, False
        again = plan_release(moved, request, obs, q_now, palm_in_object, cfg, seed, stack)
        if isinstance(again, ReleaseMotion):
            current.append(moved)
            return again, True
        return release, False

    def adjust(q_now: np.ndarray, palm_close: Pose, palm_now: Pose) -> ReleaseMotion | None:
        if len(log) - n_checks >= pipe.in_hand_checks:
            return None
        start = time.perf_counter()

        def done(fitness: float, n: int, error: tuple[float, float, float], reason: str, shift: float = 0.0,
                 replaced: bool = False) -> None:  # fmt: skip
            turn, off, tilt = error
            placed = tuple(np.asarray(current[-1].object_place).ravel().tolist()) if replaced else ()
            log.append(InHandCheck(n, fitness, turn, off, not reason, reason, time.perf_counter() - start, shift,
                                   tilt, placed))  # fmt: skip

        fresh = sense_held(world, cfg, np.random.default_rng(seed + len(log) - n_checks), obs.pick)
        guess = palm_now.matrix() @ invert_transform(palm_close.matrix())
        moved, reg = register(obs.Z_O, guess, fresh)
        if not reg.registered:
            done(reg.fitness, len(fresh), (math.nan, math.nan, math.nan), "not_registered")
            return None
        object_now = nearest_equivalent(moved @ np.asarray(plan.object_pick), guess @ np.asarray(plan.object_pick))
        palm_in_object = invert_transform(object_now) @ palm_now.matrix()
        error = (*landing_error(expected[-1], palm_in_object), landing_tilt(landings[-1], expected[-1], palm_in_object))
        off = error[0] > pipe.in_hand_tol_deg or error[1] > pipe.in_hand_tol_m
        if not off and (error[2] <= pipe.in_hand_tilt_tol_deg or not cfg.motion.release_level):
            done(reg.fitness, len(fresh), error, "within_tolerance")
            return None
        release, replaced = release_for(palm_in_object, q_now, off)
        if not isinstance(release, ReleaseMotion):
            done(reg.fitness, len(fresh), error, release.reason)
            return None
        done(reg.fitness, len(fresh), error, "", release.shift, replaced)
        expected.append(palm_in_object)
        landings.append(np.asarray(current[-1].object_place) if release.landing is None else release.landing)
        return release

    return adjust
