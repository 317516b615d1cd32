"""Schemas of motion planning (OMPL), physical execution, outcome judgement and the trial pipeline."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class MotionConfig:
    """OMPL joint-space planning against the *perceived* world (DESIGN §6 "Motion")."""

    planner: str = "RRTConnect"
    max_checks: int = 60000  # validity checks per free-space search (≈ 5 s; a hopeless query fails after them)
    constrained_max_checks: int = 15000  # per orientation-held transfer search (≈ 5 s; a hopeless transfer costs ≈ 3×)
    simplify_checks: int = 3000  # validity checks of path simplification
    quick_checks: int = 3000  # first pass over a plan's candidates: every search's budget (see trial/stages.py; 0: off)
    time_limit: float = 120.0  # s: backstop per search against a hanging check (results never depend on the clock)
    check_resolution: float = 0.002  # OMPL validity-checking resolution (fraction of the space extent, 13.99 rad)
    recheck_step: float = 0.01  # m: dense re-check, no robot point moves more than this between checks
    margin: float = 0.005  # m: obstacles are inflated by this in the checker
    orientation_tol: float = 0.2  # rad: transfer keeps the palm tilt (about horizontal axes) within this
    constrained: bool = True  # transfer with OMPL's projected constrained planning (else free, re-checked)
    constrained_planner: str = "BKPIECE1"  # OMPL planner on the manifold (RRTConnect: 0.3-5 s where it takes 0.2-0.9)
    constrained_delta: float = 0.1  # rad: step along the manifold of OMPL's projected state space (0.05: 1.5× slower)
    search_clearance: float = 0.01  # m: OMPL searches see the obstacles grown by this (unless an end is then invalid)
    pregrasp_offset: float = 0.10  # m back along palm +x from the grasp
    lift: float = 0.12  # m straight up after closing
    preplace_offset: float = 0.10  # m above the place pose
    retract: float = 0.10  # m back along palm −x after release
    straight_step: float = 0.005  # m between the IK waypoints of a straight segment
    place_touch: float = 0.005  # m: near the place pose its table may be penetrated by ``margin`` plus this
    release_reach: float = 0.05  # m: a re-planned release (motion.pick_place.plan_release) may land the object up to
    # this nearer the robot's base where the corrected palm is out of reach (placements at the reach's edge)
    # the in-hand check also re-plans a release that would land the object tilted more than
    # pipeline.in_hand_tilt_tol_deg from level, and a re-planned release tries its landings stood level first (plans
    # tilt ≤ 3°); off: in the default run at 5753507 (docs/benchmark/release/5753507/) it gave joint 4 more quiet
    # releases of 93 on unreachable_target and lost 3 placements (the fingers opening into a neighbour, 2 of them)
    release_level: bool = False
    seed: int = 0  # OMPL's RNG seed is seed + the trial seed


@dataclass
class ExecutionConfig:
    """Joint position control along the planned paths at the physics rate; the hand by :mod:`sim.hand`."""

    joint_speed: float = 0.6  # rad/s peak of the fastest joint (the paper: MoveIt velocity scaling 0.2, ≈ 0.3 rad/s);
    # at 0.8 a fingertip top grasp of a tall 0.5 kg box swung 19° in the hand during the transfer and fell over; 0.6
    # against 0.4 on 30 unreachable_target scenes: placed 27/26/19 against 27/24/19 (joint, sequential, sampling),
    # 4.5 s less simulated per trial (docs/benchmark/speed/joint_speed_0.6); the grasp labels' transport turns at up
    # to 0.75 rad/s (grasp.data.transport_yaw)
    free_joint_speed: float = 0.8  # rad/s: joint_speed for the free segments with the hand empty (to_pregrasp,
    # to_home): nothing swings in it, and the arm tracks within 3 mrad; half of a quickstart's to_pregrasp time
    straight_speed: float = 0.05  # m/s along straight segments (approach, lift, descent, retract)
    arm_force_scale: float = 1.0  # × the URDF torque limits as motor forces
    position_gain: float = 0.3
    velocity_gain: float = 1.0
    touchdown: float = 0.03  # m: after the descent, keep descending until the object touches its support, at most this
    touchdown_speed: float = 0.02  # m/s
    touchdown_load: float = 0.0  # × the object's weight its support carries before the squeeze is relaxed (0: touching)
    level_rate_deg_s: float = 6.0  # °/s: at touchdown turn an object resting on an edge or a corner flat about it,
    # still held (execution/level.py; 0: not). Without turning back a turn that does not bring it flat (520b38b,
    # docs/benchmark/release/520b38b/): quiet releases joint 57 → 67/93 and 53 → 63/95, but placed 90 → 89 and
    # 92 → 89 and lost to the release 5 → 8 of 200 (turns the wrong way for touchdowns tilted 13–26°)
    close_s: float = 1.2  # s to close the fingers
    relax_ramp_s: float = 0.0  # s over which the squeeze is let go (geometrically; 0: in one step) …
    relax_s: float = 0.3  # … then s with the fingers held lightly before opening
    open_s: float = 1.2  # s to open them
    settle_s: float = 1.0  # s after release before the placement is judged
    hold_s: float = 0.3  # s still after the lift
    check_every: int = 12  # physics steps between checks for a lost object and of object speeds (20 Hz at 240 Hz)
    lost_slip: float = 0.03  # m the object must move in the palm frame (with no hand contact) to count as lost
    blocked_tol: float = 0.05  # rad: the arm ending a segment farther than this from its end is blocked
    explosion_speed: float = 5.0  # m/s: an object faster than this was thrown by the solver (grasp-physics.md §1.4)


@dataclass
class OutcomeConfig:
    """Success criteria (DESIGN §6 "Outcome")."""

    lift_min: float = 0.05  # m: grasp success needs the object raised at least this
    tilt_max_deg: float = 20.0  # upright: object z within this of world z
    knocked_tilt_deg: float = 20.0  # another object tilted more than this is knocked over …
    knocked_shift: float = 0.05  # … or moved more than this (m)
    region_margin: float = 0.0  # m the placed object's centre may lie outside the region
    height_tol: float = 0.02  # m: resting = bottom within this of the placement surface


@dataclass
class PipelineConfig:
    """One trial: plan → motion → execution → outcome."""

    motion_retries: int = 3  # feasible plans tried (best first) when motion planning fails for one
    # after the transfer, sense the carried object (trial/in_hand.py) and re-plan the release when it would land more
    # than in_hand_tol_deg or in_hand_tol_m off the plan's placement …
    in_hand_check: bool = True
    in_hand_tol_deg: float = 3.0
    in_hand_tol_m: float = 0.005
    # … or, with motion.release_level, tilt it more than this from level (a placement planned tilted within
    # planning.upright_tol_deg drops onto its face when let go)
    in_hand_tilt_tol_deg: float = 0.5
    in_hand_replace: bool = True  # a release that cannot land the object as planned: plan the placement again
    in_hand_checks: int = 2  # at most: the first after the transfer, each next at the pre-place a re-plan moved to
    pictures: str = "all"  # all | final | none: a trial's PNGs (scene, grasp, place, final; each ≈ 0.2 s to render)
    video: str = "none"  # none | failures | all: a trial writes execution.mp4 (failures: only when not placed)
    # frames per simulated second, px (the render camera of sim.render, at this size): a frame costs 0.078 s at
    # 480 × 360 and 0.038 s at 320 × 240, so a benchmark's failure videos at 10 fps and 480 × 360 were a quarter of
    # its wall time (issue 16); 5 fps and 320 × 240 cost a quarter of that
    video_fps: float = 5.0
    video_width: int = 320
    video_height: int = 240
