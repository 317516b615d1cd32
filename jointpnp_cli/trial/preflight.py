"""What a trial needs beyond a valid configuration, checked before any trial starts: the planning methods exist,
the robot's config matches its URDF, the grasp model's checkpoint serves the configuration, and OMPL has the
configured planners. Every problem is returned (none raised), for the commands' one validation pass."""

from __future__ import annotations

from collections.abc import Sequence

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.grasp.model import checkpoint_problems
from jointpnp_cli.planning.methods.registry import METHOD_NAMES
from jointpnp_cli.robot.spec import robot_spec


def method_problems(names: Sequence[str], option: str = "--method") -> list[Problem]:
    """One problem per name that is not a registered planning method."""
    expected = "one of " + ", ".join(METHOD_NAMES)
    return [Problem(option, "method", expected, name) for name in names if name not in METHOD_NAMES]


def planner_problems(cfg: Config) -> list[Problem]:
    """``motion.planner`` and ``motion.constrained_planner`` must name OMPL geometric planners."""
    from ompl import base as ob
    from ompl import geometric as og

    out = []
    for key in ("planner", "constrained_planner"):
        name = getattr(cfg.motion, key)
        kind = getattr(og, name, None) if name else None
        if not (isinstance(kind, type) and issubclass(kind, ob.Planner)):
            expected = "an OMPL geometric planner, e.g. RRTConnect, BKPIECE1, PRM, RRTstar"
            out.append(Problem("config", f"motion.{key}", expected, name))
    return out


def robot_problems(cfg: Config) -> list[Problem]:
    """The robot's config must match its URDF (:func:`~jointpnp_cli.robot.spec.robot_spec`)."""
    try:
        robot_spec(cfg.robot)
    except InputError as exc:
        return exc.problems
    return []


def pipeline_problems(cfg: Config, methods: Sequence[str], option: str = "--method") -> list[Problem]:
    """Every problem that would stop the trials of ``methods`` under ``cfg`` before they plan anything."""
    return method_problems(methods, option) + planner_problems(cfg) + robot_problems(cfg) + checkpoint_problems(cfg)
