"""Configuration: dataclass schemas for every config group, registered in Hydra's ConfigStore.

``compose(overrides)`` reads ``conf/config.yaml`` with Hydra's compose API, checks every value
against these schemas and returns a typed :class:`Config`. Any problem — an unknown key, a value
of the wrong type, a value out of range, a malformed override — becomes an :class:`InputError`.
"""

from __future__ import annotations

from jointpnp_cli.config.check import check
from jointpnp_cli.config.compose import compose, compose_dict, to_config, to_yaml
from jointpnp_cli.config.device import torch_device, torch_threads
from jointpnp_cli.config.paths import CONF_DIR, REPO_ROOT
from jointpnp_cli.config.schema.grasp import (
    GraspConfigGroup,
    GraspDataConfig,
    GraspModelConfig,
    GraspQuickConfig,
    GraspTrainConfig,
)
from jointpnp_cli.config.schema.motion import ExecutionConfig, MotionConfig, OutcomeConfig, PipelineConfig
from jointpnp_cli.config.schema.planning import PlanningConfig, SolverConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.config.schema.scenes import ClutterPackSuite, ScenesConfig, SequenceSuite, UnreachableTargetSuite
from jointpnp_cli.config.schema.sim import (
    CameraConfig,
    PerceptionConfig,
    PhysicsConfig,
    RenderConfig,
    RobotConfig,
    SDFConfig,
    SimConfig,
)

__all__ = [
    "CONF_DIR",
    "REPO_ROOT",
    "CameraConfig",
    "ClutterPackSuite",
    "Config",
    "ExecutionConfig",
    "GraspConfigGroup",
    "GraspDataConfig",
    "GraspModelConfig",
    "GraspQuickConfig",
    "GraspTrainConfig",
    "MotionConfig",
    "OutcomeConfig",
    "PerceptionConfig",
    "PhysicsConfig",
    "PipelineConfig",
    "PlanningConfig",
    "RenderConfig",
    "RobotConfig",
    "SDFConfig",
    "ScenesConfig",
    "SequenceSuite",
    "SimConfig",
    "SolverConfig",
    "UnreachableTargetSuite",
    "check",
    "compose",
    "compose_dict",
    "to_config",
    "to_yaml",
    "torch_device",
    "torch_threads",
]
