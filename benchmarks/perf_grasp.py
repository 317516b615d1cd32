"""Grasp model performance (issue #4): the planner's grasp cost, value and gradient, after conditioning.

* value + gradient: −log F − 0.5 log MDN for a batch of 64 grasps (one object view, conditioned once), forward
  and backward w.r.t. the grasps; median over runs (target ≤ 10 ms on 2 cores);
* encode: one view through the voxel encoder, the classifier's object branch and the MDN head (median);
* baseline in the same run: the same 64 grasps with the encoder re-run for every grasp (what conditioning saves).

Uses the shipped checkpoint (``checkpoints/grasp_voxel.pt``) when it exists, else a freshly initialised model
of the default architecture (same cost). One torch thread by default: these ops are tiny, and with two threads
torch's OpenMP workers slow down 20–50× whenever another process holds the second core (measured on this
2-core box: 3 ms → 136 ms). Usage: ``.venv/bin/python benchmarks/perf_grasp.py [--reps N]
[--threads N] [--checkpoint PATH]``. The last line is ``grasp: value_grad_ms_64=<…> encode_ms=<…>
checkpoint_mb=<…>``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import torch

from jointpnp_cli.config import GraspModelConfig
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.grasp.model import CheckpointError, GraspModel, load_checkpoint, save_checkpoint


def median_ms(fn: Callable[[], object], reps: int, warmup: int = 10) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(reps):
        start = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def load_model(path: Path) -> tuple[GraspModel, str, float]:
    """The shipped model (or a fresh default one), where it came from, and its checkpoint size in MB."""
    try:
        return load_checkpoint(path), str(path), path.stat().st_size / 1e6
    except CheckpointError:
        model = GraspModel(GraspModelConfig()).eval()
        with tempfile.TemporaryDirectory() as tmp:
            size = save_checkpoint(model, Path(tmp) / "m.pt").stat().st_size / 1e6
        return model, "untrained default architecture (no checkpoint)", size


def inputs(n: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    gen = torch.Generator().manual_seed(0)
    voxels = (torch.rand(1, 32, 32, 32, generator=gen) < 0.08).to(torch.uint8)
    dims = torch.tensor([[0.08, 0.06, 0.2]])
    grasps = torch.randn(n, 7, generator=gen) * torch.tensor([0.05, 0.05, 0.05, 0.5, 0.5, 0.5, 0.3])
    grasps[:, 6] = grasps[:, 6].abs() + 0.5
    return voxels, dims, grasps


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=50)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--checkpoint", type=Path, default=REPO_ROOT / GraspModelConfig().checkpoint)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    model, source, size_mb = load_model(args.checkpoint)
    for p in model.parameters():
        p.requires_grad_(False)
    voxels, dims, grasps = inputs(64)
    print(f"model: {source}; {sum(p.numel() for p in model.parameters())} parameters; threads {args.threads}")

    with torch.no_grad():
        code = model.condition(voxels, dims)

    def value_grad() -> None:
        g = grasps.clone().requires_grad_(True)
        model.cost(code, g).sum().backward()

    def encode() -> None:
        with torch.no_grad():
            model.condition(voxels, dims)

    def per_grasp_encode() -> None:
        g = grasps.clone().requires_grad_(True)
        c = model.condition(voxels.expand(64, -1, -1, -1), dims.expand(64, -1))
        model.cost(c, g).sum().backward()

    vg = median_ms(value_grad, args.reps)
    enc = median_ms(encode, args.reps)
    base = median_ms(per_grasp_encode, max(5, args.reps // 10))
    print(f"value+grad, 64 grasps, conditioned once : {vg:8.2f} ms  (target ≤ 10 ms)")
    print(f"encode one view (encoder + heads)       : {enc:8.2f} ms")
    print(f"baseline: encoder re-run per grasp (64) : {base:8.2f} ms  → conditioning saves ×{base / vg:.1f}")
    print(f"checkpoint size                         : {size_mb:8.2f} MB  (limit 15 MB)")
    ok = math.isfinite(vg) and vg <= 10.0 and size_mb <= 15.0
    print(f"grasp: value_grad_ms_64={vg:.2f} encode_ms={enc:.2f} checkpoint_mb={size_mb:.2f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
