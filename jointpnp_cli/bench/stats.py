"""Statistics of a benchmark: Wilson score intervals for success rates, the exact McNemar test for paired
successes, and location/spread summaries that ignore stages that did not run (NaN).

Pure Python and numpy, no scipy: the numbers must be checkable by hand.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

Z95 = 1.959963984540054  # standard normal quantile at 0.975


def wilson_interval(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion ``successes / n`` (95% for the default ``z``).

    ``(nan, nan)`` when ``n == 0``. Unlike the normal (Wald) interval it stays inside [0, 1] and is not
    degenerate at 0/n or n/n, which matters at the paper's 16–30 trials per method.
    """
    if n < 0 or not 0 <= successes <= n:
        raise ValueError(f"need 0 <= successes <= n, got {successes} of {n}")
    if n == 0:
        return math.nan, math.nan
    p = successes / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def mcnemar_exact(b: int, c: int) -> float:
    """Two-sided exact McNemar p-value from the discordant pair counts ``b`` and ``c``.

    Under the null each discordant pair is equally likely to go either way, so min(b, c) ~ Binomial(b + c, ½):
    p = min(1, 2 · P[X ≤ min(b, c)]). No discordant pairs gives p = 1.
    """
    if b < 0 or c < 0:
        raise ValueError(f"discordant counts must be ≥ 0, got {b}, {c}")
    n = b + c
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(min(b, c) + 1))
    return min(1.0, 2.0 * tail / 2.0**n)


@dataclass(frozen=True)
class PairedTest:
    """Exact McNemar test of method A against method B on the same (scene, repeat) pairs.

    ``a_only``: pairs where A succeeded and B failed (b); ``b_only``: the reverse (c).
    """

    n_pairs: int
    a_only: int
    b_only: int
    both: int
    p_value: float


def paired_test(a: Sequence[bool], b: Sequence[bool]) -> PairedTest:
    """McNemar test on aligned outcome lists (``a[i]`` and ``b[i]`` are the same pair)."""
    if len(a) != len(b):
        raise ValueError(f"paired outcomes need equal lengths, got {len(a)} and {len(b)}")
    a_only = sum(1 for x, y in zip(a, b, strict=True) if x and not y)
    b_only = sum(1 for x, y in zip(a, b, strict=True) if y and not x)
    both = sum(1 for x, y in zip(a, b, strict=True) if x and y)
    return PairedTest(len(a), a_only, b_only, both, mcnemar_exact(a_only, b_only))


@dataclass(frozen=True)
class Spread:
    """Mean, sample standard deviation (ddof 1) and median of the finite values; ``n`` counts them."""

    n: int
    mean: float
    sd: float
    median: float


def spread(values: Iterable[float]) -> Spread:
    """:class:`Spread` of the finite values (NaN: the stage did not run); all NaN when there are none."""
    arr = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if arr.size == 0:
        return Spread(0, math.nan, math.nan, math.nan)
    sd = float(arr.std(ddof=1)) if arr.size > 1 else math.nan
    return Spread(int(arr.size), float(arr.mean()), sd, float(np.median(arr)))
