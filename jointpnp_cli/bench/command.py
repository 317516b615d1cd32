"""`pnp benchmark` and `pnp report`, behind the thin Typer layer of ``cli.py``.

A new run composes the config from the overrides, picks the scenes, writes ``config.yaml``, the scene copies and
``manifest.json`` into its folder, then runs the grid and the report. ``--resume DIR`` reuses that folder's
spec, config and scenes, so the resumed grid is exactly the interrupted one; options that would change it are
refused (exit 2), only the cluster (``--workers``, ``--scheduler``) may differ.
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException
from rich.console import Console

from jointpnp_cli.bench.manifest import (
    CONFIG,
    TRIALS,
    BenchmarkSpec,
    default_run_dir,
    new_manifest,
    now,
    read_manifest,
    write_manifest,
)
from jointpnp_cli.bench.runner import dask_client, run_grid, scheduler_problems, trial_grid
from jointpnp_cli.bench.scenes import PAPER_SUITES, load_run_scenes, save_run_scenes, suite_scenes
from jointpnp_cli.bench.worker import DEFAULT_TRIAL_FN, resolve
from jointpnp_cli.config.compose import compose_checked, to_config, to_yaml
from jointpnp_cli.config.files import folder_problem
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem, Problems
from jointpnp_cli.grasp.model import checkpoint_problems
from jointpnp_cli.planning.methods.registry import METHOD_NAMES
from jointpnp_cli.scene.files import user_suites
from jointpnp_cli.scene.spec import SceneSpec
from jointpnp_cli.trial.preflight import planner_problems

DEFAULT_TIMEOUT_S = 900.0


@dataclass(frozen=True)
class BenchmarkArgs:
    """The command line of `pnp benchmark` (None: not given)."""

    suite: str | None = None
    method: str | None = None
    n_scenes: int | None = None
    repeats: int | None = None
    workers: int | None = None
    scheduler: str | None = None
    out_dir: Path | None = None
    resume: Path | None = None
    timeout_s: float | None = None
    trial_fn: str | None = None
    overrides: tuple[str, ...] = ()
    scenes: tuple[Path, ...] = ()  # a user's scene files, folders or globs (instead of built-in suites)


def _names(value: str | None, default: tuple[str, ...], allowed: tuple[str, ...], option: str) -> tuple[str, ...]:
    if value is None:
        return default
    names = _split(value) or ()
    bad = [n for n in names if n not in allowed]
    if bad or not names:
        raise InputError.single(option, option.lstrip("-"), "a comma list of " + ", ".join(allowed), value)
    return names


def _positive(value: int | None, option: str) -> None:
    if value is not None and value < 1:
        raise InputError.single(option, option.lstrip("-"), "a positive whole number", str(value))


def _timeout(value: float | None) -> float:
    timeout = DEFAULT_TIMEOUT_S if value is None else value
    if not timeout >= 0:  # also NaN
        raise InputError.single("--timeout", "timeout", "seconds ≥ 0 (0: no limit)", str(timeout))
    return timeout


def spec_from_args(args: BenchmarkArgs) -> BenchmarkSpec:
    """The spec of a new run from its command line, checked (every bad option reported at once)."""
    from jointpnp_cli.scene.generate import SUITES

    found = Problems()
    for value, option in ((args.n_scenes, "--n-scenes"), (args.repeats, "--repeats"), (args.workers, "--workers")):
        found.attempt(_positive, value, option)
    timeout = found.attempt(_timeout, args.timeout_s)
    if args.scenes and (args.suite is not None or args.n_scenes is not None):
        found.add([Problem("--scenes", "--scenes", "no --suite or --n-scenes with it (the files are the suites)")])
    user = found.attempt(user_suites, args.scenes) if args.scenes else None
    suites = tuple(user) if user is not None else found.attempt(_names, args.suite, PAPER_SUITES, SUITES, "--suite")
    methods = found.attempt(_names, args.method, METHOD_NAMES, METHOD_NAMES, "--method")
    found.raise_any()
    assert suites is not None and methods is not None and timeout is not None
    return BenchmarkSpec(
        suites=suites,
        methods=methods,
        n_scenes=args.n_scenes,
        repeats=args.repeats or 1,
        timeout_s=timeout or None,
        overrides=args.overrides,
        trial_fn=args.trial_fn or DEFAULT_TRIAL_FN,
    )


def check_trial_fn(path: str) -> None:
    """Fail early (exit 2) when the trial function cannot be imported, rather than with a grid of error rows."""
    try:
        resolve(path)
    except (ImportError, AttributeError, ValueError, TypeError) as exc:
        raise InputError.single("--trial-fn", "trial function", "an importable 'module:function'", str(exc)) from None


def environment_problems(
    cfg: Config | None, trial_fn: str, run_dir: Path, scheduler: str | None, option: str = "--out"
) -> list[Problem]:
    """What would stop the run after its start: its folder (``option`` names it), the trial function, what the
    trials need under ``cfg`` (OMPL planners, the grasp checkpoint) and the scheduler."""
    found = Problems()
    found.add([folder_problem(run_dir, option, "run folder")])
    found.attempt(check_trial_fn, trial_fn)
    if cfg is not None:
        found.add(planner_problems(cfg) + checkpoint_problems(cfg))
    if scheduler:
        found.add(scheduler_problems(scheduler))
    return found.found


@dataclass(frozen=True)
class Run:
    """A run folder ready to go: its spec, config, scenes and manifest."""

    run_dir: Path
    spec: BenchmarkSpec
    cfg: Config
    scenes: dict[str, list[SceneSpec]]
    manifest: dict[str, Any]


def new_run(args: BenchmarkArgs, console: Console) -> Run:
    """Check everything (one pass, every problem at once), then choose the scenes and write ``config.yaml``,
    the scenes and ``manifest.json``."""
    from jointpnp_cli.bench.runner import trial_seed

    found = Problems()
    spec = found.attempt(spec_from_args, args)
    cfg, problems = compose_checked(list(args.overrides))
    found.add(problems)
    run_dir = args.out_dir or default_run_dir(spec.suites if spec else PAPER_SUITES)
    if (run_dir / TRIALS).exists() or (run_dir / CONFIG).exists():
        found.add([Problem(str(run_dir), "--out", "a folder without a run (use --resume to continue one)")])
    found.add(environment_problems(cfg, args.trial_fn or DEFAULT_TRIAL_FN, run_dir, args.scheduler))
    found.raise_any()
    assert spec is not None and cfg is not None
    if args.scenes:
        chosen = {suite: [(s, "user") for s in items] for suite, items in user_suites(args.scenes).items()}
    else:
        with console.status("scenes: the committed ones, and the rest generated from the suite seed"):
            chosen = {suite: suite_scenes(suite, spec.n_scenes, cfg) for suite in spec.suites}
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / CONFIG).write_text(to_yaml(cfg), encoding="utf-8")
    entries = save_run_scenes(run_dir, chosen)
    seeds = {
        suite: {s.name: [trial_seed(cfg.seed, suite, s.name, r) for r in range(spec.repeats)] for s, _ in items}
        for suite, items in chosen.items()
    }
    expected = sum(len(v) for v in chosen.values()) * len(spec.methods) * spec.repeats
    seed_info = {"config_seed": cfg.seed, "scene_seed": cfg.scenes.seed, "trials": seeds}
    manifest = new_manifest(spec, seed_info, entries, expected, cfg.robot.name)
    write_manifest(run_dir, manifest)
    generated = sum(1 for items in chosen.values() for _, src in items if src == "generated")
    if generated:
        console.print(f"generated {generated} scenes beyond the committed ones (suite seed {cfg.scenes.seed})")
    return Run(run_dir, spec, cfg, load_run_scenes(run_dir, entries), manifest)


def _split(value: str | None) -> tuple[str, ...] | None:
    return None if value is None else tuple(dict.fromkeys(n.strip() for n in value.split(",") if n.strip()))


def _same(given: Any, kept: Any, option: str) -> None:
    """A resumed run keeps its grid: an option given again must repeat the run's own value."""
    if given is not None and given != kept:
        expected = f"the resumed run's own value {kept!r} (or leave it out)"
        raise InputError.single(option, option.lstrip("-"), expected, str(given))


def load_run_config(run_dir: Path) -> Config:
    """A run folder's own resolved ``config.yaml`` as a :class:`Config` (an :class:`InputError` when unreadable)."""
    from jointpnp_cli.config.schema.root import Config as Schema

    path = run_dir / CONFIG
    try:
        # (a run written before robots were data names no robot: the schema's default robot, the iiwa7_reflex, fills it)
        return to_config(OmegaConf.merge(OmegaConf.structured(Schema), OmegaConf.load(path)))  # type: ignore[arg-type]
    except (OSError, OmegaConfBaseException) as exc:
        raise InputError.single(str(path), "config", "the run's resolved configuration", str(exc)) from None


def resume_run(args: BenchmarkArgs) -> Run:
    """Reopen ``args.resume``: its manifest's spec, its ``config.yaml`` and its scene copies (checked first)."""
    run_dir = Path(args.resume or ".")
    manifest = read_manifest(run_dir)
    if manifest is None or "spec" not in manifest:
        raise InputError.single(str(run_dir), "--resume", "a benchmark run folder with manifest.json", "none found")
    spec = BenchmarkSpec.from_json(manifest["spec"])
    found = Problems()
    if args.overrides:
        expected = "none: a resumed run keeps its config.yaml"
        found.add([Problem("overrides", "overrides", expected, " ".join(args.overrides))])
    found.attempt(_same, args.out_dir, run_dir, "--out")
    found.attempt(_same, _split(args.suite), spec.suites, "--suite")
    found.attempt(_same, _split(args.method), spec.methods, "--method")
    found.attempt(_same, args.n_scenes, spec.n_scenes, "--n-scenes")
    found.attempt(_same, args.repeats, spec.repeats, "--repeats")
    found.attempt(_same, args.timeout_s, spec.timeout_s or 0.0, "--timeout")
    found.attempt(_same, args.trial_fn, spec.trial_fn, "--trial-fn")
    found.attempt(_positive, args.workers, "--workers")
    cfg = found.attempt(load_run_config, run_dir)
    scenes = found.attempt(load_run_scenes, run_dir, manifest["scenes"])
    found.add(environment_problems(cfg, spec.trial_fn, run_dir, args.scheduler, "--resume"))
    found.raise_any()
    assert cfg is not None and scenes is not None
    return Run(run_dir, spec, cfg, scenes, manifest)


def benchmark(args: BenchmarkArgs, console: Console) -> Path:
    """`pnp benchmark`: run (or resume) the grid, then write the report; returns the run folder."""
    run = resume_run(args) if args.resume is not None else new_run(args, console)
    spec = run.spec
    tasks = trial_grid(run.scenes, spec.methods, spec.repeats, run.cfg, run.run_dir, spec.trial_fn, spec.timeout_s)
    workers = args.workers or os.cpu_count() or 1
    cluster = args.scheduler or f"LocalCluster({workers} workers)"
    console.print(f"benchmark → {run.run_dir}: {len(tasks)} trials on {cluster}", highlight=False)
    session: dict[str, Any] = {"started": now(), "cluster": cluster, "finished": None}
    run.manifest["sessions"].append(session)
    write_manifest(run.run_dir, run.manifest)
    try:
        with terminate_as_interrupt(), dask_client(workers, args.scheduler) as client:
            result = run_grid(tasks, run.run_dir / TRIALS, client, console)
    except KeyboardInterrupt:
        session.update(finished=now(), interrupted=True)
        write_manifest(run.run_dir, run.manifest)
        console.print(
            f"interrupted: the rows written stay; continue with `pnp benchmark --resume {run.run_dir}`", soft_wrap=True
        )
        raise
    session.update(finished=now(), written=result.written, already=result.already, missing=result.missing)
    if result.missing == 0:
        run.manifest["finished"] = session["finished"]
    write_manifest(run.run_dir, run.manifest)
    console.print(f"{result.written} trials written ({result.already} already there)", highlight=False)
    report(run.run_dir, console)
    return run.run_dir


@contextmanager
def terminate_as_interrupt() -> Iterator[None]:
    """Inside the block a SIGTERM (``kill PID``) stops the driver as Ctrl-C does: the rows written stay, the
    manifest says interrupted and the cluster's workers are closed, not left running. (A driver started in the
    background by a non-interactive shell inherits SIGINT ignored, so ``kill`` is how such a run is stopped.)"""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def report(run_dir: Path, console: Console) -> list[Path]:
    """`pnp report DIR`: ``summary.csv``, ``summary.md`` and ``plots/`` from the run's files."""
    from jointpnp_cli.bench.report import write_report

    if not (run_dir / TRIALS).is_file():
        raise InputError.single(str(run_dir), "trials.csv", "a benchmark run folder with trials.csv", "none found")
    paths = write_report(run_dir)
    for path in paths:
        console.print(f"wrote {path}", highlight=False)
    return paths
