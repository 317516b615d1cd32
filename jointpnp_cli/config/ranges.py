"""The range of every numeric config field (or why it has none), checked by :func:`jointpnp_cli.config.check.check`.

:data:`RANGES` holds the scalars, :data:`LISTS` the lists of numbers and :data:`UNBOUNDED` the fields that may take
any finite value, each with its reason. A test walks the schema and fails for a numeric field in none of them.
Relations between fields (near < far, min ≤ max, …) are checked in :mod:`jointpnp_cli.config.check`.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

SEED_MAX = 2**31 - 1  # seeds go to numpy's SeedSequence (≥ 0) and OMPL (a 32-bit seed)


@dataclass(frozen=True)
class Range:
    """``lo ≤ x ≤ hi`` (``<`` where open; None: no bound), finite; ``whole``: an integer field."""

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    unit: str = ""
    whole: bool = False

    def holds(self, x: float) -> bool:
        if not math.isfinite(x):
            return False
        low = self.lo is None or (x > self.lo if self.lo_open else x >= self.lo)
        high = self.hi is None or (x < self.hi if self.hi_open else x <= self.hi)
        return low and high

    def text(self) -> str:
        kind = "a whole number" if self.whole else "a number"
        unit = f" ({self.unit})" if self.unit else ""
        if self.lo is not None and self.hi is not None:
            left, right = "(" if self.lo_open else "[", ")" if self.hi_open else "]"
            return f"{kind} in {left}{_num(self.lo)}, {_num(self.hi)}{right}{unit}"
        if self.lo is not None:
            return f"{kind} {'>' if self.lo_open else '≥'} {_num(self.lo)}{unit}"
        if self.hi is not None:
            return f"{kind} {'<' if self.hi_open else '≤'} {_num(self.hi)}{unit}"
        return f"a finite number{unit}"


@dataclass(frozen=True)
class ListRange:
    """A list of numbers: ``length`` of them (None: any, at least ``min_len``), each in ``each``; ``ordered``:
    non-decreasing (a ``[low, high]`` interval)."""

    each: Range
    length: int | None = None
    min_len: int = 0
    ordered: bool = False

    def text(self) -> str:
        count = f"{self.length}" if self.length is not None else f"at least {self.min_len}"
        order = ", low ≤ high" if self.ordered else ""
        return f"a list of {count}: each {self.each.text()}{order}"

    def holds(self, values: list[float]) -> bool:
        if self.length is not None and len(values) != self.length:
            return False
        if len(values) < self.min_len or not all(self.each.holds(float(v)) for v in values):
            return False
        return not self.ordered or all(a <= b for a, b in itertools.pairwise(values))


def _num(x: float) -> str:
    return f"{x:g}"


def _pos(unit: str = "") -> Range:
    return Range(0.0, lo_open=True, unit=unit)


def _nonneg(unit: str = "") -> Range:
    return Range(0.0, unit=unit)


COUNT = Range(1, whole=True)
COUNT0 = Range(0, whole=True)
SEED = Range(0, SEED_MAX, whole=True)
PROB = Range(0.0, 1.0)
M, S, RAD, DEG = "m", "s", "rad", "degrees"
ANGLE = Range(0.0, 180.0, lo_open=True, unit=DEG)

RANGES: dict[str, Range] = {
    "seed": SEED,
    # sim
    "sim.camera.width": COUNT, "sim.camera.height": COUNT,
    "sim.camera.fov_deg": Range(1.0, 179.0, True, True, DEG),
    "sim.camera.near": _pos(M), "sim.camera.far": _pos(M), "sim.camera.depth_noise_std": _nonneg(M),
    "sim.camera.per_table": COUNT, "sim.camera.distance": _pos(M), "sim.camera.height_above": _pos(M),
    "sim.camera.arc_deg": Range(0.0, 360.0, unit=DEG),
    "sim.render.width": COUNT, "sim.render.height": COUNT,
    "sim.render.fov_deg": Range(1.0, 179.0, True, True, DEG), "sim.render.point_size": _pos("pixels"),
    "sim.physics.time_step": Range(0.0, 0.05, lo_open=True, unit=S), "sim.physics.solver_iterations": COUNT,
    "sim.physics.free_solver_iterations": COUNT,
    "sim.physics.object_friction": _nonneg(), "sim.physics.hand_friction": _nonneg(),
    "sim.physics.spinning_friction": _nonneg(M), "sim.physics.contact_stiffness": _pos("N/m"),
    "sim.physics.contact_damping": _nonneg("N·s/m"), "sim.physics.table_friction": _nonneg(),
    "sim.physics.settle_s": _nonneg(S), "sim.physics.rest_speed": _pos("m/s"),
    # perception, sdf
    "perception.voxel_dim": Range(4, whole=True), "perception.voxel_fill": COUNT,
    "perception.downsample": _nonneg(M), "perception.min_points": COUNT,
    "perception.outlier_std_ratio": _nonneg(),
    "sdf.resolution": _pos(M), "sdf.truncation": _pos(M), "sdf.padding": _nonneg(M),
    "sdf.close_voxels": COUNT0,
    # scenes
    "scenes.seed": SEED, "scenes.benchmark_scenes": COUNT,
    "scenes.unreachable_target.n_scenes": COUNT, "scenes.clutter_pack.n_scenes": COUNT,
    "scenes.inline.n_scenes": COUNT, "scenes.inline.n_objects": COUNT,
    "scenes.stack.n_scenes": COUNT, "scenes.stack.n_objects": COUNT,
    # grasp model and training
    "grasp.model.feature_dim": COUNT, "grasp.model.object_hidden": COUNT, "grasp.model.grasp_hidden": COUNT,
    "grasp.model.head_hidden": COUNT, "grasp.model.prior_hidden": COUNT, "grasp.model.components": COUNT,
    "grasp.model.dropout": Range(0.0, 1.0, hi_open=True), "grasp.model.w_prior": _nonneg(),
    "grasp.train.seed": SEED, "grasp.train.threads": COUNT0, "grasp.train.epochs": COUNT,
    "grasp.train.lr": _pos(), "grasp.train.weight_decay": _nonneg(), "grasp.train.views_per_batch": COUNT,
    "grasp.train.prior_epochs": COUNT, "grasp.train.prior_lr": _pos(), "grasp.train.prior_batch": COUNT,
    "grasp.train.check_views": COUNT0, "grasp.train.check_samples": COUNT, "grasp.train.check_maxiter": COUNT,
    "grasp.train.quick.feature_dim": COUNT, "grasp.train.quick.hidden": COUNT, "grasp.train.quick.epochs": COUNT,
    "grasp.train.quick.prior_epochs": COUNT, "grasp.train.quick.check_views": COUNT0,
    "grasp.train.quick.check_samples": COUNT, "grasp.train.quick.check_maxiter": COUNT,
    "grasp.train.quick.test_objects": COUNT0,
    # grasp data
    "grasp.data.seed": SEED, "grasp.data.train_urdfs": COUNT0, "grasp.data.train_primitives": COUNT0,
    "grasp.data.val_urdfs": COUNT0, "grasp.data.val_primitives": COUNT0, "grasp.data.test_urdfs": COUNT0,
    "grasp.data.test_suite_urdfs": COUNT0, "grasp.data.poses": COUNT, "grasp.data.eval_poses": COUNT,
    "grasp.data.grasps_per_pose": COUNT, "grasp.data.workers": COUNT, "grasp.data.solver_iterations": COUNT,
    "grasp.data.pose_attempts": COUNT, "grasp.data.drop_settle_s": _pos(S), "grasp.data.top_fraction": PROB,
    "grasp.data.standoff_top": _nonneg(M), "grasp.data.standoff_side": _nonneg(M),
    "grasp.data.standoff_std": _nonneg(M), "grasp.data.standoff_min": _nonneg(M),
    "grasp.data.standoff_max": _nonneg(M), "grasp.data.short_height": _nonneg(M),
    "grasp.data.short_reach": _pos(M), "grasp.data.short_std": _nonneg(M), "grasp.data.position_noise": _nonneg(M),
    "grasp.data.roll_noise": _nonneg(RAD), "grasp.data.tilt_noise": _nonneg(RAD),
    "grasp.data.narrow_axis_prob": PROB, "grasp.data.preshape_mode_prob": PROB,
    "grasp.data.preshape_mode_std": _nonneg(RAD), "grasp.data.side_clearance": _nonneg(M),
    "grasp.data.side_height_spread": Range(0.0, 0.5), "grasp.data.table_margin": _nonneg(M),
    "grasp.data.approach_distance": _nonneg(M), "grasp.data.approach_s": _pos(S),
    "grasp.data.approach_tolerance": _pos(M), "grasp.data.close_s": _pos(S), "grasp.data.lift_height": _pos(M),
    "grasp.data.lift_s": _pos(S), "grasp.data.shake_amplitude": _nonneg(M), "grasp.data.shake_hz": _pos("Hz"),
    "grasp.data.hold_s": _nonneg(S), "grasp.data.success_lift": _nonneg(M),
    "grasp.data.transport_yaw": Range(-math.pi, math.pi, unit=RAD), "grasp.data.transport_s": _pos(S),
    "grasp.data.transport_tilt_deg": ANGLE,
    "grasp.data.min_finger_contacts": COUNT0,
    # planning
    "planning.solver.outer_iters": COUNT, "planning.solver.inner_iters": COUNT, "planning.solver.mu0": _pos(),
    "planning.solver.rho": Range(1.0, lo_open=True), "planning.solver.shrink": Range(0.0, 1.0, True, True),
    "planning.solver.mu_max": _pos(), "planning.solver.lambda_max": _pos(), "planning.solver.tol": _pos(),
    "planning.solver.ftol": _nonneg(), "planning.solver.xtol": _nonneg(), "planning.solver.stall_iters": COUNT,
    "planning.solver.inner_gtol": _nonneg(), "planning.solver.inner_ftol": _nonneg(),
    "planning.solver.memory": COUNT, "planning.solver.prune_margin": _nonneg(),
    "planning.w_grasp": _nonneg(), "planning.w_place": _nonneg(), "planning.w_joint_reg": _nonneg(),
    "planning.rest_band": _nonneg(M), "planning.upright_tol_deg": Range(0.0, 180.0, unit=DEG),
    "planning.stack_tol": _pos(M), "planning.temperature": _pos(M), "planning.joint_margin": Range(0.0, 1.0, unit=RAD),
    "planning.object_points": COUNT, "planning.object_spacing": _pos(M), "planning.palm_spacing": _pos(M),
    "planning.shell_spacing": _pos(M), "planning.finger_spacing": _pos(M), "planning.grasp_samples": COUNT,
    "planning.n_inits": COUNT, "planning.place_candidates": COUNT, "planning.yaws": COUNT,
    "planning.prior_cell": _pos(M), "planning.prior_height": _pos(M), "planning.prior_separation": _nonneg(M),
    "planning.ik_seeds": COUNT, "planning.sampling_n": COUNT, "planning.sampling_grasps": COUNT,
    "planning.sampling_refine": COUNT, "planning.sampling_trust": _pos(RAD), "planning.seed_offset": SEED,
    "planning.threads": COUNT0, "planning.release_samples": COUNT,
    # motion, execution, outcome, pipeline
    "motion.max_checks": COUNT, "motion.constrained_max_checks": COUNT,
    "motion.simplify_checks": Range(0, whole=True), "motion.quick_checks": Range(0, whole=True),
    "motion.time_limit": _pos(S),
    "motion.check_resolution": Range(0.0, 1.0, True, True), "motion.recheck_step": _pos(M),
    "motion.margin": _nonneg(M), "motion.orientation_tol": _pos(RAD), "motion.constrained_delta": _pos(RAD),
    "motion.search_clearance": _nonneg(M), "motion.pregrasp_offset": _nonneg(M), "motion.lift": _nonneg(M),
    "motion.preplace_offset": _nonneg(M), "motion.retract": _nonneg(M), "motion.straight_step": _pos(M),
    "motion.place_touch": _nonneg(M), "motion.release_reach": _nonneg(M), "motion.seed": SEED,
    "execution.joint_speed": _pos("rad/s"), "execution.free_joint_speed": _pos("rad/s"),
    "execution.straight_speed": _pos("m/s"),
    "execution.arm_force_scale": _pos(), "execution.position_gain": _pos(), "execution.velocity_gain": _nonneg(),
    "execution.touchdown": _nonneg(M), "execution.touchdown_speed": _pos("m/s"),
    "execution.touchdown_load": _nonneg(), "execution.level_rate_deg_s": _nonneg(), "execution.close_s": _pos(S),
    "execution.relax_ramp_s": _nonneg(S), "execution.relax_s": _nonneg(S), "execution.open_s": _pos(S),
    "execution.settle_s": _nonneg(S),
    "execution.hold_s": _nonneg(S), "execution.check_every": COUNT, "execution.lost_slip": _pos(M),
    "execution.blocked_tol": _pos(RAD), "execution.explosion_speed": _pos("m/s"),
    "outcome.lift_min": _nonneg(M), "outcome.tilt_max_deg": ANGLE, "outcome.knocked_tilt_deg": ANGLE,
    "outcome.knocked_shift": _pos(M), "outcome.height_tol": _pos(M),
    "pipeline.motion_retries": COUNT, "pipeline.video_fps": _pos("frames/s"), "pipeline.video_width": COUNT,
    "pipeline.video_height": COUNT, "pipeline.in_hand_tol_deg": _nonneg(DEG), "pipeline.in_hand_tol_m": _nonneg(M),
    "pipeline.in_hand_tilt_tol_deg": _nonneg(DEG), "pipeline.in_hand_checks": COUNT,
    "robot.hand.control.preshape_force": _pos(), "robot.hand.control.close_force": _pos(),
    "robot.hand.control.close_velocity": _pos(), "robot.hand.control.open_force": _pos(),
    "robot.hand.control.open_velocity": _pos(), "robot.hand.control.relax_force": _nonneg(),
    "robot.hand.control.release_angle": _nonneg(), "robot.hand.control.release_velocity": _pos(),
    "robot.hand.control.passive_friction": _nonneg(), "robot.hand.control.passive_spring": _nonneg(),
    "robot.hand.control.passive_stop_force": _nonneg(), "robot.hand.control.mount_force": _pos("N"),
}  # fmt: skip

_ANY = Range()
LISTS: dict[str, ListRange] = {
    "sim.render.eye": ListRange(Range(unit=M), length=3),
    "sim.render.target": ListRange(Range(unit=M), length=3),
    "robot.home": ListRange(Range(-math.pi * 2, math.pi * 2, unit=RAD), min_len=1),  # one per arm joint: robot/spec
    "robot.stow_offset": ListRange(Range(unit=M), length=3),
    "robot.grasp_frame.xyz": ListRange(Range(unit=M), length=3),
    "robot.grasp_frame.rpy": ListRange(Range(-math.pi * 2, math.pi * 2, unit=RAD), length=3),
    "scenes.unreachable_target.clutter_levels": ListRange(COUNT0, min_len=1),
    "scenes.unreachable_target.pick_radius": ListRange(_pos(M), length=2, ordered=True),
    "scenes.unreachable_target.clutter_band": ListRange(_pos(M), length=2, ordered=True),
    "scenes.unreachable_target.clutter_gap": ListRange(_nonneg(M), length=2, ordered=True),
    "scenes.clutter_pack.pick_neighbours": ListRange(COUNT0, length=2, ordered=True),
    "scenes.clutter_pack.neighbour_gap": ListRange(_nonneg(M), length=2, ordered=True),
    "scenes.clutter_pack.cluster_size": ListRange(COUNT, length=2, ordered=True),
    "scenes.clutter_pack.cluster_gap": ListRange(_nonneg(M), length=2, ordered=True),
    "grasp.model.channels": ListRange(COUNT, min_len=1),
    "grasp.train.lr_decay_at": ListRange(Range(0.0, 1.0, True, True), ordered=True),
    "grasp.train.quick.channels": ListRange(COUNT, min_len=1),
    "grasp.data.pick_radius": ListRange(_pos(M), length=2, ordered=True),
}

UNBOUNDED: dict[str, str] = {
    "sim.physics.gravity": "a signed acceleration along world z (m/s²): negative pulls down, 0 is weightless",
    "planning.object_clearance": "a signed distance (m): negative lets the carried object touch the scene",
    "planning.hand_clearance": "a signed distance (m): negative allows contact at the placement",
    "planning.release_clearance": "a signed distance (m): negative lets the retracting hand touch the scene",
    "planning.palm_clearance": "a signed distance (m): negative allows the palm into the object",
    "planning.finger_clearance": "a signed distance (m): 0 is touching, negative lets the sweeps enter the object",
    "planning.clutter_clearance": "a signed distance (m): negative allows contact with the clutter",
    "planning.table_clearance": "a signed distance (m): negative allows the palm into the table",
    "planning.finger_table_clearance": "a signed distance (m): the finger sweeps over-reach, so negative by default",
    "planning.prior_free_sd": "a signed distance threshold (m) on the scene SDF: negative counts only deep cells",
    "robot.hand.control.close_target": "a joint position (rad or m) of the closing joints, either side of open",
    "robot.hand.control.open_target": "a joint position (rad or m) of the closing joints, either side of closed",
    "outcome.region_margin": "a signed distance (m): positive widens the region, negative shrinks it",
}
