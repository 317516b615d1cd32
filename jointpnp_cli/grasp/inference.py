"""Grasp inference (paper §IV-B after Lu et al., RAM 2020): MDN samples refined by L-BFGS-B.

Each of ``n`` samples from the object-conditioned MDN (palms inside the object's box rejected) is refined
by scipy's L-BFGS-B on the grasp cost −log F(θ) − w_prior · log p_MDN(θ) with torch gradients; bounds:
preshape [0, π/2], palm position within ``margin`` of the box (and ``table_margin`` above the table when its
height is given), angles free. The result lists the refined grasps best (lowest cost) first.
Grasps are ``[x, y, z, roll, pitch, yaw(, preshape)]`` in the object frame (m, rad): 7-D for a hand with a
preshape, 6-D without (the model's size).
"""

from __future__ import annotations

import copy
import time
from dataclasses import dataclass

import numpy as np
import torch
from scipy.optimize import minimize

from jointpnp_cli.grasp.config_space import POSE_DIM, PRESHAPE_MAX, GraspConfig
from jointpnp_cli.grasp.model import GraspModel, ObjectCode

Bounds = list[tuple[float | None, float | None]]


@dataclass(frozen=True)
class InferredGrasps:
    """Refined grasps (n, D), best first, with their ``costs`` (n,), success probabilities F (n,),
    ``log_prior`` (n,), the MDN samples they started from ``initial`` (n, D) and L-BFGS-B ``iterations``."""

    grasps: np.ndarray
    costs: np.ndarray
    success_prob: np.ndarray
    log_prior: np.ndarray
    initial: np.ndarray
    iterations: np.ndarray
    time_s: float

    @property
    def best(self) -> GraspConfig:
        return GraspConfig.from_vector(self.grasps[0])


def grasp_bounds(
    dims: np.ndarray, margin: float = 0.3, table_z: float | None = None, table_margin: float = 0.02,
    n_preshape: int = 1,
) -> Bounds:  # fmt: skip
    """L-BFGS-B bounds of the grasp on a box ``dims`` (m): position in the box ± ``margin`` (z from
    ``table_z + table_margin`` when given, else from the box bottom), angles free, the preshape (if the hand has
    one: ``n_preshape`` 1) [0, π/2]."""
    half = 0.5 * np.asarray(dims, dtype=float)
    z_low = -half[2] if table_z is None else table_z + table_margin
    return [
        (-half[0] - margin, half[0] + margin),
        (-half[1] - margin, half[1] + margin),
        (float(z_low), half[2] + margin),
        (None, None),
        (None, None),
        (None, None),
        *[(0.0, PRESHAPE_MAX)] * n_preshape,
    ]


def _clip(grasps: torch.Tensor, bounds: Bounds) -> torch.Tensor:
    lo = torch.tensor([-np.inf if b[0] is None else b[0] for b in bounds], dtype=grasps.dtype)
    hi = torch.tensor([np.inf if b[1] is None else b[1] for b in bounds], dtype=grasps.dtype)
    return torch.maximum(torch.minimum(grasps, hi.to(grasps.device)), lo.to(grasps.device))


def sample_initial(
    code: ObjectCode, dims: np.ndarray, n: int, bounds: Bounds, generator: torch.Generator, max_rounds: int = 20
) -> torch.Tensor:
    """``n`` MDN samples (n, 7) of the single view in ``code`` with palms outside the box ``dims``, clipped
    to ``bounds``; after ``max_rounds`` rounds of 4n draws the shortfall is filled with inside samples."""
    half = torch.as_tensor(0.5 * np.asarray(dims, dtype=float), dtype=code.dims.dtype, device=code.dims.device)
    kept: list[torch.Tensor] = []
    drawn = []
    for _ in range(max_rounds):
        g = code.mixture.sample(4 * n, generator)[0]
        drawn.append(g)
        kept.append(g[~(g[:, :3].abs() < half).all(-1)])
        if sum(len(k) for k in kept) >= n:
            break
    pool = torch.cat([*kept, *drawn])[:n]
    return _clip(pool, bounds)


def around(x0: np.ndarray, bounds: Bounds, trust_region: tuple[float, float] | None) -> Bounds:
    """``bounds`` intersected with x0 ± (position, angle) ``trust_region`` (the preshape keeps its bounds)."""
    if trust_region is None:
        return bounds
    out: Bounds = []
    for i, (lo, hi) in enumerate(bounds):
        if i >= POSE_DIM:
            out.append((lo, hi))
            continue
        r = trust_region[0] if i < 3 else trust_region[1]
        out.append((x0[i] - r if lo is None else max(lo, x0[i] - r), x0[i] + r if hi is None else min(hi, x0[i] + r)))
    return out


def refine(
    model: GraspModel,
    code: ObjectCode,
    x0: np.ndarray,
    bounds: list[Bounds],
    maxiter: int,
    w_prior: float | None = None,
) -> tuple[np.ndarray, int]:
    """One L-BFGS-B solve of the summed cost of the grasps ``x0`` (n, 7) (the costs are independent, so the
    sum's minimiser is every grasp's), ``bounds`` per grasp; returns (grasps (n, 7), iterations)."""
    dtype, device = code.features.dtype, code.features.device
    n = x0.shape[0]

    def fun(x: np.ndarray) -> tuple[float, np.ndarray]:
        g = torch.tensor(x.reshape(n, -1), dtype=dtype, device=device, requires_grad=True)
        cost = model.cost(code, g, w_prior).sum()
        (grad,) = torch.autograd.grad(cost, g)
        return float(cost.detach()), grad.double().cpu().numpy().ravel()

    flat = [b for per_grasp in bounds for b in per_grasp]
    res = minimize(
        fun, np.asarray(x0, float).ravel(), jac=True, method="L-BFGS-B", bounds=flat, options={"maxiter": maxiter}
    )
    return np.asarray(res.x).reshape(n, -1), int(res.nit)


def infer_grasps(
    model: GraspModel,
    voxels: np.ndarray,
    dims: np.ndarray,
    n_samples: int,
    generator: torch.Generator,
    maxiter: int = 60,
    w_prior: float | None = None,
    table_z: float | None = None,
    trust_region: tuple[float, float] | None = None,
    double: bool = True,
    batched: bool = True,
) -> InferredGrasps:
    """Grasps for one object view: voxels (32, 32, 32), dims (3,) m; ``table_z`` the table top in the object
    frame (m) if known; ``trust_region`` (m, rad): keep each palm within that box around its MDN sample (Lu et
    al.'s "constraint" bounds, e.g. (0.05, 0.05π)). ``double``: optimise a float64 copy of the model (cleaner
    L-BFGS-B line searches). ``batched``: one L-BFGS-B run on all samples stacked (one torch pass per step;
    much faster), else one run per sample."""
    start = time.perf_counter()
    net = copy.deepcopy(model).double().eval() if double else model.eval()
    for p in net.parameters():
        p.requires_grad_(False)
    dtype = torch.float64 if double else torch.float32
    vox = torch.as_tensor(np.asarray(voxels)[None], device=net.device)
    dim_t = torch.as_tensor(np.asarray(dims, dtype=float)[None], dtype=dtype, device=net.device)
    with torch.no_grad():
        code = net.condition(vox, dim_t)
    bounds = grasp_bounds(dims, table_z=table_z, n_preshape=net.norm.dim - POSE_DIM)
    init = sample_initial(code, dims, n_samples, bounds, generator).cpu().numpy()
    per_grasp = [around(x0, bounds, trust_region) for x0 in init]
    if batched:
        grasps, nit = refine(net, code, init, per_grasp, maxiter, w_prior)
        iterations = np.full(len(init), nit)
    else:
        solved = [refine(net, code, init[i : i + 1], per_grasp[i : i + 1], maxiter, w_prior) for i in range(len(init))]
        grasps, iterations = np.concatenate([s[0] for s in solved]), np.array([s[1] for s in solved])
    with torch.no_grad():
        g = torch.as_tensor(grasps, dtype=dtype, device=net.device)
        log_f = net.log_prob_success(code, g).cpu().numpy()
        log_p = net.log_prior(code, g).cpu().numpy()
        costs = net.cost(code, g, w_prior).cpu().numpy()
    order = np.argsort(costs, kind="stable")
    return InferredGrasps(
        grasps[order],
        costs[order],
        np.exp(log_f[order]),
        log_p[order],
        init[order],
        iterations[order],
        time.perf_counter() - start,
    )
