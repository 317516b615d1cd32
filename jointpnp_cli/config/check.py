"""Checks that the type schema cannot express: every numeric field's range (:mod:`jointpnp_cli.config.ranges`),
the relations between fields, the choices of string fields and the device. Every problem is returned, none
raised here; paths are checked by :mod:`jointpnp_cli.config.files` where a command needs them."""

from __future__ import annotations

import dataclasses
import functools
import math
import typing
from typing import Any

from jointpnp_cli.config.device import device_problem
from jointpnp_cli.config.ranges import LISTS, RANGES, UNBOUNDED, ListRange, Range
from jointpnp_cli.config.schema.grasp import GraspDataConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import Problem

SRC = "config"
CHOICES: dict[str, tuple[str, ...]] = {
    "sim.camera.renderer": ("tiny", "opengl"),
    "sdf.method": ("brushfire", "edt"),
    "perception.frame_yaw": ("min_area", "world"),
    "grasp.train.class_weight": ("balanced", "none"),
    "pipeline.video": ("none", "failures", "all"),
    "pipeline.pictures": ("none", "final", "all"),
}


def check(cfg: Config) -> list[Problem]:
    """Every problem of ``cfg`` that the schema's types let through (ranges, relations, choices, devices)."""
    problems = [p for key, rng in RANGES.items() if (p := _scalar(key, get(cfg, key), rng))]
    problems += [p for key, rng in LISTS.items() if (p := _list(key, get(cfg, key), rng))]
    problems += [p for key in UNBOUNDED if (p := _finite(key, get(cfg, key)))]
    problems += [Problem(SRC, k, "one of " + ", ".join(c), str(get(cfg, k))) for k, c in CHOICES.items()
                 if get(cfg, k) not in c]  # fmt: skip
    problems += _quick_data(cfg.grasp.train.quick.data)
    problems += relations(cfg)
    problems += [p for key in ("device", "sdf.device") if (p := device_problem(get(cfg, key), key))]
    return problems


def get(cfg: Any, key: str) -> Any:
    """The value at the dotted ``key`` of ``cfg``."""
    return functools.reduce(getattr, key.split("."), cfg)


def _scalar(key: str, value: Any, rng: Range) -> Problem | None:
    return None if _is_number(value) and rng.holds(float(value)) else Problem(SRC, key, rng.text(), str(value))


def _list(key: str, value: Any, rng: ListRange) -> Problem | None:
    ok = isinstance(value, list) and all(_is_number(v) for v in value) and rng.holds(value)
    return None if ok else Problem(SRC, key, rng.text(), str(value))


def _finite(key: str, value: Any) -> Problem | None:
    ok = _is_number(value) and math.isfinite(float(value))
    return None if ok else Problem(SRC, key, "a finite number: " + UNBOUNDED[key], str(value))


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _quick_data(data: dict[str, int]) -> list[Problem]:
    """``grasp.train.quick.data``: whole-number ``grasp.data`` fields, each within that field's range."""
    hints = typing.get_type_hints(GraspDataConfig)
    known = [f.name for f in dataclasses.fields(GraspDataConfig) if hints[f.name] is int]
    out = []
    for name, value in data.items():
        key = f"grasp.train.quick.data.{name}"
        if name not in known:
            out.append(Problem(SRC, key, "a whole-number field of grasp.data: " + ", ".join(known), "unknown"))
        elif p := _scalar(key, value, RANGES[f"grasp.data.{name}"]):
            out.append(p)
    return out


def _rule(ok: bool, key: str, expected: str, got: Any) -> list[Problem]:
    return [] if ok else [Problem(SRC, key, expected, str(got))]


def relations(cfg: Config) -> list[Problem]:
    """Relations between fields (each problem names the field that should change)."""
    cam, pe, sdf, sv, d = cfg.sim.camera, cfg.perception, cfg.sdf, cfg.planning.solver, cfg.grasp.data
    out = _rule(cam.near < cam.far, "sim.camera.near", "less than sim.camera.far", f"{cam.near} ≥ {cam.far}")
    out += _rule(pe.voxel_fill <= pe.voxel_dim, "perception.voxel_fill", "≤ perception.voxel_dim", pe.voxel_fill)
    out += _rule(sdf.resolution <= 0 or sdf.truncation >= 2 * sdf.resolution, "sdf.truncation",
                 "≥ 2 × sdf.resolution", sdf.truncation)  # fmt: skip
    out += _rule(sv.mu0 <= sv.mu_max, "planning.solver.mu0", "≤ planning.solver.mu_max", sv.mu0)
    out += _rule(d.standoff_min <= d.standoff_max, "grasp.data.standoff_min", "≤ grasp.data.standoff_max",
                 d.standoff_min)  # fmt: skip
    out += _rule(d.train_urdfs + d.train_primitives >= 1, "grasp.data.train_urdfs",
                 "at least one training object (train_urdfs + train_primitives ≥ 1)", d.train_urdfs)  # fmt: skip
    out += _rule(d.val_urdfs + d.val_primitives >= 1, "grasp.data.val_urdfs",
                 "at least one validation object (val_urdfs + val_primitives ≥ 1)", d.val_urdfs)  # fmt: skip
    channels = cfg.grasp.model.channels
    out += _rule(len(channels) <= 5 and 2 ** len(channels) <= pe.voxel_dim, "grasp.model.channels",
                 "at most 5 stride-2 convolutions, and 2^layers ≤ perception.voxel_dim", channels)  # fmt: skip
    return out
