"""`pnp config show`: the resolved configuration."""

from __future__ import annotations

from jointpnp_cli.cli.app import Overrides, config_app, handles_input_errors, out


@config_app.command("show")
@handles_input_errors
def config_show(overrides: Overrides = None) -> None:
    """Print the resolved configuration (after overrides) as YAML."""
    from jointpnp_cli.config.compose import compose, to_yaml

    out.print(to_yaml(compose(overrides)), end="", highlight=False, markup=False)
