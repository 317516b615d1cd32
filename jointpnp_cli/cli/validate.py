"""The one validation pass each verb makes before any work starts: the configuration (types, ranges, relations,
devices), every input file, the folders it will write and what its trials need (methods, OMPL planners, the
grasp checkpoint). Every problem found is reported together (one :class:`~jointpnp_cli.errors.InputError`, exit 2).

``pnp benchmark`` makes the same pass in :mod:`jointpnp_cli.bench.command` (which composes its own config).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from jointpnp_cli.config.compose import compose_checked
from jointpnp_cli.config.files import folder_problem
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import Problem, Problems
from jointpnp_cli.scene.spec import SceneSpec, load_scene


class Validation(Problems):
    """Collects a verb's problems; :meth:`done` raises them all (nothing has been started yet)."""

    def config(self, overrides: Sequence[str]) -> Config | None:
        """The composed configuration, its problems kept. None when Hydra could not compose it; with range
        problems it is still returned, so that the checks reading other fields report theirs too (the verb uses
        it only after :meth:`done`)."""
        cfg, problems = compose_checked(list(overrides))
        self.add(problems)
        return cfg

    def scene(self, path: Path) -> SceneSpec | None:
        """The scene file, with every problem it has (None when it has any)."""
        return self.attempt(load_scene, path)

    def folder(self, path: Path | None, option: str) -> None:
        """``path`` (given with ``option``) is a folder the verb may write, or may create."""
        if path is not None:
            self.add([folder_problem(path, option, "output folder")])

    def pipeline(self, cfg: Config | None, methods: Sequence[str]) -> None:
        """What trials of ``methods`` need: registered methods, OMPL planners, a grasp checkpoint for ``cfg``."""
        from jointpnp_cli.trial.preflight import method_problems, pipeline_problems

        self.add(method_problems(methods) if cfg is None else pipeline_problems(cfg, methods))

    def positive(self, value: int | None, option: str) -> None:
        if value is not None and value < 1:
            self.add([_problem(option, "a positive whole number", str(value))])

    def done(self) -> None:
        self.raise_any()


def _problem(option: str, expected: str, got: str) -> Problem:
    return Problem(option, option.lstrip("-"), expected, got)
