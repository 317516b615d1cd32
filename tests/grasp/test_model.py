"""The voxel grasp classifier and the MDN prior (grasp/model.py, grasp/mdn.py): shapes, gradients, densities,
samples, checkpoints."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

from jointpnp_cli.config import GraspModelConfig
from jointpnp_cli.grasp.mdn import GraspNormalizer, Mixture
from jointpnp_cli.grasp.model import (
    CHECKPOINT_VERSION,
    CheckpointError,
    GraspModel,
    VoxelEncoder,
    load_checkpoint,
    save_checkpoint,
)

SMALL = GraspModelConfig(
    channels=[4, 8, 8], feature_dim=16, object_hidden=16, grasp_hidden=16, head_hidden=16, prior_hidden=16
)


def _views(n: int, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    gen = torch.Generator().manual_seed(seed)
    voxels = (torch.rand(n, 32, 32, 32, generator=gen) < 0.08).to(torch.uint8)
    dims = 0.05 + 0.15 * torch.rand(n, 3, generator=gen)
    return voxels, dims


def _grasps(n: int, seed: int = 1, dtype: torch.dtype = torch.float32) -> torch.Tensor:
    gen = torch.Generator().manual_seed(seed)
    g = torch.randn(n, 7, generator=gen, dtype=torch.float64)
    g[:, :3] *= 0.08
    g[:, 6] = torch.rand(n, generator=gen, dtype=torch.float64) * math.pi / 2
    return g.to(dtype)


def _model(cfg: GraspModelConfig = SMALL, seed: int = 0) -> GraspModel:
    torch.manual_seed(seed)
    model = GraspModel(cfg).eval()
    model.norm.fit(_grasps(500, seed=7))
    return model


def test_encoder_and_heads_have_the_documented_shapes() -> None:
    enc = VoxelEncoder([8, 16, 32], 64)
    voxels, dims = _views(3)
    assert enc(voxels).shape == (3, 64)
    model = _model(GraspModelConfig())
    code = model.condition(voxels, dims)
    assert code.features.shape == (3, 64 + 3) and code.dims.shape == (3, 3)
    grasps = _grasps(3)
    log_f = model.log_prob_success(code, grasps)
    assert log_f.shape == (3,) and bool((log_f < 0).all())
    p = model.classifier(voxels, dims, grasps)
    assert p.shape == (3,) and bool(((p > 0) & (p < 1)).all())
    assert torch.allclose(p.log(), log_f, atol=1e-5)
    assert model.log_prior(code, grasps).shape == (3,)
    assert code.mixture.sample(5, torch.Generator().manual_seed(0)).shape == (3, 5, 7)
    assert code.mixture.component_means().shape == (3, 2, 7)
    assert model.cost(code, grasps).shape == (3,)


def test_one_encoding_serves_many_grasps_and_matches_per_grasp_forward() -> None:
    model = _model()
    voxels, dims = _views(1)
    grasps = _grasps(20)
    code = model.condition(voxels, dims)  # one view, shared by all grasps
    shared = model.log_prob_success(code, grasps)
    per_grasp = model.classifier(voxels.expand(20, -1, -1, -1), dims.expand(20, -1), grasps).log()
    assert torch.allclose(shared, per_grasp, atol=1e-5)
    prior_shared = model.log_prior(code, grasps)
    prior_each = model.log_prior(model.condition(voxels.expand(20, -1, -1, -1), dims.expand(20, -1)), grasps)
    assert torch.allclose(prior_shared, prior_each, atol=1e-4)


def test_encoder_runs_once_per_view() -> None:
    model = _model()
    calls: list[int] = []
    model.classifier.encoder.register_forward_hook(lambda _m, inp, _o: calls.append(inp[0].shape[0]))
    code = model.condition(*_views(2))
    model.cost(code.take(torch.tensor([0] * 30 + [1] * 30)), _grasps(60)).sum().backward()
    assert calls == [2]


def test_gradients_wrt_grasps_match_finite_differences_in_float64() -> None:
    model = _model().double()
    voxels, dims = _views(2)
    code = model.condition(voxels, dims.double())
    index = torch.tensor([0, 1, 0, 1])

    def cost(g: torch.Tensor) -> torch.Tensor:
        return model.cost(code.take(index), g)

    grasps = _grasps(4, dtype=torch.float64).requires_grad_(True)
    assert torch.autograd.gradcheck(cost, (grasps,), eps=1e-6, atol=1e-5, rtol=1e-4)
    assert torch.autograd.gradcheck(lambda g: model.log_prob_success(code.take(index), g), (grasps,), eps=1e-6)


def _reference_mixture(seed: int = 3) -> Mixture:
    """A random mixture from the network's own head (float64), with a non-trivial normalisation."""
    model = _model(seed=seed).double()
    model.norm.mean.copy_(torch.tensor([0.0, 0.01, 0.1, 0.2, 0.5, -0.3, 0.8], dtype=torch.float64))
    model.norm.std.copy_(torch.tensor([0.05, 0.06, 0.07, 0.8, 0.6, 1.0, 0.4], dtype=torch.float64))
    voxels, dims = _views(1, seed=seed)
    with torch.no_grad():
        return model.condition(voxels, dims.double()).mixture


def test_mixture_density_agrees_with_torch_distributions() -> None:
    mix = _reference_mixture()
    with torch.no_grad():
        loc = mix.component_means()[0]
        scale = mix.scale_tril[0] * mix.norm.std[:, None]
        ref = torch.distributions.MixtureSameFamily(
            torch.distributions.Categorical(logits=mix.log_weights[0]),
            torch.distributions.MultivariateNormal(loc, scale_tril=scale),
        )
        g = mix.sample(500, torch.Generator().manual_seed(0))[0]
        assert torch.allclose(mix.log_prob(g), ref.log_prob(g), atol=1e-8)


def test_mixture_density_integrates_to_one() -> None:
    """Importance sampling from a Gaussian twice as wide as the mixture: E_q[p/q] = ∫p = 1."""
    mix = _reference_mixture()
    with torch.no_grad():
        q = torch.distributions.MultivariateNormal(mix.mean()[0], covariance_matrix=4.0 * mix.covariance()[0])
        torch.manual_seed(0)
        g = q.sample((200_000,))
        ratio = (mix.log_prob(g) - q.log_prob(g)).exp()
        estimate, stderr = ratio.mean().item(), (ratio.std() / math.sqrt(len(ratio))).item()
    assert abs(estimate - 1.0) < max(4 * stderr, 0.02), (estimate, stderr)


def test_mixture_samples_have_the_mixture_mean_and_covariance() -> None:
    mix = _reference_mixture()
    with torch.no_grad():
        g = mix.sample(200_000, torch.Generator().manual_seed(1))[0]
        mean, cov = mix.mean()[0], mix.covariance()[0]
        sd = cov.diagonal().sqrt()
        assert torch.allclose(g.mean(0), mean, atol=0.02 * sd.max().item())
        corr_err = (torch.cov(g.T) - cov) / (sd[:, None] * sd[None, :])
        assert corr_err.abs().max() < 0.03
        comp = mix.sample(20_000, torch.Generator().manual_seed(2), component=1)[0]
        assert torch.allclose(comp.mean(0), mix.component_means()[0, 1], atol=0.05 * sd.max().item())


def test_mixture_cholesky_diagonal_is_positive() -> None:
    mix = _reference_mixture(seed=5)
    diag = mix.scale_tril.diagonal(dim1=-2, dim2=-1)
    assert bool((diag > 0).all())
    assert torch.equal(mix.scale_tril, mix.scale_tril.tril())


def test_normalizer_fit_and_inverse() -> None:
    g = _grasps(100, dtype=torch.float64)
    norm = GraspNormalizer().double().fit(g)
    assert torch.allclose(norm.denormalize(norm.normalize(g)), g)
    assert torch.allclose(norm.normalize(g).mean(0), torch.zeros(7, dtype=torch.float64), atol=1e-10)


def test_checkpoint_round_trip(tmp_path: Path) -> None:
    model = _model()
    path = save_checkpoint(model, tmp_path / "m.pt", {"test_auc": 0.5})
    loaded = load_checkpoint(path)
    voxels, dims = _views(2)
    grasps = _grasps(2)
    a, b = model.condition(voxels, dims), loaded.condition(voxels, dims)
    assert torch.allclose(model.cost(a, grasps), loaded.cost(b, grasps))
    assert torch.equal(loaded.norm.std, model.norm.std)
    assert loaded.cfg == model.cfg
    assert path.stat().st_size < 15e6


def _message(exc: CheckpointError) -> str:
    return str(exc)


def test_missing_checkpoint_names_file_and_command(tmp_path: Path) -> None:
    path = tmp_path / "nothing_here.pt"
    with pytest.raises(CheckpointError) as info:
        load_checkpoint(path)
    assert str(path) in _message(info.value) and "pnp train-grasp" in _message(info.value)


@pytest.mark.parametrize("damage", ["garbage", "other_dict", "version", "architecture"])
def test_incompatible_checkpoint_names_file_and_command(tmp_path: Path, damage: str) -> None:
    path = tmp_path / f"{damage}.pt"
    if damage == "garbage":
        path.write_bytes(b"not a checkpoint at all")
    elif damage == "other_dict":
        torch.save({"weights": torch.zeros(3)}, path)
    else:
        save_checkpoint(_model(), path)
        blob = torch.load(path, weights_only=True)
        if damage == "version":
            blob["version"] = CHECKPOINT_VERSION + 1
        else:
            blob["model_config"]["channels"] = [4, 8, 16]
        torch.save(blob, path)
    with pytest.raises(CheckpointError) as info:
        load_checkpoint(path)
    assert str(path) in _message(info.value) and "pnp train-grasp" in _message(info.value)


def test_a_checkpoint_of_another_robot_is_an_input_error_naming_robot(tmp_path: Path) -> None:
    """A checkpoint records the robot whose hand it was trained with; serving another robot is refused up front."""
    from jointpnp_cli.config import compose
    from jointpnp_cli.grasp.model import checkpoint_problems

    mine = save_checkpoint(_model(), tmp_path / "reflex.pt")  # the default robot's
    theirs = save_checkpoint(_model(), tmp_path / "panda.pt", robot="panda")
    assert torch.load(theirs, weights_only=False)["robot"] == "panda"
    assert checkpoint_problems(compose([f"grasp.model.checkpoint={mine}"])) == []
    problems = checkpoint_problems(compose([f"grasp.model.checkpoint={theirs}"]))
    assert [(p.field, p.got) for p in problems] == [("robot", "iiwa7_reflex")]
    assert "panda" in problems[0].expected


def test_a_hand_without_preshape_has_a_six_d_model(tmp_path: Path) -> None:
    """The parallel gripper's grasps are the palm pose alone: the model, its prior and its checkpoint are 6-D."""
    torch.manual_seed(0)
    model = GraspModel(SMALL, 6).eval()
    model.norm.fit(_grasps(500, seed=7)[:, :6])
    voxels, dims = _views(2)
    code = model.double().condition(voxels, dims.double())
    grasps = _grasps(4, dtype=torch.float64)[:, :6].requires_grad_(True)
    index = torch.tensor([0, 1, 0, 1])
    assert torch.autograd.gradcheck(lambda g: model.cost(code.take(index), g), (grasps,), eps=1e-6, atol=1e-5)
    assert code.mixture.sample(5)[0].shape == (5, 6)
    loaded = load_checkpoint(save_checkpoint(model.float(), tmp_path / "six.pt", robot="panda"))
    assert loaded.norm.dim == 6 and loaded.prior.mixture_head is not None
    with pytest.raises(RuntimeError):
        loaded.cost(loaded.condition(voxels, dims), _grasps(2))  # a 7-D grasp does not fit
