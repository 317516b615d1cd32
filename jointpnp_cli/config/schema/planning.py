"""Schemas of the ``planning`` group: the methods' budgets and weights, and the solver's."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class SolverConfig:
    """Augmented-Lagrangian solver (``planning/solver.py``): outer PHR loop over scipy L-BFGS-B."""

    outer_iters: int = 40  # outer (multiplier/penalty) iterations, as the authors' MAX_ITERS
    inner_iters: int = 100  # L-BFGS-B iterations per outer iteration
    mu0: float = 10.0  # initial penalty
    rho: float = 10.0  # penalty growth when the violation did not shrink enough
    shrink: float = 0.25  # required violation ratio (new / old) to keep the penalty
    mu_max: float = 1.0e8
    lambda_max: float = 1.0e8  # multiplier clip
    tol: float = 1.0e-3  # feasible: every constraint violation ≤ tol (the authors' FP_PRECISION)
    ftol: float = 1.0e-6  # outer stop: relative objective change …
    xtol: float = 1.0e-6  # … or largest step (units of x)
    stall_iters: int = 3  # stop after this many outer iterations at mu_max without progress
    inner_gtol: float = 1.0e-7  # L-BFGS-B projected-gradient tolerance
    inner_ftol: float = 1.0e-12  # L-BFGS-B relative merit-change tolerance
    memory: int = 20  # L-BFGS-B correction pairs
    prune_margin: float = 0.0  # stop an init whose f exceeds a feasible init's f by more than this (0: never)
    batched: bool = True  # several inits: one L-BFGS-B run on the stacked vector (else one after another)


@dataclass
class PlanningConfig:
    """The pick-and-place problem, its initialisation and the methods (``planning/``); m, rad, s.

    Cost = w_grasp·(−log F − grasp.model.w_prior·log MDN) + w_place·α·H (+ w_joint_reg·‖q_place − q_grasp‖²).
    Clearances are signed distances to the sensed scene (soft-min over points, temperature ``temperature``).
    """

    # The pick-and-place problem's scale: constraints in m (violations ~1e-2) against costs ~1, so the penalty
    # starts at 1e3 (at 10 the first outer iterations trade clearance for grasp cost; at 1e4 3 of 8 scenes lost a
    # placement 0.25 m nearer the target); the outer loop stops once feasible and f moves < 0.1 (1e-2: 26 % more
    # torch passes on 12 unreachable_target scenes for the same plans, G within 0.005 in every scene; past 0.1
    # nothing changes; issue 16); inner solves stop at 50 steps (25: 3 of 8 scenes lost that nearer placement) or a
    # relative merit change < 3e-4 (1e-6: 38 % more torch passes on 8 unreachable_target scenes for the same mean G;
    # 1e-3: G 0.972 -> 0.898 in one of them; 1e-12 doubled them again); an init whose f is 0.03 above a feasible
    # one's stops (its tail set the batch's length; 0.1: 5 % more passes on those 8 scenes, the same plans), and so
    # does one stuck infeasible once another is feasible (solver.py; without: 7 % more passes on the 30 perf_plan
    # scenes, mean G 0.884 against 0.882: a smaller batch rounds differently, and the solves drift apart).
    solver: SolverConfig = field(
        default_factory=lambda: SolverConfig(
            mu0=1.0e3,
            ftol=0.1,
            xtol=1.0e-3,
            inner_iters=50,
            inner_gtol=1.0e-5,
            inner_ftol=3.0e-4,
            prune_margin=0.03,
        )
    )
    method: str = "joint"  # joint | sequential | sampling (`pnp plan --method` overrides)
    w_grasp: float = 1.0  # weight of the grasp cost −log F − w_prior·log MDN
    w_place: float = 10.0  # weight of the placement cost α·H (H in m² for target: ½‖Δxy‖²)
    w_joint_reg: float = 0.0  # ‖q_place − q_grasp‖² (rad²); the authors' regulariser is off too
    object_clearance: float = 0.015  # carried object vs the place scene
    hand_clearance: float = 0.025  # hand + wrist spheres at place vs the place scene
    release_clearance: float = 0.01  # the open hand along its retract (motion.retract back along palm −x) vs it
    release_samples: int = 2  # points of the retract where that clearance is checked
    palm_clearance: float = 0.02  # palm shell + wrist spheres at grasp vs the pick object
    finger_clearance: float = 0.0  # finger sweeps at grasp vs the pick object (not inside it)
    clutter_clearance: float = 0.01  # hand at grasp vs other objects near the pick object (when there are any)
    table_clearance: float = 0.01  # palm shell and wrist spheres above every table top, at grasp and at place
    finger_table_clearance: float = -0.02  # finger sweeps vs the table (the sweep over-reaches the real fingers)
    rest_band: float = 0.02  # object centre height at place: rest height … rest height + rest_band
    upright_tol_deg: float = 2.0  # SE(2) tasks: object z axis within this of world z (stack: some object axis)
    stack_tol: float = 0.01  # stack tasks: the object's centre within this of the support's centre (x and y, m)
    temperature: float = 0.003  # soft-min temperature over points (m)
    joint_margin: float = 0.05  # rad: joint bounds are the limits shrunk by this
    object_points: int = 160  # carried-object points (surface of the pick object's SDF), at most
    object_spacing: float = 0.015  # their spacing
    palm_spacing: float = 0.03  # hand sampling for the constraints: palm face, shell, finger sweeps
    shell_spacing: float = 0.04
    finger_spacing: float = 0.02
    grasp_samples: int = 64  # MDN draws per initialisation round (palms inside the object box rejected)
    n_inits: int = 6  # initialisations solved (joint: grasp × best place; sequential: per stage); 4 planned 23 %
    # faster for the same mean G on the 30 perf_plan scenes but placed fewer in physics: on the first 73
    # unreachable_target scenes joint 58 against 66, sequential 51 against 60 of 72 (of the changed plans +4 −8 and
    # +6 −14; sampling, whose plans do not depend on it, +5 −3; docs/benchmark/speed/n_inits_4/; issue 16)
    place_candidates: int = 24  # ranked free cells IK-checked per grasp
    yaws: int = 8  # yaws of the place prior (evenly spaced over 2π)
    prior_cell: float = 0.01  # place-prior grid cell (m)
    prior_height: float = 0.5  # height band of the place occupancy above the table (m)
    prior_free_sd: float = 0.01  # a cell is occupied where the scene SDF is below this in its band
    prior_separation: float = 0.03  # ranked candidates closer than this (same yaw) are merged
    ik_seeds: int = 6
    sampling_n: int = 450  # sampling: (grasp, place) pairs
    sampling_grasps: int = 30  # … from this many IK-feasible grasps (the rest are place candidates per grasp)
    sampling_refine: int = 3  # best pairs refined (q_place only, grasp fixed)
    sampling_trust: float = 0.15  # rad: refinement stays within q_place ± this
    seed_offset: int = 0  # added to the run seed for the planner's random draws
    threads: int = 1  # torch CPU threads while planning (0: torch's default); tiny batches: 1 is fastest
