"""The same arithmetic on every x86-64 machine with AVX2 (``jointpnp_cli/__init__.py``): numpy's transcendental
loops and OpenBLAS's LAPACK kernels give other last bits with AVX-512, which changed whole trials between the machine
that ran the committed benchmarks (AVX2) and an AVX-512 one. The hashes below are the AVX2 results, measured with
the pin on an AVX-512 machine and equal to an unpinned run's where AVX-512 is absent; without the pin an AVX-512
machine gives others (numpy exp ``57640a14…``, LAPACK solve ``7e84cc26…``, one OpenBLAS thread)."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest

import jointpnp_cli
from jointpnp_cli import SAME_ON_EVERY_X86, X86

x86_only = pytest.mark.skipif(not X86, reason="the pin and its reference results are x86-64's")


def _digest(a: np.ndarray) -> str:
    return hashlib.sha1(np.ascontiguousarray(a).tobytes()).hexdigest()[:8]


@x86_only
def test_numpy_and_lapack_give_the_avx2_results() -> None:
    assert jointpnp_cli.numerics_pinned()
    x = np.random.default_rng(0).uniform(-10, 10, 100_000)
    assert _digest(np.exp(x)) == "bf7ff908"
    assert _digest(np.log(np.abs(x))) == "5cfae9bb"
    rng = np.random.default_rng(0)
    A, B = rng.standard_normal((200, 200)), rng.standard_normal((200, 7))
    assert _digest(np.linalg.solve(A, B)) == "8fc04ae7"


@x86_only
def test_pnp_pins_before_numpy_loads() -> None:
    """A fresh ``pnp`` process, with none of the pinning variables in its environment, runs pinned."""
    env = {k: v for k, v in os.environ.items() if k not in SAME_ON_EVERY_X86}
    code = ("import jointpnp_cli.cli.main, os, jointpnp_cli as j; "
            "print(j.numerics_pinned(), os.environ['OPENBLAS_CORETYPE'])")  # fmt: skip
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["True", "Haswell"]
