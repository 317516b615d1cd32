"""The root of the configuration: :class:`Config`, one field per config group."""

from __future__ import annotations

from dataclasses import dataclass, field

from jointpnp_cli.config.robots import robot_config
from jointpnp_cli.config.schema.grasp import (
    GraspConfigGroup,
)
from jointpnp_cli.config.schema.motion import ExecutionConfig, MotionConfig, OutcomeConfig, PipelineConfig
from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.config.schema.scenes import ScenesConfig
from jointpnp_cli.config.schema.sim import (
    PerceptionConfig,
    RobotConfig,
    SDFConfig,
    SimConfig,
)


@dataclass
class Config:
    seed: int = 0
    device: str = "auto"  # auto | cpu | cuda | cuda:N
    sim: SimConfig = field(default_factory=SimConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    sdf: SDFConfig = field(default_factory=SDFConfig)
    robot: RobotConfig = field(default_factory=robot_config)  # conf/robot/<default robot>.yaml
    scenes: ScenesConfig = field(default_factory=ScenesConfig)
    grasp: GraspConfigGroup = field(default_factory=GraspConfigGroup)
    planning: PlanningConfig = field(default_factory=PlanningConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    execution: ExecutionConfig = field(default_factory=ExecutionConfig)
    outcome: OutcomeConfig = field(default_factory=OutcomeConfig)
    pipeline: PipelineConfig = field(default_factory=PipelineConfig)
