"""The `pnp` entry point: the Typer app with every verb registered (one module per verb)."""

from __future__ import annotations

from jointpnp_cli.cli import benchmark, config, plan, render, replay, report, scenes, train_grasp
from jointpnp_cli.cli.app import app

VERBS = (benchmark, config, plan, render, replay, report, scenes, train_grasp)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
