"""The scene's signed distance: posed object grids plus analytic table tops, queried as one field.

``SceneSDF`` holds one :class:`~jointpnp_cli.mapping.sdf_grid.SDFGrid` per object (each in its own frame, with its pose)
and the tables as :class:`TablePlane` s. Adding a placed object is ``scene.add(grid, pose)``: the grid's
field is shared, nothing is recomputed (paper §IV-C, "reusable and updatable as objects are placed").

``query(points)`` returns the minimum over members (the union's distance, exact outside every object up to
grid error) or, with a ``temperature`` τ (m), the soft-min ``-τ·log Σ_i exp(-d_i/τ)``, whose gradient is
the softmax-weighted blend of the members' gradients — smooth where two objects are equally near, which the
optimiser prefers. The soft-min is never above the min and at most ``τ·log(M)`` below it (M members); with
members at the truncation distance contributing ≈ ``exp(-(trunc - d)/τ)``, it equals the min to well under
a millimetre once τ ≲ 5 mm. Every member is clipped to the scene's ``truncation``, so points far from
everything get ``truncation`` and a zero gradient. Points are world-frame, metres, any leading shape.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch.autograd.function import once_differentiable

from jointpnp_cli.config import SDFConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.sdf_grid import PoseLike, SDFGrid, as_matrix, build_object_sdf, normaliser, sample_coords
from jointpnp_cli.perception.object_frame import object_frame
from jointpnp_cli.perception.sense import Observation


@dataclass(frozen=True)
class TablePlane:
    """A table top: the rectangle ``center ± size/2`` (world xy, m) at height ``top_z``, solid below it.

    Its signed distance is that of the semi-infinite prism under the rectangle: above the top it is the
    height (inside the footprint) or the distance to the top's edge (outside it); below the top and inside
    the footprint it is minus the distance to the nearest of the top and the side faces.
    """

    center: tuple[float, float]
    size: tuple[float, float]
    top_z: float

    @staticmethod
    def from_spec(table: Any) -> TablePlane:
        """From anything with ``center``, ``size`` and ``top_z`` (e.g. ``scene.spec.TableSpec``)."""
        return TablePlane(
            (float(table.center[0]), float(table.center[1])),
            (float(table.size[0]), float(table.size[1])),
            float(table.top_z),
        )

    def covers(self, x: float, y: float) -> bool:
        """Whether the world point ``(x, y)`` lies over this table's top."""
        return abs(x - self.center[0]) <= self.size[0] / 2 and abs(y - self.center[1]) <= self.size[1] / 2

    def signed_distance(self, points: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Value ``(N,)`` (m) and gradient ``(N, 3)`` at world points ``(N, 3)``; differentiable."""
        c = torch.tensor(self.center, dtype=points.dtype, device=points.device)
        half = torch.tensor(self.size, dtype=points.dtype, device=points.device) / 2
        rel = points[:, :2] - c
        q = torch.cat(((rel.abs() - half), points[:, 2:3] - self.top_z), dim=1)
        qp = q.clamp(min=0.0)
        outside = qp.square().sum(1).clamp(min=1e-18).sqrt()
        inner, face = q.max(1)
        value = torch.where(inner > 0, outside, inner)
        sign = torch.cat((torch.where(rel < 0, -1.0, 1.0).to(rel.dtype), torch.ones_like(rel[:, :1])), dim=1)
        face_normal = torch.nn.functional.one_hot(face, 3).to(points.dtype)
        grad = torch.where((inner > 0)[:, None], qp / outside[:, None], face_normal) * sign
        return value, grad.detach()


class SceneSDF:
    """Posed object grids (by name) and table tops; the union's (soft-)minimum signed distance.

    ``truncation``: the largest distance reported (m); use the grids' ``SDFConfig.truncation``. Query points
    must be on the grids' device (``SDFConfig.device``); results come back in the points' dtype.
    """

    def __init__(self, tables: Iterable[TablePlane] = (), truncation: float = 0.15) -> None:
        self.tables: list[TablePlane] = list(tables)
        self.truncation = float(truncation)
        self._grids: dict[str, SDFGrid] = {}
        self._maps: tuple[torch.Tensor, torch.Tensor] | None = None

    def add(self, grid: SDFGrid, pose: PoseLike | None = None, name: str | None = None) -> str:
        """Add an object's grid, optionally at a new world ← object ``pose``; returns its name."""
        key = name if name is not None else f"object_{len(self._grids)}"
        if key in self._grids:
            raise KeyError(f"scene already has a member named {key!r}")
        self._grids[key] = grid if pose is None else grid.with_pose(pose)
        self._maps = None
        return key

    def remove(self, name: str) -> SDFGrid:
        """Take an object out (e.g. the one just picked); returns its grid."""
        self._maps = None
        return self._grids.pop(name)

    @property
    def grids(self) -> dict[str, SDFGrid]:
        """The members by name (a copy of the mapping; the grids themselves are shared)."""
        return dict(self._grids)

    def __len__(self) -> int:
        return len(self._grids) + len(self.tables)

    def _grid_coords(self, flat: torch.Tensor) -> torch.Tensor:
        """``(N, 3G)``: every grid's grid_sample coordinates of the points, in one matrix product."""
        if not self._grids:
            return flat.new_zeros((len(flat), 0))
        if self._maps is None:  # every grid's normaliser side by side (reset by add and remove)
            maps = [normaliser(g) for g in self._grids.values()]
            self._maps = torch.cat([m[0] for m in maps], dim=1), torch.cat([m[1] for m in maps])
        a, b = self._maps
        return torch.addmm(b, flat.to(a.dtype), a)

    def _grid_samples(self, flat: torch.Tensor, values: torch.Tensor) -> _Samples:
        """No autograd: every grid's samples at the points inside its box (below the truncation where the grid's
        own is larger), written into ``values`` (rows 0 … G−1); one gather and one scatter for all grids."""
        grids = list(self._grids.values())
        coords = self._grid_coords(flat)
        ok = coords.abs() <= 1.0
        inside = (ok[:, 0::3] & ok[:, 1::3] & ok[:, 2::3]).T  # (G, N)
        member, point = inside.nonzero().unbind(1)  # by grid, then point
        picked = coords.view(-1, 3).index_select(0, point * len(grids) + member)
        parts = [sample_coords(g, c) for g, c in zip(grids, picked.split(inside.sum(1).tolist()), strict=True)]
        value = _joined(parts, 1)[0].to(flat.dtype)
        grad = _joined([out[1:].T @ g.pose[:3, :3].T for g, out in zip(grids, parts, strict=True)], 0).to(flat.dtype)
        wide = [g.truncation > self.truncation for g in grids]
        if any(wide):
            keep = (value < self.truncation) | ~torch.tensor(wide, device=member.device)[member]
            member, point, value, grad = member[keep], point[keep], value[keep], grad[keep]
        values.view(-1).index_put_((member * len(flat) + point,), value)
        return _Samples(member, point, grad)

    def _evaluate(self, flat: torch.Tensor) -> tuple[torch.Tensor, _Samples]:
        """No autograd: values ``(M, N)`` clipped to the truncation, and the members' gradients where they are
        below it (:class:`_Samples`)."""
        values = flat.new_full((len(self), len(flat)), self.truncation)
        parts: list[_Samples] = []
        with torch.no_grad():
            if self._grids:
                parts.append(self._grid_samples(flat, values))
            for m, table in enumerate(self.tables, start=len(self._grids)):
                value, grad = table.signed_distance(flat)
                near = value < self.truncation
                values[m] = torch.where(near, value, self.truncation)
                idx = near.nonzero().squeeze(1)
                parts.append(_Samples(torch.full_like(idx, m), idx, grad[near]))
        return values, _Samples.cat(parts, flat)

    def member_values(self, points: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Every member's value ``(M, N)`` and gradient ``(M, N, 3)`` at points ``(..., 3)`` (flattened).

        Members are the grids in insertion order, then the tables; values are clipped to the truncation
        (where a value is clipped its gradient is zero). No autograd.
        """
        flat = points.reshape(-1, 3)
        values, s = self._evaluate(flat)
        grads = flat.new_zeros((len(self), len(flat), 3))
        grads[s.member, s.point] = s.grad
        return values, grads

    def query(self, points: torch.Tensor, temperature: float | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """Scene signed distance ``(...)`` (m) and gradient ``(..., 3)`` at world points ``(..., 3)``.

        ``temperature`` ``None``: the minimum over members; else the soft-min with that τ (m) (module doc).
        Autograd flows from the value to ``points`` (first order, through the returned gradient).
        """
        lead = points.shape[:-1]
        flat = points.reshape(-1, 3)
        if len(self) == 0:
            value, grad = flat.new_full((len(flat),), self.truncation), torch.zeros_like(flat)
        else:
            value, grad = _SceneField.apply(flat, self, temperature)
        return value.reshape(lead), grad.reshape(*lead, 3)

    def combine(self, flat: torch.Tensor, temperature: float | None) -> tuple[torch.Tensor, torch.Tensor]:
        """No autograd: the (soft-)min value ``(N,)`` and its gradient ``(N, 3)`` at points ``(N, 3)`` (a point's
        member gradients are added in member order)."""
        values, s = self._evaluate(flat)
        grad = torch.zeros_like(flat)
        if temperature is None:
            value, arg = values.min(0)
            won = arg[s.point] == s.member
            grad[s.point[won]] = s.grad[won]
        else:
            value = soft_min(values, temperature, dim=0)
            weight = torch.softmax(-values / temperature, dim=0)
            picked = weight.view(-1).index_select(0, s.member * len(flat) + s.point)
            grad.index_add_(0, s.point, picked[:, None] * s.grad)
        return value, grad


@dataclass(frozen=True)
class _Samples:
    """Sparse member gradients: sample k is member ``member[k]`` at point ``point[k]`` with world gradient
    ``grad[k] (3,)``; ordered by member, then point."""

    member: torch.Tensor
    point: torch.Tensor
    grad: torch.Tensor

    @staticmethod
    def cat(parts: list[_Samples], like: torch.Tensor) -> _Samples:
        """The samples of ``parts`` in order (none: empty, on ``like``'s device and dtype)."""
        if not parts:
            empty = torch.zeros(0, dtype=torch.long, device=like.device)
            return _Samples(empty, empty, like.new_zeros((0, 3)))
        return _Samples(*(_joined(list(t), 0) for t in zip(*((p.member, p.point, p.grad) for p in parts), strict=True)))


class _SceneField(torch.autograd.Function):
    """The scene's (soft-)min as one autograd node: backward is ``grad_out · ∇``, the returned gradient."""

    @staticmethod
    def forward(
        ctx: Any, flat: torch.Tensor, scene: SceneSDF, temperature: float | None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        value, grad = scene.combine(flat.detach(), temperature)
        ctx.save_for_backward(grad)
        ctx.mark_non_differentiable(grad)
        return value, grad

    @staticmethod
    @once_differentiable
    def backward(ctx: Any, g_value: torch.Tensor, _g_grad: torch.Tensor) -> tuple[torch.Tensor, None, None]:
        (grad,) = ctx.saved_tensors
        return g_value[:, None] * grad, None, None


def build_scene_sdf(
    objects: Mapping[str, tuple[np.ndarray | torch.Tensor, PoseLike]],
    tables: Iterable[TablePlane],
    cfg: SDFConfig,
) -> SceneSDF:
    """A scene from segmented clouds: ``objects`` maps a name to ``(points_world (N, 3), pose world ← object)``.

    Each object is extruded down to the top of the table under its frame origin (none: no extrusion).
    """
    tables = list(tables)
    scene = SceneSDF(tables, cfg.truncation)
    for name, (points, pose) in objects.items():
        origin = as_matrix(pose, "cpu")[:3, 3].tolist()
        under = [t.top_z for t in tables if t.covers(origin[0], origin[1]) and t.top_z <= origin[2]]
        scene.add(build_object_sdf(points, pose, cfg, table_z=max(under) if under else None), name=name)
    return scene


def observed_scene_sdf(
    obs: Observation, tables: Iterable[TablePlane], cfg: Config, exclude: Iterable[str] = ()
) -> SceneSDF:
    """The scene SDF of what was sensed: one grid per segmented object cloud (in its own object frame), the
    tables as planes. Objects named in ``exclude`` (e.g. the pick object) and empty clouds are left out."""
    skip = set(exclude)
    objects = {
        name: (cloud.points, object_frame(cloud, cfg.perception.frame_yaw).matrix())
        for name, cloud in obs.objects.items()
        if name not in skip and len(cloud) > 0
    }
    return build_scene_sdf(objects, tables, cfg.sdf)


def _joined(parts: list[torch.Tensor], dim: int) -> torch.Tensor:
    """``torch.cat(parts, dim)`` without the copy of a single part."""
    return parts[0] if len(parts) == 1 else torch.cat(parts, dim)


def soft_min(values: torch.Tensor, temperature: float, dim: int = -1) -> torch.Tensor:
    """``-τ·log Σ exp(-v/τ)`` along ``dim``: a smooth lower bound of the min (within ``τ·log n``)."""
    return -temperature * torch.logsumexp(-values / temperature, dim=dim)
