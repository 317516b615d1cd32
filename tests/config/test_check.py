"""The config check: every numeric field has a range (or a stated reason for none), a value outside it is a
problem naming the field, the value and the range; devices must exist; output folders must be writable."""

from __future__ import annotations

import dataclasses
import math
import os
import typing
from pathlib import Path
from typing import Any

import pytest
import torch

from jointpnp_cli.config.check import check, get
from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.files import file_problem, folder_problem
from jointpnp_cli.config.ranges import LISTS, RANGES, UNBOUNDED, Range
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem

NUMBER = (int, float)


def numeric_fields(cls: Any = Config, prefix: str = "") -> dict[str, Any]:
    """Every numeric (or list/dict of numbers) leaf of the schema, dotted path → type."""
    out: dict[str, Any] = {}
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        kind = hints[f.name]
        if dataclasses.is_dataclass(kind):
            out |= numeric_fields(kind, f"{prefix}{f.name}.")
        elif kind in NUMBER or any(a in NUMBER for a in typing.get_args(kind)):
            out[prefix + f.name] = kind
    return out


def with_value(cfg: Any, key: str, value: Any) -> Any:
    """``cfg`` with the dotted field ``key`` set to ``value`` (a copy)."""
    head, _, rest = key.partition(".")
    if not rest:
        return dataclasses.replace(cfg, **{head: value})
    return dataclasses.replace(cfg, **{head: with_value(getattr(cfg, head), rest, value)})


def outside(rng: Range) -> list[float]:
    """Values just outside ``rng`` (and NaN)."""
    values = [math.nan]
    if rng.lo is not None:
        values.append(rng.lo if rng.lo_open else rng.lo - 1)
    if rng.hi is not None:
        values.append(rng.hi if rng.hi_open else rng.hi + 1)
    return [int(v) if rng.whole and math.isfinite(v) else v for v in values]


def test_every_numeric_field_has_a_range_or_a_reason() -> None:
    fields = numeric_fields()
    covered = set(RANGES) | set(LISTS) | set(UNBOUNDED) | {"grasp.train.quick.data"}
    assert len(fields) > 200
    assert not sorted(set(fields) - covered), "numeric config fields without a range or a reason"
    assert not sorted(covered - set(fields) - {"grasp.train.quick.data"}), "ranges of fields that do not exist"
    assert all(len(reason) > 20 for reason in UNBOUNDED.values())


def test_the_defaults_pass() -> None:
    assert check(compose()) == []
    assert check(Config()) == []


@pytest.mark.parametrize("key", sorted(RANGES))
def test_a_value_outside_its_range_names_the_field_value_and_range(key: str) -> None:
    base, rng = Config(), RANGES[key]
    for value in outside(rng):
        problems = [p for p in check(with_value(base, key, value)) if p.field == key]
        assert problems, f"{key}={value} passed"
        assert problems[0].got == str(value) and problems[0].expected == rng.text()


@pytest.mark.parametrize("key", sorted(LISTS))
def test_a_list_with_a_bad_entry_names_the_field(key: str) -> None:
    base, rng = Config(), LISTS[key]
    good = list(get(base, key))
    bad_values = [[*good, *good, 1.0] if rng.length else [], [math.inf] * max(len(good), 1)]
    if rng.ordered:
        bad_values.append(sorted(good, reverse=True) if good and good[0] != good[-1] else [2.0, 1.0])
    for value in bad_values:
        if rng.holds(value):
            continue  # e.g. an empty list where any length is allowed
        assert any(p.field == key for p in check(with_value(base, key, value))), f"{key}={value} passed"


@pytest.mark.parametrize("key", sorted(UNBOUNDED))
def test_unbounded_fields_must_still_be_finite(key: str) -> None:
    assert any(p.field == key for p in check(with_value(Config(), key, math.inf)))
    assert not [p for p in check(with_value(Config(), key, -0.5)) if p.field == key]


def problems_of(overrides: list[str]) -> list[Problem]:
    with pytest.raises(InputError) as info:
        compose(overrides)
    return info.value.problems


def test_issue_cases_through_overrides_all_at_once() -> None:
    overrides = ["grasp.train.epochs=-1", "planning.solver.mu0=1e9", "grasp.train.quick.data.poses=-1",
                 "grasp.train.quick.data.bogus=1", "sim.camera.width=wide", "motion.time_limit=nan"]  # fmt: skip
    text = "\n".join(str(p) for p in problems_of(overrides))
    assert "config: grasp.train.epochs: expected a whole number ≥ 1 (got -1)" in text
    assert "planning.solver.mu0: expected ≤ planning.solver.mu_max" in text
    assert "grasp.train.quick.data.poses: expected a whole number ≥ 1 (got -1)" in text
    assert "override grasp.train.quick.data.bogus=1: grasp.train.quick.data.bogus" in text
    assert "override sim.camera.width=wide: sim.camera.width" in text
    assert "motion.time_limit: expected a number > 0 (s) (got nan)" in text


def test_relations_between_fields() -> None:
    problems = problems_of(["grasp.data.standoff_min=0.2", "sim.camera.near=5.0", "grasp.data.train_urdfs=0",
                            "grasp.data.train_primitives=0"])  # fmt: skip
    fields = {p.field for p in problems}
    assert {"grasp.data.standoff_min", "sim.camera.near", "grasp.data.train_urdfs"} <= fields


def test_cuda_device_without_cuda_is_a_problem(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    problems = problems_of(["device=cuda", "sdf.device=cuda:1"])
    assert [(p.field, p.got) for p in problems] == [("device", "cuda"), ("sdf.device", "cuda:1")]
    assert "auto or cpu" in problems[0].expected


def test_cuda_index_beyond_the_devices_is_a_problem(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    monkeypatch.setattr(torch.cuda, "device_count", lambda: 2)
    assert compose(["device=cuda:1"]).device == "cuda:1"
    (problem,) = problems_of(["device=cuda:2"])
    assert problem.field == "device" and "cuda:0 … cuda:1" in problem.expected


def test_folder_checks(tmp_path: Path) -> None:
    assert folder_problem(tmp_path, "--out", "out") is None
    assert folder_problem(tmp_path / "new" / "deeper", "--out", "out") is None
    assert not (tmp_path / "new").exists(), "checking creates nothing"
    blocker = tmp_path / "file.txt"
    blocker.write_text("x")
    problem = folder_problem(blocker / "sub", "--out", "out")
    assert problem is not None and "is a file" in problem.got and problem.source == "--out"
    assert folder_problem(blocker, "--out", "out") is not None
    assert list(tmp_path.iterdir()) == [blocker], "the write probe leaves nothing behind"


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_read_only_folder_is_a_problem(tmp_path: Path) -> None:
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    problem = folder_problem(locked / "run", "--out", "out")
    assert problem is not None and "cannot write" in problem.got


def test_file_check(tmp_path: Path) -> None:
    assert file_problem(tmp_path / "nope.pt", "config", "ckpt", "a file") is not None
    assert file_problem(tmp_path, "config", "ckpt", "a file") is not None
    (tmp_path / "a.pt").write_text("x")
    assert file_problem(tmp_path / "a.pt", "config", "ckpt", "a file") is None
