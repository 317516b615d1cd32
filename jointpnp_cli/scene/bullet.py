"""PyBullet clients, quietly: the C library prints a build banner on import and ``argv[0]=`` on connect.

Import pybullet through this module and create clients with :func:`connect` so that the command line's
output (tables, file paths) stays clean. Every world gets its own DIRECT client, never the global one.
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager

_LIBC = ctypes.CDLL(None)


@contextmanager
def quiet_c_output() -> Iterator[None]:
    """Send what C code writes to file descriptors 1 and 2 to /dev/null for the duration of the block."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), 1)
            os.dup2(devnull.fileno(), 2)
            try:
                yield
            finally:
                _LIBC.fflush(None)  # C stdio buffers must reach /dev/null, not the restored streams
    finally:
        for fd, copy in zip((1, 2), saved, strict=True):
            os.dup2(copy, fd)
            os.close(copy)


with quiet_c_output():
    import pybullet
    from pybullet_utils.bullet_client import BulletClient


def connect(gui: bool = False) -> BulletClient:
    """A new headless (DIRECT) PyBullet client; with ``gui``, PyBullet's window when a display exists (one per
    process), else a warning and a headless client."""
    if gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        print("warning: no display (DISPLAY unset): running headless", file=sys.stderr)
        gui = False
    with quiet_c_output():
        return BulletClient(connection_mode=pybullet.GUI if gui else pybullet.DIRECT)
