"""Shared test set-up: the arm's kinematics (one per session), and one torch thread everywhere. The tests'
networks and batches are tiny, and with two threads torch's workers slow down 10–100× whenever the other core is
busy (pytest -n 2 keeps both busy)."""

from __future__ import annotations

from collections.abc import Iterator

# isort: off
import jointpnp_cli  # noqa: F401  (first: it pins numpy's and torch's arithmetic before torch loads numpy)
import pytest
import torch

# isort: on

from jointpnp_cli.robot.kinematics import ArmKinematics


@pytest.fixture(scope="session", autouse=True)
def one_torch_thread() -> Iterator[None]:
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


@pytest.fixture(scope="session")
def kin() -> ArmKinematics:
    """The arm's batched FK/IK (torch, CPU, float64)."""
    return ArmKinematics()
