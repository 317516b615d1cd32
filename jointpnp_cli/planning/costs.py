"""Placement costs H(x_p) of the paper (§IV-A, Eq. 7–10) and the placement likelihood G = exp(−α·H) (Eq. 6).

Every cost takes the placed object's pose ``T`` — a batch ``(B, 4, 4)`` of object-frame-in-world transforms
(object frame of DESIGN §3: origin at the centre of the object's bounding box, axes snapped to the world axes
when the object was sensed, dims ``(dx, dy, dz)`` along them) — and returns ``(B,)``, differentiable in ``T``
(torch autograd; any dtype/device, float64 for the solver). Lower is better and ``H ≥ 0``, so ``G ∈ (0, 1]``;
``H = 0`` at the ideal placement for target, stack and inline (pack's floor is the area of the tightest
arrangement). The solver's placement term is ``−ln G = α·H``.

Choices (the paper's equations are the starting point; see each function):

* target (Eq. 7): ``½(‖xy − xy_t‖² + w_ψ·d_ψ²)``; the height is left to the placement constraints.
* pack (Eq. 8): the paper's two bounding-box areas (cluster ∪ object, and object ∪ reference point), with smooth
  max/min over the object's footprint corners.
* stack (Eq. 9): the object's extents along x and z (a smooth weighted root-sum-square form without spurious
  minima) minus their minimum over rotations, plus pulls to the support's centre and to the resting height.
* inline (Eq. 10): squared perpendicular distance to the line; optional pull along it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import torch

from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.planning.smooth import softmax, softmin
from jointpnp_cli.scene.spec import COSTS

XY = tuple[float, float]


@dataclass(frozen=True)
class PlacementTask:
    """One placement's task cost: which H (``kind``), its α and parameters. World frame, SI units.

    Only the fields of ``kind`` are used. ``object_dims`` are the placed object's ``(dx, dy, dz)`` (m).

    * target: ``target_xy``, ``target_yaw`` (rad); ``yaw_weight`` w_ψ (m²/rad²) and ``yaw_symmetry`` k (the
      heading distance has period 2π/k: 2 for a box frame, 4 for a square footprint, 0 = no heading term).
    * pack: ``cluster_xy`` — xy points (m) of the cluster's footprint (corners of its objects' footprints, or
      their sensed points; centres at least); ``pack_reference`` — the reference point (None: the min-x, min-y
      corner of the cluster's box, as in the authors' code); ``smooth`` — temperature (m) of the smooth max/min.
    * stack: ``support_xy`` (centre x_c of the support's top), ``support_top`` (its top z), ``stack_yaw`` (heading
      of the horizontal axis whose extent is penalised; 0 = world x as in Eq. 9), ``stack_xy_weight`` and
      ``stack_z_weight`` (1/m: a 1 cm offset costs like 1 cm of extra extent at 100), ``stack_height_weight``
      (w_h ≥ 1: the vertical extent's weight against the horizontal one).
    * inline: ``line_point`` x_t, ``line_angle`` θ_l (direction of the line from world +x, rad), ``along_target``
      (m along the line from x_t) and ``along_weight`` (0 = Eq. 10 alone: anywhere on the line is ideal).
    """

    kind: str
    alpha: float = 1.0
    object_dims: tuple[float, float, float] = (0.05, 0.05, 0.05)
    target_xy: XY = (0.0, 0.0)
    target_yaw: float = 0.0
    yaw_weight: float = 0.01
    yaw_symmetry: int = 2
    cluster_xy: tuple[XY, ...] = ()
    pack_reference: XY | None = None
    smooth: float = 0.002
    support_xy: XY = (0.0, 0.0)
    support_top: float = 0.0
    stack_yaw: float = 0.0
    stack_xy_weight: float = 100.0
    stack_z_weight: float = 100.0
    stack_height_weight: float = 10.0
    line_point: XY = (0.0, 0.0)
    line_angle: float = 0.0
    along_target: float = 0.0
    along_weight: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in COSTS:
            raise ValueError(f"cost kind must be one of {', '.join(COSTS)}, got {self.kind!r}")
        if self.alpha < 0 or min(self.object_dims) <= 0 or self.yaw_symmetry < 0 or self.stack_height_weight < 1:
            raise ValueError("need alpha ≥ 0, positive object_dims, yaw_symmetry ≥ 0 and stack_height_weight ≥ 1")
        if self.kind == "pack" and not self.cluster_xy:
            raise ValueError("a pack task needs cluster_xy (at least the cluster objects' centres)")


# ----------------------------------------------------------------------------- the four costs


def target_cost(task: PlacementTask, T: torch.Tensor) -> torch.Tensor:
    """Eq. 7: ``H = ½(‖xy − xy_t‖² + w_ψ·d_ψ²)`` (m²) for poses ``T (B, 4, 4)`` → ``(B,)``.

    The paper's squared distance between pose vectors would weigh 1 rad like 1 m: a 90° turn would count more
    than the whole place table, so heading could override the task (get near the target). We weigh it by
    ``w_ψ = 0.01 m²/rad²`` (1 rad ≈ 10 cm) and use a smooth, symmetric heading distance
    ``d_ψ² = 2(1 − cos kΔψ)/k²`` (= Δψ² near 0, period 2π/k, no kink at ±π/k): a box turned by π is the same box.
    """
    dxy = T[:, :2, 3] - T.new_tensor(task.target_xy)
    h = 0.5 * (dxy * dxy).sum(-1)
    if task.yaw_symmetry == 0 or task.yaw_weight == 0:
        return h
    k = task.yaw_symmetry
    cos_k = _chebyshev(_heading_cos(T, task.target_yaw), k)
    return h + 0.5 * task.yaw_weight * 2.0 * (1.0 - cos_k) / (k * k)


def pack_cost(task: PlacementTask, T: torch.Tensor) -> torch.Tensor:
    """Eq. 8: ``H = L_E·W_E + A(object ∪ r)`` (m²) for poses ``T (B, 4, 4)`` → ``(B,)``.

    ``L_E·W_E`` is the area of the xy box enclosing the cluster and the placed object; ``A(object ∪ r)`` the area
    of the box enclosing the placed object and the reference point r (the paper's text; its printed second term
    ``(1,1,0)·T₂·(L,W,1)ᵀ`` is linear, not an area — the authors' code computes the area, as we do). Box extents
    use a smooth max/min (temperature ``smooth``) over the 8 corners of the object's box at ``T``, so tilted
    objects are handled and the gradient reaches every extreme corner.
    """
    corners = _box_corners(T, task.object_dims)[..., :2]  # (B, 8, 2)
    cluster = T.new_tensor(task.cluster_xy)  # (M, 2)
    lo, hi = cluster.amin(0), cluster.amax(0)
    ref = T.new_tensor(task.pack_reference) if task.pack_reference is not None else lo
    union = _box_area(corners, lo, hi, task.smooth)
    with_ref = _box_area(corners, ref, ref, task.smooth)
    return union + with_ref


def stack_cost(task: PlacementTask, T: torch.Tensor) -> torch.Tensor:
    """Eq. 9 + position: ``H = (e − e_min) + w_xy‖xy − x_c‖² + w_z(z − z_rest)²`` (m), ``T (B,4,4)`` → ``(B,)``.

    Eq. 9 sums the object's axis-aligned extents along the penalised horizontal axis a (world x turned by
    ``stack_yaw``) and along z, ``(1,0,1)·|R|·(dx,dy,dz)ᵀ``. With ``|·|`` every axis-aligned orientation is a
    local minimum (a kink of slope +d_j in each tilt), so descent never lays a standing block down; and the plain
    sum cannot tell "thin side down" from "thin side along a". We use ``e = sqrt(‖D r_a‖² + w_h‖D r_z‖²)``,
    ``D = diag(d)``, ``r_k`` = world axis k in the object frame: ``‖D r_k‖`` is exactly the extent at axis-aligned
    poses, and the weighted sum of squares is Brockett's cost over the orthonormal pair (r_a, r_z), whose only
    local minima are the global ones: ``e_min = sqrt(d₂² + w_h d₁²)`` (d₁ ≤ d₂ ≤ d₃) — the block on its side, the
    smallest dim vertical (minimum stack height), the longest along the free horizontal axis. ``w_h``
    (``stack_height_weight``, 10 as in the authors' code) makes height count more than width. Roll and pitch get
    smooth gradients everywhere. The paper constrains the position to x_c (the code by ±1 cm bounds); we add
    pulls to the support's centre (``w_xy``) and to the resting height on its top,
    ``z_rest = top + ½·Σ_j |R_zj| d_j`` (``w_z``).
    """
    R, dims = T[:, :3, :3], T.new_tensor(task.object_dims)
    c, s = math.cos(task.stack_yaw), math.sin(task.stack_yaw)
    row_a = c * R[:, 0, :] + s * R[:, 1, :]  # the penalised world axis in the object frame, (B, 3)
    w_h = task.stack_height_weight
    spread = ((row_a * dims) ** 2).sum(-1) + w_h * ((R[:, 2, :] * dims) ** 2).sum(-1)
    d = dims.sort().values
    extent = (torch.sqrt(spread) - torch.sqrt(d[1] ** 2 + w_h * d[0] ** 2)).clamp_min(0.0)
    z_rest = task.support_top + 0.5 * (R[:, 2, :].abs() @ dims)
    dxy = T[:, :2, 3] - T.new_tensor(task.support_xy)
    dz = T[:, 2, 3] - z_rest
    return extent + task.stack_xy_weight * (dxy * dxy).sum(-1) + task.stack_z_weight * dz * dz


def inline_cost(task: PlacementTask, T: torch.Tensor) -> torch.Tensor:
    """Eq. 10: ``H = d_⊥² + w_s (s − s*)²`` (m²) for ``T (B, 4, 4)`` → ``(B,)``.

    ``d_⊥ = n·(xy − x_t)`` is the distance from the line through x_t with direction ``u = (cos θ_l, sin θ_l)``,
    ``s = u·(xy − x_t)`` the position along it. Eq. 10's ``K_θ = R_z(θ)ᵀ K_x R_z(θ)`` measures the same d_⊥² with
    θ counted from world +y (θ = 0: the line x = x_t of the authors' code); we count the direction from +x, as
    the scene files do (``line.angle`` ≈ π/2: a line along y). Eq. 10's leading minus is a sign slip: the Gaussian
    ``exp(−d_⊥²)`` is the likelihood.
    """
    c, s = math.cos(task.line_angle), math.sin(task.line_angle)
    d = T[:, :2, 3] - T.new_tensor(task.line_point)
    perp = -s * d[:, 0] + c * d[:, 1]
    h = perp * perp
    if task.along_weight == 0:
        return h
    along = c * d[:, 0] + s * d[:, 1] - task.along_target
    return h + task.along_weight * along * along


_COSTS = {"target": target_cost, "pack": pack_cost, "stack": stack_cost, "inline": inline_cost}


def task_cost(task: PlacementTask, object_pose_T: torch.Tensor) -> torch.Tensor:
    """H of ``task`` for object poses ``(B, 4, 4)`` (or one ``(4, 4)``) in the world frame → ``(B,)`` (or ``()``)."""
    single = object_pose_T.dim() == 2
    T = object_pose_T[None] if single else object_pose_T
    h = _COSTS[task.kind](task, T)
    return h[0] if single else h


def likelihood(task: PlacementTask, object_pose_T: torch.Tensor) -> torch.Tensor:
    """Placement likelihood ``G = exp(−α·H)`` ∈ (0, 1] (Eq. 6), same shapes as :func:`task_cost`."""
    return torch.exp(-task.alpha * task_cost(task, object_pose_T))


# ----------------------------------------------------------------------------- from a request


def from_request(
    request: PlanRequest,
    object_dims: Sequence[float],
    *,
    cluster_xy: Sequence[Sequence[float]] = (),
    support_top: float | None = None,
) -> PlacementTask:
    """The task of ``request.task`` for an object of ``object_dims`` (dx, dy, dz in m).

    pack: ``cluster_xy`` — xy points of the cluster's *sensed* footprint (Eq. 8's L_E, W_E are the extents of the
    cluster cloud Z_E; :func:`~jointpnp_cli.planning.plan_scene.cluster_footprint`); a request holds no object
    positions. stack: ``support_top`` — top z of the current stack (default: the region table's top).
    """
    spec = request.task
    dims = (float(object_dims[0]), float(object_dims[1]), float(object_dims[2]))
    base: dict[str, Any] = {"kind": spec.cost, "alpha": spec.alpha, "object_dims": dims}
    if spec.cost == "target" and spec.target is not None:
        base |= {"target_xy": _xy(spec.target.xy), "target_yaw": spec.target.yaw}
    elif spec.cost == "inline" and spec.line is not None:
        base |= {"line_point": spec.line.point, "line_angle": spec.line.angle}
    elif spec.cost == "stack" and spec.stack_xy is not None:
        top = request.region_table.top_z if support_top is None else support_top
        base |= {"support_xy": spec.stack_xy, "support_top": float(top)}
    elif spec.cost == "pack":
        base |= {"cluster_xy": tuple(_xy(p) for p in cluster_xy)}
    else:
        raise ValueError(f"scene {request.scene_name}: a {spec.cost} task lacks its geometry")
    return PlacementTask(**base)


# ----------------------------------------------------------------------------- helpers


def _xy(p: Sequence[float]) -> XY:
    return (float(p[0]), float(p[1]))


def _heading_cos(T: torch.Tensor, yaw: float) -> torch.Tensor:
    """cos(ψ − yaw) for the heading ψ of the object's x axis projected on the table, ``(B,)``."""
    ax, ay = T[:, 0, 0], T[:, 1, 0]
    norm = torch.sqrt(ax * ax + ay * ay + 1e-12)
    return (ax * math.cos(yaw) + ay * math.sin(yaw)) / norm


def _chebyshev(x: torch.Tensor, k: int) -> torch.Tensor:
    """T_k(x) = cos(k·acos x): cos(kΔ) from cos Δ without an acos (smooth at Δ = 0)."""
    prev, cur = torch.ones_like(x), x
    for _ in range(k - 1):
        prev, cur = cur, 2.0 * x * cur - prev
    return cur


def _box_corners(T: torch.Tensor, dims: tuple[float, float, float]) -> torch.Tensor:
    """The 8 corners ``(B, 8, 3)`` (world) of the object's box ``dims`` centred on the object frame ``T``."""
    signs = torch.tensor([[i >> 2 & 1, i >> 1 & 1, i & 1] for i in range(8)], dtype=T.dtype, device=T.device)
    local = (signs - 0.5) * T.new_tensor(dims)
    return local @ T[:, :3, :3].transpose(-1, -2) + T[:, None, :3, 3]


def _box_area(points: torch.Tensor, lo: torch.Tensor, hi: torch.Tensor, tau: float) -> torch.Tensor:
    """Area ``(B,)`` of the smooth xy box enclosing ``points (B, N, 2)`` and the box ``[lo, hi]`` (2,)."""
    batch = points.shape[0]
    top = torch.cat([points, hi.expand(batch, 1, 2)], dim=1)
    bottom = torch.cat([points, lo.expand(batch, 1, 2)], dim=1)
    size = softmax(top, tau, dim=1) - softmin(bottom, tau, dim=1)
    return size[:, 0] * size[:, 1]
