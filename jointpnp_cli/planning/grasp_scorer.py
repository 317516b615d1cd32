"""The grasp terms of the pick-and-place problem: log F of the voxel CNN and the MDN log prior of 7-D grasps
(``[x, y, z, roll, pitch, yaw, preshape]``, the palm in the object frame), for one object view whose code is
computed once; float64 on the planner's device."""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence

import numpy as np
import torch
from torch import Tensor

from jointpnp_cli.grasp.mdn import Mixture
from jointpnp_cli.grasp.model import GraspModel, ObjectCode

TWO_PI = 2.0 * math.pi
GIMBAL_FADE = 0.05  # cos(pitch) scale under which the MDN prior fades (see GraspScorer.faded_log_prior)


class GraspScorer:
    """log F and the MDN log prior of 7-D grasps for one object view, the view's code computed once (float64)."""

    def __init__(self, model: GraspModel, code: ObjectCode, w_prior: float) -> None:
        self.model, self.code, self.w_prior = model, code, float(w_prior)
        mix = code.mixture
        turns = torch.arange(-2, 3, dtype=mix.means.dtype, device=mix.means.device) * TWO_PI
        self.dim = int(mix.means.shape[-1])  # 7, or 6 for a hand without a preshape
        images = torch.zeros(len(turns) ** 2, self.dim, dtype=mix.means.dtype, device=mix.means.device)
        images[:, 3], images[:, 5] = turns.repeat_interleave(len(turns)), turns.repeat(len(turns))
        self._images = images  # (25, D): 2π turns of roll and yaw
        # the second representation (roll + π, π − pitch, yaw + π) as flip_shift + grasp·flip_sign (exact: ±1)
        self._flip_sign = torch.ones(self.dim, dtype=mix.means.dtype, device=mix.means.device)
        self._flip_sign[4] = -1.0
        self._flip_shift = torch.zeros_like(self._flip_sign)
        self._flip_shift[3:6] = math.pi
        self._inv_tril = torch.linalg.inv(mix.scale_tril[0]).detach()  # (K, D, D)
        self._log_norm = (
            mix.log_weights[0]
            - mix.scale_tril[0].diagonal(dim1=-2, dim2=-1).log().sum(-1)
            - 0.5 * mix.means.shape[-1] * math.log(TWO_PI)
        ).detach() - mix.norm.log_det()

    @staticmethod
    def prepare(
        model: GraspModel, voxels: np.ndarray, dims: Sequence[float] | np.ndarray, w_prior: float, device: torch.device
    ) -> GraspScorer:
        """A float64 copy of ``model`` on ``device``, conditioned on ``voxels`` (32, 32, 32) and ``dims`` (3,) m."""
        net = copy.deepcopy(model).to(device=device, dtype=torch.float64).eval()
        for p in net.parameters():
            p.requires_grad_(False)
        vox = torch.as_tensor(np.asarray(voxels)[None], device=device)
        with torch.no_grad():
            code = net.condition(vox, torch.as_tensor([list(dims)], dtype=torch.float64, device=device))
        return GraspScorer(net, code, w_prior)

    @property
    def mixture(self) -> Mixture:
        return self.code.mixture

    def log_success(self, grasps: Tensor) -> Tensor:
        """log F ``(N,)`` of grasps ``(N, D)``."""
        return self.model.log_prob_success(self.code, grasps)

    def log_prior(self, grasps: Tensor) -> Tensor:
        """log p_MDN ``(N,)`` made independent of the Euler chart: the MDN reads raw (roll, pitch, yaw), a chart with
        a seam at ±π and a second representation of every rotation, (roll + π, π − pitch, yaw + π). Summed over
        both representations and the 2π images of roll and yaw (k = −2 … 2), the density is smooth across the
        seams (a plain wrap would jump there and stall L-BFGS-B line searches); only the gimbal (pitch = ±π/2,
        a palm straight down) stays singular, as in any Euler chart."""
        flipped = torch.addcmul(self._flip_shift.to(grasps), grasps, self._flip_sign.to(grasps))
        pts = torch.stack([grasps, flipped], 1)[:, :, None, :] + self._images.to(grasps)  # (N, 2, I, D)
        u = self.mixture.norm.normalize(pts.reshape(len(grasps), -1, self.dim))  # (N, M, D)
        diff = u[:, :, None, :] - self.mixture.means[0].to(grasps)  # (N, M, K, D)
        z = torch.einsum("kij,nmkj->nmki", self._inv_tril.to(grasps), diff)
        log_n = self._log_norm.to(grasps) - 0.5 * z.square().sum(-1)  # (N, M, K)
        return torch.logsumexp(log_n.reshape(len(grasps), -1), dim=-1)

    def faded_log_prior(self, grasps: Tensor) -> Tensor:
        """``s·log p_MDN`` with ``s = cos²p / (cos²p + c²)`` (c = GIMBAL_FADE): near the gimbal (pitch p → ±π/2)
        d(roll, yaw)/dR grows like 1/cos p, and so would the prior's gradient; faded there, the term stays smooth
        (s ≥ 0.9 once the palm is 8.5° off vertical; F, which reads the rotation matrix, is unaffected)."""
        c2 = torch.cos(grasps[:, 4]).square()
        return c2 / (c2 + GIMBAL_FADE**2) * self.log_prior(grasps)

    def cost(self, grasps: Tensor) -> Tensor:
        """The grasp cost ``(N,)`` the planner minimises: −log F − w_prior·(faded) log p_MDN."""
        return -self.log_success(grasps) - self.w_prior * self.faded_log_prior(grasps)
