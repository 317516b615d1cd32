"""Scene YAML: the dialect (YAML 1.2 booleans) and reading typed fields while collecting every problem."""

from __future__ import annotations

import math
import re
from typing import Any

import yaml

from jointpnp_cli.errors import Problem


class FieldReader:
    """Collects problems while reading fields from parsed YAML."""

    def __init__(self, src: str):
        self.src = src
        self.problems: list[Problem] = []

    def fail(self, fld: str, expected: str, got: Any = "") -> None:
        self.problems.append(Problem(self.src, fld, expected, _short(got)))

    def string(self, d: dict, key: str, fld: str, default: str | None = None) -> str | None:
        if key not in d:
            if default is None:
                self.fail(fld, "a string (required field is missing)")
            return default
        if not isinstance(d[key], str) or not d[key]:
            self.fail(fld, "a non-empty string", d[key])
            return default
        return d[key]

    def number(self, d: dict, key: str, fld: str, default: float | None = None, positive: bool = False) -> float:
        if key not in d:
            if default is None:
                self.fail(fld, "a number (required field is missing)")
                return math.nan
            return default
        val = d[key]
        if isinstance(val, bool) or not isinstance(val, int | float) or not math.isfinite(val):
            self.fail(fld, "a finite number", val)
            return math.nan
        if positive and val <= 0:
            self.fail(fld, "a positive number", val)
        return float(val)

    def flag(self, d: dict, key: str, fld: str, default: bool = False) -> bool:
        if key not in d:
            return default
        if not isinstance(d[key], bool):
            self.fail(fld, "true or false", d[key])
            return default
        return d[key]

    def integer(self, d: dict, key: str, fld: str, default: int | None) -> Any:
        if key not in d or d[key] is None:
            return default
        if isinstance(d[key], bool) or not isinstance(d[key], int):
            self.fail(fld, "an integer", d[key])
            return default
        return d[key]

    def vector(self, d: dict, key: str, fld: str, n: int, default: tuple | None = None) -> tuple:
        if key not in d:
            if default is None:
                self.fail(fld, f"a list of {n} numbers (required field is missing)")
                return (math.nan,) * n
            return default
        val = d[key]
        ok = isinstance(val, list | tuple) and len(val) == n
        ok = ok and all(not isinstance(x, bool) and isinstance(x, int | float) and math.isfinite(x) for x in val)
        if not ok:
            self.fail(fld, f"a list of {n} finite numbers", val)
            return (math.nan,) * n
        return tuple(float(x) for x in val)

    def items(self, d: dict, key: str, parse: Any) -> list:
        val = d.get(key)
        if not isinstance(val, list) or not val:
            self.fail(key, "a non-empty list", "missing" if val is None else val)
            return []
        out = []
        for i, item in enumerate(val):
            fld = f"{key}[{i}]"
            if not isinstance(item, dict):
                self.fail(fld, "a mapping", item)
                continue
            out.append(parse(self, item, fld))
        return out

    def sub(self, d: dict, key: str, parse: Any) -> Any:
        val = d.get(key)
        if not isinstance(val, dict):
            self.fail(key, "a mapping", "missing" if val is None else val)
            return None
        return parse(self, val, key)

    def unknown(self, d: dict, allowed: set[str], fld: str) -> None:
        for key in d:
            if key not in allowed:
                self.fail(f"{fld}.{key}", "one of the fields " + ", ".join(sorted(allowed)), "an unknown field")


def _short(val: Any) -> str:
    text = "" if val == "" else repr(val)
    return text if len(text) <= 60 else text[:57] + "..."


# ----------------------------------------------------------------------------- YAML 1.2 booleans


class _Loader(yaml.SafeLoader):
    """A safe loader with YAML 1.2 booleans: only true/false, so ``on: pick_table`` keeps the key ``on``."""


class _Dumper(yaml.SafeDumper):
    """A safe dumper that writes ``on`` (and yes/no/off) unquoted, as :class:`_Loader` reads them."""


def _yaml12_bools(cls: type[yaml.SafeLoader] | type[yaml.SafeDumper]) -> None:
    cls.yaml_implicit_resolvers = {
        first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
        for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    pattern = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
    cls.add_implicit_resolver("tag:yaml.org,2002:bool", pattern, list("tTfF"))


_yaml12_bools(_Loader)
_yaml12_bools(_Dumper)


def read_yaml(text: str) -> Any:
    """Parse scene YAML safely, with YAML 1.2 booleans."""
    return yaml.load(text, Loader=_Loader)


def dump_yaml(data: Any) -> str:
    """Write scene YAML that :func:`read_yaml` reads back unchanged (flow style for short lists)."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=None, width=110)
