"""`pnp train-grasp`: generate (or reuse) the grasp data, train both networks, evaluate, check in physics,
write ``<out>/grasp_voxel.pt`` and ``<out>/grasp_voxel.json``.

``--quick`` puts the tiny profile of ``grasp.train.quick`` (model, schedules, check sizes, and a few objects
and grasps of data written under ``<out>/grasp_data``) *before* the user's overrides, so those still win.
"""

from __future__ import annotations

import dataclasses
import json
import math
import platform
import subprocess
import time
from pathlib import Path
from typing import Any

import torch
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.grasp.check import physics_check
from jointpnp_cli.grasp.data import (
    GraspDataset,
    Unit,
    all_units,
    data_root,
    generate,
    is_done,
    load_dataset,
    run_unit,
    shard_path,
)
from jointpnp_cli.grasp.data_physics import check_physics
from jointpnp_cli.grasp.model import GraspModel, checkpoint_path, save_checkpoint
from jointpnp_cli.grasp.splits import SPLITS, object_splits
from jointpnp_cli.grasp.train import History, ViewData, evaluate, fit_model


def quick_overrides(cfg: Config) -> list[str]:
    """Hydra overrides of the ``--quick`` profile (``grasp.train.quick``)."""
    q, h = cfg.grasp.train.quick, cfg.grasp.train.quick.hidden
    model = [
        f"grasp.model.channels=[{','.join(str(c) for c in q.channels)}]",
        f"grasp.model.feature_dim={q.feature_dim}",
    ]
    model += [f"grasp.model.{k}={h}" for k in ("object_hidden", "grasp_hidden", "head_hidden", "prior_hidden")]
    train = [
        f"grasp.train.{k}={getattr(q, k)}"
        for k in ("epochs", "prior_epochs", "check_views", "check_samples", "check_maxiter")
    ]
    train += ["grasp.train.views_per_batch=4", "grasp.train.threads=1"]
    data = [f"grasp.data.{k}={v}" for k, v in q.data.items()]
    return model + train + data


def resolve_config(overrides: list[str], quick: bool, out_dir: Path) -> Config:
    """The config of a run: ``--quick``'s profile first, then the user's overrides; quick data under ``out_dir``."""
    cfg = compose(overrides)
    if not quick:
        return cfg
    cfg = compose(quick_overrides(cfg) + overrides)
    if not any(o.lstrip("+").startswith("grasp.data.out_dir=") for o in overrides):
        data = dataclasses.replace(cfg.grasp.data, out_dir=str(out_dir / "grasp_data"))
        cfg = dataclasses.replace(cfg, grasp=dataclasses.replace(cfg.grasp, data=data))
    return cfg


def generate_data(cfg: Config, quick: bool, workers: int | None) -> None:
    """Every missing shard of the three splits; ``--quick``: only the first ``quick.test_objects`` test objects."""
    if not quick:
        generate(cfg, SPLITS, workers, progress=True)
        return
    generate(cfg, ("train", "val"), workers, progress=True)
    root = data_root(cfg)
    for name in object_splits(cfg.grasp.data)["test"][: cfg.grasp.train.quick.test_objects]:
        unit = Unit("test", name, 0)
        if not is_done(root, unit):
            run_unit(unit, cfg, root)


def git_commit() -> str:
    """``git rev-parse HEAD`` of the repository (``+dirty`` when the tree has changes), or ``unknown``."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, check=True)
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            check=True,
        )
        return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def load_splits(cfg: Config) -> dict[str, GraspDataset]:
    """Train / val / test datasets of ``grasp.data.out_dir``; an empty train or val split is an input error."""
    root = data_root(cfg)
    check_physics(cfg, root)
    configured = {shard_path(root, unit) for unit in all_units(cfg, SPLITS)}
    sets = {s: load_dataset(root, s, only=configured) for s in SPLITS}
    for split in ("train", "val"):
        if len(sets[split]) == 0:
            raise InputError.single(
                str(root / split),
                "grasp data",
                "shards of simulated grasps (run `pnp train-grasp` without --skip-data to generate them)",
                "none found",
            )
    return sets


def data_counts(sets: dict[str, GraspDataset]) -> dict[str, Any]:
    """Grasp, view, object and success counts per split, and the object names."""
    out: dict[str, Any] = {"n_grasps": sum(len(d) for d in sets.values())}
    for split, d in sets.items():
        out[f"n_{split}_grasps"] = len(d)
        out[f"n_{split}_views"] = d.n_views
        out[f"n_{split}_objects"] = len(set(d.objects.tolist()))
        out[f"{split}_success_rate"] = float(d.labels.mean()) if len(d) else float("nan")
    out["objects"] = {split: sorted(set(d.objects.tolist())) for split, d in sets.items()}
    return out


def _progress(console: Console) -> Progress:
    cols = (
        TextColumn("{task.description:<14}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    return Progress(*cols, console=console, transient=False)


def _clean(value: Any) -> Any:
    """JSON-safe: NaN/inf → None, tuples → lists, recursively."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    return value


def report(
    cfg: Config,
    counts: dict[str, Any],
    metrics: dict[str, dict[str, float]],
    check: dict[str, Any],
    history: History,
    timings: dict[str, float],
    quick: bool,
    device: torch.device,
) -> dict[str, Any]:
    """The JSON written next to the checkpoint (all required keys at the top level)."""
    return _clean(
        {
            "n_grasps": counts["n_grasps"],
            "n_train_objects": counts["n_train_objects"],
            "test_auc": metrics["test"]["auc"],
            "test_accuracy": metrics["test"]["accuracy"],
            "val_auc": metrics["val"]["auc"],
            "val_accuracy": metrics["val"]["accuracy"],
            "optimized_success_rate": check["optimized_success_rate"],
            "heuristic_success_rate": check["heuristic_success_rate"],
            "quick": quick,
            "data": counts,
            "metrics": metrics,
            "physics_check": check,
            "history": dataclasses.asdict(history),
            "timings_s": timings,
            "config": {
                "model": dataclasses.asdict(cfg.grasp.model),
                "train": dataclasses.asdict(cfg.grasp.train),
                "data": dataclasses.asdict(cfg.grasp.data),
            },
            "robot": cfg.robot.name,
            "git_commit": git_commit(),
            "torch_version": torch.__version__,
            "python": platform.python_version(),
            "device": str(device),
            "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        }
    )


def summary_table(result: dict[str, Any]) -> Table:
    table = Table("", "value", title="grasp model")
    m, c = result["metrics"], result["physics_check"]
    for split in ("val", "test"):
        table.add_row(
            f"{split} AUC / accuracy / Brier",
            " / ".join("-" if m[split][k] is None else f"{m[split][k]:.3f}" for k in ("auc", "accuracy", "brier")),
        )
        table.add_row(
            f"{split} expected calibration error", "-" if m[split].get("ece") is None else f"{m[split]['ece']:.3f}"
        )
    for method in ("optimized", "heuristic"):
        t = c["transport"][method]
        held = f"{t['held_before_transport']} / {t['survived_transport']} of {c['n_trials_per_method']}"
        table.add_row(f"physics: {method} (held before / after transport)", held)
    table.add_row("physics: optimised predicted / observed", f"{c['optimized_mean_predicted']:.3f} / "
                  f"{c['optimized_success_rate']:.3f}")  # fmt: skip
    table.add_row("grasps (train / all)", f"{result['data']['n_train_grasps']} / {result['n_grasps']}")
    return table


def train_grasp(
    out_dir: Path | None, quick: bool, workers: int | None, skip_data: bool, overrides: list[str], console: Console
) -> dict[str, Any]:
    """`pnp train-grasp`: the whole run (module docstring); returns the JSON report. ``out_dir`` defaults to
    the folder of ``grasp.model.checkpoint`` (``checkpoints/`` of the repository)."""
    out_dir = out_dir or checkpoint_path(compose(overrides).grasp.model).parent
    cfg = resolve_config(overrides, quick, out_dir)
    tcfg, device, timings = cfg.grasp.train, torch_device(cfg), {}
    if tcfg.threads > 0:
        torch.set_num_threads(tcfg.threads)
    start = time.perf_counter()
    if not skip_data:
        console.print(f"grasp data → {data_root(cfg)}")
        generate_data(cfg, quick, workers)
    timings["data_s"] = time.perf_counter() - start
    sets = load_splits(cfg)
    counts = data_counts(sets)
    views = {s: ViewData.from_dataset(d) for s, d in sets.items()}
    console.print(f"training on {counts['n_train_grasps']} grasps of {counts['n_train_objects']} objects ({device})")
    with _progress(console) as progress:
        t0 = time.perf_counter()
        model, history = fit_model(cfg.grasp.model, tcfg, views["train"], views["val"], device, progress=progress)
        timings["train_s"] = time.perf_counter() - t0
        metrics = {s: evaluate(model, views[s]) for s in SPLITS if views[s].n_grasps}
        metrics.setdefault("test", {"auc": float("nan"), "accuracy": float("nan")})
        t0 = time.perf_counter()
        check = physics_check(model, cfg, tcfg.check_views, tcfg.check_samples, tcfg.check_maxiter, progress)
        timings["check_s"] = time.perf_counter() - t0
    timings["total_s"] = time.perf_counter() - start
    return write_outputs(
        model, cfg, out_dir, report(cfg, counts, metrics, check, history, timings, quick, device), console
    )


def write_outputs(
    model: GraspModel, cfg: Config, out_dir: Path, result: dict[str, Any], console: Console
) -> dict[str, Any]:
    """Write the checkpoint and its JSON into ``out_dir``; adds ``checkpoint_mb`` to the report."""
    name = Path(cfg.grasp.model.checkpoint).name
    meta = {
        k: result[k]
        for k in (
            "n_grasps",
            "n_train_objects",
            "test_auc",
            "optimized_success_rate",
            "heuristic_success_rate",
            "git_commit",
            "created",
        )
    }
    path = save_checkpoint(model, out_dir / name, meta, cfg.robot.name)
    result["checkpoint"] = _relative(path)
    result["checkpoint_mb"] = path.stat().st_size / 1e6
    json_path = path.with_suffix(".json")
    json_path.write_text(json.dumps(result, indent=2) + "\n")
    console.print(summary_table(result))
    console.print(f"wrote {path} ({result['checkpoint_mb']:.2f} MB) and {json_path}")
    return result


def _relative(path: Path) -> str:
    """``path`` relative to the repository when it lies inside it (no machine paths in committed metadata)."""
    from jointpnp_cli.config.paths import REPO_ROOT

    try:
        return str(path.resolve().relative_to(REPO_ROOT))
    except ValueError:
        return str(path)
