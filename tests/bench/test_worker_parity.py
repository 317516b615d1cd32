"""One trial is one function of (scene, method, config, seed), whichever process runs it (issue 20): the benchmark's
worker path (the run's scene copy, a forked child, the trial seed) and `pnp plan SCENE seed=S` give the same
record in every non-time column, for a single-object scene and a 2-step sequence; and a trial whose motion
planner is slowed down (as on a loaded machine) plans the same motions."""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from jointpnp_cli.bench.runner import trial_seed
from jointpnp_cli.bench.scenes import load_run_scenes, save_run_scenes
from jointpnp_cli.bench.worker import DEFAULT_TRIAL_FN, TrialTask, run_task
from jointpnp_cli.cli.main import app
from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.motion.checker import MotionChecker
from jointpnp_cli.scene.spec import SceneSpec, load_scene, save_scene
from jointpnp_cli.trial.run import trial

SMALL = ["sim.render.width=160", "sim.render.height=120"]
QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"


def two_cups() -> SceneSpec:
    """``inline_002`` cut to its first two cups on the same world; both are placed with this seed (a sequence stops
    at a failed step, and ``inline_001``'s first cup was lost at 5609745)."""
    scene = load_scene(REPO_ROOT / "scenes" / "inline" / "inline_002.yaml")
    return replace(scene, name="inline_two", task=replace(scene.task, sequence=scene.task.sequence[:2]))


def same(a: dict[str, Any], b: dict[str, Any]) -> list[str]:
    """The keys whose values differ, times and file lists aside (NaN equals NaN)."""

    def eq(x: Any, y: Any) -> bool:
        return (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y)) or x == y

    skip = ("time", "wall", "files")
    return [k for k in a if not any(s in k for s in skip) and not eq(a[k], b.get(k))]


def outcome(folder: Path) -> dict[str, Any]:
    """A trial folder's ``outcome.json`` without what is measured in seconds (execution phases, motion times, the
    in-hand checks' ``time_s``)."""
    data = json.loads((folder / "outcome.json").read_text())
    steps = data.pop("steps") if isinstance(data.get("steps"), list) else []
    drop = ("execution", "motion_times_s", "sdf_check")
    timed = ("time", "wall", "files")

    def untimed(s: Any) -> Any:
        if isinstance(s, list):
            return [untimed(v) for v in s]
        if not isinstance(s, dict):
            return s
        return {k: untimed(v) for k, v in s.items() if not any(t in k for t in timed)}

    data["steps_json"] = [untimed({k: v for k, v in s.items() if k not in drop}) for s in steps]
    return untimed({k: v for k, v in data.items() if k not in drop})


@pytest.mark.sim
@pytest.mark.slow
@pytest.mark.parametrize("make", [lambda: load_scene(QUICKSTART), two_cups], ids=["single", "sequence"])
def test_benchmark_worker_and_pnp_plan_give_the_same_trial(make: Any, tmp_path: Path) -> None:
    scene = make()
    path = tmp_path / f"{scene.name}.yaml"
    save_scene(scene, path)
    seed = trial_seed(0, scene.suite, scene.name, 0)
    cfg = compose(SMALL)
    entries = save_run_scenes(tmp_path / "run", {scene.suite: [(load_scene(path), "test")]})
    copy = load_run_scenes(tmp_path / "run", entries)[scene.suite][0]
    task = TrialTask(scene.suite, copy, "joint", 0, seed, cfg, str(tmp_path / "bench"), DEFAULT_TRIAL_FN, 600)
    record = run_task(task, mode="fork")
    result = CliRunner().invoke(app, ["plan", str(path), "--out", str(tmp_path / "plan"), f"seed={seed}", *SMALL])
    assert result.exit_code in (0, 1), result.output
    plan_out = outcome(tmp_path / "plan")
    assert same(plan_out, outcome(tmp_path / "bench")) == []
    assert plan_out["seed"] == record.seed == seed and plan_out["steps_placed"] == record.steps_placed
    assert len(plan_out["steps_json"]) == len(scene.task.sequence)  # a sequence reaches its second step


@pytest.mark.sim
@pytest.mark.slow
def test_a_slowed_motion_planner_plans_the_same_motions(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """Every validity check of the motion planner 0.2 ms slower (a busy machine): the same record and the same
    motions (the quickstart: the planner's budgets are per motion query, so one step shows it)."""
    scene, cfg = load_scene(QUICKSTART), compose(SMALL)
    plain = trial(scene, "joint", cfg, 7)
    valid = MotionChecker.valid

    def slow(self: MotionChecker, *args: Any, **kwargs: Any) -> bool:
        time.sleep(2e-4)
        return valid(self, *args, **kwargs)

    monkeypatch.setattr(MotionChecker, "valid", slow)
    slowed = trial(scene, "joint", cfg, 7)
    assert plain.motion is not None and len(plain.steps) == len(slowed.steps)
    for a, b in zip([plain, *plain.steps], [slowed, *slowed.steps], strict=True):
        assert same(asdict(a.record), asdict(b.record)) == []
        assert (a.motion is None) == (b.motion is None)
        if a.motion is not None and b.motion is not None:
            for sa, sb in zip(a.motion.segments(), b.motion.segments(), strict=True):
                assert sa.name == sb.name and (sa.q == sb.q).all()
