"""A benchmark run's folder and its ``manifest.json``: what was asked (suites, methods, sizes, overrides), the
scenes and seeds, the code (git commit, package versions), the host, and one entry per session (the first run
and every ``--resume``) with its start, end and counts.
"""

from __future__ import annotations

import json
import math
import os
import platform
import socket
import subprocess
import time
from dataclasses import asdict, dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

from jointpnp_cli.config.paths import REPO_ROOT

MANIFEST = "manifest.json"
CONFIG = "config.yaml"
TRIALS = "trials.csv"
PACKAGES = ("jointpnp", "torch", "numpy", "scipy", "pybullet", "ompl", "open3d-cpu", "dask", "distributed")


@dataclass(frozen=True)
class BenchmarkSpec:
    """What a benchmark run is asked to do; fixed for the run's lifetime (a resume reuses it)."""

    suites: tuple[str, ...]
    methods: tuple[str, ...]
    n_scenes: int | None  # None: each suite's configured size
    repeats: int
    timeout_s: float | None
    overrides: tuple[str, ...]
    trial_fn: str

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> BenchmarkSpec:
        return cls(
            suites=tuple(data["suites"]),
            methods=tuple(data["methods"]),
            n_scenes=data.get("n_scenes"),
            repeats=int(data["repeats"]),
            timeout_s=data.get("timeout_s"),
            overrides=tuple(data.get("overrides", ())),
            trial_fn=str(data["trial_fn"]),
        )


def now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%S%z")


def default_run_dir(suites: tuple[str, ...], root: Path | None = None) -> Path:
    """``results/benchmark/<suite-or-all>/<YYYYmmdd-HHMMSS>/``."""
    name = suites[0] if len(suites) == 1 else "all"
    return (root or REPO_ROOT / "results") / "benchmark" / name / time.strftime("%Y%m%d-%H%M%S")


def _git(*args: str) -> str:
    done = subprocess.run(["git", *args], cwd=REPO_ROOT, capture_output=True, text=True, check=True, timeout=10)
    return done.stdout.strip()


def git_commit() -> str:
    """``git rev-parse HEAD`` (``+dirty`` with uncommitted changes to tracked files), or ``unknown``."""
    try:
        return _git("rev-parse", "HEAD") + ("+dirty" if _git("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def versions() -> dict[str, str]:
    """Python and the installed versions of the packages a trial depends on (without importing them)."""
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def host() -> dict[str, Any]:
    """The machine; ``numerics_pinned``: numpy ran its AVX2 loops (``jointpnp_cli/__init__.py``), so the rows
    repeat on any x86-64 machine with AVX2."""
    import jointpnp_cli

    return {
        "hostname": socket.gethostname(),
        "platform": platform.platform(),
        "cpus": os.cpu_count(),
        "machine": platform.machine(),
        "numerics_pinned": jointpnp_cli.numerics_pinned(),
    }


def new_manifest(
    spec: BenchmarkSpec, seeds: dict[str, Any], scenes: dict[str, Any], expected: int, robot: str
) -> dict[str, Any]:
    return {
        "command": "benchmark",
        "spec": spec.to_json(),
        "robot": robot,
        "seeds": seeds,
        "scenes": scenes,
        "expected_trials": expected,
        "git_commit": git_commit(),
        "versions": versions(),
        "host": host(),
        "started": now(),
        "finished": None,
        "sessions": [],
    }


def _clean(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    return value


def write_manifest(run_dir: Path, manifest: dict[str, Any]) -> Path:
    """Write (atomically) ``<run>/manifest.json``."""
    path = run_dir / MANIFEST
    tmp = path.with_suffix(".json.part")
    tmp.write_text(json.dumps(_clean(manifest), indent=2) + "\n", encoding="utf-8")
    os.replace(tmp, path)
    return path


def read_manifest(run_dir: Path) -> dict[str, Any] | None:
    path = run_dir / MANIFEST
    if not path.is_file():
        return None
    data = json.loads(path.read_text(encoding="utf-8"))
    return data if isinstance(data, dict) else None
