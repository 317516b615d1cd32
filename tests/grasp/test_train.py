"""Grasp-model training, augmentation, inference, the physics-check summary and `pnp train-grasp --quick`."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch
from grasp_synthetic import synthetic_dataset
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.config import GraspModelConfig, GraspTrainConfig
from jointpnp_cli.geometry import euler_to_matrix_t, matrix_to_euler_t
from jointpnp_cli.grasp.check import mcnemar_p, summarize, wilson
from jointpnp_cli.grasp.command import resolve_config
from jointpnp_cli.grasp.inference import around, grasp_bounds, infer_grasps
from jointpnp_cli.grasp.model import load_checkpoint
from jointpnp_cli.grasp.symmetry import (
    N_SYMMETRIES,
    symmetry_matrix,
    transform_dims,
    transform_grasps,
    transform_voxels,
)
from jointpnp_cli.grasp.train import (
    ViewData,
    binary_metrics,
    class_weights,
    evaluate,
    expected_calibration_error,
    fit_model,
    iterate_batches,
    reliability,
)

SMALL = GraspModelConfig(
    channels=[4, 8, 8], feature_dim=16, object_hidden=32, grasp_hidden=32, head_hidden=32, prior_hidden=32
)


@pytest.fixture(scope="module")
def tiny() -> tuple[ViewData, ViewData]:
    return (
        ViewData.from_dataset(synthetic_dataset(24, 2, 20, seed=0)),
        ViewData.from_dataset(synthetic_dataset(4, 2, 20, seed=1, split="val")),
    )


# ----------------------------------------------------------------------------- symmetries


def test_matrix_to_euler_inverts_euler_to_matrix() -> None:
    rpy = torch.tensor([[0.3, -0.7, 2.5], [-2.0, 1.2, -0.4], [1.0, 0.0, 3.0]], dtype=torch.float64)
    assert torch.allclose(matrix_to_euler_t(euler_to_matrix_t(rpy)), rpy, atol=1e-12)


@pytest.mark.parametrize("k", range(N_SYMMETRIES))
def test_symmetry_moves_voxels_dims_and_grasps_together(k: int) -> None:
    vox = torch.zeros(32, 32, 32, dtype=torch.uint8)
    vox[25, 10, 5] = 1
    centre = torch.tensor([25.0, 10.0, 5.0]) + 0.5 - 16  # voxel centre in units of the voxel edge
    moved = transform_voxels(vox, k).nonzero()[0].float() + 0.5 - 16
    s = symmetry_matrix(k)
    assert torch.allclose(moved, s @ centre)
    dims = torch.tensor([0.1, 0.2, 0.3])
    assert torch.allclose(transform_dims(dims, k), (s.abs() @ dims))
    g = torch.tensor([[0.1, 0.02, 0.03, 0.3, 0.4, 0.5, 0.7]], dtype=torch.float64)
    h = transform_grasps(g, k)
    rot, rot_h = euler_to_matrix_t(g[:, 3:6])[0], euler_to_matrix_t(h[:, 3:6])[0]
    s64 = s.double()
    assert torch.allclose(h[0, :3], s64 @ g[0, :3]) and h[0, 6] == g[0, 6]
    assert torch.allclose(rot_h[:, 0], s64 @ rot[:, 0]) and torch.allclose(rot_h[:, 2], s64 @ rot[:, 2])
    assert torch.det(rot_h) == pytest.approx(1.0)


# ----------------------------------------------------------------------------- data and metrics


def test_batches_group_whole_views(tiny: tuple[ViewData, ViewData]) -> None:
    train, _ = tiny
    seen = []
    for batch in iterate_batches(train, 5, np.random.default_rng(0), augment=True):
        assert len(batch.voxels) <= 5 and batch.local.max() < len(batch.voxels)
        assert len(batch.grasps) == len(batch.labels) == len(batch.local)
        seen.append(len(batch.grasps))
    assert sum(seen) == train.n_grasps


def test_binary_metrics_known_values() -> None:
    m = binary_metrics(np.array([0.9, 0.8, 0.3, 0.2]), np.array([1, 0, 1, 0]))
    assert m["auc"] == pytest.approx(0.75) and m["accuracy"] == pytest.approx(0.5)
    assert m["brier"] == pytest.approx((0.01 + 0.64 + 0.49 + 0.04) / 4)
    assert math.isnan(binary_metrics(np.array([0.5, 0.6]), np.array([1, 1]))["auc"])
    assert class_weights(torch.tensor([1.0, 0.0, 0.0, 0.0]), "balanced") == pytest.approx((4 / 6, 2.0))
    assert class_weights(torch.tensor([1.0, 0.0]), "none") == (1.0, 1.0)


def test_training_learns_the_synthetic_rule(tiny: tuple[ViewData, ViewData]) -> None:
    train, val = tiny
    tcfg = GraspTrainConfig(epochs=10, prior_epochs=5, views_per_batch=2, lr=3e-3)
    model, history = fit_model(SMALL, tcfg, train, val, torch.device("cpu"))
    assert len(history.classifier) == 10 and len(history.prior) == 5
    assert 0 <= history.best_epoch < 10
    assert history.prior[-1]["train_nll"] < history.prior[0]["train_nll"]
    metrics = evaluate(model, val)
    assert metrics["auc"] > 0.8, metrics
    assert math.isfinite(metrics["prior_nll"])


# ----------------------------------------------------------------------------- inference


def test_inference_improves_the_cost_and_respects_bounds(tiny: tuple[ViewData, ViewData]) -> None:
    train, val = tiny
    model, _ = fit_model(
        SMALL, GraspTrainConfig(epochs=2, prior_epochs=3, views_per_batch=4), train, val, torch.device("cpu")
    )
    dims = val.dims[0].numpy()
    table_z = -dims[2] / 2
    out = infer_grasps(
        model, val.voxels[0].numpy(), dims, 4, torch.Generator().manual_seed(0), maxiter=20, table_z=table_z
    )
    assert out.grasps.shape == (4, 7) and np.all(np.diff(out.costs) >= 0)
    for lo_hi, col in zip(grasp_bounds(dims, table_z=table_z), out.grasps.T, strict=True):
        lo, hi = (-np.inf if lo_hi[0] is None else lo_hi[0]), (np.inf if lo_hi[1] is None else lo_hi[1])
        assert np.all(col >= lo - 1e-9) and np.all(col <= hi + 1e-9)
    code = model.double().condition(val.voxels[:1], val.dims[:1].double())
    with torch.no_grad():
        start_cost = model.cost(code, torch.as_tensor(out.initial, dtype=torch.float64)).numpy()
    assert out.costs.sum() < start_cost.sum() and out.costs[0] <= start_cost.min() + 1e-6
    assert out.best.preshape == pytest.approx(out.grasps[0, 6])


def test_trust_region_narrows_the_bounds() -> None:
    bounds = grasp_bounds(np.array([0.1, 0.1, 0.2]), table_z=-0.1)
    x0 = np.array([0.0, 0.0, 0.15, 0.0, 1.5, 0.0, 0.3])
    narrow = around(x0, bounds, (0.05, 0.1))
    assert narrow[2] == pytest.approx((0.10, 0.20)) and narrow[4] == pytest.approx((1.4, 1.6))
    assert narrow[6] == bounds[6] == (0.0, math.pi / 2)
    assert around(x0, bounds, None) is bounds


# ----------------------------------------------------------------------------- physics-check summary


def test_wilson_and_mcnemar() -> None:
    lo, hi = wilson(8, 10)
    assert 0.44 < lo < 0.5 and 0.94 < hi < 0.97
    assert mcnemar_p(0, 0) == 1.0 and mcnemar_p(6, 0) == pytest.approx(2 / 64)
    views = [(True, "", False, "transport"), (True, "", True, ""), (False, "lift", False, "transport")]
    rows = [
        {"object": f"o{k % 2}", "method": m, "success": s, "failure_phase": f, "predicted": 0.9}
        for k, (a, fa, b, fb) in enumerate(views)
        for m, s, f in (("optimized", a, fa), ("heuristic", b, fb))
    ]
    out = summarize(rows, skipped=1)
    assert out["optimized_success_rate"] == pytest.approx(2 / 3) and out["heuristic_success_rate"] == pytest.approx(
        1 / 3
    )
    assert out["only_optimized"] == 1 and out["only_heuristic"] == 0 and out["skipped_views"] == 1
    # held through lift and shake, then lost or turned in the transport
    assert out["transport"]["optimized"] == {"held_before_transport": 2, "survived_transport": 2}
    assert out["transport"]["heuristic"] == {"held_before_transport": 3, "survived_transport": 1}
    assert out["per_object"] == {"o0": {"trials": 2, "optimized": 1, "heuristic": 0},
                                 "o1": {"trials": 1, "optimized": 1, "heuristic": 1}}  # fmt: skip
    assert out["optimized_mean_predicted"] == pytest.approx(0.9)


def test_calibration_error_and_reliability_table() -> None:
    probs = np.array([0.05, 0.15, 0.15, 0.95, 0.95, 0.95, 0.95])
    labels = np.array([0, 0, 1, 1, 1, 1, 0])
    table = reliability(probs, labels)
    assert [(r["low"], r["n"]) for r in table] == [(0.0, 1), (0.1, 2), (0.9, 4)]
    assert table[1]["observed"] == pytest.approx(0.5) and table[2]["predicted"] == pytest.approx(0.95)
    # |0 − 0.05|·1 + |0.5 − 0.15|·2 + |0.75 − 0.95|·4, over 7
    assert expected_calibration_error(probs, labels) == pytest.approx((0.05 + 0.7 + 0.8) / 7)
    assert expected_calibration_error(labels.astype(float), labels) == 0.0  # certain and right


# ----------------------------------------------------------------------------- the command


def test_quick_profile_comes_before_user_overrides(tmp_path: Path) -> None:
    cfg = resolve_config(["grasp.train.epochs=7"], True, tmp_path)
    assert cfg.grasp.train.epochs == 7 and cfg.grasp.model.channels == [4, 8, 8]
    assert cfg.grasp.data.out_dir == str(tmp_path / "grasp_data") and cfg.grasp.data.poses == 1
    assert resolve_config([], False, tmp_path).grasp.model.channels == [16, 32, 32]


def test_skip_data_without_data_exits_2_naming_the_folder(tmp_path: Path) -> None:
    data = tmp_path / "no_data"
    result = CliRunner().invoke(
        app, ["train-grasp", "--skip-data", "--out", str(tmp_path), f"grasp.data.out_dir={data}"]
    )
    assert result.exit_code == 2, result.output
    assert str(data / "train") in result.output and "--skip-data" in result.output
    assert "Traceback" not in result.output


@pytest.mark.slow
@pytest.mark.sim
@pytest.mark.parametrize(
    ("robot", "name", "dim"), [("iiwa7_reflex", "grasp_voxel", 7), ("panda", "grasp_voxel_panda", 6)]
)
def test_train_grasp_quick_end_to_end(tmp_path: Path, robot: str, name: str, dim: int) -> None:
    """The whole `pnp train-grasp` for each robot: its floating hand's grasps, a model of its grasp size, a
    checkpoint named after it that records it."""
    args = ["train-grasp", "--quick", "--out", str(tmp_path), "--workers", "2", f"robot={robot}"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    report = json.loads((tmp_path / f"{name}.json").read_text())
    assert report["robot"] == robot
    for key in (
        "n_grasps",
        "n_train_objects",
        "test_auc",
        "optimized_success_rate",
        "heuristic_success_rate",
        "git_commit",
        "torch_version",
        "config",
        "metrics",
        "physics_check",
        "timings_s",
    ):
        assert key in report, key
    assert report["n_grasps"] > 0 and report["n_train_objects"] >= 2
    check = report["physics_check"]
    assert check["n_trials_per_method"] + check["skipped_views"] == 1
    assert len(check["trials"]) == 2 * check["n_trials_per_method"]
    model = load_checkpoint(tmp_path / f"{name}.pt")
    assert model.cfg.channels == [4, 8, 8] and model.norm.dim == dim
    assert (tmp_path / "grasp_data" / "train").is_dir()
