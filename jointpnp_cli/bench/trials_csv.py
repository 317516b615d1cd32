"""``trials.csv`` (DESIGN §7): one row per finished trial, appended and flushed as each trial finishes.

The writer never rewrites a row: it appends, flushes and fsyncs one complete line at a time. A line torn by a
hard kill (no final newline) is dropped when the file is opened again, so that trial is simply run again.
NaN is written as an empty cell.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from jointpnp_cli.trial.record import COLUMNS, TrialRecord

Key = tuple[str, str, str, int]


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


def _drop_torn_line(path: Path) -> bool:
    """Truncate ``path`` after its last newline; True when a partial line was removed."""
    data = path.read_bytes()
    if not data or data.endswith(b"\n"):
        return False
    with path.open("r+b") as fh:
        fh.truncate(data.rfind(b"\n") + 1)
    return True


class TrialWriter:
    """Appends :class:`TrialRecord` rows to a CSV file, one durable line per call.

    A new (or empty) file gets the :data:`~jointpnp_cli.trial.record.COLUMNS` header. An existing file keeps its own
    header: columns it lacks are not written, columns it has that the record lacks stay empty.
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.dropped_torn_line = self.path.exists() and _drop_torn_line(self.path)
        fresh = not self.path.exists() or self.path.stat().st_size == 0
        self.columns = list(COLUMNS) if fresh else _header(self.path)
        self._fh: TextIO = self.path.open("a", newline="", encoding="utf-8")
        if fresh:
            self._write_line(self.columns)

    def _write_line(self, cells: list[str]) -> None:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow(cells)
        self._fh.write(buf.getvalue())
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def write(self, record: TrialRecord) -> None:
        row = record.to_row()
        self._write_line([_cell(row.get(c, "")) for c in self.columns])

    def close(self) -> None:
        self._fh.close()

    def __enter__(self) -> TrialWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _header(path: Path) -> list[str]:
    with path.open(newline="", encoding="utf-8") as fh:
        return next(csv.reader(fh), list(COLUMNS))


@dataclass(frozen=True)
class TrialTable:
    """The rows of a ``trials.csv``; ``skipped`` counts lines that did not parse (a torn last line, …)."""

    records: tuple[TrialRecord, ...]
    skipped: int = 0

    def keys(self) -> set[Key]:
        return {r.key for r in self.records}


def read_trials(path: Path) -> TrialTable:
    """Every parseable row of ``path`` (an absent file is empty). A repeated key keeps its first row."""
    path = Path(path)
    if not path.exists():
        return TrialTable(())
    text = path.read_text(encoding="utf-8")
    torn = bool(text) and not text.endswith("\n")
    lines = text.splitlines(keepends=True)
    if torn:
        lines = lines[:-1]
    records: dict[Key, TrialRecord] = {}
    skipped = int(torn)
    for row in csv.DictReader(lines):
        try:
            record = TrialRecord.from_row(row)
        except (ValueError, TypeError):
            skipped += 1
            continue
        records.setdefault(record.key, record)
    return TrialTable(tuple(records.values()), skipped)
