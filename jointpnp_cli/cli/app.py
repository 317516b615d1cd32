"""The `pnp` command line (Typer). Thin: parse arguments, compose the config, call the library.

Every command takes trailing Hydra overrides, e.g. ``pnp render scene.yaml sim.camera.width=640``.
Bad input (a scene file, a config value, an override) is reported with file, field and expectation,
and exits with code 2 — never a traceback.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console

from jointpnp_cli.errors import InputError

app = typer.Typer(
    help="jointpnp: plan a grasp and its placement together, and measure it in PyBullet.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
scenes_app = typer.Typer(help="Generate and check scene files.", no_args_is_help=True)
config_app = typer.Typer(help="Inspect the configuration.", no_args_is_help=True)
app.add_typer(scenes_app, name="scenes")
app.add_typer(config_app, name="config")

out = Console()
err = Console(stderr=True)
F = TypeVar("F", bound=Callable[..., Any])

Overrides = Annotated[
    list[str] | None, typer.Argument(help="Hydra overrides, e.g. sim.camera.width=640 seed=3", show_default=False)
]


def handles_input_errors(fn: F) -> F:
    """Turn :class:`InputError` into a clear message and exit code 2."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            for problem in exc.problems:
                err.print(f"[bold red]error:[/] {problem}", highlight=False, soft_wrap=True)
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]


def quiet_pybullet() -> None:
    """Import pybullet with its C-level banner silenced (see :mod:`jointpnp_cli.scene.bullet`)."""
    import jointpnp_cli.scene.bullet  # noqa: F401


# ----------------------------------------------------------------------------- config


# ----------------------------------------------------------------------------- scenes


# ----------------------------------------------------------------------------- pictures


OutPng = Annotated[Path | None, typer.Option("--out", help="PNG to write (default: results/render/<name>.png)")]


# ----------------------------------------------------------------------------- grasp model


# ----------------------------------------------------------------------------- planning


# ----------------------------------------------------------------------------- benchmark
