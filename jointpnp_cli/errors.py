"""User-facing input errors: each names the file, the field and what was expected.

The CLI turns an :class:`InputError` into a readable message and exit code 2, never a traceback.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, TypeVar


@dataclass(frozen=True)
class Problem:
    """One problem with one field of one input file."""

    source: str  # a file path, or "overrides" / "config"
    field: str  # dotted path of the field, e.g. "objects[2].model"
    expected: str  # what was expected, in words
    got: str = ""  # what was found, short

    def __str__(self) -> str:
        got = f" (got {self.got})" if self.got else ""
        return f"{self.source}: {self.field}: expected {self.expected}{got}"


class InputError(Exception):
    """Bad user input: a bad scene file, config value or override. Holds every problem found."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    @classmethod
    def single(cls, source: str, field: str, expected: str, got: str = "") -> InputError:
        return cls([Problem(source, field, expected, got)])


T = TypeVar("T")


class Problems:
    """Collects the problems of several checks so that they are all reported at once (one :class:`InputError`)."""

    def __init__(self) -> None:
        self.found: list[Problem] = []

    def attempt(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T | None:
        """``fn(*args, **kwargs)``, or None with its problems kept when it raises :class:`InputError`."""
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            self.found.extend(exc.problems)
            return None

    def add(self, problems: Iterable[Problem | None]) -> None:
        self.found.extend(p for p in problems if p is not None)

    def raise_any(self) -> None:
        """Raise every problem found (in the order found, without repeats), if there is any."""
        if self.found:
            raise InputError(list(dict.fromkeys(self.found)))
