"""Smooth stand-ins for min and max used by the planning costs and constraints (torch, differentiable).

A hard ``min`` over many points sends the gradient to the one arg-min point only (the authors' collision
constraints did that: a non-smooth max-type constraint). The soft versions spread the gradient over all points
with weights ``softmax(∓v/τ)``, so a constraint "clearance ≥ ε" built on them sees every point near the surface.

Bias: for ``N`` values, ``min(v) − τ·ln N ≤ softmin(v, τ) ≤ min(v)`` (and the mirror image for ``softmax``), so a
constraint ``softmin(sd) ≥ ε`` is conservative: it implies ``min(sd) ≥ ε``. ``temperature = 0`` gives the hard one.
"""

from __future__ import annotations

import torch


def softmin(values: torch.Tensor, temperature: float, dim: int = -1) -> torch.Tensor:
    """Smooth minimum ``−τ·logsumexp(−v/τ)`` of ``values`` along ``dim`` (same units as ``values``).

    ``temperature`` τ ≥ 0 is in the units of ``values`` (e.g. m for signed distances); 0 is the hard minimum.
    The result has ``dim`` removed. Gradient w.r.t. ``values``: ``softmax(−v/τ)`` along ``dim`` (sums to 1).
    """
    _check(temperature)
    if temperature == 0:
        return values.amin(dim=dim)
    return -temperature * torch.logsumexp(values / -temperature, dim=dim)  # v/(−τ) ≡ −v/τ bit for bit, one op less


def softmin_violation(values: torch.Tensor, temperature: float, dim: int = -1) -> torch.Tensor:
    """``−softmin(values, τ)`` along ``dim``, which is kept (size 1): the constraint ``g ≤ 0`` of "every value
    ≥ 0" (same units as ``values``). ``τ·logsumexp(v/(−τ))`` is bit for bit the negated :func:`softmin` (the
    roundings of ±τ·x are symmetric), in fewer ops."""
    _check(temperature)
    if temperature == 0:
        return -values.amin(dim=dim, keepdim=True)
    return temperature * torch.logsumexp(values / -temperature, dim=dim, keepdim=True)


def _check(temperature: float) -> None:
    if temperature < 0:
        raise ValueError(f"temperature must be ≥ 0, got {temperature}")


def softmax(values: torch.Tensor, temperature: float, dim: int = -1) -> torch.Tensor:
    """Smooth maximum ``τ·logsumexp(v/τ)`` along ``dim``; ``max(v) ≤ softmax ≤ max(v) + τ·ln N``; τ = 0: hard max."""
    return -softmin(-values, temperature, dim=dim)
