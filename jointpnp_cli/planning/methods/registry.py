"""The one registry of planning methods: name → ``method(ctx) -> MethodResult``.

The config check, the benchmark's method list, the report's order and the tests take their method names from
:data:`METHODS` (in this order). A new method is one module in this package and one line here.
"""

from __future__ import annotations

from jointpnp_cli.errors import InputError
from jointpnp_cli.planning.methods.base import Method
from jointpnp_cli.planning.methods.joint import joint
from jointpnp_cli.planning.methods.sampling import sampling
from jointpnp_cli.planning.methods.sequential import sequential

METHODS: dict[str, Method] = {"joint": joint, "sequential": sequential, "sampling": sampling}
METHOD_NAMES: tuple[str, ...] = tuple(METHODS)


def get_method(name: str) -> Method:
    """The method registered as ``name``; an unknown name is an :class:`InputError` (exit 2)."""
    if name not in METHODS:
        raise InputError.single("--method", "method", "one of " + ", ".join(METHODS), name)
    return METHODS[name]
