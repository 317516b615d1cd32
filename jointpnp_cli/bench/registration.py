"""How well a sequence's tracking registered each placed object, from the trials' ``outcome.json`` files.

After step k of a sequence the next sensing registers the object placed at step k (``mapping/tracking.py``); the
trial's report scores that registration against the true body motion (``steps[k].sdf_check.registration``:
``error_m`` centre error, ``error_deg`` angle error, ``adds_m`` ADD-S). The truth is used here, in the report, only.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from jointpnp_cli.bench.aggregate import ordered
from jointpnp_cli.bench.html import trial_folder
from jointpnp_cli.trial.record import TrialRecord


@dataclass(frozen=True)
class ErrorSpread:
    """Median, 95th percentile and maximum of ``n`` finite values (NaN when there are none)."""

    n: int
    median: float
    p95: float
    max: float

    @staticmethod
    def of(values: list[float]) -> ErrorSpread:
        arr = np.asarray([v for v in values if math.isfinite(v)], dtype=float)
        if arr.size == 0:
            return ErrorSpread(0, math.nan, math.nan, math.nan)
        return ErrorSpread(int(arr.size), float(np.median(arr)), float(np.percentile(arr, 95)), float(arr.max()))


@dataclass(frozen=True)
class RegistrationSummary:
    """The registrations of the object placed at ``step`` (from 1) in one suite × method: ``n`` of them,
    ``accepted`` by the ICP test (else the planned motion was kept), and the spreads of the centre error (m), the
    angle error (°) and ADD-S (m)."""

    suite: str
    method: str
    step: int
    n: int
    accepted: int
    centre: ErrorSpread
    angle: ErrorSpread
    adds: ErrorSpread


def step_registrations(outcome: dict[str, Any]) -> list[tuple[int, dict[str, Any]]]:
    """``(step, registration)`` of every scored registration in one trial's ``outcome.json`` content."""
    found = []
    for k, step in enumerate(outcome.get("steps") or [], start=1):
        reg = (step.get("sdf_check") or {}).get("registration")
        if reg is not None:
            found.append((k, reg))
    return found


def registration_summaries(
    run_dir: Path, records: tuple[TrialRecord, ...] | list[TrialRecord]
) -> list[RegistrationSummary]:
    """Per suite, method and step, the registrations of ``records``' trials (trials without an ``outcome.json``,
    e.g. a timeout, or without a registration contribute nothing)."""
    groups: dict[tuple[str, str, int], list[dict[str, Any]]] = {}
    for r in records:
        path = Path(run_dir) / trial_folder(r) / "outcome.json"
        if not path.is_file():
            continue
        for k, reg in step_registrations(json.loads(path.read_text(encoding="utf-8"))):
            groups.setdefault((r.suite, r.method, k), []).append(reg)
    rank = {m: i for i, m in enumerate(ordered({key[1] for key in groups}))}
    groups = dict(sorted(groups.items(), key=lambda item: (item[0][0], rank[item[0][1]], item[0][2])))
    return [
        RegistrationSummary(
            suite=suite,
            method=method,
            step=k,
            n=len(regs),
            accepted=sum(bool(g.get("registered")) for g in regs),
            centre=ErrorSpread.of([_number(g, "error_m") for g in regs]),
            angle=ErrorSpread.of([_number(g, "error_deg") for g in regs]),
            adds=ErrorSpread.of([_number(g, "adds_m") for g in regs]),
        )
        for (suite, method, k), regs in groups.items()
    ]


def _number(reg: dict[str, Any], key: str) -> float:
    value = reg.get(key)
    return math.nan if value is None else float(value)
