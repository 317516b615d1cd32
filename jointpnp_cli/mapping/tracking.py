"""Tracking a placed object by sensing: register its kept cloud to a fresh one (ICP), from a guessed motion.

:func:`register` carries the model's cloud of the object by the ``guess`` (the planned motion of the step: where
the planner meant to put it) and aligns it to the object's freshly segmented cloud by point-to-plane ICP (open3d,
``registration_icp``), coarse to fine (correspondences within each of ``ICP_DISTANCES`` in turn: the last,
tight pass keeps the model's unseen sides from pulling on the fresh cloud's edges). Execution may leave the object
centimetres from the plan and turned, so ICP also starts from the guess re-centred on the fresh cloud and turned
by each of ``START_YAWS``; the best fit wins (the guess's own unless another fits clearly better). The registered
motion is ``T_icp · guess``. The two clouds come from different cameras (the pick table's and the place table's) and see
different sides, so the alignment is partial; a result that matches too few of the model's points within
``SCORE_DISTANCE`` (fitness < ``MIN_FITNESS``) or moves the guess implausibly far (> ``MAX_CORRECTION``: off the
table) is rejected and the guess kept (``registered`` False) — what the planner meant is then the best estimate.

:func:`registration_error` scores an estimated pose against a reference one (the caller's ground truth, for the
report only): the error at the object's centre, the rotation angle, and the symmetric mean distance of the
object's points (ADD-S, meaningful for round objects whose turn about their axis cannot be seen).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from jointpnp_cli.perception.cloud import PointCloud

ICP_DISTANCES = (0.03, 0.01, 0.005)  # m: correspondence distances of the coarse-to-fine ICP passes
SCORE_DISTANCE = 0.01  # m: fitness and RMSE are measured with correspondences within this
ICP_ITERATIONS = 40  # per pass
NORMAL_RADIUS = 0.015  # m: the fresh cloud's normals (point-to-plane) from neighbours within this
MIN_POINTS = 20  # fewer points in either cloud: no registration
MIN_FITNESS = 0.3  # fraction of the model's points with a fresh point within SCORE_DISTANCE
MAX_CORRECTION = 0.3  # m: a larger correction of the guess is not believed (the object left the table)
START_YAWS = tuple(k * math.pi / 4 for k in range(-3, 5))  # rad: turns tried about the fresh cloud's centre
FITNESS_MARGIN = 0.02  # another start must fit this much better than the guess's own to be taken
ROUND_DIGITS = 9  # decimals kept of an ICP result (rad, m): below open3d's run-to-run noise, far below its accuracy


@dataclass(frozen=True)
class Registration:
    """How one object's grid was moved. ``n_model``/``n_fresh``: points of the two clouds; ``fitness``: fraction of
    the model's points with a fresh point within the fine ICP distance; ``rmse_m``: RMS distance of those pairs;
    ``correction_m``/``correction_deg``: how far ICP moved the guess (at the cloud's centroid) and turned it;
    ``registered``: whether the ICP result was used (else the guess); ``time_s``: registration and update.
    ``error_m``/``error_deg``/``adds_m``: the estimate against a reference pose (:func:`registration_error`),
    filled only by a caller that knows the truth (a trial's report); NaN otherwise."""

    name: str
    n_model: int
    n_fresh: int
    fitness: float
    rmse_m: float
    correction_m: float
    correction_deg: float
    registered: bool
    time_s: float
    error_m: float = math.nan
    error_deg: float = math.nan
    adds_m: float = math.nan

    def scored(self, error: tuple[float, float, float]) -> Registration:
        """This registration with its ``(error_m, error_deg, adds_m)`` against a reference."""
        return dataclasses.replace(self, error_m=error[0], error_deg=error[1], adds_m=error[2])


def register(model: PointCloud, guess: np.ndarray, fresh: PointCloud) -> tuple[np.ndarray, Registration]:
    """The world motion (4, 4) that carries ``model`` (the object's kept cloud at its pose before the step, world)
    onto ``fresh``, starting from ``guess``; see the module docstring."""
    start = time.perf_counter()
    src = model.points @ guess[:3, :3].T + guess[:3, 3]
    name = model.source or ""
    if len(src) < MIN_POINTS or len(fresh) < MIN_POINTS:
        reg = Registration(name, len(src), len(fresh), 0.0, math.nan, 0.0, 0.0, False, time.perf_counter() - start)
        return guess, reg
    T, fitness, rmse = _best_icp(src, fresh.points)
    centre = src.mean(0)
    shift = float(np.linalg.norm(T[:3, :3] @ centre + T[:3, 3] - centre))
    ok = fitness >= MIN_FITNESS and shift <= MAX_CORRECTION
    reg = Registration(name, len(src), len(fresh), fitness, rmse, shift, _angle_deg(T[:3, :3]), ok,
                       time.perf_counter() - start)  # fmt: skip
    return (T @ guess if ok else guess), reg


def starts(src: np.ndarray, dst: np.ndarray) -> list[np.ndarray]:
    """ICP starting transforms (4, 4, world) for ``src`` carried by the guess: the guess itself (identity), then the
    guess moved so that the x-y centres of the two clouds' boxes coincide, turned about the vertical through that
    centre by each of ``START_YAWS`` — a placement that slipped or turned far from the plan is still found."""
    shift = np.zeros(3)
    shift[:2] = _box_centre(dst)[:2] - _box_centre(src)[:2]
    pivot = _box_centre(dst)
    out = [np.eye(4)]
    for yaw in START_YAWS:
        c, s = math.cos(yaw), math.sin(yaw)
        T = np.eye(4)
        T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
        T[:3, 3] = pivot - T[:3, :3] @ pivot + T[:3, :3] @ shift
        out.append(T)
    return out


def _best_icp(src: np.ndarray, dst: np.ndarray) -> tuple[np.ndarray, float, float]:
    """The best of the ICP runs from every start (:func:`starts`): the highest fitness, the guess's own run kept
    unless another beats it by more than ``FITNESS_MARGIN`` (a symmetric object fits equally well turned)."""
    target = _target(dst)
    first, *others = starts(src, dst)
    runs = [_icp(src, target, first)]
    if runs[0][1] >= 1.0 - FITNESS_MARGIN:  # no other start can beat it by the margin (fitness ≤ 1): same answer
        return runs[0]
    runs += [_icp(src, target, T0) for T0 in others]
    best = max(range(len(runs)), key=lambda k: (runs[k][1], -runs[k][2]))
    return runs[0] if runs[0][1] >= runs[best][1] - FITNESS_MARGIN else runs[best]


def _box_centre(points: np.ndarray) -> np.ndarray:
    return np.asarray(0.5 * (points.min(0) + points.max(0)))


def _target(dst: np.ndarray) -> Any:
    """``dst`` (N, 3) as an open3d cloud with its normals (point-to-plane ICP needs them), built once per fresh
    cloud."""
    import open3d as o3d  # 1–2 s to import: the benchmark's forkserver imports it once (bench/worker.py HEAVY)

    target = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(dst))
    target.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=NORMAL_RADIUS, max_nn=30))
    return target


def _icp(src: np.ndarray, target: Any, T0: np.ndarray) -> tuple[np.ndarray, float, float]:
    """Point-to-plane ICP of ``src`` ((N, 3), world) onto ``target`` (:func:`_target`) from ``T0``: the transform,
    fitness and inlier RMSE (within ``SCORE_DISTANCE``)."""
    import open3d as o3d

    reg = o3d.pipelines.registration
    source = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(src))
    T = T0
    for distance in ICP_DISTANCES:
        result = reg.registration_icp(source, target, distance, T, reg.TransformationEstimationPointToPlane(),
                                      reg.ICPConvergenceCriteria(max_iteration=ICP_ITERATIONS))  # fmt: skip
        T = np.asarray(result.transformation, dtype=np.float64)
    score = reg.evaluate_registration(source, target, SCORE_DISTANCE, T)
    return _rounded(T), float(score.fitness), round(float(score.inlier_rmse), ROUND_DIGITS)


def _rounded(T: np.ndarray) -> np.ndarray:
    """``T`` with its rotation vector (rad) and translation (m) rounded to ``ROUND_DIGITS`` decimals: open3d's ICP
    differs between runs of the same inputs in the last bits (measured: 4e-16), which physics would amplify; the
    same inputs must give the same registration."""
    from scipy.spatial.transform import Rotation

    out = np.eye(4)
    out[:3, :3] = Rotation.from_rotvec(np.round(Rotation.from_matrix(T[:3, :3]).as_rotvec(), ROUND_DIGITS)).as_matrix()
    out[:3, 3] = np.round(T[:3, 3], ROUND_DIGITS)
    return out


def registration_error(
    points_local: np.ndarray, estimate: np.ndarray, reference: np.ndarray
) -> tuple[float, float, float]:  # fmt: skip
    """``(error_m, error_deg, adds_m)`` of the object pose ``estimate`` (4, 4, world ← object) against
    ``reference``: the distance of their origins (the object frame's centre), the angle between their rotations,
    and ADD-S — the mean distance from each of the object's points (``points_local`` (N, 3), object frame) at the
    estimate to the nearest of them at the reference."""
    from scipy.spatial import cKDTree

    error_m = float(np.linalg.norm(estimate[:3, 3] - reference[:3, 3]))
    error_deg = _angle_deg(estimate[:3, :3].T @ reference[:3, :3])
    if len(points_local) == 0:
        return error_m, error_deg, math.nan
    at_est = points_local @ estimate[:3, :3].T + estimate[:3, 3]
    at_ref = points_local @ reference[:3, :3].T + reference[:3, 3]
    adds = float(cKDTree(at_ref).query(at_est)[0].mean())
    return error_m, error_deg, adds


def _angle_deg(R: np.ndarray) -> float:
    return float(np.degrees(np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))))
