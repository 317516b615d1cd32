"""The planner's answer handed to motion planning, execution and the files: :class:`PickPlacePlan`."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from jointpnp_cli.planning.solver import SolveStatus


@dataclass(frozen=True)
class PickPlacePlan:
    """A planned pick and place, world frame (m, rad); poses are (4, 4) arrays, None where no solution.

    ``q_grasp``/``q_place`` (n_arm,) arm joints, ``preshape`` rad; ``palm_grasp`` = FK(q_grasp), ``palm_place`` =
    FK(q_place); ``palm_in_object`` the grasp in the sensed object frame and ``grasp`` its model vector (7-D, or
    6-D without a preshape); ``object_pick`` the sensed object frame, ``object_place`` the planned one (the
    rigid-grasp coupling);
    ``grasp_probability`` F, ``placement_likelihood`` G = exp(−αH), ``task_cost`` H (m²·…); ``costs`` and
    ``violations`` per term (the joint problem's), ``max_violation``; ``status`` feasible | infeasible |
    no_init | nan | error and ``reason``; ``times`` per stage (s); ``alternatives``: the method's other feasible
    solutions as plans, best first (at most ``pipeline.motion_retries − 1``), to try when this one cannot be
    executed.
    """

    scene: str
    method: str
    status: SolveStatus
    reason: str
    seed: int
    pick: str = ""
    q_grasp: np.ndarray | None = None
    q_place: np.ndarray | None = None
    preshape: float | None = None
    palm_grasp: np.ndarray | None = None
    palm_place: np.ndarray | None = None
    palm_in_object: np.ndarray | None = None
    grasp: np.ndarray | None = None
    object_pick: np.ndarray | None = None
    object_place: np.ndarray | None = None
    grasp_probability: float | None = None
    placement_likelihood: float | None = None
    task_cost: float | None = None
    costs: dict[str, float] = field(default_factory=dict)
    violations: dict[str, float] = field(default_factory=dict)
    max_violation: float | None = None
    iterations: int = 0
    n_inits: int = 0
    stages: dict[str, str] = field(default_factory=dict)
    times: dict[str, float] = field(default_factory=dict)
    alternatives: tuple[PickPlacePlan, ...] = ()

    def __post_init__(self) -> None:  # a plain string (plan.json, a test's replace) becomes its enum
        object.__setattr__(self, "status", SolveStatus(self.status))

    @property
    def feasible(self) -> bool:
        return self.status == SolveStatus.FEASIBLE

    def candidates(self) -> tuple[PickPlacePlan, ...]:
        """This plan and its feasible alternatives, best first (empty when infeasible)."""
        return (self, *self.alternatives) if self.feasible else ()

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict (arrays as nested lists); alternatives are counted, not written."""
        out = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()}
        out.pop("alternatives")
        return out | {"n_alternatives": len(self.alternatives)}
