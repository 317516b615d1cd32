"""One trial (DESIGN §2): build the world → sense → plan → motion (OMPL) → execute (physics) → judge.

:func:`run_trial` returns the :class:`~jointpnp_cli.trial.record.TrialRecord` of ``trials.csv``; :func:`trial` also
keeps the plan, the motion and the outcome, and writes the trial's files when given a folder: ``plan.json``,
``outcome.json``, ``config.yaml`` and the pictures ``scene.png`` (before), ``grasp.png`` / ``place.png`` (the
robot at the planned grasp and placement) and ``final.png`` (after the release and settling).

A sequence task (``task.sequence``: several objects, placed in order on the same world) runs one *step* per
object: sense (the arm is stowed for the cameras) → plan with the :class:`~jointpnp_cli.mapping.scene_model.SceneModel`
kept since the first step (the placed objects' grids moved by their achieved motion, nothing rebuilt; on a stack
the last block is the support) → motion, ending back at home (``to_home``) → execute → judge. Each step's
sensing also checks the model against a rebuild from that fresh sensing around the object placed before
(:func:`agreement`); a final sensing checks the last one. The first failed step stops the sequence. Its files go to
``steps/<k>_<object>/``; the trial's ``outcome.json`` lists the ``steps`` and ``strip.png`` puts their final
pictures side by side (:mod:`jointpnp_cli.trial.sequence`).

When motion planning fails for the best plan, the method's next feasible solutions are tried, best first, up to
``pipeline.motion_retries`` plans in all (the paper's operator re-planned by hand). Every stage is timed.
``outcome.json`` and the console tables come from :mod:`jointpnp_cli.trial.report`.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import replace
from pathlib import Path

import numpy as np

from jointpnp_cli.config.compose import to_yaml
from jointpnp_cli.config.device import torch_threads
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.faults import ERROR_FILE, failed, mark_explosion
from jointpnp_cli.trial.record import Trial, TrialRecord, TrialStatus
from jointpnp_cli.trial.report import write_outcome
from jointpnp_cli.trial.sequence import run_sequence
from jointpnp_cli.trial.stages import picture, plan_to_outcome, sense_step, timed, with_times


def run_trial(
    scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None = None, suite: str = "", repeat: int = 0
) -> TrialRecord:
    """The ``trials.csv`` row of one trial (see :func:`trial`)."""
    return trial(scene, method, cfg, seed, out_dir, suite, repeat).record


def trial(
    scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None = None, suite: str = "", repeat: int = 0
) -> Trial:
    """Plan ``scene`` with ``method`` and execute the plan in PyBullet; files go to ``out_dir`` when given.

    A fault inside the trial is its row, never a crash: an unexpected exception (OMPL, PyBullet, torch, …) gives
    an ``error`` record (:func:`failed`, the traceback in ``<out_dir>/error.txt``), physics that blew up gives
    an ``exec_failed`` record ``exploded`` in the phase where it did (:func:`mark_explosion`). Bad input
    (:class:`~jointpnp_cli.errors.InputError`) is not a fault of the trial and propagates."""
    times: dict[str, float] = {}
    start = time.perf_counter()
    base = TrialRecord(
        suite or scene.suite, scene.name, method, repeat, seed, TrialStatus.OK, n_clutter=n_clutter(scene),
        robot=cfg.robot.name,
    )  # fmt: skip
    result = Trial(base)
    try:
        _run(scene, method, cfg, seed, out_dir, result, times)
    except InputError:
        raise
    except Exception as exc:  # a fault of this trial: a row, not a crashed benchmark
        failed(result, exc, out_dir, len(scene.pick_objects))
    mark_explosion(result)
    times["total"] = time.perf_counter() - start
    if result.steps:  # the stages' times are the steps' sums already
        result.record = replace(result.record, total_time_s=times["total"])
    else:
        result.record = with_times(result.record, times)
    if out_dir is not None:
        _write_outcome(result, out_dir)
    return result


def _run(
    scene: SceneSpec, method: str, cfg: Config, seed: int, out_dir: Path | None, result: Trial,
    times: dict[str, float],
) -> None:  # fmt: skip
    """The trial's work, filling ``result`` (see the module docstring)."""
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "config.yaml").write_text(to_yaml(cfg))
    with timed(times, "world"):
        world = World.build(scene, cfg)
    picks = [o.name for o in scene.pick_objects]
    with world, torch_threads(cfg.planning.threads):
        picture(world, cfg, out_dir, "scene.png", result, times)
        if len(picks) == 1:
            _run_stages(world, scene, picks[0], method, cfg, seed, out_dir, result, times)
        else:
            run_sequence(world, scene, picks, method, cfg, seed, out_dir, result)


def _write_outcome(result: Trial, out_dir: Path) -> None:
    """``outcome.json``; a trial whose results cannot be written says so in ``error.txt`` (its row stays)."""
    try:
        result.files.append(write_outcome(result, out_dir))
    except Exception as exc:
        with (out_dir / ERROR_FILE).open("a", encoding="utf-8") as fh:
            fh.write("writing outcome.json failed:\n" + "".join(traceback.format_exception(exc)))


def _run_stages(
    world: World, scene: SceneSpec, pick: str, method: str, cfg: Config, seed: int, out_dir: Path | None,
    result: Trial, times: dict[str, float],
) -> None:  # fmt: skip
    """sense → plan → motion → execute → judge, filling ``result``; a stage that fails names itself and stops."""
    obs = sense_step(world, cfg, np.random.default_rng(seed), pick, result, times)
    if obs is not None:
        plan_to_outcome(world, scene, obs, method, cfg, seed, out_dir, result, times)


def n_clutter(scene: SceneSpec) -> int:
    """Objects in the scene other than the ones to pick (a record column)."""
    return sum(1 for o in scene.objects if o.role != "pick")
