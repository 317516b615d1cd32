"""The physics check of a grasp model: optimised grasps against heuristic grasps on held-out objects.

For each of ``n_views`` fresh resting poses of the test split's objects (round-robin over the objects, pose
indices from ``POSE_OFFSET`` so they differ from the data's poses), part a's bench is built and sensed
(:func:`~jointpnp_cli.grasp.trial.build_bench`); then, from the same saved state, with the same trial code
(:func:`~jointpnp_cli.grasp.trial.run_trial`):

* **optimised**: the best of ``n_samples`` MDN samples refined by L-BFGS-B on −log F − w_prior log MDN
  (:func:`~jointpnp_cli.grasp.inference.infer_grasps`), one trial;
* **heuristic**: one grasp of the data sampler (:func:`~jointpnp_cli.grasp.sampler.sample_for_frame`), one trial.

Both methods get the same number of trials on the same poses; the report has both success rates, their
Wilson 95% intervals, the paired counts and an exact McNemar p-value, the grasps that were held through the
lift and shake and those that also survived the transport (the label's last phase), the optimised grasps'
mean predicted probability against their observed rate, a per-object table, and one row per trial.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import torch
from rich.progress import Progress
from scipy.stats import binomtest

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.grasp.config_space import GraspConfig
from jointpnp_cli.grasp.data import data_root, unit_rng
from jointpnp_cli.grasp.inference import infer_grasps
from jointpnp_cli.grasp.model import GraspModel
from jointpnp_cli.grasp.sampler import gripper_of, sample_for_frame
from jointpnp_cli.grasp.splits import grasp_object, object_splits
from jointpnp_cli.grasp.train import log_line
from jointpnp_cli.grasp.trial import GraspBench, build_bench, run_trial
from jointpnp_cli.robot.spec import robot_spec
from jointpnp_cli.scene.generate import PICK_TABLE

POSE_OFFSET = 1000  # check poses are (object, POSE_OFFSET + k): never a data pose
SEED_TAG = 7919  # added to grasp.data.seed for the check's generators


def wilson(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (NaNs for n = 0)."""
    if n == 0:
        return float("nan"), float("nan")
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def mcnemar_p(only_a: int, only_b: int) -> float:
    """Two-sided exact McNemar p-value from the discordant pair counts."""
    n = only_a + only_b
    return 1.0 if n == 0 else float(binomtest(only_a, n, 0.5).pvalue)


def _predicted(model: GraspModel, bench: GraspBench, grasp: np.ndarray) -> float:
    """The model's P(success) of one grasp (6 or 7,) on the bench's sensed view."""
    obs = bench.observation
    with torch.no_grad():
        code = model.condition(
            torch.as_tensor(obs.voxels.occupancy[None]).to(model.device),
            torch.as_tensor(obs.object_frame.dims[None], dtype=torch.float32).to(model.device),
        )
        g = torch.as_tensor(grasp[None], dtype=torch.float32, device=model.device)
        return float(model.log_prob_success(code, g).exp())


def check_view(
    model: GraspModel,
    bench: GraspBench,
    cfg: Config,
    rng: np.random.Generator,
    gen: torch.Generator,
    n_samples: int,
    maxiter: int,
) -> list[dict[str, Any]]:
    """One optimised and one heuristic trial on one bench; a row per trial."""
    data, frame = cfg.grasp.data, bench.observation.object_frame
    table_z = PICK_TABLE.top_z - float(frame.pose.position[2])
    inferred = infer_grasps(
        model, bench.observation.voxels.occupancy, frame.dims, n_samples, gen, maxiter, table_z=table_z
    )
    spec = robot_spec(cfg.robot)
    heuristic = sample_for_frame(frame, PICK_TABLE.top_z, 1, data, rng, hand=gripper_of(spec))[0]
    rows = []
    for method, grasp, prob, infer_s in (
        ("optimized", inferred.grasps[0], float(inferred.success_prob[0]), inferred.time_s),
        ("heuristic", heuristic.grasp.vector(spec.hand.n_preshape), None, 0.0),
    ):
        outcome = run_trial(bench, GraspConfig.from_vector(grasp), data)
        rows.append(
            {
                "method": method,
                "success": bool(outcome.success),
                "failure_phase": outcome.failure_phase,
                "lifted_m": float(outcome.lifted_m),
                "predicted": _predicted(model, bench, grasp) if prob is None else prob,
                "grasp": [float(v) for v in grasp],
                "infer_s": infer_s,
            }
        )
    return rows


def summarize(rows: list[dict[str, Any]], skipped: int) -> dict[str, Any]:
    """Rates, intervals and paired counts of the trial rows (two rows per view, same order)."""
    opt = [r["success"] for r in rows if r["method"] == "optimized"]
    heu = [r["success"] for r in rows if r["method"] == "heuristic"]
    n = len(opt)
    only_opt = sum(a and not b for a, b in zip(opt, heu, strict=True))
    only_heu = sum(b and not a for a, b in zip(opt, heu, strict=True))
    return {
        "n_views": n,
        "n_trials_per_method": n,
        "skipped_views": skipped,
        "optimized_successes": sum(opt),
        "heuristic_successes": sum(heu),
        "optimized_success_rate": sum(opt) / n if n else float("nan"),
        "heuristic_success_rate": sum(heu) / n if n else float("nan"),
        "optimized_ci95": wilson(sum(opt), n),
        "heuristic_ci95": wilson(sum(heu), n),
        "only_optimized": only_opt,
        "only_heuristic": only_heu,
        "mcnemar_p": mcnemar_p(only_opt, only_heu),
        "transport": {m: _transport_row(rows, m) for m in ("optimized", "heuristic")},
        "optimized_mean_predicted": _mean([r["predicted"] for r in rows if r["method"] == "optimized"]),
        "per_object": _per_object(rows),
    }


def _mean(values: list[float]) -> float:
    return float(np.mean(values)) if values else float("nan")


def _transport_row(rows: list[dict[str, Any]], method: str) -> dict[str, int]:
    """Trials of ``method`` held through the lift and shake, and of those the ones that survived the transport."""
    mine = [r for r in rows if r["method"] == method]
    held = sum(r["success"] or r["failure_phase"] == "transport" for r in mine)
    return {"held_before_transport": held, "survived_transport": sum(r["success"] for r in mine)}


def _per_object(rows: list[dict[str, Any]]) -> dict[str, dict[str, int]]:
    """Per object: trials and successes of each method."""
    out: dict[str, dict[str, int]] = {}
    for r in rows:
        if "object" not in r:
            continue
        entry = out.setdefault(r["object"], {"trials": 0, "optimized": 0, "heuristic": 0})
        entry["trials"] += r["method"] == "optimized"
        entry[r["method"]] += bool(r["success"])
    return out


def physics_check(
    model: GraspModel,
    cfg: Config,
    n_views: int,
    n_samples: int,
    maxiter: int,
    progress: Progress | None = None,
    split: str = "test",
) -> dict[str, Any]:
    """Run the check (module docstring) on the objects of ``split`` (``test``: held out; ``val`` for tuning)
    and return :func:`summarize`'s dict plus ``split``, ``trials`` and ``time_s``."""
    start = time.perf_counter()
    data = cfg.grasp.data
    names = object_splits(data)[split]
    rows: list[dict[str, Any]] = []
    skipped = 0
    task = progress.add_task("physics check", total=n_views) if progress else None
    model = model.eval()
    for k in range(n_views):
        name, pose = names[k % len(names)], POSE_OFFSET + k // len(names)
        rng = unit_rng(data.seed + SEED_TAG, name, pose)
        gen = torch.Generator().manual_seed(int(rng.integers(2**31)))
        bench = build_bench(grasp_object(name, data, data_root(cfg) / "meshes"), cfg, rng)
        if bench is None:
            skipped += 1
        else:
            try:
                for row in check_view(model, bench, cfg, rng, gen, n_samples, maxiter):
                    rows.append({"object": name, "pose": pose, **row})
            finally:
                bench.close()
        if progress is not None and task is not None:
            progress.advance(task)
        if k % 10 == 9 or k == n_views - 1:
            done = summarize(rows, skipped)
            log_line(
                progress,
                f"physics check {k + 1}/{n_views}: optimized {done['optimized_successes']}, "
                f"heuristic {done['heuristic_successes']} of {done['n_views']}",
            )
    return {**summarize(rows, skipped), "split": split, "trials": rows, "time_s": time.perf_counter() - start}
