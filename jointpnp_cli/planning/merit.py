"""The augmented-Lagrangian merit of a :class:`Problem` of named terms, evaluated for a batch of requests in one
torch pass (:mod:`jointpnp_cli.planning.solver` runs the outer loops and L-BFGS-B around it)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
import torch

Terms = dict[str, torch.Tensor]


@runtime_checkable
class Problem(Protocol):
    """A problem of named terms, batched over ``x (B, n)`` float64 (any device).

    ``bounds``: ``(lower, upper)`` arrays ``(n,)`` (±inf allowed). ``cost_terms(x)``: name → ``(B,)``, summed into
    f. ``constraint_terms(x)``: name → ``(B, m)`` (or ``(B,)``) values of g ≤ 0. ``equality_terms(x)``: name →
    ``(B, p)`` values of h = 0 (``{}`` if none). Term names and sizes must not change between calls.
    """

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]: ...

    def cost_terms(self, x: torch.Tensor) -> Terms: ...

    def constraint_terms(self, x: torch.Tensor) -> Terms: ...

    def equality_terms(self, x: torch.Tensor) -> Terms: ...


@dataclass(frozen=True)
class Request:
    """One merit evaluation for run ``run`` at ``x (n,)`` with multipliers ``lam (m,)``, ``nu (p,)`` (None: zeros)
    and penalty."""

    run: int
    x: np.ndarray
    lam: np.ndarray | None
    nu: np.ndarray | None
    mu: float


@dataclass(frozen=True)
class Eval:
    """Merit value and gradient ``(n,)`` at a request's x, with f, g ``(m,)`` and h ``(p,)`` there."""

    merit: float
    grad: np.ndarray
    f: float
    g: np.ndarray
    h: np.ndarray


def evaluate_batch(problem: Problem, requests: Sequence[Request], device: torch.device) -> list[Eval]:
    """One torch pass: the merits of ``requests`` (independent rows of one batch) and their gradients."""
    x = torch.as_tensor(np.stack([q.x for q in requests]), dtype=torch.float64, device=device).requires_grad_(True)
    with torch.enable_grad():  # grad mode is per thread, and a caller may hold no_grad
        costs, cons, eqs = terms_at(problem, x)
        f, g, h = _sum(costs, x), cat_terms(cons, x), cat_terms(eqs, x)
        lam = _rows([q.lam for q in requests], g)
        nu = _rows([q.nu for q in requests], h)
        mu = g.new_tensor([q.mu for q in requests])
        shifted = torch.relu(lam + mu[:, None] * g)
        merit = f + (shifted * shifted - lam * lam).sum(1) / (2.0 * mu) + (nu * h).sum(1) + 0.5 * mu * (h * h).sum(1)
        (grad,) = torch.autograd.grad(merit.sum(), x, allow_unused=True, materialize_grads=True)
    out = [t.detach().cpu().numpy().astype(np.float64) for t in (merit, grad, f, g, h)]
    return [Eval(float(out[0][k]), out[1][k], float(out[2][k]), out[3][k], out[4][k]) for k in range(len(requests))]


def _rows(values: list[np.ndarray | None], like: torch.Tensor) -> torch.Tensor:
    """Multipliers ``(B, m)`` as a tensor like ``like``; None rows are zeros; a size mismatch is an error."""
    m = like.shape[1]
    rows = [np.zeros(m) if v is None else v for v in values]
    if any(len(v) != m for v in rows):
        raise ValueError(f"constraint terms changed size between evaluations (now {m} values)")
    return like.new_tensor(np.stack(rows)) if rows else like.new_zeros(0, m)


def terms_at(problem: Problem, x: torch.Tensor) -> tuple[Terms, Terms, Terms]:
    """The three term dicts at ``x (B, n)``, each value reshaped to ``(B,)`` (costs) or ``(B, m)``."""
    b = x.shape[0]
    costs = {k: _shaped(v, (b,)) for k, v in problem.cost_terms(x).items()}
    cons = {k: _shaped(v, (b, -1)) for k, v in problem.constraint_terms(x).items()}
    eqs = {k: _shaped(v, (b, -1)) for k, v in problem.equality_terms(x).items()}
    return costs, cons, eqs


def _shaped(v: torch.Tensor, shape: tuple[int, ...]) -> torch.Tensor:
    """``v`` reshaped to ``shape`` (``(B,)`` or ``(B, -1)``); ``v`` itself where it has that shape already (a
    reshape to the same shape would still add an autograd node)."""
    same = v.dim() == len(shape) and v.shape[0] == shape[0]
    return v if same else v.reshape(shape)


def _sum(terms: Terms, x: torch.Tensor) -> torch.Tensor:
    return torch.stack(list(terms.values()), 0).sum(0) if terms else x.new_zeros(x.shape[0])


def cat_terms(terms: Terms, x: torch.Tensor) -> torch.Tensor:
    return torch.cat(list(terms.values()), 1) if terms else x.new_zeros(x.shape[0], 0)
