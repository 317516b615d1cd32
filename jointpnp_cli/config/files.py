"""Path checks for the validation before a command starts: a folder it will write, a file it will read.

Writability is tested by creating (and removing) a small file in the folder, or in its nearest existing ancestor
when the folder does not exist yet: permission bits, read-only mounts and full disks all show up, also for root.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.errors import Problem

FOLDER = "a folder that exists and can be written, or can be created"


def repo_path(value: str) -> Path:
    """A config path: relative to the repository root unless absolute (``~`` expanded)."""
    path = Path(value).expanduser()
    return path if path.is_absolute() else REPO_ROOT / path


def folder_problem(path: Path, source: str, field: str) -> Problem | None:
    """None when ``path`` is a writable folder or could be created; otherwise why not."""
    path = Path(path).expanduser()
    if path.exists() and not path.is_dir():
        return Problem(source, field, FOLDER, f"{path} is a file")
    base = path
    while not base.exists() and base != base.parent:
        base = base.parent
    if not base.is_dir():
        return Problem(source, field, FOLDER, f"{base} is a file, so {path} cannot be created")
    why = _write_probe(base)
    if why:
        where = str(path) if base == path else f"{path} (in {base})"
        return Problem(source, field, FOLDER, f"cannot write {where}: {why}")
    return None


def file_problem(path: Path, source: str, field: str, what: str) -> Problem | None:
    """None when ``path`` is an existing, readable file; otherwise a problem expecting ``what``."""
    path = Path(path).expanduser()
    if not path.is_file():
        return Problem(source, field, what, f"{path}: {'a folder' if path.is_dir() else 'no such file'}")
    if not os.access(path, os.R_OK):
        return Problem(source, field, what, f"{path}: not readable")
    return None


def _write_probe(folder: Path) -> str:
    """'' when a file can be created in ``folder``, else the operating system's reason."""
    try:
        fd, name = tempfile.mkstemp(prefix=".pnp-write-check-", dir=folder)
    except OSError as exc:
        return exc.strerror or type(exc).__name__
    os.close(fd)
    os.unlink(name)
    return ""
