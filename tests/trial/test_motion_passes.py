"""The motion stage's two passes over a plan's candidates: a quick one with every search cut to
``motion.quick_checks``, then the full budgets for the candidates that ran out of checks (trial/stages.py).

The motion planner is replaced by a stand-in that knows, per candidate, the budget it needs and the failure it
gives; the real planner's budgets are tested in tests/motion."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.motion.pick_place import MotionFailure
from jointpnp_cli.motion.trajectory import PickPlaceMotion, Segment
from jointpnp_cli.trial import stages
from jointpnp_cli.trial.record import Trial, TrialRecord, TrialStatus

FULL, FULL_FREE = compose([]).motion.constrained_max_checks, compose([]).motion.max_checks


@dataclass(frozen=True)
class Candidate:
    """A plan candidate the stand-in planner solves with ``needs`` checks, else fails for ``reason``."""

    index: int
    needs: int
    reason: str = "no_motion_to_preplace"


@dataclass(frozen=True)
class Plan:
    options: tuple[Candidate, ...]

    def candidates(self) -> tuple[Candidate, ...]:
        return self.options


class Arm:
    robot_spec = None

    def arm_q(self) -> np.ndarray:
        return np.zeros(7)


def motion() -> PickPlaceMotion:
    seg = Segment("s", np.zeros((2, 7)))
    return PickPlaceMotion(0.0, seg, seg, seg, seg, seg, seg)


def run(monkeypatch: pytest.MonkeyPatch, options: tuple[Candidate, ...], *overrides: str
        ) -> tuple[object, list[tuple[int, int]], Trial]:  # fmt: skip
    """The chosen candidate, the planner's calls as (candidate, constrained budget), and the trial."""
    calls: list[tuple[int, int]] = []

    def planner(c: Candidate, request: object, obs: object, start: object, cfg: Config, seed: int, *_: object
                ) -> PickPlaceMotion | MotionFailure:  # fmt: skip
        budget = cfg.motion.constrained_max_checks
        calls.append((c.index, budget))
        assert seed == 5 + c.index and cfg.motion.max_checks == (3000 if budget == 3000 else FULL_FREE)
        return motion() if budget >= c.needs else MotionFailure("transfer", c.reason, "stand-in")

    monkeypatch.setattr(stages, "plan_pick_place", planner)
    cfg = compose([f"pipeline.motion_retries={len(options)}", *overrides])
    trial = Trial(TrialRecord("s", "scene", "joint", 0, 5, TrialStatus.OK))
    chosen = stages._motion(Arm(), None, None, Plan(options), cfg, 5, trial)  # type: ignore[arg-type]
    return chosen, calls, trial


def test_a_candidate_with_a_quick_motion_goes_before_a_better_one_that_needs_the_full_search(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    options = (Candidate(0, FULL), Candidate(1, 100), Candidate(2, 100))
    chosen, calls, trial = run(monkeypatch, options)
    assert chosen == options[1] and calls == [(0, 3000), (1, 3000)]
    assert trial.record.plans_tried == 2 and trial.motion_failures == []  # candidate 0 was not given up for good


def test_the_full_pass_retries_only_candidates_that_ran_out_of_checks(monkeypatch: pytest.MonkeyPatch) -> None:
    options = (Candidate(0, FULL + 1), Candidate(1, FULL + 1, "approach_blocked"), Candidate(2, FULL))
    chosen, calls, trial = run(monkeypatch, options)
    assert chosen == options[2]
    assert calls == [(0, 3000), (1, 3000), (2, 3000), (0, FULL), (2, FULL)]
    assert [f.reason for f in trial.motion_failures] == ["approach_blocked", "no_motion_to_preplace"]
    assert trial.record.plans_tried == 3


def test_without_quick_checks_or_with_one_candidate_every_search_has_its_full_budget(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    options = (Candidate(0, FULL), Candidate(1, 100))
    assert run(monkeypatch, options, "motion.quick_checks=0")[:2] == (options[0], [(0, FULL)])
    assert run(monkeypatch, options[:1])[:2] == (options[0], [(0, FULL)])
    none, calls, trial = run(monkeypatch, (Candidate(0, FULL + 1), Candidate(1, FULL + 1)))
    assert none is None and calls == [(0, 3000), (1, 3000), (0, FULL), (1, FULL)]
    assert [f.reason for f in trial.motion_failures] == ["no_motion_to_preplace"] * 2
