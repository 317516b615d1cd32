"""User-facing input errors: each names the file, the field and what was expected.

The CLI turns an :class:`InputError` into a readable message and exit code 2, never a traceback.
"""

from __future__ import annotations

from dataclasses import dataclass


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
