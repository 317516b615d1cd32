"""A mixture of full-covariance Gaussians over the 7-D grasp, as the MDN prior head outputs it (DESIGN §6).

The mixture lives in *normalised* grasp coordinates u = (g − mean) / std (per-dimension statistics of the
training grasps); :class:`Mixture` converts to and from grasp units (m, rad), so callers only see the 7-D grasp
``[x, y, z, roll, pitch, yaw, preshape]`` of :mod:`jointpnp_cli.grasp.config_space` in the object frame.
Densities are over grasp units: log p(g) = log p_u(u) − Σ log std.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import Tensor, nn

from jointpnp_cli.grasp.config_space import GRASP_DIM


class GraspNormalizer(nn.Module):
    """Per-dimension affine normalisation of the grasp (6- or 7-D); ``mean``/``std`` are checkpoint buffers."""

    mean: Tensor
    std: Tensor

    def __init__(self, dim: int = GRASP_DIM) -> None:
        super().__init__()
        self.dim = dim
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("std", torch.ones(dim))

    def fit(self, grasps: Tensor, min_std: float = 1e-3) -> GraspNormalizer:
        """Set the statistics from training grasps (N, 7); a std below ``min_std`` is raised to it."""
        self.mean.copy_(grasps.mean(0).to(self.mean))
        self.std.copy_(grasps.std(0).clamp_min(min_std).to(self.std))
        return self

    def normalize(self, grasps: Tensor) -> Tensor:
        """(…, 7) grasp units → (…, 7) normalised."""
        return (grasps - self.mean) / self.std

    def denormalize(self, u: Tensor) -> Tensor:
        """(…, 7) normalised → (…, 7) grasp units."""
        return u * self.std + self.mean

    def log_det(self) -> Tensor:
        """Σ log std: the log-Jacobian of grasp units w.r.t. normalised coordinates (scalar)."""
        return self.std.log().sum()


@dataclass(frozen=True)
class Mixture:
    """K-component Gaussian mixtures, one per object view, over the normalised grasp.

    ``log_weights`` (V, K) (log-softmax), ``means`` (V, K, 7) and ``scale_tril`` (V, K, 7, 7) (lower-triangular
    Cholesky factors with a positive diagonal) in normalised coordinates; ``norm`` maps to grasp units.
    """

    log_weights: Tensor
    means: Tensor
    scale_tril: Tensor
    norm: GraspNormalizer

    @property
    def n_views(self) -> int:
        return int(self.log_weights.shape[0])

    def take(self, index: Tensor) -> Mixture:
        """The mixtures of views ``index`` (M,) → a Mixture with V = M (e.g. one row per grasp)."""
        return Mixture(self.log_weights[index], self.means[index], self.scale_tril[index], self.norm)

    def log_prob(self, grasps: Tensor) -> Tensor:
        """log density (N,) of grasps (N, 7) in grasp units; V must be 1 (shared) or N (one view per grasp)."""
        u = self.norm.normalize(grasps)
        diff = (u[:, None, :] - self.means).unsqueeze(-1)  # (N, K, 7, 1)
        z = torch.linalg.solve_triangular(self.scale_tril.expand(*diff.shape[:2], -1, -1), diff, upper=False)
        maha = z.squeeze(-1).square().sum(-1)  # (N, K)
        log_det = self.scale_tril.diagonal(dim1=-2, dim2=-1).log().sum(-1)  # (V, K)
        dim = grasps.shape[-1]
        log_n = -0.5 * maha - log_det - 0.5 * dim * math.log(2.0 * math.pi)
        return torch.logsumexp(self.log_weights + log_n, dim=-1) - self.norm.log_det()

    def sample(self, n: int, generator: torch.Generator | None = None, component: int | None = None) -> Tensor:
        """``n`` grasps per view, (V, n, 7) in grasp units; ``component`` fixes the mixture component."""
        device = generator.device if generator is not None else self.means.device
        n_views = int(self.log_weights.shape[0])
        if component is None:
            probs = self.log_weights.exp().to(device)
            comp = torch.multinomial(probs, n, replacement=True, generator=generator)  # (V, n)
        else:
            comp = torch.full((n_views, n), component, dtype=torch.long, device=device)
        noise = torch.randn(n_views, n, self.means.shape[-1], 1, generator=generator, device=device)
        comp, noise = comp.to(self.means.device), noise.to(self.means)
        rows = torch.arange(n_views, device=self.means.device)[:, None]
        u = self.means[rows, comp] + (self.scale_tril[rows, comp] @ noise).squeeze(-1)
        return self.norm.denormalize(u)

    def component_means(self) -> Tensor:
        """(V, K, 7) component means in grasp units."""
        return self.norm.denormalize(self.means)

    def component_covariances(self) -> Tensor:
        """(V, K, 7, 7) component covariances in grasp units (D L Lᵀ D, D = diag(std))."""
        scaled = self.scale_tril * self.norm.std[:, None]
        return scaled @ scaled.transpose(-1, -2)

    def weights(self) -> Tensor:
        """(V, K) mixture weights."""
        return self.log_weights.exp()

    def mean(self) -> Tensor:
        """(V, 7) mean of the mixture in grasp units."""
        return (self.weights()[..., None] * self.component_means()).sum(-2)

    def covariance(self) -> Tensor:
        """(V, 7, 7) covariance of the mixture in grasp units (within + between components)."""
        w, mu, mean = self.weights(), self.component_means(), self.mean()
        spread = (mu - mean[:, None]).unsqueeze(-1)
        between = spread @ spread.transpose(-1, -2)
        return (w[..., None, None] * (self.component_covariances() + between)).sum(1)


class MixtureHead(nn.Module):
    """Linear heads from a feature (V, H) to a :class:`Mixture` of ``components`` full-covariance Gaussians.

    The Cholesky diagonal is softplus(·) + ``min_scale`` (normalised units), so it is positive and the density
    stays bounded; the strictly-lower part is a free linear output.
    """

    tril_rows: Tensor
    tril_cols: Tensor

    def __init__(self, hidden: int, components: int = 2, dim: int = GRASP_DIM, min_scale: float = 1e-2) -> None:
        super().__init__()
        self.k, self.dim, self.min_scale = components, dim, min_scale
        self.logits = nn.Linear(hidden, components)
        self.mu = nn.Linear(hidden, components * dim)
        self.diag = nn.Linear(hidden, components * dim)
        self.lower = nn.Linear(hidden, components * dim * (dim - 1) // 2)
        self.register_buffer("tril_rows", torch.tril_indices(dim, dim, offset=-1)[0], persistent=False)
        self.register_buffer("tril_cols", torch.tril_indices(dim, dim, offset=-1)[1], persistent=False)

    def forward(self, h: Tensor, norm: GraspNormalizer) -> Mixture:
        v, k, d = h.shape[0], self.k, self.dim
        diag = nn.functional.softplus(self.diag(h)).view(v, k, d) + self.min_scale
        lower = h.new_zeros(v, k, d, d)
        lower[..., self.tril_rows, self.tril_cols] = self.lower(h).view(v, k, -1)
        tril = torch.diag_embed(diag) + lower
        return Mixture(torch.log_softmax(self.logits(h), -1), self.mu(h).view(v, k, d), tril, norm)
