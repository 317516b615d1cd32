"""The row of one trial (DESIGN §7 ``trials.csv``), shared by the pipeline that fills it and the benchmark
runner and report that write and read it.

``status`` is a :class:`TrialStatus`: ``ok`` (the plan was executed; grasp/place success say how it went),
``plan_failed`` (no feasible plan), ``motion_failed`` (no motion for any tried plan), ``exec_failed`` (the
simulation could not run the motion), ``timeout`` and ``error`` (set by the runner). ``failure_stage`` (a
:class:`FailureStage`) is ``sense``, ``plan``, ``motion``, an execution phase (``close``, ``lift``, ``transfer``,
``descend``, ``place``, …), ``execute`` or ``runner`` (timeouts, dead workers) and ``failure_reason`` a short code — a
:class:`~jointpnp_cli.planning.solver.SolveStatus` (plan), a
:class:`~jointpnp_cli.motion.free.MotionFailureReason`, an :class:`~jointpnp_cli.execution.outcome.OutcomeReason`
or the runner's (``worker_died``, ``exceeded_900s``, …) — both empty on success. The CSV holds their strings.

A sequence task (``task.sequence``: several objects placed one after another on the same world) is one trial:
``grasp_success``/``place_success`` hold for the whole sequence (every step grasped / placed), ``steps``,
``steps_grasped`` and ``steps_placed`` count per step, ``failed_step`` names the step whose failure stopped it,
and the likelihoods are the mean over the steps (0 for a failed one).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

from jointpnp_cli.config.robots import DEFAULT_ROBOT
from jointpnp_cli.execution.outcome import Outcome
from jointpnp_cli.execution.record import Execution
from jointpnp_cli.mapping.scene_model import Agreement
from jointpnp_cli.motion.pick_place import MotionFailure
from jointpnp_cli.motion.trajectory import PickPlaceMotion
from jointpnp_cli.planning.result import PickPlacePlan

if TYPE_CHECKING:
    from jointpnp_cli.trial.in_hand import InHandCheck


class TrialStatus(StrEnum):
    """How far a trial got: ``ok`` (executed; grasp/place success say how it went) or where it stopped."""

    OK = "ok"
    PLAN_FAILED = "plan_failed"
    MOTION_FAILED = "motion_failed"
    EXEC_FAILED = "exec_failed"
    TIMEOUT = "timeout"
    ERROR = "error"


class FailureStage(StrEnum):
    """Where a trial failed: a pipeline stage, an execution phase that the judge names, or the runner."""

    NONE = ""
    SENSE = "sense"
    PLAN = "plan"
    MOTION = "motion"
    TO_PREGRASP = "to_pregrasp"
    APPROACH = "approach"
    CLOSE = "close"
    LIFT = "lift"
    HOLD = "hold"
    TRANSFER = "transfer"
    ADJUST = "adjust"
    DESCEND = "descend"
    TOUCHDOWN = "touchdown"
    LEVEL = "level"
    RELAX = "relax"
    UNLOAD = "unload"
    EASE = "ease"
    OPEN = "open"
    RETRACT = "retract"
    TO_HOME = "to_home"
    SETTLE = "settle"
    PLACE = "place"
    EXECUTE = "execute"
    RUNNER = "runner"


@dataclass(frozen=True)
class TrialRecord:
    """One trial; times in seconds, distances in metres, NaN where a stage did not run."""

    suite: str
    scene: str
    method: str
    repeat: int
    seed: int
    status: TrialStatus
    failure_stage: FailureStage = FailureStage.NONE
    failure_reason: str = ""
    grasp_success: bool = False
    place_success: bool = False
    placement_likelihood: float = 0.0  # G at the achieved pose, 0 when the placement failed
    planned_likelihood: float = math.nan  # G at the planned pose
    target_distance_m: float = math.nan  # achieved object centre to the task target (target tasks)
    grasp_probability: float = math.nan  # F of the planned grasp
    max_violation: float = math.nan
    iterations: int = 0
    sdf_time_s: float = math.nan
    init_time_s: float = math.nan
    solve_time_s: float = math.nan
    plan_time_s: float = math.nan
    motion_time_s: float = math.nan
    exec_time_s: float = math.nan
    total_time_s: float = math.nan
    n_clutter: int = 0
    knocked_over: int = 0  # other objects knocked over during the trial
    plans_tried: int = 0  # feasible plans handed to motion planning
    steps: int = 1  # objects the scene's task places in order (task.sequence; 1 for a single pick and place)
    steps_grasped: int = 0  # steps whose grasp succeeded (a sequence stops at the first failed step)
    steps_placed: int = 0  # steps whose placement succeeded; place_success = all ``steps`` placed
    failed_step: int = -1  # index of the step that failed (-1: none failed)
    release_peak_speed_m_s: float = math.nan  # the pick object's peak speed from touchdown to the end of settling
    release_shift_m: float = math.nan  # its displacement over the same span (m)
    in_hand_shift_m: float = math.nan  # how far the pick object moved in the hand from the close to touchdown (m)
    in_hand_turn_deg: float = math.nan  # … and how far it turned (°): a placement planned for the grasp is off by it
    robot: str = DEFAULT_ROBOT  # conf/robot/<name>.yaml (rows written before robots were data: the iiwa)

    def __post_init__(self) -> None:  # a plain string (a CSV cell) becomes its enum; an unknown one is an error
        object.__setattr__(self, "status", TrialStatus(self.status))
        object.__setattr__(self, "failure_stage", FailureStage(self.failure_stage))

    @property
    def key(self) -> tuple[str, str, str, int]:
        """(suite, scene, method, repeat): a row's identity for resuming."""
        return self.suite, self.scene, self.method, self.repeat

    def to_row(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_row(cls, row: dict[str, str]) -> TrialRecord:
        """A record from a CSV row of strings (missing columns take their defaults)."""
        values: dict[str, Any] = {}
        for f in fields(cls):
            if f.name not in row or row[f.name] is None:
                continue
            raw, kind = row[f.name], str(f.type)
            if kind == "bool":
                values[f.name] = raw.strip().lower() in ("true", "1")
            elif kind == "int":
                values[f.name] = int(float(raw)) if raw != "" else 0
            elif kind == "float":
                values[f.name] = float(raw) if raw != "" else math.nan
            else:
                values[f.name] = raw
        return cls(**values)


COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(TrialRecord))


@dataclass
class Trial:
    """Everything one trial (or one step of a sequence) produced (``record`` is the CSV row). A sequence's trial
    has its ``steps``, each a :class:`Trial` of one object with the model ``check`` made after it; its plan,
    motion and outcome fields are the last step's."""

    record: TrialRecord
    plan: PickPlacePlan | None = None
    motion: PickPlaceMotion | None = None
    motion_failures: list[MotionFailure] = field(default_factory=list)
    in_hand: list[InHandCheck] = field(default_factory=list)  # the checks before the descent
    execution: Execution | None = None
    outcome: Outcome | None = None
    files: list[Path] = field(default_factory=list)
    steps: list[Trial] = field(default_factory=list)
    check: Agreement | None = None
    pick: str = ""
