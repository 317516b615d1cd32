"""The learned grasp model (DESIGN §6, paper §IV-B): a voxel 3-D CNN classifier F and an MDN prior.

Inputs: the object's 32³ binary voxel grid and its box dims (dx, dy, dz) m (:class:`~jointpnp_cli.perception.sense.
VoxelGrid`), and 7-D grasps ``[x, y, z, roll, pitch, yaw, preshape]`` (palm pose in the object frame, m and
rad, fixed-axis XYZ Euler; preshape rad in [0, π/2]). The voxel encoding is computed once per object view
(:meth:`GraspModel.condition`) and reused for any number of grasps; every output is differentiable w.r.t. the
grasps (the planner's gradients).

* :class:`VoxelEncoder`: stride-2 3-D convolutions (ELU) → flatten → linear → LayerNorm → ELU.
* :class:`GraspClassifier`: object branch (encoding ‖ dims → MLP), grasp branch (geometric grasp features →
  MLP), joint head → one logit; P(success) = sigmoid(logit).
* :class:`GraspPrior`: MDN on (encoding ‖ dims) → :class:`~jointpnp_cli.grasp.mdn.Mixture` of 2
  full-covariance Gaussians (Cholesky, positive diagonal) over the 7-D grasp.

Checkpoints (:func:`save_checkpoint`, :func:`load_checkpoint`) carry a format version, the architecture and
the grasp normalisation; a missing or incompatible file raises :class:`CheckpointError`, which names the file
and says to run ``pnp train-grasp``.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import pickle
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from torch import Tensor, nn

from jointpnp_cli.config import GraspModelConfig
from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.config.robots import DEFAULT_ROBOT
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.geometry import euler_to_matrix_t
from jointpnp_cli.grasp.config_space import GRASP_DIM, POSE_DIM
from jointpnp_cli.grasp.mdn import GraspNormalizer, Mixture, MixtureHead

CHECKPOINT_FORMAT = "jointpnp.grasp_voxel"
CHECKPOINT_VERSION = 1
VOXEL_DIM = 32
POSE_FEATURES = 21  # see grasp_features(); + the preshape entries


def mlp(sizes: list[int], dropout: float = 0.0) -> nn.Sequential:
    """Linear → LayerNorm → ELU (→ Dropout) for each consecutive pair of ``sizes``."""
    layers: list[nn.Module] = []
    for a, b in itertools.pairwise(sizes):
        layers += [nn.Linear(a, b), nn.LayerNorm(b), nn.ELU()]
        if dropout > 0:
            layers.append(nn.Dropout(dropout))
    return nn.Sequential(*layers)


class VoxelEncoder(nn.Module):
    """3-D CNN: (V, 32, 32, 32) occupancy (any dtype, 0/1) → (V, ``feature_dim``) encoding.

    Each conv halves the grid (first kernel 4, then 3; padding 1), so 32³ → 16³ → 8³ → 4³ for three layers.
    """

    def __init__(self, channels: list[int], feature_dim: int, grid: int = VOXEL_DIM) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        c_in = 1
        for i, c in enumerate(channels):
            layers += [nn.Conv3d(c_in, c, kernel_size=4 if i == 0 else 3, stride=2, padding=1), nn.ELU()]
            c_in = c
        self.conv = nn.Sequential(*layers)
        side = grid // 2 ** len(channels)
        self.fc = nn.Sequential(nn.Linear(c_in * side**3, feature_dim), nn.LayerNorm(feature_dim), nn.ELU())

    def forward(self, voxels: Tensor) -> Tensor:
        x = voxels.to(next(self.fc.parameters())).unsqueeze(1).contiguous(memory_format=torch.channels_last_3d)
        return self.fc(self.conv(x).flatten(1))


def grasp_features(grasps: Tensor, dims: Tensor, norm: GraspNormalizer) -> Tensor:
    """Geometric features (N, 21 + P) of grasps (N, 6 + P) (P preshape entries) on object boxes ``dims`` (N, 3) m,
    smooth in the grasp.

    [normalised palm position (3), palm position / (half extent + 2 cm) (3), palm approach axis x and
    thumb→finger axis z in the object frame (6), object centre in the palm frame / 0.1 m (3), half extent of
    the box along the palm's x, y, z axes / 0.1 m (3), dims / 0.1 m (3), normalised preshape (P)]. Rotation
    matrices instead of Euler angles: no wrap-around at ±π, no gimbal lock at the top-grasp pitch π/2.
    """
    rot = euler_to_matrix_t(grasps[:, 3:6])  # (N, 3, 3) palm → object
    pos = grasps[:, :3]
    centre_in_palm = -(rot.transpose(-1, -2) @ pos.unsqueeze(-1)).squeeze(-1)
    extent = ((rot.square() + 1e-4).sqrt().transpose(-1, -2) @ (0.5 * dims).unsqueeze(-1)).squeeze(-1)
    u = norm.normalize(grasps)
    rel = pos / (0.5 * dims + 0.02)
    parts = [u[:, :3], rel, rot[..., 0], rot[..., 2], centre_in_palm / 0.1, extent / 0.1, dims / 0.1, u[:, POSE_DIM:]]
    return torch.cat(parts, dim=-1)


def _broadcast(features: Tensor, n: int) -> Tensor:
    """Per-view features (V, F) → per-grasp (n, F); V must be 1 or n."""
    if features.shape[0] == n:
        return features
    if features.shape[0] == 1:
        return features.expand(n, -1)
    raise ValueError(f"features for {features.shape[0]} views do not match {n} grasps (need 1 or {n} views)")


class GraspClassifier(nn.Module):
    """F(θ_g; voxels, dims) = P(success): the voxel CNN classifier.

    ``condition(voxels (V,32,32,32), dims (V,3)) -> features (V, H+3)`` runs the encoder and the object branch
    once per view; ``logit / log_prob_success(features (V or 1, H+3), grasps (N,7)) -> (N,)``.
    """

    def __init__(self, cfg: GraspModelConfig, norm: GraspNormalizer) -> None:
        super().__init__()
        self.encoder = VoxelEncoder(list(cfg.channels), cfg.feature_dim)
        n_features = POSE_FEATURES + norm.dim - POSE_DIM
        self.norm = norm
        half = max(cfg.object_hidden // 2, 8)
        self.object_branch = mlp([cfg.feature_dim + 3, cfg.object_hidden, half])
        self.grasp_branch = mlp([n_features, cfg.grasp_hidden, cfg.grasp_hidden])
        self.head = nn.Sequential(
            mlp([half + cfg.grasp_hidden, cfg.head_hidden, cfg.head_hidden // 2], cfg.dropout),
            nn.Linear(cfg.head_hidden // 2, 1),
        )

    def encode(self, voxels: Tensor, dims: Tensor) -> Tensor:
        """(V, 32, 32, 32), (V, 3) → encoder output ‖ dims (V, feature_dim + 3); the expensive part."""
        dims = dims.to(self.norm.mean)
        return torch.cat([self.encoder(voxels), dims], dim=-1)

    def condition_encoded(self, encoding: Tensor) -> Tensor:
        """Encoding ‖ dims (V, E+3) → classifier object features ‖ dims (V, H+3)."""
        return torch.cat([self.object_branch(encoding), encoding[:, -3:]], dim=-1)

    def condition(self, voxels: Tensor, dims: Tensor) -> Tensor:
        """Per-view features (V, H+3) for :meth:`logit` / :meth:`log_prob_success`."""
        return self.condition_encoded(self.encode(voxels, dims))

    def logit(self, features: Tensor, grasps: Tensor) -> Tensor:
        """Success logit (N,) of grasps (N, 7) given per-view features (1 or N rows)."""
        feats = _broadcast(features, grasps.shape[0])
        g = self.grasp_branch(grasp_features(grasps, feats[:, -3:], self.norm))
        return self.head(torch.cat([feats[:, :-3], g], dim=-1)).squeeze(-1)

    def log_prob_success(self, features: Tensor, grasps: Tensor) -> Tensor:
        """log F (N,): log P(success), numerically stable (log-sigmoid of the logit)."""
        return nn.functional.logsigmoid(self.logit(features, grasps))

    def forward(self, voxels: Tensor, dims: Tensor, grasps: Tensor) -> Tensor:
        """P(success) (N,) for grasps (N, 7) on views (N or 1, 32, 32, 32), dims (N or 1, 3)."""
        return self.logit(self.condition(voxels, dims), grasps).sigmoid()


class GraspPrior(nn.Module):
    """The MDN prior p(θ_g | voxels, dims): encoding ‖ dims (V, E+3) → per-view :class:`Mixture`."""

    def __init__(self, cfg: GraspModelConfig, norm: GraspNormalizer) -> None:
        super().__init__()
        self.norm = norm
        self.trunk = mlp([cfg.feature_dim + 3, cfg.prior_hidden, cfg.prior_hidden])
        self.mixture_head = MixtureHead(cfg.prior_hidden, cfg.components, norm.dim)

    def condition(self, encoding: Tensor) -> Mixture:
        """The mixture of each view (V components sets) from encodings (V, E+3)."""
        return self.mixture_head(self.trunk(encoding), self.norm)

    def log_prob(self, encoding: Tensor, grasps: Tensor) -> Tensor:
        """log p (N,) of grasps (N, 7) (grasp units) given encodings (1 or N rows)."""
        return self.condition(encoding).log_prob(grasps)

    def sample(self, encoding: Tensor, n: int, generator: torch.Generator | None = None) -> Tensor:
        """``n`` grasps per view, (V, n, 7)."""
        return self.condition(encoding).sample(n, generator)

    def component_means(self, encoding: Tensor) -> Tensor:
        """(V, K, 7) component means (grasp units); the top mode has the larger palm z."""
        return self.condition(encoding).component_means()


@dataclass(frozen=True)
class ObjectCode:
    """What one conditioning pass gives for V views: ``features`` (V, H+3) for the classifier, ``mixture``
    (the prior's per-view mixtures) and ``dims`` (V, 3) m."""

    features: Tensor
    mixture: Mixture
    dims: Tensor

    def take(self, index: Tensor) -> ObjectCode:
        """The codes of views ``index`` (M,)."""
        return ObjectCode(self.features[index], self.mixture.take(index), self.dims[index])


class GraspModel(nn.Module):
    """Classifier + prior sharing one voxel encoder and one grasp normalisation; the grasp cost. ``grasp_dim``:
    7 for a hand with a preshape, 6 without (:func:`~jointpnp_cli.grasp.config_space.grasp_dim`)."""

    def __init__(self, cfg: GraspModelConfig, grasp_dim: int = GRASP_DIM) -> None:
        super().__init__()
        self.cfg = cfg
        self.norm = GraspNormalizer(grasp_dim)
        self.classifier = GraspClassifier(cfg, self.norm)
        self.prior = GraspPrior(cfg, self.norm)

    @property
    def device(self) -> torch.device:
        return self.norm.mean.device

    def condition(self, voxels: Tensor, dims: Tensor) -> ObjectCode:
        """Encode views (V, 32, 32, 32) with dims (V, 3) m once, for any number of grasps."""
        encoding = self.classifier.encode(voxels, dims)
        return ObjectCode(self.classifier.condition_encoded(encoding), self.prior.condition(encoding), encoding[:, -3:])

    def log_prob_success(self, code: ObjectCode, grasps: Tensor) -> Tensor:
        """log F (N,) for grasps (N, 7); ``code`` has 1 or N views."""
        return self.classifier.log_prob_success(code.features, grasps)

    def log_prior(self, code: ObjectCode, grasps: Tensor) -> Tensor:
        """log MDN density (N,) for grasps (N, 7) (per unit of m³·rad⁴)."""
        return code.mixture.log_prob(grasps)

    def cost(self, code: ObjectCode, grasps: Tensor, w_prior: float | None = None) -> Tensor:
        """Grasp cost (N,) = −log F − w_prior · log prior (w_prior defaults to the config's, 0.5)."""
        w = self.cfg.w_prior if w_prior is None else w_prior
        return -self.log_prob_success(code, grasps) - w * self.log_prior(code, grasps)


# ----------------------------------------------------------------------------- checkpoints


class CheckpointError(InputError):
    """A grasp-model checkpoint that is missing or cannot be used; names the file and the fix."""

    def __init__(self, path: Path | str, reason: str) -> None:
        self.path = Path(path)
        expected = f"a grasp model checkpoint (format {CHECKPOINT_VERSION}); run `pnp train-grasp` to write one"
        super().__init__([Problem(str(path), "grasp checkpoint", expected, reason)])


def checkpoint_path(cfg: GraspModelConfig) -> Path:
    """``cfg.checkpoint`` as a path (relative paths are relative to the repository root)."""
    path = Path(cfg.checkpoint).expanduser()
    return path if path.is_absolute() else REPO_ROOT / path


def load_grasp_model(cfg: Config) -> GraspModel:
    """The shipped grasp model of ``cfg`` (``grasp.model.checkpoint``) on ``cfg``'s torch device."""
    return load_checkpoint(checkpoint_path(cfg.grasp.model), torch_device(cfg))


def save_checkpoint(
    model: GraspModel, path: Path, meta: dict[str, Any] | None = None, robot: str = DEFAULT_ROBOT
) -> Path:  # fmt: skip
    """Write ``model`` (float32 weights on the CPU, its architecture, normalisation), the ``robot`` whose hand
    its grasps were simulated with, and ``meta`` to ``path``."""
    state = {
        k: v.detach().to("cpu", torch.float32 if v.is_floating_point() else v.dtype).clone()
        for k, v in model.state_dict().items()
    }
    blob = {
        "format": CHECKPOINT_FORMAT,
        "version": CHECKPOINT_VERSION,
        "model_config": dataclasses.asdict(model.cfg),
        "robot": robot,
        "state_dict": state,
        "meta": meta or {},
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(blob, path)
    return path


def load_checkpoint(path: Path | str, device: torch.device | str | None = None) -> GraspModel:
    """Read a checkpoint written by :func:`save_checkpoint` into an eval-mode model on ``device``.

    Raises :class:`CheckpointError` (naming ``path`` and ``pnp train-grasp``) if the file is missing, unreadable,
    of another format or version, or its weights do not fit its architecture.
    """
    return _model_from(_read_blob(Path(path)), path).to(device or "cpu").eval()


def _model_from(blob: dict[str, Any], path: Path | str) -> GraspModel:
    try:
        known = {f.name for f in dataclasses.fields(GraspModelConfig)}
        cfg = GraspModelConfig(**{k: v for k, v in dict(blob["model_config"]).items() if k in known})
        model = GraspModel(cfg, int(blob["state_dict"]["norm.mean"].shape[0]))  # the grasp's size: 6 or 7
        model.load_state_dict(blob["state_dict"])
    except (KeyError, TypeError, ValueError, RuntimeError) as exc:
        raise CheckpointError(path, f"incompatible weights or architecture ({_short(exc)})") from None
    return model


def checkpoint_problems(cfg: Config) -> list[Problem]:
    """Why ``grasp.model.checkpoint`` cannot serve ``cfg`` (cheap after the first call per file), or [].

    The file must exist, be a readable checkpoint of this format whose weights fit its architecture, read the
    configured voxel grid, and agree with every architecture field of ``grasp.model`` that the configuration sets
    (a field left at its default takes the checkpoint's value)."""
    path = checkpoint_path(cfg.grasp.model)
    try:
        stat = path.stat()
    except OSError:
        return list(CheckpointError(path, "file not found").problems)
    found = _checked(str(path), stat.st_mtime_ns, stat.st_size)
    if isinstance(found, tuple):
        return list(found)
    out = []
    if cfg.robot.name != found.robot:
        expected = f"{found.robot}, the robot whose hand the grasp model {path} was trained with (or its own one)"
        out.append(Problem("config", "robot", expected, cfg.robot.name))
    if cfg.perception.voxel_dim != VOXEL_DIM:
        expected = f"{VOXEL_DIM}, the voxel grid of the grasp model {path}"
        out.append(Problem("config", "perception.voxel_dim", expected, str(cfg.perception.voxel_dim)))
    default = GraspModelConfig()
    for name in ARCHITECTURE:
        mine, theirs = getattr(cfg.grasp.model, name), found.model.get(name)
        if mine != getattr(default, name) and mine != theirs:
            expected = f"{theirs}, as the checkpoint {path} was trained (or a checkpoint trained with {mine})"
            out.append(Problem("config", f"grasp.model.{name}", expected, str(mine)))
    return out


ARCHITECTURE = ("channels", "feature_dim", "object_hidden", "grasp_hidden", "head_hidden", "prior_hidden", "components")


@dataclasses.dataclass(frozen=True)
class _Trained:
    """What a readable checkpoint was trained as: its ``model`` config and its ``robot``."""

    model: dict[str, Any]
    robot: str


@functools.lru_cache(maxsize=8)
def _checked(path: str, mtime_ns: int, size: int) -> _Trained | tuple[Problem, ...]:
    """The checkpoint's model config and robot once its weights load, else its problems (cached per file version).
    A checkpoint written before robots were data names none: it was the iiwa7_reflex's."""
    try:
        blob = _read_blob(Path(path))
        _model_from(blob, path)
    except CheckpointError as exc:
        return tuple(exc.problems)
    return _Trained(dict(blob["model_config"]), str(blob.get("robot", DEFAULT_ROBOT)))


def checkpoint_meta(path: Path | str) -> dict[str, Any]:
    """The ``meta`` dict stored with a checkpoint (metrics, data counts, …)."""
    return dict(_read_blob(Path(path)).get("meta", {}))


def _read_blob(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise CheckpointError(path, "file not found")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except (RuntimeError, pickle.UnpicklingError, EOFError, zipfile.BadZipFile, OSError, ValueError) as exc:
        raise CheckpointError(path, f"not a readable torch checkpoint ({_short(exc)})") from None
    if not isinstance(blob, dict) or blob.get("format") != CHECKPOINT_FORMAT:
        raise CheckpointError(path, "not a jointpnp grasp model checkpoint")
    if blob.get("version") != CHECKPOINT_VERSION:
        raise CheckpointError(
            path, f"checkpoint format version {blob.get('version')}, this code reads {CHECKPOINT_VERSION}"
        )
    return blob


def _short(exc: Exception, limit: int = 160) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= limit else text[: limit - 1] + "…"
