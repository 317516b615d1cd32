"""Tracking by sensing (issue 15): ICP registers a placed object's kept cloud to its fresh cloud from the planned
motion; a wrong guess is corrected, an unbelievable result is rejected, and the scores mean what they say."""

from __future__ import annotations

import math

import numpy as np
import pytest

from jointpnp_cli.geometry import Pose, yaw_quat
from jointpnp_cli.mapping.tracking import MAX_CORRECTION, register, registration_error
from jointpnp_cli.perception.cloud import PointCloud


def box_surface(dims: tuple[float, float, float], step: float, rng: np.random.Generator) -> np.ndarray:
    """Points (N, 3) on the top and the four sides of a box centred at the origin (the bottom is never seen)."""
    half = np.asarray(dims) / 2
    pts = rng.uniform(-half, half, (int(2 * np.prod(dims) / step**3 * step) + 2000, 3))
    face = rng.integers(0, 5, len(pts))
    axis, sign = np.array([2, 0, 0, 1, 1])[face], np.array([1, 1, -1, 1, -1])[face]
    pts[np.arange(len(pts)), axis] = sign * half[axis]
    return pts


def motion(xy: tuple[float, float], z: float, yaw: float) -> np.ndarray:
    return Pose(np.array([xy[0], xy[1], z]), yaw_quat(yaw)).matrix()


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(3)


def test_icp_corrects_a_guess_that_is_off_by_centimetres(rng: np.random.Generator) -> None:
    """A box (0.09 × 0.05 × 0.15) carried by a true motion; the guess is 1.5 cm and 6° off; the fresh cloud sees
    only two sides and the top (another camera), with noise. The registered motion is within 2 mm and 1°."""
    local = box_surface((0.09, 0.05, 0.15), 0.004, rng)
    before = motion((0.5, -0.4), 0.075, 0.2)
    model = PointCloud(local @ before[:3, :3].T + before[:3, 3], "box")
    after = motion((0.6, 0.4), 0.075, 0.9)
    truth = after @ np.linalg.inv(before)
    off = motion((0.012, -0.009), 0.0, math.radians(6))  # about the object's centre
    guess = after @ off @ np.linalg.inv(after) @ truth
    at_truth = local @ after[:3, :3].T + after[:3, 3]
    seen = at_truth[(local[:, 0] > -0.0449) & (local[:, 1] < 0.0249)]  # the −x and +y sides are hidden
    fresh = PointCloud(seen + rng.normal(0, 0.0008, seen.shape), "box")
    est, reg = register(model, guess, fresh)
    assert reg.registered and reg.fitness > 0.5 and reg.rmse_m < 0.003
    assert reg.correction_m == pytest.approx(math.hypot(0.012, 0.009), abs=0.005)
    assert reg.correction_deg == pytest.approx(6.0, abs=1.0)
    err = registration_error(local, est @ before, after)
    assert err[0] < 0.002 and err[1] < 1.0 and err[2] < 0.002


def test_a_placement_far_from_the_plan_and_turned_is_still_found(rng: np.random.Generator) -> None:
    """The box slipped 8 cm and turned 40° from where the plan put it (the guess): the starts re-centred on the
    fresh cloud and turned find it."""
    local = box_surface((0.10, 0.05, 0.05), 0.004, rng)
    before = motion((0.5, -0.4), 0.025, 0.0)
    model = PointCloud(local @ before[:3, :3].T + before[:3, 3], "brick")
    after = motion((0.6, 0.4), 0.025, 0.3)
    planned = motion((0.66, 0.45), 0.025, 0.3 + math.radians(40))
    at_truth = local @ after[:3, :3].T + after[:3, 3]
    fresh = PointCloud(at_truth[local[:, 1] < 0.0249] + rng.normal(0, 0.0008, (int((local[:, 1] < 0.0249).sum()), 3)))
    est, reg = register(model, planned @ np.linalg.inv(before), fresh)
    assert reg.registered and reg.correction_m > 0.07
    err_m, err_deg, adds = registration_error(local, est @ before, after)
    assert err_m < 0.003 and adds < 0.003 and min(err_deg, 180 - err_deg) < 2.0  # a brick turned by π is the same


def test_a_fresh_cloud_of_something_else_far_away_keeps_the_guess(rng: np.random.Generator) -> None:
    local = box_surface((0.05, 0.05, 0.05), 0.004, rng)
    model = PointCloud(local + [0.5, 0.0, 0.025], "cube")
    guess = motion((0.1, 0.2), 0.0, 0.0)
    elsewhere = PointCloud(local + [0.6 + 2 * MAX_CORRECTION, 0.2, 0.025], "cube")
    est, reg = register(model, guess, elsewhere)
    assert not reg.registered and np.array_equal(est, guess)
    est, reg = register(model, guess, PointCloud(local[:5], "cube"))  # too few points: no registration
    assert not reg.registered and np.array_equal(est, guess) and math.isnan(reg.rmse_m)


def test_registration_error_of_a_round_object_turned_about_its_axis() -> None:
    """A cylinder turned 90° about its axis: the rotation error is 90°, the centre and ADD-S errors ≈ 0; shifted
    by 1 cm, every score says 1 cm."""
    a = np.linspace(0, 2 * math.pi, 90, endpoint=False)
    local = np.column_stack([0.03 * np.cos(a), 0.03 * np.sin(a), np.zeros_like(a)])
    ref = np.eye(4)
    turned = motion((0.0, 0.0), 0.0, math.pi / 2)
    err_m, err_deg, adds = registration_error(local, turned, ref)
    assert err_m == pytest.approx(0.0) and err_deg == pytest.approx(90.0) and adds < 0.002
    err_m, err_deg, adds = registration_error(local, motion((0.01, 0.0), 0.0, 0.0), ref)
    assert err_m == pytest.approx(0.01) and err_deg == pytest.approx(0.0, abs=1e-6) and adds < 0.01


def test_a_guess_that_already_fits_is_not_searched_further(rng: np.random.Generator,
                                                           monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    """The guess's own ICP run fits ≥ 1 − FITNESS_MARGIN, so no other start could be taken: only that run is made
    (an in-hand check of a grasp that held), and the answer is the one the search of every start gives."""
    from jointpnp_cli.mapping import tracking

    local = box_surface((0.09, 0.05, 0.15), 0.004, rng)
    before = motion((0.5, -0.4), 0.075, 0.2)
    model = PointCloud(local[local[:, 0] > -0.0449] @ before[:3, :3].T + before[:3, 3], "box")  # seen before
    after = motion((0.52, -0.38), 0.075, 0.25)
    guess = after @ np.linalg.inv(before)
    at_truth = local @ after[:3, :3].T + after[:3, 3]
    fresh = PointCloud(at_truth + rng.normal(0, 0.0005, at_truth.shape), "box")  # seen all round now
    calls: list[int] = []
    icp = tracking._icp
    monkeypatch.setattr(tracking, "_icp", lambda *a: calls.append(1) or icp(*a))
    est, reg = register(model, guess, fresh)
    assert reg.registered and reg.fitness >= 1.0 - tracking.FITNESS_MARGIN and len(calls) == 1
    src = model.points @ guess[:3, :3].T + guess[:3, 3]
    target = tracking._target(fresh.points)
    runs = [icp(src, target, T0) for T0 in tracking.starts(src, fresh.points)]
    assert len(runs) == len(tracking.START_YAWS) + 1
    assert runs[0][1] >= max(r[1] for r in runs) - tracking.FITNESS_MARGIN  # the full search keeps it too
    np.testing.assert_allclose(est, runs[0][0] @ guess, atol=1e-9)
