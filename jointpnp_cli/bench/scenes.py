"""The scenes of a benchmark run: the committed suite files first, more generated from the suite seed.

Scene ``k`` of a suite is ``scenes/<suite>/<suite>_<k:03d>.yaml`` when that file exists and was generated from
the configured suite seed (``cfg.scenes.seed``); otherwise it is generated (the generator is deterministic, so a
committed file and a generated scene ``k`` agree). Every scene a run uses is copied into the run folder
(``<run>/scenes/<suite>/``), which makes the run self-contained and its resume independent of later edits.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError
from jointpnp_cli.scene.spec import SceneSpec, load_scene, save_scene
from jointpnp_cli.sim.check import check_scene_physics

PAPER_SUITES = ("unreachable_target", "clutter_pack")


def committed_scene(suite: str, k: int, seed: int, root: Path | None = None) -> SceneSpec | None:
    """Scene ``k`` of the committed ``suite`` when its file exists and came from ``seed``."""
    path = (root or REPO_ROOT / "scenes") / suite / f"{suite}_{k:03d}.yaml"
    if not path.is_file():
        return None
    scene = load_scene(path)
    return scene if scene.seed == seed else None


def suite_scenes(suite: str, n: int | None, cfg: Config, root: Path | None = None) -> list[tuple[SceneSpec, str]]:
    """Scenes 0 … n−1 of ``suite`` (``n`` None: ``scenes.benchmark_scenes`` for a paper suite, else the suite's
    ``n_scenes``), each with ``committed``/``generated``."""
    from jointpnp_cli.scene.generate import SUITES, generate_scene

    if suite not in SUITES:
        raise InputError.single("--suite", "suite", "one of " + ", ".join(SUITES), suite)
    default = cfg.scenes.benchmark_scenes if suite in PAPER_SUITES else getattr(cfg.scenes, suite).n_scenes
    count = default if n is None else n
    out: list[tuple[SceneSpec, str]] = []
    for k in range(count):
        scene = committed_scene(suite, k, cfg.scenes.seed, root)
        if scene is not None:
            out.append((scene, "committed"))
        else:
            out.append((generate_scene(suite, k, cfg.scenes.seed, cfg, check_scene_physics), "generated"))
    return out


def save_run_scenes(run_dir: Path, scenes: dict[str, list[tuple[SceneSpec, str]]]) -> dict[str, list[dict[str, Any]]]:
    """Write every scene to ``<run>/scenes/<suite>/<name>.yaml``; the manifest's ``scenes`` entry."""
    entries: dict[str, list[dict[str, Any]]] = {}
    for suite, items in scenes.items():
        entries[suite] = []
        for scene, source in items:
            rel = Path("scenes") / suite / f"{scene.name}.yaml"
            save_scene(scene, run_dir / rel)
            entries[suite].append({"name": scene.name, "file": str(rel), "source": source, "level": scene.level})
    return entries


def load_run_scenes(run_dir: Path, entries: dict[str, list[dict[str, Any]]]) -> dict[str, list[SceneSpec]]:
    """The scenes a run's manifest lists, from its own copies."""
    return {suite: [load_scene(run_dir / e["file"]) for e in items] for suite, items in entries.items()}
