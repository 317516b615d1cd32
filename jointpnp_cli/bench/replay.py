"""`pnp replay RUN_DIR SCENE METHOD [REPEAT]`: one trial of a benchmark run again, exactly as the run ran it.

The run's own files decide everything: its resolved ``config.yaml``, its copy of the scene
(``scenes/<suite>/<name>.yaml``), the trial's seed from its ``trials.csv`` row and the run's trial function. The
trial's files go to ``RUN_DIR/replays/<scene>__<method>__<repeat>/``; the replayed record is compared with the row
on every column that is not a time.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from jointpnp_cli.bench.command import load_run_config
from jointpnp_cli.bench.manifest import TRIALS, BenchmarkSpec, read_manifest
from jointpnp_cli.bench.scenes import load_run_scenes
from jointpnp_cli.bench.trials_csv import read_trials
from jointpnp_cli.bench.worker import resolve
from jointpnp_cli.errors import InputError
from jointpnp_cli.trial.record import TrialRecord


def differences(a: TrialRecord, b: TrialRecord) -> dict[str, tuple[Any, Any]]:
    """The columns (times aside) where ``a`` and ``b`` differ, with both values (NaN equals NaN)."""

    def same(x: Any, y: Any) -> bool:
        return x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))

    left, right = asdict(a), asdict(b)
    return {k: (v, right[k]) for k, v in left.items() if not k.endswith("_time_s") and not same(v, right[k])}


@dataclass(frozen=True)
class Replay:
    """The run's row, the replayed record and where the replay's files are."""

    original: TrialRecord
    replayed: TrialRecord
    out_dir: Path

    @property
    def differences(self) -> dict[str, tuple[Any, Any]]:
        return differences(self.original, self.replayed)

    @property
    def reproduced(self) -> bool:
        return not self.differences


def find_row(run_dir: Path, scene: str, method: str, repeat: int) -> TrialRecord:
    """The run's ``trials.csv`` row of (scene, method, repeat); an :class:`InputError` naming what is missing."""
    rows = read_trials(run_dir / TRIALS).records
    for r in rows:
        if (r.scene, r.method, r.repeat) == (scene, method, repeat):
            return r
    scenes = sorted({r.scene for r in rows})
    if scene not in scenes:
        raise InputError.single(str(run_dir / TRIALS), "SCENE", "a scene of the run: " + ", ".join(scenes), scene)
    methods = sorted({r.method for r in rows if r.scene == scene})
    if method not in methods:
        raise InputError.single(str(run_dir / TRIALS), "METHOD", "one of " + ", ".join(methods), method)
    raise InputError.single(str(run_dir / TRIALS), "REPEAT", "a repeat the run has for that trial", str(repeat))


def replay(run_dir: Path, scene: str, method: str, repeat: int = 0) -> Replay:
    """Run the trial again from the run's own config, scene copy, seed and trial function."""
    run_dir = Path(run_dir)
    manifest = read_manifest(run_dir)
    if manifest is None or "spec" not in manifest:
        raise InputError.single(str(run_dir), "RUN_DIR", "a benchmark run folder with manifest.json", "none found")
    row = find_row(run_dir, scene, method, repeat)
    cfg = load_run_config(run_dir)
    spec = load_run_scenes(run_dir, {row.suite: manifest["scenes"][row.suite]})[row.suite]
    scene_spec = next(s for s in spec if s.name == scene)
    out_dir = run_dir / "replays" / f"{scene}__{method}__{repeat}"
    trial_fn = resolve(BenchmarkSpec.from_json(manifest["spec"]).trial_fn)
    record = trial_fn(scene_spec, method, cfg, row.seed, out_dir, row.suite, repeat)
    return Replay(row, record, out_dir)
