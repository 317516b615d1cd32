"""Motion planning of a pick and place (DESIGN §6 "Motion"): OMPL in the arm's joint space against the
*perceived* world of :class:`~jointpnp_cli.motion.checker.MotionChecker`.

This module owns the assembly: ``plan_pick_place(plan, scene, obs, q_home, cfg, seed)`` returns a
:class:`~jointpnp_cli.motion.trajectory.PickPlaceMotion` (home → pre-grasp free, straight approach, [close],
straight lift with the object attached, orientation-held transfer to the pre-place, straight descent, [open],
straight retract) or a :class:`MotionFailure` naming the stage and the reason. Every segment's first
configuration is the previous one's last. The straight segments are solved first (they are cheap and fail fast),
the OMPL queries last. ``plan_release(plan, scene, obs, q_now, palm_in_object, cfg, seed)`` re-plans the end for
an object sensed turned or slipped in the hand after the transfer (a :class:`ReleaseMotion`: a free ``adjust`` to a
new pre-place, the descent and the retract, so that it lands where the plan put it). Near its anchor a straight
segment is relaxed: the approach may touch the pick object, the lift leaves its table, the descent and the retract
may touch the placement table (to ``margin + place_touch``).

:class:`MotionPlanner` combines the queries, each in a module of its own:

* free segments and the dense re-check: :mod:`jointpnp_cli.motion.free`;
* the orientation-held transfer (:class:`UprightConstraint`, constrained planning, the free fallback with a tilt
  check): :mod:`jointpnp_cli.motion.transfer`;
* straight segments (damped least-squares IK along a line, tilted retries): :mod:`jointpnp_cli.motion.straight`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np

from jointpnp_cli.config import MotionConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.geometry import levelled, tilt_from_level
from jointpnp_cli.motion.checker import JointVector, MotionChecker, table_name
from jointpnp_cli.motion.free import MotionError, tilt
from jointpnp_cli.motion.straight import STRAIGHT_TILTS, StraightPlanner, anchor_zone, palm_ik
from jointpnp_cli.motion.trajectory import PickPlaceMotion, ReleaseMotion, Segment
from jointpnp_cli.motion.transfer import TransferPlanner, UprightConstraint
from jointpnp_cli.robot.spec import robot_spec

__all__ = [
    "MotionError",
    "MotionFailure",
    "MotionPlanner",
    "UprightConstraint",
    "plan_pick_place",
    "plan_release",
    "tilt",
]


@dataclass(frozen=True)
class MotionFailure:
    """Motion planning failed at ``stage`` (a segment name) for ``reason`` (a
    :class:`~jointpnp_cli.motion.free.MotionFailureReason`); ``detail`` is for people; ``time_s`` the motion
    planner's seconds until then, ``times`` per segment planned so far."""

    stage: str
    reason: str
    detail: str
    time_s: float = 0.0
    times: dict[str, float] = field(default_factory=dict)


class MotionPlanner(TransferPlanner, StraightPlanner):
    """Joint-space queries against one :class:`MotionChecker`: :meth:`free`, :meth:`transfer`, :meth:`straight`
    and :meth:`check_path`; every query raises :class:`MotionError` on failure."""


# ----------------------------------------------------------------------------- the pick and place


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
                    seed: int = 0, support: tuple[str, ...] = (),
                    home: JointVector | None = None) -> PickPlaceMotion | MotionFailure:  # fmt: skip
    """Motion for a :class:`~jointpnp_cli.planning.plan.PickPlacePlan` in the world perceived as ``obs``
    (:class:`~jointpnp_cli.perception.sense.Observation`) with the tables of ``scene`` (:class:`SceneSpec`), from
    ``q_home`` (n_arm,) rad. ``support``: sensed objects the placement rests on (a stack), which the descent and the
    retract may touch like the placement table. ``home``: also plan ``to_home``, from the retract's end back to
    ``home`` with the object left at its planned place (a sequence's next step starts there, and its cameras see
    past the arm). ``times``: seconds per segment, ``checker`` (building the perceived world), ``total``.

    A plan that turns the object (SE(3), a stack) has different palm tilts at grasp and at place: its transfer is
    planned free, not orientation-held."""
    mcfg = cfg.motion if isinstance(cfg, Config) else cfg
    stages = _Stages()
    needed = (plan.q_grasp, plan.q_place, plan.palm_in_object, plan.object_pick, plan.object_place)
    if any(v is None for v in needed):
        return MotionFailure("plan", "no_plan", f"the plan has no solution ({plan.status})", 0.0)
    with _checker(plan, scene, obs, cfg, stages) as checker:
        try:
            mp = MotionPlanner(checker, mcfg, seed)
            segments = _plan_segments(mp, plan, scene, obs, np.asarray(q_home), stages, support)
            if home is not None:
                checker.detach(plan.object_place)
                back = stages.run("to_home", lambda: mp.free(segments["retract"].end, np.asarray(home),
                                                             "no_motion_to_home"))  # fmt: skip
                segments["to_home"] = Segment("to_home", back)
        except _StageFailure as exc:
            return exc.failure
    stages.times["total"] = stages.elapsed()
    return PickPlaceMotion(preshape=float(plan.preshape or 0.0), times=dict(stages.times),
                           palm_in_object=np.asarray(plan.palm_in_object, dtype=float), **segments)  # fmt: skip


def plan_release(plan: Any, scene: Any, obs: Any, q_now: JointVector, palm_in_object: np.ndarray,
                 cfg: Config | MotionConfig, seed: int = 0,
                 support: tuple[str, ...] = ()) -> ReleaseMotion | MotionFailure:  # fmt: skip
    """The release for the object carried at ``palm_in_object`` (4, 4: the palm in the object frame, as sensed after
    the transfer; the plan's grasp turned or slipped in the hand), so that the object lands at the plan's
    ``object_place``: the palm there by IK from the plan's ``q_place``, the straight descent and retract from it, and
    a free ``adjust`` motion from ``q_now`` (the transfer's end) to the new pre-place, the object attached as sensed.
    Same perceived world and relaxations as :func:`plan_pick_place`.

    The landings stood level are tried first (``motion.release_level``: the plan may tilt the object by up to
    ``planning.upright_tol_deg`` plus the solver's tolerance, and an object let go tilted drops onto its face), then
    those as planned. A placement at the reach's edge may put the corrected palm out of reach (the plan's own palm
    just within it), and a corrected palm turned about the vertical may hit a neighbour with the open hand: then
    other landings of the object are tried (:func:`release_landings`, up to ``motion.release_reach`` nearer the
    base); the first with IK, descent and retract is taken (the last one's failure else); the release's ``landing``
    says which."""
    mcfg, stages = cfg.motion if isinstance(cfg, Config) else cfg, _Stages()
    with _checker(plan, scene, obs, cfg, stages) as ch:
        try:
            mp = MotionPlanner(ch, mcfg, seed)
            shift, landing, descend, retract = _release_end(mp, stages, plan, scene, obs, palm_in_object, support)
            adjust = stages.run("adjust", lambda: mp.free(np.asarray(q_now), descend[0], "no_motion_to_preplace"))
        except _StageFailure as exc:
            return exc.failure
    return ReleaseMotion(Segment("adjust", adjust), Segment("descend", descend, True, mcfg.preplace_offset),
                         Segment("retract", retract, True, mcfg.retract), dict(stages.times), shift,
                         landing, np.asarray(palm_in_object, dtype=float))  # fmt: skip


RELEASE_REACH_STEP = 0.005  # m: plan_release's landings toward the base
LEVEL_MIN_DEG = 0.05  # a landing tilted less than this is level already


def release_landings(plan: Any, palm_in_object: np.ndarray, reach: float,
                     level: bool = True) -> Iterator[tuple[float, np.ndarray]]:  # fmt: skip
    """``(shift, object pose)`` of the landings :func:`plan_release` tries, in order: the plan's ``object_place``,
    then the same turned about the vertical so that the palm keeps the plan's heading (a grasp turned in the hand
    about the vertical; the hand then clears the neighbours as planned), each moved toward the robot's base (the
    world origin) by ``RELEASE_REACH_STEP`` at a time up to ``reach`` m. With ``level``, where the plan's placement
    is tilted by more than ``LEVEL_MIN_DEG``, all of these stood level (:func:`~jointpnp_cli.geometry.levelled`)
    come first: plans at the reach's edge use the tilt to reach further, and stood level there the palm is out of
    reach until the object lands 5–15 mm nearer the base (`unreachable_target_020`, `_049`)."""
    place = np.asarray(plan.object_place, dtype=float)
    inward = -place[:3, 3] * np.array([1.0, 1.0, 0.0])
    inward /= max(float(np.linalg.norm(inward)), 1e-9)
    m = (place @ palm_in_object)[:3, :3] @ (place @ np.asarray(plan.palm_in_object))[:3, :3].T
    yaw = float(np.arctan2(m[0, 1] - m[1, 0], m[0, 0] + m[1, 1]))  # argmax over θ of trace(Rz(θ) · m)
    c, s = np.cos(yaw), np.sin(yaw)
    turned = place.copy()
    turned[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ place[:3, :3]
    planned = (place, turned) if abs(yaw) > np.radians(1.0) else (place,)
    tilted = level and tilt_from_level(place[:3, :3]) > LEVEL_MIN_DEG
    for poses in ([levelled(p) for p in planned], planned) if tilted else (planned,):
        for shift in np.arange(0.0, reach + 1e-9, RELEASE_REACH_STEP):
            for pose in poses:
                landing = pose.copy()
                landing[:3, 3] += shift * inward
                yield float(shift), landing


def _release_end(mp: MotionPlanner, stages: _Stages, plan: Any, scene: Any, obs: Any, palm_in_object: np.ndarray,
                 support: tuple[str, ...]) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """``(shift, landing, descend, retract)`` of :func:`plan_release`'s first landing that works (the last failure
    else)."""
    ch, q_seed = mp.checker, np.asarray(plan.q_place, dtype=float)
    touch = _place_touch(scene, support, mp.cfg)
    failure: _StageFailure | None = None
    for shift, landing in release_landings(plan, palm_in_object, mp.cfg.release_reach, mp.cfg.release_level):
        try:
            q_place = stages.run("descend", partial(_ik, ch, q_seed, landing @ palm_in_object))
            ch.detach(landing)
            retract = _retract(mp, stages, q_place, obs.pick, touch)
            ch.attach(q_place, palm_in_object)
            return shift, landing, _descend(mp, stages, q_place, touch), retract
        except _StageFailure as exc:
            failure = exc
    assert failure is not None
    raise failure


@contextmanager
def _checker(plan: Any, scene: Any, obs: Any, cfg: Config | MotionConfig, stages: _Stages) -> Iterator[MotionChecker]:
    """The perceived world of ``obs`` with the tables of ``scene`` (its build time in ``stages.times``)."""
    mcfg = cfg.motion if isinstance(cfg, Config) else cfg
    robot = robot_spec(cfg.robot) if isinstance(cfg, Config) else None  # None: the default robot
    t = time.perf_counter()
    objects = {name: cloud.points for name, cloud in obs.objects.items()}
    with MotionChecker.from_observation(scene.tables, objects, obs.pick, plan.object_pick, float(plan.preshape or 0.0),
                                        mcfg.margin, robot) as checker:  # fmt: skip
        stages.times["checker"] = time.perf_counter() - t
        yield checker


def _ik(ch: MotionChecker, seed: np.ndarray, palm: np.ndarray) -> np.ndarray:
    q = palm_ik(ch, seed, palm[:3, 3], palm[:3, :3])
    if q is None:
        raise MotionError("no_ik_preplace", "no IK for the palm at the place with the object as sensed in the hand")
    return q


def _place_touch(scene: Any, support: tuple[str, ...], cfg: MotionConfig) -> dict[str, float]:
    """Near the place pose, the placement table (and a stack's support) may be penetrated by this (m)."""
    touch = cfg.margin + cfg.place_touch
    return {table_name(scene.task.region): touch} | {n: touch for n in support}


def _retract(mp: MotionPlanner, stages: _Stages, q_place: np.ndarray, pick: str, touch: dict[str, float]) -> np.ndarray:
    """The straight retract back along palm −x from ``q_place`` (the hand open, the object left at its place)."""
    x_place = mp.checker.palm_pose(q_place)[:3, 0]
    zone = anchor_zone(frozenset({pick}), touch)
    return stages.run("retract", lambda: mp.straight(q_place, -mp.cfg.retract * x_place, False,
                      ("retract_blocked", "retract_blocked"), zone, STRAIGHT_TILTS))  # fmt: skip


def _descend(mp: MotionPlanner, stages: _Stages, q_place: np.ndarray, touch: dict[str, float]) -> np.ndarray:
    """The straight descent onto ``q_place`` from ``preplace_offset`` above (the object attached)."""
    up = np.array([0.0, 0.0, 1.0])
    return stages.run("descend", lambda: mp.straight(q_place, mp.cfg.preplace_offset * up, True,
                      ("no_ik_preplace", "descent_blocked"), anchor_zone(touch=touch), STRAIGHT_TILTS))  # fmt: skip


def _plan_segments(mp: MotionPlanner, plan: Any, scene: Any, obs: Any, q_home: np.ndarray,
                   stages: _Stages, support: tuple[str, ...] = ()) -> dict[str, Segment]:  # fmt: skip
    """The six segments, cheapest first; raises :class:`_StageFailure`."""
    ch, cfg = mp.checker, mp.cfg
    q_grasp, q_place = np.asarray(plan.q_grasp, dtype=float), np.asarray(plan.q_place, dtype=float)
    x_grasp = ch.palm_pose(q_grasp)[:3, 0]
    up = np.array([0.0, 0.0, 1.0])
    xy = (float(plan.object_pick[0, 3]), float(plan.object_pick[1, 3]))
    pick_table = frozenset(table_name(t.name) for t in scene.tables if t.contains(xy))  # under the sensed object
    touch = _place_touch(scene, support, cfg)
    if not ch.valid(q_home):
        detail = f"home configuration invalid: {ch.collisions(q_home)[:3]}"
        raise _StageFailure(MotionFailure("to_pregrasp", "start_in_collision", detail, stages.elapsed()))
    approach = stages.run("approach", lambda: mp.straight(q_grasp, -cfg.pregrasp_offset * x_grasp, True,
                          ("no_ik_pregrasp", "approach_blocked"), anchor_zone(frozenset({obs.pick}))))  # fmt: skip
    ch.detach(plan.object_place)
    retract = _retract(mp, stages, q_place, obs.pick, touch)
    ch.attach(q_grasp, plan.palm_in_object)
    lift = stages.run("lift", lambda: mp.straight(q_grasp, cfg.lift * up, False, ("lift_blocked", "lift_blocked"),
                      anchor_zone(pick_table), STRAIGHT_TILTS))  # fmt: skip
    descend = _descend(mp, stages, q_place, touch)
    ch.detach()
    to_pregrasp = stages.run("to_pregrasp", lambda: mp.free(q_home, approach[0], "no_motion_to_pregrasp"))
    ch.attach(q_grasp, plan.palm_in_object)
    vertical = ch.vertical_in_palm(q_grasp)
    if tilt(ch, descend[0], vertical) > cfg.orientation_tol:  # the plan turns the object (SE(3)): free transfer
        transfer = stages.run("transfer", lambda: mp.free(lift[-1], descend[0], "no_motion_to_preplace"))
    else:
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
