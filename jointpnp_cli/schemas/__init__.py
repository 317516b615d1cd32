"""Dataclass schemas of the config groups; :mod:`jointpnp_cli.config` composes and checks them."""
