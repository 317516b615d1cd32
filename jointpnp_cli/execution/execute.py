"""Physical execution of a planned pick and place (DESIGN §6 "Execution"): joint position control at 240 Hz.

:func:`execute` runs a :class:`~jointpnp_cli.motion.trajectory.PickPlaceMotion` in a :class:`World` whose arm is
at the motion's start (home): preshape → ``to_pregrasp`` → ``approach`` → ``close`` → ``lift`` → ``hold`` →
``transfer`` [→ ``adjust``] → ``descend`` → ``touchdown`` [→ ``level``: :mod:`~jointpnp_cli.execution.level`] →
``relax`` → ``unload`` → ``ease`` → ``open`` → ``retract`` [→ ``to_home``] → ``settle``. The object is held
by friction alone (never a constraint between hand and object); the hand is actuated by :class:`HandController`
(setting V4).

This module runs the phases in order and owns the stop conditions; :mod:`jointpnp_cli.execution.runner` steps the
world (the arm's control, the checks for a lost object) and runs each phase. A segment's targets per physics step
come from :mod:`jointpnp_cli.execution.timing`; what happened is recorded as the
:class:`~jointpnp_cli.execution.record.Execution` it returns. A lost object, or an arm that cannot reach a
segment's end (``execution.blocked_tol`` rad), stops the motion early: the arm holds where it is and the world
settles for ``settle_s`` so that the outcome can be judged.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.level import backed_off, level
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.execution.runner import Runner, StepHook, StepInfo
from jointpnp_cli.geometry import Pose
from jointpnp_cli.motion.trajectory import PickPlaceMotion, ReleaseMotion, Segment
from jointpnp_cli.robot.kinematics import arm_kinematics
from jointpnp_cli.sim.hand import HandController
from jointpnp_cli.sim.world import World

__all__ = ["MAX_ADJUSTS", "PHASES", "Adjust", "StepHook", "StepInfo", "execute"]

PHASES = (
    "to_pregrasp",
    "approach",
    "close",
    "lift",
    "hold",
    "transfer",
    "adjust",
    "descend",
    "touchdown",
    "level",
    "relax",
    "unload",
    "ease",
    "open",
    "retract",
    "to_home",
    "settle",
)  # fmt: skip (to_home: only when the motion has one)
# after the transfer: (the arm's commanded q, the palm's pose at the end of the close, the palm's pose now) → a
# release re-planned for the object's sensed pose in the hand, or None to keep the motion's own (or the last one's)
Adjust = Callable[[np.ndarray, Pose, Pose], ReleaseMotion | None]
BACK_OFF = 0.03  # m the retract backs straight away from the hand's place after a level turn
MAX_ADJUSTS = 5  # times ``adjust`` is asked at most (after the transfer, then after each re-planned release's move)


@contextmanager
def _solver_iterations(world: World, iterations: int) -> Iterator[None]:
    """The physics solver at ``iterations`` per step inside the block, then back at ``sim.physics``'s."""
    world.client.setPhysicsEngineParameter(numSolverIterations=int(iterations))
    try:
        yield
    finally:
        world.client.setPhysicsEngineParameter(numSolverIterations=world.cfg.sim.physics.solver_iterations)


# ----------------------------------------------------------------------------- execute


def execute(world: World, motion: PickPlaceMotion, cfg: Config, pick: str, hook: StepHook | None = None,
            hook_every: int = 8, adjust: Adjust | None = None) -> Execution:  # fmt: skip
    """Run ``motion`` in ``world`` by physics and return what happened (see the module docstring).

    ``pick`` names the object to carry (a key of ``world.body_ids``). The arm is teleported to the motion's first
    waypoint if it is not there (the distance is recorded as ``start_offset``) and the hand reset open at the
    motion's preshape. ``hook`` (if any) is called every ``hook_every`` physics steps (8: 30 Hz) with a
    :class:`StepInfo`, e.g. to draw a GUI or record video frames. ``adjust`` (if any) is asked after the transfer
    for a release re-planned from the object's sensed pose in the hand; its ``adjust`` segment then runs as phase
    ``adjust`` and its descent and retract replace the motion's; it is asked again at the end of each such move
    until it answers None (the last release stands). Nothing is judged here: see
    :func:`jointpnp_cli.execution.outcome.judge`.
    """
    assert world.robot_id is not None, "execution needs a world with a robot"
    start = motion.to_pregrasp.start
    offset = float(np.abs(world.arm_q() - start).max())
    if offset > 1e-6:
        world.set_arm(start)
    hand = HandController(world.client, world.robot_id, world.cfg.sim.physics, robot=world.robot_spec)
    hand.reset(motion.preshape)
    start_poses = world.object_poses()
    run = Runner(world, hand, cfg.execution, pick, hook, max(1, hook_every))
    run.command(start, np.zeros_like(start))
    _run_phases(run, motion, adjust)
    stopped = run.records[-1].name if run.stop_reason else ""
    run.command(world.arm_q() if run.stop_reason else run.q_cmd, np.zeros(world.robot_spec.n_arm))
    run.still("settle", cfg.execution.settle_s)
    return Execution(pick, motion.preshape, start_poses, tuple(run.records), world.object_poses(), stopped,
                     run.stop_reason, offset, cfg.execution.explosion_speed)  # fmt: skip


def _run_phases(run: Runner, motion: PickPlaceMotion, adjust: Adjust | None = None) -> None:
    """to_pregrasp … retract, stopping at the first phase that fails (``run.stop_reason`` says why)."""
    ex, hand = run.ex, run.hand
    with _solver_iterations(run.world, run.world.cfg.sim.physics.free_solver_iterations):
        reached = run.follow("to_pregrasp", motion.to_pregrasp, empty=True)
    if not (reached and run.follow("approach", motion.approach)):
        return
    hand.close()
    run.still("close", ex.close_s)
    run.grip = run.object_in_palm()
    if not (run.follow("lift", motion.lift) and run.still("hold", ex.hold_s, check=True)):
        return
    if not run.follow("transfer", motion.transfer):
        return
    close = run.records[[r.name for r in run.records].index("close")].palm
    release: ReleaseMotion | None = None
    for _ in range(MAX_ADJUSTS if adjust is not None and close is not None else 0):
        assert adjust is not None and close is not None
        if (again := adjust(run.q_cmd, close, run.palm_pose())) is None:
            break
        if not run.follow("adjust", again.adjust):
            return
        release = again
    descend, retract = (motion.descend, motion.retract) if release is None else (release.descend, release.retract)
    if not run.follow("descend", descend, guarded=True):
        return
    run.touchdown(descend)
    held = motion.palm_in_object if release is None else release.palm_in_object
    levelled = run.ex.level_rate_deg_s > 0 and held is not None and level(run, descend, run.ex.level_rate_deg_s, held)
    if _release(run, descend, retract, levelled) and motion.to_home is not None:
        run.follow("to_home", motion.to_home, empty=True)


def _release(run: Runner, descend: Segment, retract: Segment, levelled: bool = False) -> bool:
    """From touchdown: relax the squeeze, stop pressing, open the fingers gently, retract; False when blocked.
    After a level turn the retract first backs straight away from where the hand is, then goes to its end."""
    ex, hand = run.ex, run.hand
    run.relax(ex.relax_ramp_s, ex.relax_s)
    run.unload(descend)
    run.grip = None
    run.still("ease", hand.ease_open())
    hand.open()
    run.still("open", max(ex.open_s, hand.opening_time()))
    back = backed_off(arm_kinematics(run.world.robot_spec), run.q_cmd, BACK_OFF) if levelled else None
    rest = [retract.q] if back is None else [back, retract.q[-1]]
    path = np.vstack([run.q_cmd, *rest])
    return run.follow("retract", Segment(retract.name, path, True, retract.length_m))
