"""Levelling at touchdown (phase ``level``, with ``execution.level_rate_deg_s`` > 0): an object that touched down on
an edge or a corner is turned flat about it, still held, before the fingers let it go.

An object let go while it rests on an edge rocks flat on its own: from a tilt θ on a footprint w wide its centre
meets the support at up to √(¾ g w θ) (0.12 m/s for 3° on 6 cm), and a touchdown is rarely level to better than a
degree (the plan's upright tolerance, the in-hand estimate, the grasp creeping in the hand on the way down). Here
the arm turns the palm about what the object rests on, at ``level_rate_deg_s``, until the support carries it
across its footprint.

What the robot uses is what it senses. Where the object rests and when it rests flat: the support's contacts with
the carried object (their centre of pressure and their spread: what a wrist force-torque sensor and a tactile pad
report, read from the simulator's contact points). Which way to turn: toward the object's centre (a stable object
leans over its footprint), as last sensed in the hand (the motion's ``palm_in_object``: the plan's grasp, or the
in-hand check's) with the palm's pose from the arm's joints. The turn stops when the contacts spread across the
footprint (``FLAT_SPREAD``), or after ``LEVEL_MAX_DEG``. A turn that ran the whole ``LEVEL_MAX_DEG`` without the
object coming down flat was the wrong one (the grasp had turned in the hand past the edge it rests on, and lowering
the centre's side tips it further: `clutter_pack_068`, 13–26° at touchdown) and is turned back as slowly.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from jointpnp_cli.execution.runner import GUARD_EVERY, SUPPORT_BAND, Runner
from jointpnp_cli.motion.trajectory import Segment
from jointpnp_cli.robot.kinematics import ArmKinematics, arm_kinematics

SUPPORT_NORMAL_Z = 0.8  # a support's contact normal is within 37° of vertical
FLAT_SPREAD = 0.004  # m: support contacts spread this far across their narrowest direction: the object rests flat
EDGE_SPREAD = 0.004  # m: … along their widest only: it rests on an edge (less: on a corner)
LEVEL_MIN_OFFSET = 0.003  # m: a centre this near above what the object rests on gives no side to turn to
LEVEL_MAX_DEG = 10.0  # ° the palm turns at most
HOVER = 0.005  # m: at most this far on down to where the support first pushes back
SINK_SPEED = 0.005  # m/s the pivot sinks while the object touches nothing (the arm tracks the turn to ~0.1 mm)
LEVEL_PRESS = 8.0  # × the object's weight its support may carry in the turn (more: it jams the object in)
DAMPING = 0.01  # of the damped least-squares joint velocities


def support_contacts(run: Runner) -> tuple[np.ndarray, np.ndarray]:
    """Points (N, 3, world, m) and normal forces (N,) of the carried object's contacts with what holds it up: not the
    robot, near the object's lowest point, pushing it up (a neighbour touched on the side is not a support)."""
    low = run.client.getAABB(run.body)[0][2]
    found = [
        (c[5], c[9]) for c in run.client.getContactPoints(bodyA=run.body)
        if c[2] != run.robot and c[5][2] <= low + SUPPORT_BAND and c[9] > 0 and c[7][2] >= SUPPORT_NORMAL_Z
    ]  # fmt: skip
    return np.array([p for p, _ in found]).reshape(-1, 3), np.array([f for _, f in found])


def sensed_centre(palm: np.ndarray, palm_in_object: np.ndarray) -> np.ndarray:
    """The object's centre (3,, world, m) as sensed: the origin of its frame from the palm's pose now (4, 4) and the
    grasp in the object frame. (Its tilt is not to be trusted by now: the grasp creeps about the fingers' contacts on
    the way down, 1–4° per second; the centre, a few centimetres from them, moves millimetres.)"""
    return (palm @ np.linalg.inv(palm_in_object))[:3, 3]


def tilt_axis(points: np.ndarray, forces: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """(pivot, unit axis) of the turn that brings the object down flat on its support, or None when it rests flat,
    nothing holds it up, or its centre is (within ``LEVEL_MIN_OFFSET``) above what it rests on: about the edge it
    rests on (its contacts in a line) or, on a corner, about the horizontal at right angles to the centre; turning
    positively about the axis lowers the centre's side (a stable object leans over its footprint). The pivot is the
    support's centre of pressure."""
    carrying = forces > 0.02 * forces.sum() if len(forces) else forces.astype(bool)
    if not carrying.any():
        return None
    pivot = (points * forces[:, None]).sum(0) / forces.sum()
    flat = points[carrying, :2] - points[carrying, :2].mean(0)
    spread, directions = np.linalg.eigh(flat.T @ flat / len(flat))  # ascending
    widths = np.sqrt(np.maximum(spread, 0.0))
    if widths[0] >= FLAT_SPREAD:
        return None
    inward = (centre - pivot)[:2]
    if widths[1] >= EDGE_SPREAD:
        inward = inward - (inward @ directions[:, 1]) * directions[:, 1]  # across the edge
    if np.linalg.norm(inward) < LEVEL_MIN_OFFSET:
        return None
    axis = np.array([-inward[1], inward[0], 0.0]) / np.linalg.norm(inward)  # z × (centre − pivot): it goes down
    return pivot, axis


def level(run: Runner, descend: Segment, rate_deg_s: float, palm_in_object: np.ndarray) -> bool:
    """Phase ``level``: go on down ``descend``'s direction until the support carries some of the object's weight (a
    guarded descent stops at the first contact point, which may be a millimetre short of touching; at most
    ``HOVER``; nothing is done after a touchdown that found no support), then turn the
    palm about what the object rests on until it rests flat (module docstring), at ``rate_deg_s``, by at most
    ``LEVEL_MAX_DEG``, and not pressing it on with more than ``LEVEL_PRESS`` × its weight; the turn's pivot and
    axis are found again every few steps (while it touches nothing, the last turn goes on, sinking at
    ``SINK_SPEED``). A turn that reached ``LEVEL_MAX_DEG`` still on an edge or a corner is turned back to where it
    began. True when the palm stays turned (the retract must then first back away from where the hand is:
    :func:`backed_off`)."""
    run.begin("level")
    weight = run.weight()
    if not run.supported():  # the touchdown found nothing under it (held up by the hand, say): leave it be
        run.end()
        return False
    if run.support_force() <= 0.0:
        run.lower(descend, HOVER, lambda: run.support_force() > 0.0, 1)
    rate, kin = math.radians(rate_deg_s), arm_kinematics(run.world.robot_spec)
    start = q = run.q_cmd.copy()
    turn = tilt_axis(*support_contacts(run), sensed_centre(_palm(kin, q), palm_in_object))
    turned, sink, steps = turn is not None and rate > 0, 0.0, math.ceil(math.radians(LEVEL_MAX_DEG) / rate / run.dt)
    for k in range(1, steps + 1 if turned else 0):
        if turn is None:
            break
        pivot, axis = turn
        pose, jac = kin.fk_and_jacobian(torch.as_tensor(q, dtype=torch.float64))
        omega = axis * rate
        linear = np.cross(omega, pose[:3, 3].numpy() - pivot) - np.array([0.0, 0.0, sink])
        dq = _joint_rates(jac.numpy(), np.concatenate([linear, omega]))
        q = q + dq * run.dt
        run.command(q, dq)
        run.step()
        if k % GUARD_EVERY == 0:
            points, forces = support_contacts(run)
            if forces.sum() > LEVEL_PRESS * weight:
                break
            sink = SINK_SPEED if len(forces) == 0 else 0.0  # lifted off by a fraction of a millimetre: go on, lower
            if len(forces):
                turn = tilt_axis(points, forces, sensed_centre(_palm(kin, q), palm_in_object))
    else:
        if turned and turn is not None:  # the whole turn and still not flat: the wrong way, back to where it began
            _move(run, q, start, steps)
            q, turned = start, False
    run.command(q, np.zeros_like(q))
    run.end()
    return turned


def _move(run: Runner, q0: np.ndarray, q1: np.ndarray, steps: int) -> None:
    """From ``q0`` to ``q1`` in joint space over ``steps`` physics steps."""
    rate = (q1 - q0) / (steps * run.dt)
    for k in range(1, steps + 1):
        run.command(q0 + (q1 - q0) * k / steps, rate)
        run.step()


def _palm(kin: ArmKinematics, q: np.ndarray) -> np.ndarray:
    return kin.fk(torch.as_tensor(q, dtype=torch.float64)).numpy()


def backed_off(kin: ArmKinematics, q: np.ndarray, distance: float, step: float = 0.002) -> np.ndarray:
    """Joint angles (n_arm,) that move the palm ``distance`` m back along its own −x (its approach reversed, as the
    planned retract does) from ``q``, its orientation kept: after a level turn the planned retract's first waypoints
    are where the hand was before it turned, and going back to them would drag the object just let go of."""
    q = np.asarray(q, dtype=float).copy()
    for _ in range(max(1, math.ceil(distance / step))):
        pose, jac = kin.fk_and_jacobian(torch.as_tensor(q, dtype=torch.float64))
        q = q + _joint_rates(jac.numpy(), np.concatenate([-pose[:3, 0].numpy() * step, np.zeros(3)]))
    return q


def _joint_rates(jac: np.ndarray, twist: np.ndarray) -> np.ndarray:
    """Damped least-squares joint rates (7,) for the palm twist (6,): (v, ω)."""
    return jac.T @ np.linalg.solve(jac @ jac.T + DAMPING**2 * np.eye(6), twist)
