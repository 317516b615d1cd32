"""Training and evaluation of the grasp model: the classifier F by BCE, then the MDN prior by NLL.

Data: a grasp dataset (part a's ``GraspDataset``, or anything with its fields) of V object views and N grasps:
``voxels`` (V, 32, 32, 32) uint8, ``dims`` (V, 3) m, ``view_of_grasp`` (N,) index into the views, ``grasps``
(N, 7) (object frame), ``labels`` (N,) 0/1. Batches are groups of whole views, so the encoder runs once per
view for all its grasps. Augmentation draws one of the 8 box symmetries about z per view and step
(:mod:`jointpnp_cli.grasp.symmetry`). The classifier keeps its best validation-AUC epoch; the prior is then
trained on the frozen encodings of the successful grasps (all 8 symmetries) and keeps its best validation NLL.
"""

from __future__ import annotations

import copy
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import torch
from rich.progress import Progress
from scipy.stats import rankdata
from torch import Tensor

from jointpnp_cli.config import GraspModelConfig, GraspTrainConfig
from jointpnp_cli.grasp.model import GraspModel
from jointpnp_cli.grasp.symmetry import N_SYMMETRIES, transform_dims, transform_grasps, transform_voxels


class GraspData(Protocol):
    """The fields of a grasp dataset that training reads (see the module docstring)."""

    @property
    def voxels(self) -> np.ndarray: ...
    @property
    def dims(self) -> np.ndarray: ...
    @property
    def view_of_grasp(self) -> np.ndarray: ...
    @property
    def grasps(self) -> np.ndarray: ...
    @property
    def labels(self) -> np.ndarray: ...


@dataclass(frozen=True)
class ViewData:
    """A dataset as CPU tensors, with the grasps of view v at ``order[offsets[v]:offsets[v + 1]]``."""

    voxels: Tensor  # (V, 32, 32, 32) uint8
    dims: Tensor  # (V, 3) float32, m
    grasps: Tensor  # (N, 7) float32
    labels: Tensor  # (N,) float32 0/1
    view: Tensor  # (N,) int64
    order: Tensor  # (N,) int64, grasps sorted by view
    offsets: Tensor  # (V + 1,) int64

    @staticmethod
    def from_dataset(ds: GraspData) -> ViewData:
        view = torch.as_tensor(np.asarray(ds.view_of_grasp), dtype=torch.long)
        n_views = len(ds.voxels)
        counts = torch.bincount(view, minlength=n_views)
        offsets = torch.cat([torch.zeros(1, dtype=torch.long), counts.cumsum(0)])
        return ViewData(
            torch.as_tensor(np.asarray(ds.voxels), dtype=torch.uint8),
            torch.as_tensor(np.asarray(ds.dims), dtype=torch.float32),
            torch.as_tensor(np.asarray(ds.grasps), dtype=torch.float32),
            torch.as_tensor(np.asarray(ds.labels), dtype=torch.float32),
            view,
            torch.argsort(view, stable=True),
            offsets,
        )

    @property
    def n_views(self) -> int:
        return int(self.voxels.shape[0])

    @property
    def n_grasps(self) -> int:
        return int(self.grasps.shape[0])

    def grasps_of(self, views: Tensor) -> tuple[Tensor, Tensor]:
        """Grasp indices (M,) of ``views`` (B,) and, for each, its position (M,) in ``views``."""
        parts = [self.order[self.offsets[v] : self.offsets[v + 1]] for v in views.tolist()]
        local = torch.cat([torch.full((len(p),), i, dtype=torch.long) for i, p in enumerate(parts)])
        return torch.cat(parts), local


@dataclass(frozen=True)
class Batch:
    """Views (B, 32, 32, 32) with dims (B, 3) and their grasps (M, 7), labels (M,), view position ``local`` (M,)."""

    voxels: Tensor
    dims: Tensor
    grasps: Tensor
    labels: Tensor
    local: Tensor

    def to(self, device: torch.device) -> Batch:
        return Batch(*(t.to(device) for t in (self.voxels, self.dims, self.grasps, self.labels, self.local)))


def make_batch(data: ViewData, views: Tensor, symmetries: list[int] | None = None) -> Batch:
    """The batch of ``views``; ``symmetries`` (one element per view, or None) transforms each view."""
    idx, local = data.grasps_of(views)
    voxels, dims, grasps = data.voxels[views], data.dims[views], data.grasps[idx]
    if symmetries is not None:
        voxels = torch.stack([transform_voxels(voxels[i], k) for i, k in enumerate(symmetries)])
        dims = torch.stack([transform_dims(dims[i], k) for i, k in enumerate(symmetries)])
        grasps = grasps.clone()
        for i, k in enumerate(symmetries):
            rows = local == i
            grasps[rows] = transform_grasps(grasps[rows], k)
    return Batch(voxels, dims, grasps, data.labels[idx], local)


def iterate_batches(
    data: ViewData, views_per_batch: int, rng: np.random.Generator | None = None, augment: bool = False
) -> Iterator[Batch]:
    """Batches of whole views (shuffled and augmented when ``rng`` is given)."""
    order = rng.permutation(data.n_views) if rng is not None else np.arange(data.n_views)
    for start in range(0, len(order), views_per_batch):
        views = torch.as_tensor(order[start : start + views_per_batch], dtype=torch.long)
        sym = rng.integers(0, N_SYMMETRIES, len(views)).tolist() if (augment and rng is not None) else None
        yield make_batch(data, views, sym)


# ----------------------------------------------------------------------------- metrics


CALIBRATION_BINS = 10  # equal-width bins of the predicted probability for the ECE and the reliability table


def reliability(probs: np.ndarray, labels: np.ndarray, bins: int = CALIBRATION_BINS) -> list[dict[str, float]]:
    """One row per non-empty equal-width bin of the predicted probability: its range, the mean prediction, the
    observed success rate and the count (a reliability diagram's points)."""
    p, y = np.asarray(probs, float), np.asarray(labels, float)
    which = np.minimum((p * bins).astype(int), bins - 1)
    rows = []
    for b in range(bins):
        mask = which == b
        if mask.any():
            rows.append({"low": b / bins, "high": (b + 1) / bins, "predicted": float(p[mask].mean()),
                         "observed": float(y[mask].mean()), "n": int(mask.sum())})  # fmt: skip
    return rows


def expected_calibration_error(probs: np.ndarray, labels: np.ndarray, bins: int = CALIBRATION_BINS) -> float:
    """ECE: the count-weighted mean |observed − predicted| over the reliability bins (NaN without data)."""
    rows = reliability(probs, labels, bins)
    n = sum(r["n"] for r in rows)
    return sum(r["n"] * abs(r["observed"] - r["predicted"]) for r in rows) / n if n else float("nan")


def binary_metrics(probs: np.ndarray, labels: np.ndarray) -> dict[str, Any]:
    """AUC (rank, ties averaged), accuracy at 0.5, Brier score, log loss, expected calibration error and the
    reliability table, counts; NaN AUC for one class."""
    p, y = np.clip(np.asarray(probs, float), 1e-7, 1 - 1e-7), np.asarray(labels, float)
    n_pos, n_neg = int(y.sum()), int(len(y) - y.sum())
    auc = float("nan")
    if n_pos and n_neg:
        ranks = rankdata(p)
        auc = float((ranks[y > 0.5].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))
    return {
        "auc": auc,
        "accuracy": float(np.mean((p >= 0.5) == (y > 0.5))) if len(y) else float("nan"),
        "brier": float(np.mean((p - y) ** 2)) if len(y) else float("nan"),
        "log_loss": float(-np.mean(y * np.log(p) + (1 - y) * np.log(1 - p))) if len(y) else float("nan"),
        "ece": expected_calibration_error(p, y),
        "reliability": reliability(p, y),
        "n": len(y),
        "positive_rate": float(y.mean()) if len(y) else float("nan"),
    }


@torch.no_grad()
def predict(model: GraspModel, data: ViewData, views_per_batch: int = 64) -> np.ndarray:
    """P(success) (N,) of every grasp of ``data``, in the dataset's grasp order."""
    model.eval()
    probs = torch.empty(data.n_grasps)
    for start in range(0, data.n_views, views_per_batch):
        views = torch.arange(start, min(start + views_per_batch, data.n_views))
        idx, _ = data.grasps_of(views)
        b = make_batch(data, views).to(model.device)
        feats = model.classifier.condition(b.voxels, b.dims)
        probs[idx] = model.classifier.logit(feats[b.local], b.grasps).sigmoid().cpu()
    return probs.numpy()


def evaluate(model: GraspModel, data: ViewData) -> dict[str, Any]:
    """Classifier metrics on ``data`` plus the prior's NLL per successful grasp."""
    metrics = binary_metrics(predict(model, data), data.labels.numpy())
    metrics["prior_nll"] = prior_nll(model, data)
    return metrics


# ----------------------------------------------------------------------------- classifier


@dataclass
class History:
    """Per-epoch records of both stages and the chosen epochs."""

    classifier: list[dict[str, float]] = field(default_factory=list)
    prior: list[dict[str, float]] = field(default_factory=list)
    best_epoch: int = -1
    best_prior_epoch: int = -1


def log_line(progress: Progress | None, text: str) -> None:
    """A plain progress line when the bars cannot be drawn (output to a file or a pipe)."""
    if progress is not None and not progress.console.is_terminal:
        progress.console.print(text, highlight=False)


def class_weights(labels: Tensor, mode: str) -> tuple[float, float]:
    """BCE weights (negative, positive): ``balanced`` gives each class half of the total weight."""
    n, n_pos = float(len(labels)), float(labels.sum())
    if mode == "none" or n_pos in (0.0, n):
        return 1.0, 1.0
    return n / (2 * (n - n_pos)), n / (2 * n_pos)


def _schedule(opt: torch.optim.Optimizer, epochs: int, fractions: list[float]) -> torch.optim.lr_scheduler.LRScheduler:
    milestones = sorted({max(1, round(f * epochs)) for f in fractions})
    return torch.optim.lr_scheduler.MultiStepLR(opt, milestones, gamma=0.1)


def train_classifier_epoch(
    model: GraspModel,
    data: ViewData,
    opt: torch.optim.Optimizer,
    tcfg: GraspTrainConfig,
    rng: np.random.Generator,
    weights: tuple[float, float],
    progress: Progress | None = None,
    task: Any = None,
) -> float:
    """One pass over the training views; returns the mean weighted BCE per grasp."""
    model.train()
    total, count = 0.0, 0
    for batch in iterate_batches(data, tcfg.views_per_batch, rng, tcfg.augment):
        b = batch.to(model.device)
        feats = model.classifier.condition(b.voxels, b.dims)
        logits = model.classifier.logit(feats[b.local], b.grasps)
        w = torch.where(b.labels > 0.5, weights[1], weights[0])
        loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, b.labels, weight=w)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        total, count = total + float(loss.detach()) * len(b.labels), count + len(b.labels)
        if progress is not None and task is not None:
            progress.advance(task, len(batch.voxels))
    return total / max(count, 1)


def train_classifier(
    model: GraspModel,
    train: ViewData,
    val: ViewData,
    tcfg: GraspTrainConfig,
    epochs: int,
    history: History,
    progress: Progress | None = None,
) -> None:
    """BCE training of encoder + classifier; restores the weights of the best validation-AUC epoch."""
    rng = np.random.default_rng(tcfg.seed)
    params = [*model.classifier.parameters()]
    opt = torch.optim.AdamW(params, lr=tcfg.lr, weight_decay=tcfg.weight_decay)
    sched = _schedule(opt, epochs, tcfg.lr_decay_at)
    weights = class_weights(train.labels, tcfg.class_weight)
    task = progress.add_task("classifier", total=epochs * train.n_views) if progress else None
    best, best_auc = copy.deepcopy(model.classifier.state_dict()), -1.0
    for epoch in range(epochs):
        start = time.perf_counter()
        loss = train_classifier_epoch(model, train, opt, tcfg, rng, weights, progress, task)
        sched.step()
        val_m = binary_metrics(predict(model, val), val.labels.numpy())
        history.classifier.append(
            {
                "epoch": epoch,
                "train_loss": loss,
                **{f"val_{k}": v for k, v in val_m.items()},
                "time_s": time.perf_counter() - start,
            }
        )
        log_line(progress, f"classifier epoch {epoch + 1}/{epochs}: loss {loss:.4f}, val AUC {val_m['auc']:.3f}")
        auc = val_m["auc"] if np.isfinite(val_m["auc"]) else -val_m["log_loss"]
        if auc > best_auc:
            best, best_auc, history.best_epoch = copy.deepcopy(model.classifier.state_dict()), auc, epoch
    model.classifier.load_state_dict(best)


# ----------------------------------------------------------------------------- prior


@torch.no_grad()
def encode_views(model: GraspModel, data: ViewData, symmetry: int = 0, views_per_batch: int = 64) -> Tensor:
    """Encodings ‖ dims (V, E+3) of every view of ``data`` under box symmetry ``symmetry``, on the model's device."""
    model.eval()
    out = []
    for start in range(0, data.n_views, views_per_batch):
        vox = data.voxels[start : start + views_per_batch]
        vox = torch.stack([transform_voxels(v, symmetry) for v in vox]) if symmetry else vox
        dims = transform_dims(data.dims[start : start + views_per_batch], symmetry)
        out.append(model.classifier.encode(vox.to(model.device), dims.to(model.device)))
    return torch.cat(out) if out else torch.empty(0, model.cfg.feature_dim + 3, device=model.device)


def prior_samples(model: GraspModel, data: ViewData, augment: bool) -> tuple[Tensor, Tensor, Tensor]:
    """Frozen encodings (V·S, E+3), and each successful grasp's encoding row (M,) and grasp (M, 7), S
    symmetries (8 with ``augment``, else 1)."""
    ok = data.labels > 0.5
    encs, rows, grasps = [], [], []
    for k in range(N_SYMMETRIES if augment else 1):
        encs.append(encode_views(model, data, k))
        rows.append(data.view[ok] + k * data.n_views)
        grasps.append(transform_grasps(data.grasps[ok], k))
    dev = model.device
    return torch.cat(encs), torch.cat(rows).to(dev), torch.cat(grasps).to(dev)


@torch.no_grad()
def prior_nll(model: GraspModel, data: ViewData) -> float:
    """Mean −log p (nats, grasp units) of the successful grasps of ``data`` under the prior; NaN if none."""
    enc, rows, grasps = prior_samples(model, data, augment=False)
    if len(rows) == 0:
        return float("nan")
    model.eval()
    return float(-model.prior.condition(enc[rows]).log_prob(grasps).mean())


def train_prior(
    model: GraspModel,
    train: ViewData,
    val: ViewData,
    tcfg: GraspTrainConfig,
    epochs: int,
    history: History,
    progress: Progress | None = None,
) -> None:
    """NLL training of the MDN head on frozen encodings; restores the best validation-NLL epoch."""
    enc, rows, grasps = prior_samples(model, train, tcfg.augment)
    v_enc, v_rows, v_grasps = prior_samples(model, val, augment=False)
    opt = torch.optim.AdamW(model.prior.parameters(), lr=tcfg.prior_lr, weight_decay=tcfg.weight_decay)
    sched = _schedule(opt, epochs, tcfg.lr_decay_at)
    gen = torch.Generator().manual_seed(tcfg.seed)
    task = progress.add_task("prior (MDN)", total=epochs) if progress else None
    best, best_nll = copy.deepcopy(model.prior.state_dict()), float("inf")
    for epoch in range(epochs):
        model.prior.train()
        total = 0.0
        for b in torch.randperm(len(rows), generator=gen).split(tcfg.prior_batch):
            b = b.to(model.device)
            loss = -model.prior.condition(enc[rows[b]]).log_prob(grasps[b]).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(b)
        sched.step()
        model.prior.eval()
        with torch.no_grad():
            nll = float(-model.prior.condition(v_enc[v_rows]).log_prob(v_grasps).mean()) if len(v_rows) else total
        history.prior.append({"epoch": epoch, "train_nll": total / max(len(rows), 1), "val_nll": nll})
        if epoch % 10 == 9 or epoch == epochs - 1:
            log_line(progress, f"prior epoch {epoch + 1}/{epochs}: val NLL {nll:.3f}")
        if nll < best_nll:
            best, best_nll, history.best_prior_epoch = copy.deepcopy(model.prior.state_dict()), nll, epoch
        if progress is not None and task is not None:
            progress.advance(task)
    model.prior.load_state_dict(best)


def fit_model(
    mcfg: GraspModelConfig,
    tcfg: GraspTrainConfig,
    train: ViewData,
    val: ViewData,
    device: torch.device,
    epochs: int | None = None,
    prior_epochs: int | None = None,
    progress: Progress | None = None,
) -> tuple[GraspModel, History]:
    """A new model trained on ``train`` (classifier, then prior), selected on ``val``, in eval mode."""
    torch.manual_seed(tcfg.seed)
    model = GraspModel(mcfg, train.grasps.shape[1]).to(device)  # the grasp's size follows the hand (6 or 7)
    model.norm.fit(train.grasps.to(device))
    history = History()
    train_classifier(model, train, val, tcfg, tcfg.epochs if epochs is None else epochs, history, progress)
    train_prior(model, train, val, tcfg, tcfg.prior_epochs if prior_epochs is None else prior_epochs, history, progress)
    return model.eval(), history
