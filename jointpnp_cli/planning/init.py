"""Initialisation (paper §IV-D, DESIGN §6): the place prior by 2-D convolution (the MDN grasp samples it starts
from: :mod:`jointpnp_cli.planning.init_grasps`).

Place prior: the place region (padded by the hand's overhang) is cut into ``prior_cell`` columns and height
layers; a column of a layer is *occupied* where the sensed scene's SDF is below the clearance (object or hand)
+ ``prior_free_sd`` somewhere in the layer. For one grasp and one yaw, the carried body's points (the object's,
and the hand's and wrist spheres' at that grasp) are binned into a footprint kernel per layer; the collision
count of every candidate centre is the cross-correlation of kernel and occupancy, summed over layers, computed
by FFT (one transform of the occupancy per plan). Free centres whose footprint lies inside the region are
ranked by the task cost H, thinned (``prior_separation`` per yaw), cut by a reach test (arm wrist centre within
the arm's shoulder–wrist span) and checked by IK in rank order.

Grids are indexed ``[i, j]`` along world x, y; cell ``(i, j)`` has its centre at ``origin + (i + ½, j + ½)·cell``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
from scipy import fft as scipy_fft
from scipy.fft import next_fast_len
from torch import Tensor

from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.geometry import transform_points_t
from jointpnp_cli.planning.costs import task_cost
from jointpnp_cli.planning.init_grasps import GraspSamples, wrist_reachable
from jointpnp_cli.planning.problem import PlanScene
from jointpnp_cli.robot.hand_geometry import HandGeometry, hand_points
from jointpnp_cli.robot.kinematics import ArmKinematics

LAYER_HEIGHT = 0.1  # m per height layer of the place prior
LAYER_STEP = 0.02  # m between SDF samples within a layer
HAND_PAD = 0.4  # m: the occupancy grid extends this far beyond the region (hand and wrist overhang)


# ----------------------------------------------------------------------------- occupancy and FFT correlation


@dataclass(frozen=True)
class Occupancy:
    """Layered 2-D occupancy around the place region: ``object`` and ``hand`` (L, nx, ny) bool (occupied for a
    point of the object / of the hand in that layer), ``origin`` (x, y) of the grid corner, ``cell`` (m),
    ``layers`` (L,) bottom height of each layer above ``top`` (the place surface z), ``radius`` R: kernels are
    (2R+1)² cells centred on the object; ``spectra``: rFFTs of both maps at size ``shape`` (the smallest fast FFT
    size of at least the map + R cells per axis: a kernel reaches R cells, so the circular correlation does not
    wrap into the map)."""

    object: np.ndarray
    hand: np.ndarray
    origin: tuple[float, float]
    cell: float
    layers: np.ndarray
    top: float
    radius: int
    shape: tuple[int, int]
    spectra: tuple[np.ndarray, np.ndarray]

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """World x (nx,) and y (ny,) of the cell centres."""
        nx, ny = self.object.shape[1:]
        return (self.origin[0] + (np.arange(nx) + 0.5) * self.cell, self.origin[1] + (np.arange(ny) + 0.5) * self.cell)


def region_occupancy(scene: PlanScene, cfg: PlanningConfig) -> Occupancy:
    """Sample the env SDF over the padded region (``prior_height`` high) and threshold it per layer."""
    cell, (x0, x1, y0, y1) = cfg.prior_cell, scene.region
    origin = (x0 - HAND_PAD, y0 - HAND_PAD)
    nx, ny = math.ceil((x1 - x0 + 2 * HAND_PAD) / cell), math.ceil((y1 - y0 + 2 * HAND_PAD) / cell)
    layers = np.arange(0.0, cfg.prior_height, LAYER_HEIGHT)
    heights = np.arange(LAYER_STEP / 2, cfg.prior_height, LAYER_STEP)
    sd = _column_sdf(scene, origin, cell, (nx, ny), heights)  # (nz, nx, ny)
    obj_map, hand_map = (_layered(sd, heights, layers, c + cfg.prior_free_sd)
                         for c in (cfg.object_clearance, cfg.hand_clearance))  # fmt: skip
    radius = math.ceil(HAND_PAD / cell)
    shape = (next_fast_len(nx + radius, real=True), next_fast_len(ny + radius, real=True))
    spectra = (scipy_fft.rfft2(obj_map, shape), scipy_fft.rfft2(hand_map, shape))
    return Occupancy(obj_map, hand_map, origin, cell, layers, scene.place_top, radius, shape, spectra)


def _column_sdf(
    scene: PlanScene, origin: tuple[float, float], cell: float, size: tuple[int, int], heights: np.ndarray
) -> np.ndarray:
    """Env SDF ``(nz, nx, ny)`` at every cell centre and height (truncation where there is no env)."""
    if scene.env_field is None:
        return np.full((len(heights), *size), np.inf)
    gx = origin[0] + (np.arange(size[0]) + 0.5) * cell
    gy = origin[1] + (np.arange(size[1]) + 0.5) * cell
    z = scene.place_top + heights
    pts = np.stack(np.meshgrid(gx, gy, z, indexing="ij"), -1).transpose(2, 0, 1, 3)  # (nz, nx, ny, 3)
    with torch.no_grad():
        value, _ = scene.env_field.query(torch.as_tensor(pts.reshape(-1, 3)).to(scene.object_pose))
    return value.reshape(len(heights), *size).cpu().numpy()


def _layered(sd: np.ndarray, heights: np.ndarray, layers: np.ndarray, threshold: float) -> np.ndarray:
    """``(L, nx, ny)``: occupied where sd < threshold at a height within the layer (± the threshold)."""
    out = np.zeros((len(layers), *sd.shape[1:]), dtype=bool)
    for k, lo in enumerate(layers):
        band = (heights >= lo - threshold) & (heights < lo + LAYER_HEIGHT + threshold)
        out[k] = (sd[band] < threshold).any(0) if band.any() else False
    return out


def fft_correlate(spectrum: np.ndarray, kernels: np.ndarray, occ: Occupancy) -> np.ndarray:
    """Collision counts ``(nx, ny)``: Σ_layers Σ_u K_l[u]·Occ_l[c + u] for kernels ``(L, 2R+1, 2R+1)`` (offset u
    at index u + R), from the occupancy's ``spectrum`` (L, …); outside the grid counts as free."""
    return _counts(_product(spectrum, kernels, occ), occ)


def collision_counts(object_kernels: np.ndarray, hand_kernels: np.ndarray, occ: Occupancy) -> np.ndarray:
    """:func:`fft_correlate` of the object kernels with the object map plus that of the hand kernels with the hand
    map ``(nx, ny)``, in one inverse transform."""
    return _counts(_product(occ.spectra[0], object_kernels, occ) + _product(occ.spectra[1], hand_kernels, occ), occ)


def _product(spectrum: np.ndarray, kernels: np.ndarray, occ: Occupancy) -> np.ndarray:
    """Σ_layers spectrum_l · rFFT(flipped K_l) at ``occ.shape``; empty layers (most of the object's) are skipped."""
    live = np.flatnonzero(kernels.any(axis=(1, 2)))
    flipped = kernels[live, ::-1, ::-1].astype(np.float64)
    return (spectrum[live] * scipy_fft.rfft2(flipped, occ.shape)).sum(0)


def _counts(product: np.ndarray, occ: Occupancy) -> np.ndarray:
    """The map-sized window ``(nx, ny)`` of the inverse transform of a spectrum product."""
    full = scipy_fft.irfft2(product, occ.shape)
    nx, ny = occ.object.shape[1:]
    r = occ.radius
    return full[r : r + nx, r : r + ny]


def direct_correlate(occ_map: np.ndarray, kernels: np.ndarray) -> np.ndarray:
    """The same sum as :func:`fft_correlate` by shifting (reference implementation for tests)."""
    n_layers, nx, ny = occ_map.shape
    r = kernels.shape[1] // 2
    padded = np.zeros((n_layers, nx + 2 * r, ny + 2 * r))
    padded[:, r : r + nx, r : r + ny] = occ_map
    out = np.zeros((nx, ny))
    for layer, du, dv in zip(*np.nonzero(kernels), strict=True):
        out += kernels[layer, du, dv] * padded[layer, du : du + nx, dv : dv + ny]
    return out


# ----------------------------------------------------------------------------- kernels and candidates


def body_points(scene: PlanScene, hand: HandGeometry, palm_in_object: Tensor, preshape: Tensor) -> tuple[Tensor, ...]:
    """The carried body in the object frame: object points (M, 3); hand points (N, 3); spheres (K, 3), radii (K,)."""
    pts = transform_points_t(palm_in_object, hand_points(preshape, hand).to(palm_in_object))
    spheres = transform_points_t(palm_in_object, hand.sphere_centres.to(palm_in_object))
    return scene.object_points, pts, spheres, hand.sphere_radii.to(palm_in_object)


def kernel(points: np.ndarray, yaw: float, occ: Occupancy, z0: float, radii: np.ndarray | None = None) -> np.ndarray:
    """Footprint ``(L, 2R+1, 2R+1)`` (0/1) of object-frame points (N, 3) turned by ``yaw``, the object centre at
    height ``z0`` over the place top. Points fall into the layer of their height (below the top: the first);
    points with ``radii`` (spheres) mark a disc in every layer they reach."""
    r, cell, n_layers = occ.radius, occ.cell, len(occ.layers)
    c, s = math.cos(yaw), math.sin(yaw)
    xy = points[:, :2] @ np.array([[c, s], [-s, c]])
    z = points[:, 2] + z0
    out = np.zeros((n_layers, 2 * r + 1, 2 * r + 1))
    if radii is None:
        ij = np.round(xy / cell).astype(int) + r
        layer = np.clip(np.floor(z / LAYER_HEIGHT).astype(int), 0, None)
        ok = (layer < n_layers) & (ij >= 0).all(1) & (ij <= 2 * r).all(1)
        out[layer[ok], ij[ok, 0], ij[ok, 1]] = 1.0
        return out
    offs = np.arange(-r, r + 1) * cell
    for p, h, rho in zip(xy, z, radii, strict=True):
        reach = (occ.layers <= h + rho) & (occ.layers + LAYER_HEIGHT > h - rho)
        reach[0] |= h - rho < 0
        disc = (offs[:, None] - p[0]) ** 2 + (offs[None, :] - p[1]) ** 2 <= rho**2
        out[reach] = np.maximum(out[reach], disc)
    return out


@dataclass(frozen=True)
class PlaceCandidates:
    """Collision-free placements of the object frame, best (lowest task cost) first: ``poses`` (C, 4, 4) world,
    ``cost`` (C,) task cost H."""

    poses: Tensor
    cost: Tensor

    def __len__(self) -> int:
        return int(self.poses.shape[0])


def place_candidates(
    occ: Occupancy, scene: PlanScene, hand: HandGeometry, palm_in_object: Tensor, preshape: Tensor,
    cfg: PlanningConfig, limit: int,
) -> PlaceCandidates:  # fmt: skip
    """Up to ``limit`` ranked, thinned, wrist-reachable free placements for one grasp ``(4, 4)``, preshape ``()``."""
    obj, hand_pts, spheres, radii = (t.detach().cpu().numpy() for t in body_points(scene, hand, palm_in_object,
                                                                                   preshape))  # fmt: skip
    z0 = scene.rest_height + cfg.rest_band / 2
    xs, ys = occ.centres()
    found: list[np.ndarray] = []
    for k in range(cfg.yaws):
        yaw = -math.pi + 2 * math.pi * k / cfg.yaws
        k_hand = np.maximum(kernel(hand_pts, yaw, occ, z0), kernel(spheres, yaw, occ, z0, radii))
        hits = collision_counts(kernel(obj, yaw, occ, z0), k_hand, occ)
        free = (hits < 0.5) & _inside(xs, ys, yaw, scene)
        i, j = np.nonzero(free)
        found.append(np.column_stack([xs[i], ys[j], np.full(len(i), yaw)]))
    cand = np.concatenate(found) if found else np.zeros((0, 3))
    return _rank(cand, scene, hand, palm_in_object, cfg, limit)


def _inside(xs: np.ndarray, ys: np.ndarray, yaw: float, scene: PlanScene) -> np.ndarray:
    """Bool ``(nx, ny)``: the object's box footprint turned by ``yaw`` and centred there is inside the region."""
    dx, dy, _ = scene.object_dims
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    ex, ey = c * dx / 2 + s * dy / 2, s * dx / 2 + c * dy / 2
    x0, x1, y0, y1 = scene.region
    return ((xs >= x0 + ex) & (xs <= x1 - ex))[:, None] & ((ys >= y0 + ey) & (ys <= y1 - ey))[None, :]


def poses_from(xy_yaw: np.ndarray, z: float, like: Tensor) -> Tensor:
    """Upright object poses ``(C, 4, 4)`` from rows (x, y, yaw) at height ``z``."""
    t = torch.as_tensor(xy_yaw).to(like)
    out = torch.zeros(len(t), 4, 4, dtype=like.dtype, device=like.device)
    c, s = torch.cos(t[:, 2]), torch.sin(t[:, 2])
    out[:, 0, 0], out[:, 0, 1], out[:, 1, 0], out[:, 1, 1] = c, -s, s, c
    out[:, 2, 2], out[:, 3, 3] = 1.0, 1.0
    out[:, 0, 3], out[:, 1, 3], out[:, 2, 3] = t[:, 0], t[:, 1], z
    return out


def _rank(
    cand: np.ndarray, scene: PlanScene, hand: HandGeometry, palm_in_object: Tensor, cfg: PlanningConfig, limit: int
) -> PlaceCandidates:
    """Task-cost order, wrist-reach filter, then greedy thinning per yaw."""
    z = scene.place_top + scene.rest_height + cfg.rest_band / 2
    poses = poses_from(cand, z, scene.object_pose)
    if len(poses):
        poses = poses[wrist_reachable(poses @ palm_in_object, hand)]
    with torch.no_grad():
        cost = task_cost(scene.task, poses) if len(poses) else poses.new_zeros(0)
    order = torch.argsort(cost).cpu().numpy()
    xy = poses[:, :2, 3].cpu().numpy()
    yaw = np.round(np.arctan2(poses[:, 1, 0].cpu().numpy(), poses[:, 0, 0].cpu().numpy()), 6)
    kept = thin(order, xy, yaw, cfg.prior_separation, limit)
    sel = torch.as_tensor(kept, dtype=torch.long, device=poses.device)
    return PlaceCandidates(poses[sel], cost[sel])


def thin(order: np.ndarray, xy: np.ndarray, yaw: np.ndarray, separation: float, limit: int) -> list[int]:
    """Greedy thinning: the first ``limit`` candidates (indices into ``xy (C, 2)`` m, ``yaw (C,)``) taken in
    ``order``, each skipped when a kept one of the same yaw lies closer than ``separation`` (m); one vectorised
    pass over the rest per kept candidate."""
    ranked_xy, ranked_yaw = xy[order], yaw[order]
    free = np.ones(len(order), dtype=bool)
    kept: list[int] = []
    while len(kept) < limit and free.any():
        i = int(np.argmax(free))
        kept.append(int(order[i]))
        free[i] = False
        d = ranked_xy[i + 1 :] - ranked_xy[i]
        free[i + 1 :] &= ~((ranked_yaw[i + 1 :] == ranked_yaw[i]) & (np.hypot(d[:, 0], d[:, 1]) < separation))
    return kept


# ----------------------------------------------------------------------------- IK for placements


@dataclass(frozen=True)
class PlaceInit:
    """IK-feasible placements of one grasp, best first: ``q`` (k, n_arm), object ``poses`` (k, 4, 4),
    ``cost`` (k,) H."""

    q: Tensor
    poses: Tensor
    cost: Tensor

    def __len__(self) -> int:
        return int(self.q.shape[0])


def reachable_places(
    candidates: list[PlaceCandidates],
    grasps: GraspSamples,
    kin: ArmKinematics,
    cfg: PlanningConfig,
    generator: torch.Generator,
    per_grasp: int,
) -> list[PlaceInit]:
    """For grasp g (row g of ``grasps``) and its ranked ``candidates[g]``: the first ``per_grasp`` placements with
    IK, in one IK batch, started from the grasp's q turned about the base toward the placement and keeping the
    solution nearest it: place and grasp share the arm's posture where they can, so the transfer is mostly a turn
    of the base, not a change of IK branch (those took 2–5 rad of the largest joint's travel)."""
    targets = [c.poses @ grasps.palm_in_object[g] for g, c in enumerate(candidates)]
    sizes = [len(c) for c in candidates]
    like = grasps.q
    if sum(sizes) == 0:
        return [PlaceInit(like.new_zeros(0, kin.n), like.new_zeros(0, 4, 4), like.new_zeros(0)) for _ in candidates]
    seeds = [kin.turned_about_base(q.expand(len(t), -1), kin.fk(q)[:2, 3].expand(len(t), 2), t[:, :2, 3])
             for q, t in zip(grasps.q, targets, strict=True)]  # fmt: skip
    ik = kin.ik(torch.cat(targets), n_seeds=cfg.ik_seeds, generator=generator, q_seed=torch.cat(seeds))
    out = []
    for c, q, ok in zip(candidates, ik.q.split(sizes), ik.success.split(sizes), strict=True):
        idx = torch.nonzero(ok).squeeze(1)[:per_grasp]
        out.append(PlaceInit(q[idx], c.poses[idx], c.cost[idx]))
    return out
