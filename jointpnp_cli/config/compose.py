"""Hydra composition: ``conf/config.yaml`` + overrides → a checked, typed :class:`Config`; any problem (an
unknown key, a value of the wrong type or out of range, a malformed override) becomes an :class:`InputError`."""

from __future__ import annotations

import functools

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


@functools.cache
def register() -> None:
    """Register the schemas so that the YAML files in ``conf/`` are checked against them (once per process:
    building the structured nodes is a third of a composition's time)."""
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


MAX_SEPARATE = 16  # a failed composition with up to this many overrides retries each alone, to name them all


def compose(overrides: list[str] | None = None) -> Config:
    """Resolve ``conf/config.yaml`` with Hydra ``overrides``; raise :class:`InputError` with every problem."""
    cfg, problems = compose_checked(overrides)
    if problems:
        raise InputError(problems)
    assert cfg is not None
    return cfg


def compose_checked(overrides: list[str] | None = None) -> tuple[Config | None, list[Problem]]:
    """The typed config and every problem found: Hydra's (then the config is None; each override is tried
    alone to name every bad one) or the range checks' (then the config is there, unchecked values and all, for
    checks that read other fields; use it only when the problems are empty)."""
    overrides = list(overrides or [])
    try:
        node = compose_dict(overrides)
    except InputError as exc:
        if len(overrides) < 2 or len(overrides) > MAX_SEPARATE:
            return None, exc.problems
        return None, _each_problem(overrides) or exc.problems
    try:
        cfg = _typed(node)
    except InputError as exc:
        return None, exc.problems
    return cfg, check(cfg)


def _each_problem(overrides: list[str]) -> list[Problem]:
    """Hydra stops at the first bad override: compose each alone to find every one that fails, then the rest
    together for the range checks."""
    problems, good = [], []
    for override in overrides:
        try:
            compose_dict([override])
            good.append(override)
        except InputError as exc:
            problems += exc.problems
    return problems + compose_checked(good)[1]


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
    """The checked :class:`Config` of a resolved node; :class:`InputError` with every problem."""
    cfg = _typed(node)
    problems = check(cfg)
    if problems:
        raise InputError(problems)
    return cfg


def _typed(node: DictConfig) -> Config:
    try:
        cfg = OmegaConf.to_object(node)
    except OmegaConfBaseException as exc:
        raise InputError([_problem_from(exc, [])]) from None
    assert isinstance(cfg, Config)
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
