"""Faults inside a trial become its row: an exception is an ``error`` record naming the stage where it was raised
(traceback in ``error.txt``), physics that blew up is an ``exec_failed`` record ``exploded`` in its phase; bad
input still propagates as an InputError."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.errors import InputError
from jointpnp_cli.execution.record import Execution, PhaseRecord
from jointpnp_cli.geometry import Pose
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.trial import run as trial_run
from jointpnp_cli.trial.faults import explosion, mark_explosion, phase_stage, stage_of
from jointpnp_cli.trial.record import FailureStage, Trial, TrialRecord, TrialStatus

QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"


def raiser_in(module: str, exc: BaseException) -> Callable[..., Any]:
    """A function defined in module ``module`` (its frames say so) that raises ``exc``."""
    namespace: dict[str, Any] = {"__name__": module, "exc": exc}
    exec("def boom(*args, **kwargs):\n    raise exc\n", namespace)
    return namespace["boom"]


def record() -> TrialRecord:
    return TrialRecord("s", "scene", "joint", 0, 7, TrialStatus.OK)


def caught(fn: Callable[[], None]) -> BaseException:
    try:
        fn()
    except Exception as exc:
        return exc
    raise AssertionError("nothing raised")


@pytest.mark.parametrize(
    ("module", "stage"),
    [("jointpnp_cli.perception.sense", "sense"), ("jointpnp_cli.mapping.sdf_grid", "plan"),
     ("jointpnp_cli.planning.solver", "plan"), ("jointpnp_cli.motion.free", "motion"),
     ("jointpnp_cli.execution.outcome", "execute")],
)  # fmt: skip
def test_the_deepest_stage_frame_names_the_stage(module: str, stage: str) -> None:
    inner = raiser_in(module, RuntimeError("deep"))
    namespace: dict[str, Any] = {"__name__": "jointpnp_cli.motion.pick_place", "inner": inner}
    exec("def call():\n    inner()\n", namespace)  # motion calls into the stage that raises
    assert stage_of(caught(namespace["call"]), Trial(record())) == stage


def test_frames_of_shared_packages_name_no_stage() -> None:
    in_sim = raiser_in("jointpnp_cli.sim.world", RuntimeError("pybullet.error: not connected"))
    namespace: dict[str, Any] = {"__name__": "jointpnp_cli.perception.sense", "inner": in_sim}
    exec("def call():\n    inner()\n", namespace)  # sensing calls the simulator, which raises
    assert stage_of(caught(namespace["call"]), Trial(record())) == FailureStage.SENSE


def test_without_a_stage_frame_the_plan_decides() -> None:
    exc = caught(raiser_in("jointpnp_cli.sim.world", RuntimeError("pybullet")))
    assert stage_of(exc, Trial(record())) == FailureStage.PLAN
    assert stage_of(exc, Trial(record(), plan=object())) == FailureStage.EXECUTE  # type: ignore[arg-type]


class FakeWorld:
    """Stands in for the PyBullet world: these tests are about the record, not the simulation."""

    def __enter__(self) -> FakeWorld:
        return self

    def __exit__(self, *args: Any) -> None:
        return None


@pytest.fixture
def fake_world(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(trial_run.World, "build", staticmethod(lambda scene, cfg: FakeWorld()))
    monkeypatch.setattr(trial_run, "picture", lambda *args: None)


@pytest.mark.usefixtures("fake_world")
def test_an_exception_in_a_trial_is_an_error_row_with_its_traceback(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    boom = raiser_in("jointpnp_cli.motion.free", RuntimeError("OMPL: no valid start state"))
    monkeypatch.setattr(trial_run, "_run_stages", boom)
    result = trial_run.trial(load_scene(QUICKSTART), "joint", compose(), 7, tmp_path, "suite", 2)
    rec = result.record
    assert (rec.status, rec.failure_stage, rec.failure_reason) == ("error", "motion", "exception")
    assert (rec.suite, rec.repeat, rec.seed) == ("suite", 2, 7) and not rec.grasp_success
    assert rec.total_time_s >= 0
    text = (tmp_path / "error.txt").read_text()
    assert "Traceback" in text and "RuntimeError: OMPL: no valid start state" in text
    assert json.loads((tmp_path / "outcome.json").read_text())["status"] == "error"
    assert tmp_path / "error.txt" in result.files
    assert trial_run.run_trial(load_scene(QUICKSTART), "joint", compose(), 7).status == "error"  # no folder


@pytest.mark.usefixtures("fake_world")
def test_bad_input_inside_a_trial_still_propagates(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(trial_run, "_run_stages", raiser_in("jointpnp_cli.planning.plan", InputError([])))
    with pytest.raises(InputError):
        trial_run.trial(load_scene(QUICKSTART), "joint", compose(), 7)


# ----------------------------------------------------------------------------- exploded physics


def phase(name: str, speed: float = 0.1, position: tuple[float, ...] = (0.5, 0.0, 0.1)) -> PhaseRecord:
    poses = {"pick": Pose(np.array(position), np.array([0.0, 0.0, 0.0, 1.0]))}
    return PhaseRecord(name, 1.0, 0.1, poses, (), 0.0, 0.0, 0.0, 0.0, speed)


def execution(*phases: PhaseRecord, final: tuple[float, ...] = (0.5, 0.0, 0.1)) -> Execution:
    poses = {"pick": Pose(np.array(final), np.array([0.0, 0.0, 0.0, 1.0]))}
    return Execution("pick", 0.0, poses, phases, poses, explosion_speed=5.0)


def test_explosion_names_the_first_phase_that_blew_up() -> None:
    calm = [phase("approach"), phase("close"), phase("lift")]
    assert explosion(execution(*calm)) is None and explosion(None) is None
    assert explosion(execution(calm[0], phase("close", speed=40.0), phase("lift", speed=90.0))) == "close"
    assert explosion(execution(calm[0], phase("lift", speed=math.nan))) == "lift"
    assert explosion(execution(calm[0], phase("transfer", position=(math.nan, 0.0, 0.0)))) == "transfer"
    assert explosion(execution(*calm, final=(0.0, math.inf, 0.0))) == "lift"


def test_an_exploded_execution_is_an_exec_failed_row_in_its_phase() -> None:
    result = Trial(record(), execution=execution(phase("approach"), phase("transfer", speed=12.0)))
    result.record = replace_record(result.record, grasp_success=True, place_success=True, placement_likelihood=0.9)
    mark_explosion(result)
    rec = result.record
    assert (rec.status, rec.failure_stage, rec.failure_reason) == ("exec_failed", "transfer", "exploded")
    assert not rec.grasp_success and not rec.place_success and rec.placement_likelihood == 0.0
    assert phase_stage("retract") == "retract" and phase_stage("settle") == "settle" and phase_stage("lift") == "lift"
    assert phase_stage("a_new_phase") == "execute"


def test_a_sequence_names_the_step_that_blew_up() -> None:
    ok = Trial(replace_record(record(), steps_grasped=1, steps_placed=1, place_success=True),
               execution=execution(phase("lift")))  # fmt: skip
    bad = Trial(record(), execution=execution(phase("lift"), phase("descend", position=(0.0, math.nan, 0.0))))
    result = Trial(replace_record(record(), steps=3), steps=[ok, bad])
    mark_explosion(result)
    rec = result.record
    assert (rec.failure_stage, rec.failure_reason, rec.failed_step, rec.steps_placed) == ("descend", "exploded", 1, 1)


@pytest.mark.usefixtures("fake_world")
def test_exploded_physics_wins_over_the_exception_it_caused(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """NaN poses can make the judge raise: the row says the physics exploded (the traceback is kept)."""
    blown = execution(phase("approach"), phase("close", position=(math.nan, 0.0, 0.0)))

    def stages(world: Any, scene: Any, pick: str, method: str, cfg: Any, seed: int, out: Any, result: Trial,
               times: Any) -> None:  # fmt: skip
        result.execution = blown
        raiser_in("jointpnp_cli.execution.outcome", ValueError("cannot judge NaN"))()

    monkeypatch.setattr(trial_run, "_run_stages", stages)
    rec = trial_run.trial(load_scene(QUICKSTART), "joint", compose(), 7, tmp_path).record
    assert (rec.status, rec.failure_stage, rec.failure_reason) == ("exec_failed", "close", "exploded")
    assert "cannot judge NaN" in (tmp_path / "error.txt").read_text()


def replace_record(rec: TrialRecord, **changes: Any) -> TrialRecord:
    from dataclasses import replace

    return replace(rec, **changes)


@pytest.mark.sim
def test_a_planner_exception_in_a_real_trial_is_a_row(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """The real world and sensing run; the planner raises (as a solver bug or a torch error would)."""
    from jointpnp_cli.trial import stages

    monkeypatch.setattr(stages, "plan_observed", raiser_in("jointpnp_cli.planning.plan", FloatingPointError("nan")))
    cfg = compose(["sim.render.width=160", "sim.render.height=120"])
    result = trial_run.trial(load_scene(QUICKSTART), "joint", cfg, 3, tmp_path)
    rec = result.record
    assert (rec.status, rec.failure_stage, rec.failure_reason) == ("error", "plan", "exception")
    assert not math.isnan(rec.total_time_s) and (tmp_path / "scene.png").is_file()
    assert "FloatingPointError: nan" in (tmp_path / "error.txt").read_text()
