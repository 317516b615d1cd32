"""Shared test set-up: one torch thread everywhere. The tests' networks and batches are tiny, and with two threads
torch's workers slow down 10–100× whenever the other core is busy (pytest -n 2 keeps both busy)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import torch


@pytest.fixture(scope="session", autouse=True)
def one_torch_thread() -> Iterator[None]:
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
