"""Hydra composition: ``conf/config.yaml`` + overrides → a checked, typed :class:`Config`; any problem (an
unknown key, a value of the wrong type or out of range, a malformed override) becomes an :class:`InputError`."""

from __future__ import annotations

from hydra import compose as hydra_compose
from hydra import initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.errors import HydraException, MissingConfigException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from jointpnp_cli.config.check import check
from jointpnp_cli.config.paths import CONF_DIR
from jointpnp_cli.config.schema.motion import ExecutionConfig, MotionConfig
from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.config.schema.scenes import ScenesConfig
from jointpnp_cli.config.schema.sim import (
    PerceptionConfig,
    RobotConfig,
    SDFConfig,
    SimConfig,
)
from jointpnp_cli.errors import InputError, Problem


def register() -> None:
    """Register the schemas so that the YAML files in ``conf/`` are checked against them."""
    cs = ConfigStore.instance()
    cs.store(name="base_config", node=Config)
    cs.store(group="sim", name="base_sim", node=SimConfig)
    cs.store(group="perception", name="base_perception", node=PerceptionConfig)
    cs.store(group="sdf", name="base_sdf", node=SDFConfig)
    cs.store(group="robot", name="base_robot", node=RobotConfig)
    cs.store(group="scenes", name="base_scenes", node=ScenesConfig)
    cs.store(group="planning", name="base_planning", node=PlanningConfig)
    cs.store(group="motion", name="base_motion", node=MotionConfig)
    cs.store(group="execution", name="base_execution", node=ExecutionConfig)


def compose(overrides: list[str] | None = None) -> Config:
    """Resolve ``conf/config.yaml`` with Hydra ``overrides``; raise :class:`InputError` on any problem."""
    return to_config(compose_dict(overrides))


def compose_dict(overrides: list[str] | None = None) -> DictConfig:
    """The resolved (and schema-checked) Hydra config as an OmegaConf node."""
    register()
    overrides = list(overrides or [])
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None, job_name="pnp"):
            return hydra_compose(config_name="config", overrides=overrides)
    except (HydraException, OmegaConfBaseException, ValueError) as exc:
        raise InputError([_problem_from(exc, overrides)]) from None


def to_config(node: DictConfig) -> Config:
    try:
        cfg = OmegaConf.to_object(node)
    except OmegaConfBaseException as exc:
        raise InputError([_problem_from(exc, [])]) from None
    assert isinstance(cfg, Config)
    problems = check(cfg)
    if problems:
        raise InputError(problems)
    return cfg


def to_yaml(cfg: Config) -> str:
    return OmegaConf.to_yaml(OmegaConf.structured(cfg))


def _problem_from(exc: Exception, overrides: list[str]) -> Problem:
    """One readable problem from a Hydra/OmegaConf exception (the root cause names the field)."""
    cause = exc.__cause__ or exc
    key = getattr(cause, "full_key", None) or getattr(exc, "full_key", None)
    lines = [ln.strip() for ln in str(cause).splitlines() if ln.strip() and not ln.startswith(("\t", "See "))]
    noise = ("full_key:", "object_type=", "reference_type=", "Config search path")
    lines = [ln for ln in lines if not ln.startswith(noise)]
    detail = "; ".join(lines[:3]) or type(cause).__name__
    if isinstance(exc, MissingConfigException):
        detail = " ".join(str(exc).split("Config search path")[0].split())
    source = "override " + " ".join(overrides) if overrides else str(CONF_DIR / "config.yaml")
    expected = "an existing key with a value of its type" if key else "key=value overrides of existing keys"
    return Problem(source, str(key) if key else "overrides", expected, detail)
