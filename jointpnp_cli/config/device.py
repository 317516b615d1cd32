"""Torch's device and CPU thread count as the configuration asks (torch is imported only when called)."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from jointpnp_cli.errors import Problem

if TYPE_CHECKING:
    from jointpnp_cli.config.schema.root import Config


def valid_device(name: str) -> bool:
    """Whether ``name`` is a device name the config accepts: auto, cpu, cuda or cuda:N."""
    return name in ("auto", "cpu", "cuda") or (name.startswith("cuda:") and name[5:].isdigit())


def device_problem(name: str, key: str = "device") -> Problem | None:
    """Why the device ``name`` (of config field ``key``) cannot be used on this machine, or None.

    Only a CUDA name imports torch (to ask how many CUDA devices there are)."""
    if not valid_device(name):
        return Problem("config", key, "auto, cpu, cuda or cuda:N", name)
    if not name.startswith("cuda"):
        return None
    count = cuda_devices()
    index = int(name[5:]) if ":" in name else 0
    if count == 0:
        return Problem("config", key, "a device this machine has: auto or cpu (torch sees no CUDA device)", name)
    if index >= count:
        return Problem("config", key, f"auto, cpu or cuda:0 … cuda:{count - 1} (this machine has {count})", name)
    return None


def cuda_devices() -> int:
    """How many CUDA devices torch can use here (0 for a CPU-only build or without a GPU)."""
    import torch

    try:
        return torch.cuda.device_count() if torch.cuda.is_available() else 0
    except (AssertionError, RuntimeError):
        return 0


def torch_device(cfg: Config) -> Any:
    """The torch device the config asks for (``auto``: CUDA when present, else CPU)."""
    import torch

    if cfg.device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(cfg.device)


@contextmanager
def torch_threads(n: int) -> Iterator[None]:
    """Run with ``n`` torch CPU threads (0: leave torch's setting), restoring the previous count after."""
    import torch

    before = torch.get_num_threads()
    if n > 0:
        torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)
