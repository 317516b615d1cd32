"""Scene files named on a command line: files, folders (every ``*.yaml`` below them) and glob patterns, and the
scenes they hold as suites (every file's problems reported together)."""

from __future__ import annotations

import glob
from collections.abc import Sequence
from pathlib import Path

from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.scene.spec import SceneSpec, load_scene

GLOB_CHARS = "*?["


def scene_files(paths: Sequence[Path]) -> tuple[list[Path], list[Problem]]:
    """The scene YAML files of ``paths`` (folders expanded, globs matched, sorted, each once) and a problem per path
    that names nothing."""
    files: list[Path] = []
    missing: list[Problem] = []
    for path in paths:
        if any(c in str(path) for c in GLOB_CHARS):
            matched = [Path(p) for p in sorted(glob.glob(str(path), recursive=True))]
        else:
            matched = [path] if path.exists() else []
        if not matched:
            missing.append(Problem(str(path), "path", "an existing scene file, folder or glob", "not found"))
        for m in matched:
            files.extend(sorted(m.rglob("*.yaml")) if m.is_dir() else [m])
    return list(dict.fromkeys(files)), missing


def user_suites(paths: Sequence[Path]) -> dict[str, list[SceneSpec]]:
    """The scenes of ``paths`` grouped into suites by their ``suite`` field (or, without one, their folder's name);
    every problem of every file at once (an :class:`InputError`), including two scenes of one suite sharing a name."""
    files, problems = scene_files(paths)
    suites: dict[str, list[SceneSpec]] = {}
    if not files and not problems:
        problems.append(Problem(", ".join(map(str, paths)), "--scenes", "at least one scene file", "none found"))
    for path in files:
        try:
            scene = load_scene(path)
        except InputError as exc:
            problems.extend(exc.problems)
            continue
        name = scene.suite or path.parent.name
        if any(s.name == scene.name for s in suites.get(name, [])):
            problems.append(Problem(str(path), "name", f"a scene name unique in suite {name!r}", scene.name))
            continue
        suites.setdefault(name, []).append(scene)
    if problems:
        raise InputError(problems)
    return suites
