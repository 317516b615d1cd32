"""Truncated signed distance of a voxel occupancy grid (the distance-transform core of ``sdf.py``).

Volumes are ``(Z, Y, X)`` tensors (index ``[k, j, i]`` is the voxel whose centre is ``origin + (i, j, k)·h``),
the layout ``F.grid_sample`` reads as ``(D, H, W)``. Distances are between voxel centres.

Two methods, chosen by ``SDFConfig.method``:

* ``"brushfire"`` (torch, any device): the paper's wavefront, marched one axis at a time. Along the first
  axis the 1-D distance to the nearest occupied voxel is exact by two running extrema (``cummax``/``cummin``).
  Along the other two axes the front advances one voxel per step and step ``k`` costs ``2k - 1`` (so ``k``
  steps cost ``k²``): that is the exact parabolic (squared-Euclidean) lower envelope of Felzenszwalb and
  Huttenlocher's separable transform, windowed to the truncation band. The result equals the exact Euclidean
  distance transform for every distance ≤ the truncation (metric error 0; the paper's 26-neighbour brushfire
  is Chebyshev, up to 42 % short along diagonals). Work is confined to the slab the object can reach, in
  int16 where it fits, so one object's grid is ~4× faster than scipy's EDT on 2 CPU cores.
* ``"edt"`` (scipy ``distance_transform_edt``, CPU): exact Euclidean, for reference and cross-checks.

Sign convention: occupied voxels are the sensed surface plus the filled unseen volume, read as the zero
level set (the surface layer gets 0). Free voxel: ``+d`` to the nearest occupied centre. Occupied voxel:
``-(d - h)``, where ``d`` is the distance to the nearest free centre, so the surface layer is 0 and the
value decreases by one voxel per layer inward.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import torch
from scipy import ndimage

Bounds = tuple[int, int]


def occupied_box(occ: torch.Tensor) -> list[Bounds]:
    """Half-open index ranges ``[lo, hi)`` along each of the 3 dims that hold a True voxel."""
    zy = occ.any(dim=2)
    hits = (zy.any(dim=1), zy.any(dim=0), occ.any(dim=0).any(dim=0))
    out = []
    for h in hits:
        idx = h.nonzero()
        if idx.numel() == 0:
            raise ValueError("empty occupancy: nothing to measure distances to")
        out.append((int(idx[0]), int(idx[-1]) + 1))
    return out


def _int_dtype(cap: int) -> torch.dtype:
    """Smallest integer dtype that holds ``2·cap`` (a capped value plus a step cost)."""
    return torch.int16 if 2 * cap < 2**15 else torch.int32


def line_sq_distance(seeds: torch.Tensor, w: int) -> torch.Tensor:
    """Exact squared 1-D distance (voxels²) along dim 0 to the nearest True of ``seeds``, capped at ``(w+1)²``."""
    n = seeds.shape[0]
    idx = torch.arange(n, device=seeds.device, dtype=torch.int32).view((n,) + (1,) * (seeds.dim() - 1))
    far = n + w + 2
    left = torch.where(seeds, idx, -far).cummax(0).values
    right = torch.where(seeds, idx, n + far).flip(0).cummin(0).values.flip(0)
    d = torch.minimum(idx - left, right - idx).clamp_(max=w + 1)
    cap = (w + 1) ** 2
    return (d * d).to(_int_dtype(cap))


def parabolic_pass(src: torch.Tensor, out: torch.Tensor, w: int, lo: int) -> torch.Tensor:
    """In place: ``out[i] = min(out[i], min_|δ|≤w src[i - lo + δ] + δ²)`` along dim 0; returns ``out``.

    ``src`` holds rows ``[lo, lo + m)`` of the input (every other row is at the cap ``(w+1)²``, and ``out``
    comes in at the cap with those rows already copied). The front spreads from them one voxel per step;
    ``d`` steps cost ``1 + 3 + … + (2d − 1) = d²``.
    """
    n, m = out.shape[0], src.shape[0]
    hi = lo + m
    tmp = torch.empty_like(src)
    for d in range(1, min(w, n - 1) + 1):
        up, down = min(hi + d, n) - (lo + d), hi - d - max(lo - d, 0)  # rows reached above / below
        if up <= 0 and down <= 0:
            break
        torch.add(src, d * d, out=tmp)  # one add serves both directions
        if up > 0:
            torch.minimum(out[lo + d : lo + d + up], tmp[:up], out=out[lo + d : lo + d + up])
        if down > 0:
            torch.minimum(out[hi - d - down : hi - d], tmp[m - down :], out=out[hi - d - down : hi - d])
    return out


def _pass_order(shape: tuple[int, ...], box: list[Bounds]) -> tuple[int, int, int]:
    """Axis order (a, b, c) minimising the work ``m_c·n_a·(m_b + n_b)`` (m: occupied extent, n: size)."""
    m = [hi - lo for lo, hi in box]
    a, b, c = min(itertools.permutations(range(3)), key=lambda p: m[p[2]] * shape[p[0]] * (m[p[1]] + shape[p[1]]))
    return a, b, c


def brushfire_sq_distance(occ: torch.Tensor, w: int, box: list[Bounds] | None = None) -> torch.Tensor:
    """Squared Euclidean distance (voxels², integer) of every voxel to the nearest True of ``occ`` (3-D).

    Exact wherever the distance is ≤ ``w`` voxels; every farther voxel gets a value > ``w²`` (≤ 3(w+1)²).
    ``box``: the occupied index ranges if known (saves two passes over ``occ``).
    """
    box = box or occupied_box(occ)
    a, b, c = _pass_order(tuple(occ.shape), box)
    x = occ.permute(a, b, c)  # pass 1 along dim 0, pass 2 along dim 1, pass 3 along dim 2
    (b0, b1), (c0, c1) = box[b], box[c]
    cap = (w + 1) ** 2
    f = line_sq_distance(x[:, b0:b1, c0:c1].contiguous(), w)  # (n_a, m_b, m_c)
    src = f.permute(1, 2, 0).contiguous()  # (m_b, m_c, n_a)
    g = torch.full((x.shape[1], c1 - c0, x.shape[0]), cap, dtype=f.dtype, device=occ.device)
    g[b0:b1] = src
    parabolic_pass(src, g, w, b0)  # (n_b, m_c, n_a)
    src = g.permute(1, 0, 2).contiguous()  # (m_c, n_b, n_a)
    h = torch.full((x.shape[2], x.shape[1], x.shape[0]), cap, dtype=f.dtype, device=occ.device)
    h[c0:c1] = src
    parabolic_pass(src, h, w, c0)  # (n_c, n_b, n_a)
    inverse = [0, 0, 0]
    for pos, axis in enumerate((c, b, a)):
        inverse[axis] = pos
    return h.permute(*inverse)


def edt_distance(occ: torch.Tensor) -> torch.Tensor:
    """Exact Euclidean distance (voxels, float32, on ``occ``'s device) to the nearest True (scipy)."""
    dist = ndimage.distance_transform_edt(~occ.cpu().numpy())
    return torch.from_numpy(np.asarray(dist, dtype=np.float32)).to(occ.device)


def unsigned_distance(occ: torch.Tensor, w: int, method: str, box: list[Bounds] | None = None) -> torch.Tensor:
    """Distance in voxels (float32) to the nearest True of ``occ``, exact up to ``w``; farther voxels > ``w``."""
    if method == "brushfire":
        return brushfire_sq_distance(occ, w, box).to(torch.float32).sqrt_()
    if method == "edt":
        return edt_distance(occ)
    raise ValueError(f"unknown SDF method {method!r} (expected 'brushfire' or 'edt')")


def occupied_block(occ: torch.Tensor, margin: int, box: list[Bounds] | None = None) -> tuple[slice, ...]:
    """Slices of the occupied bounding box (``box`` if known) grown by ``margin`` voxels, clipped to the grid."""
    box = box or occupied_box(occ)
    return tuple(slice(max(lo - margin, 0), min(hi + margin, n)) for (lo, hi), n in zip(box, occ.shape, strict=True))


Plane = tuple[tuple[float, float, float], float]


def _under(plane: Plane, blk: tuple[slice, ...], device: torch.device) -> torch.Tensor:
    """Mask ``(Z, Y, X)`` of the block's voxels with ``n·(i, j, k) + d < 0`` (index space)."""
    (nx, ny, nz), d = plane
    k, j, i = (torch.arange(b.start, b.stop, device=device, dtype=torch.float32) for b in blk)
    return (nx * i[None, None, :] + ny * j[None, :, None] + nz * k[:, None, None] + d) < 0


def signed_distance(
    occ: torch.Tensor,
    voxel: float,
    truncation: float,
    method: str,
    under_table: Plane | None = None,
    box: list[Bounds] | None = None,
) -> torch.Tensor:
    """Truncated signed distance (m, float32, ``(Z, Y, X)``) of the occupancy ``occ`` (``(Z, Y, X)`` bool).

    ``under_table``: a plane ``((nx, ny, nz), d)`` in voxel-index space; voxels with ``n·(i, j, k) + d < 0``
    lie under the supporting table. They are not free space, so depths inside the object are measured to
    the free air only, not through the table. ``box``: the occupied index ranges if known.
    Values are clipped to ``[-truncation, truncation]``.
    """
    w = math.ceil(truncation / voxel - 1e-9)
    box = box or occupied_box(occ)
    values = unsigned_distance(occ, w, method, box).mul_(voxel)
    blk = occupied_block(occ, 1, box)
    inner = occ[blk]
    free = ~inner
    if under_table is not None:
        free &= ~_under(under_table, blk, occ.device)
    depth = unsigned_distance(free, w, method)
    inside = (depth - 1.0).clamp_(min=0.0).mul_(-voxel)
    values[blk] = torch.where(inner, inside, values[blk])
    return values.clamp_(-truncation, truncation)


def volume_with_gradient(values: torch.Tensor, voxel: float) -> torch.Tensor:
    """``(4, Z, Y, X)``: ``values`` then its central-difference gradient ``(∂x, ∂y, ∂z)``, one-sided at borders.

    Stored channels-last (strides ``(1, 4YX, 4X, 4)``): a voxel's 4 numbers are adjacent in memory, which
    makes the trilinear gather of ``F.grid_sample`` ~1.5× faster on CPU.
    """
    half = values * (0.5 / voxel)
    vol = torch.empty((*values.shape, 4), dtype=values.dtype, device=values.device)
    vol[..., 0] = values
    g = torch.empty_like(values)
    for ch, dim in ((1, 2), (2, 1), (3, 0)):
        n = values.shape[dim]
        torch.sub(half.narrow(dim, 2, n - 2), half.narrow(dim, 0, n - 2), out=g.narrow(dim, 1, n - 2))
        for edge, (i, j) in ((0, (1, 0)), (n - 1, (n - 1, n - 2))):
            torch.sub(half.select(dim, i), half.select(dim, j), out=g.select(dim, edge))
            g.select(dim, edge).mul_(2.0)
        vol[..., ch] = g
    return vol.permute(3, 0, 1, 2)
