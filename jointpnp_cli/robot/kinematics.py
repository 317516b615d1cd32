"""Batched, differentiable forward kinematics, Jacobians and IK of the arm (torch, pytorch-kinematics).

The chain is built from the same URDF PyBullet loads (:class:`~jointpnp_cli.robot.spec.RobotSpec`), from its
base link (= world: the robot base is at the origin) to its grasp frame (the palm frame of DESIGN §3).
Every pose is a homogeneous transform ``[..., 4, 4]`` in the base/world frame, m and rad; joint vectors are
``[..., n]`` (n = the arm's dof, 7 for the iiwa) in the order of the spec's arm joints. Device and dtype follow
the ``ArmKinematics`` instance (default cpu, float64).

Note: pytorch-kinematics parses URDF origins in float32, so frame offsets carry ~1e-7 rounding
whatever the working dtype (far below the 1e-5 m agreement with PyBullet that the tests demand).
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass

import pytorch_kinematics as pk
import torch
from torch import Tensor

from jointpnp_cli.robot.spec import RobotSpec, load_robot


@dataclass(frozen=True)
class IKResult:
    """Best IK solution per target.

    ``q`` [B, 7] rad within the joint limits; ``pos_err`` [B] m (palm position error);
    ``rot_err`` [B] rad (geodesic palm orientation error); ``success`` [B] bool (both within tolerance).
    """

    q: Tensor
    pos_err: Tensor
    rot_err: Tensor
    success: Tensor


def rotation_log(rot: Tensor) -> Tensor:
    """Rotation vectors ``[..., 3]`` (axis · angle, angle in [0, π]) of rotation matrices ``[..., 3, 3]``.

    Robust near 0 (first-order series) and near π (axis from the symmetric part).
    """
    skew = 0.5 * torch.stack(
        [rot[..., 2, 1] - rot[..., 1, 2], rot[..., 0, 2] - rot[..., 2, 0], rot[..., 1, 0] - rot[..., 0, 1]],
        -1,
    )
    sin = skew.norm(dim=-1)
    cos = 0.5 * (rot.diagonal(dim1=-2, dim2=-1).sum(-1) - 1.0)
    angle = torch.atan2(sin, cos)
    small = torch.where(sin > 1e-12, angle / sin.clamp_min(1e-12), torch.ones_like(sin))
    near = skew * small.unsqueeze(-1)
    # For angles past π/2: (R + Rᵀ)/2 - cos·I = (1 - cos) a aᵀ; take its strongest column.
    eye = torch.eye(3, dtype=rot.dtype, device=rot.device)
    outer = (0.5 * (rot + rot.transpose(-1, -2)) - cos[..., None, None] * eye) / (1.0 - cos).clamp_min(1e-12)[
        ..., None, None
    ]
    col = outer.diagonal(dim1=-2, dim2=-1).argmax(-1)
    axis = torch.gather(outer, -1, col[..., None, None].expand(*col.shape, 3, 1)).squeeze(-1)
    axis = axis / axis.norm(dim=-1, keepdim=True).clamp_min(1e-12)
    sign = torch.where((axis * skew).sum(-1) < 0, -1.0, 1.0).to(rot.dtype)
    far = axis * (sign * angle).unsqueeze(-1)
    return torch.where((cos < 0).unsqueeze(-1), far, near)


def pose_error(target: Tensor, current: Tensor) -> Tensor:
    """Twist-like error ``[..., 6]`` taking ``current`` to ``target`` (both ``[..., 4, 4]``, world frame).

    First 3: position difference (m); last 3: rotation vector of ``R_target R_currentᵀ`` (rad),
    matching the rows of :meth:`ArmKinematics.jacobian` (linear first, world-frame angular).
    """
    dp = target[..., :3, 3] - current[..., :3, 3]
    dr = rotation_log(target[..., :3, :3] @ current[..., :3, :3].transpose(-1, -2))
    return torch.cat([dp, dr], -1)


class ArmKinematics:
    """FK, Jacobians and IK of a robot's arm chain from its base to its grasp (``palm``) frame.

    ``fk``/``fk_links``/``jacobian`` take joint angles ``q`` of shape ``[..., 7]`` (rad) and are
    differentiable through torch autograd (first order; pytorch-kinematics attaches an analytic
    backward). ``lower``/``upper`` [7] are the joint limits (rad).
    """

    def __init__(
        self,
        spec: RobotSpec | None = None,
        *,
        device: torch.device | str = "cpu",
        dtype: torch.dtype = torch.float64,
    ) -> None:
        self.spec = spec = spec or load_robot()
        urdf = _without_contact(spec.urdf.read_text())
        chain = pk.build_serial_chain_from_urdf(urdf, spec.grasp_link, spec.base_link)
        self.chain = chain.to(dtype=dtype, device=device)
        if tuple(self.chain.get_joint_parameter_names()) != spec.arm_joints:
            found = self.chain.get_joint_parameter_names()
            raise ValueError(f"{spec.urdf}: chain joints {found} != {spec.arm_joints}")
        self.n = spec.n_arm
        self.device, self.dtype = torch.device(device), dtype
        self.lower = torch.tensor(spec.lower, dtype=dtype, device=self.device)
        self.upper = torch.tensor(spec.upper, dtype=dtype, device=self.device)
        self.frame_names: tuple[str, ...] = tuple(self.chain.get_frame_names(exclude_fixed=False))
        self._frame_idx = {name: self.chain.frame_to_idx[name] for name in self.frame_names}
        p0, pk_, pkk, tail, self._axes = _palm_terms(self.chain, self._frame_idx[spec.grasp_link])
        self._palm_terms = p0, pk_, pkk, tail
        first = p0[0]  # the first joint turns the arm about the base's vertical when its axis is z through x = y = 0
        axis = first[:3, :3] @ self._axes[0]
        self.base_turns = bool(torch.allclose(axis.abs(), axis.new_tensor([0.0, 0.0, 1.0]), atol=1e-9)
                               and float(first[:2, 3].abs().max()) < 1e-9)  # fmt: skip

    def _all_frames(self, q: Tensor) -> Tensor:
        """World transforms of every chain frame, ``[n_frames, N, 4, 4]`` for ``q`` [N, 7]."""
        return self.chain.forward_kinematics_tensor(q)

    def frame(self, q: Tensor, name: str) -> Tensor:
        """World pose ``[..., 4, 4]`` of chain frame ``name`` (any of ``frame_names``)."""
        flat = q.reshape(-1, self.n)
        return self._all_frames(flat)[self._frame_idx[name]].reshape(*q.shape[:-1], 4, 4)

    def fk(self, q: Tensor) -> Tensor:
        """Palm pose ``[..., 4, 4]`` in the base/world frame for ``q`` [..., 7] rad.

        The palm alone, fused (the planner's hot path): per joint ``A_i = P_i·R_i(q_i)`` with the fixed offsets
        before it folded into ``P_i`` and ``R_i = I + sin q·K_i + (1 − cos q)·K_i²`` (Rodrigues, ``K_i`` the
        axis' cross-product matrix), all seven in one expression, then their product with the fixed tail
        (pairwise: 3 batched products); plain autograd (the pose of :meth:`frame`, which computes every frame).
        """
        a = self._joint_factors(q)  # (N, 7, 4, 4)
        rows = len(a)
        a = torch.cat([a, self._palm_terms[3].expand(rows, 1, 4, 4)], 1).view(-1, 4, 4)  # (N·8, 4, 4)
        while len(a) > rows:  # the product in 3 halvings: pairs (0·1, 2·3, …) of a row's factors
            lhs, rhs = a.view(-1, 2, 4, 4).unbind(1)
            a = torch.bmm(lhs, rhs)
        return a.reshape(*q.shape[:-1], 4, 4)

    def _joint_factors(self, q: Tensor) -> Tensor:
        """``A_i = P_i·R_i(q_i)`` ``[N, n, 4, 4]`` of ``q`` [..., n] flattened (see :meth:`fk`)."""
        p0, p1, p2, _ = self._palm_terms
        flat = q.reshape(-1, self.n).to(p0)
        s, c = flat.sin()[..., None, None], flat.cos()[..., None, None]
        return torch.addcmul(torch.addcmul(p0, s, p1), 1.0 - c, p2)

    def fk_flange(self, q: Tensor) -> Tensor:
        """Flange pose ``[..., 4, 4]`` in the base/world frame for ``q`` [..., 7] rad."""
        return self.frame(q, self.spec.flange_link)

    def fk_links(self, q: Tensor) -> dict[str, Tensor]:
        """World poses ``[..., 4, 4]`` of every chain frame by name.

        The frames: the arm's links, the flange and the hand's fixed frames up to the palm.
        """
        frames = self._all_frames(q.reshape(-1, self.n))
        batch = q.shape[:-1]
        return {name: frames[i].reshape(*batch, 4, 4) for name, i in self._frame_idx.items()}

    def fk_and_jacobian(self, q: Tensor) -> tuple[Tensor, Tensor]:
        """Palm pose ``[..., 4, 4]`` and geometric palm Jacobian ``[..., 6, 7]`` from one fused pass (no autograd
        needed): the running products ``T_i = A_1⋯A_i`` of :meth:`fk`'s factors give joint i's world axis
        ``R(T_i)·k_i`` and origin ``t(T_i)`` (``R_i`` turns about its own axis through the origin of ``P_i``), so
        column i is ``[k × (p_palm − o_i); k]``."""
        a = self._joint_factors(q)
        running = [a[:, 0]]
        for i in range(1, self.n):
            running.append(torch.bmm(running[-1], a[:, i]))
        frames = torch.stack(running, 1)  # (N, 7, 4, 4)
        pose = torch.matmul(running[-1], self._palm_terms[3])
        axes = torch.einsum("nikl,il->nik", frames[..., :3, :3], self._axes)  # (N, 7, 3)
        linear = torch.cross(axes, pose[:, None, :3, 3] - frames[..., :3, 3], dim=-1)
        jac = torch.cat([linear, axes], -1).transpose(1, 2)  # (N, 6, 7)
        return pose.reshape(*q.shape[:-1], 4, 4), jac.reshape(*q.shape[:-1], 6, self.n)

    def jacobian(self, q: Tensor) -> Tensor:
        """Geometric palm Jacobian ``[..., 6, 7]`` in the base/world frame at the palm origin.

        Rows 0-2: linear velocity of the palm origin (m/s per rad/s); rows 3-5: angular velocity.
        """
        return self.fk_and_jacobian(q)[1]

    def random_q(self, n: int, generator: torch.Generator | None = None, margin: float = 0.0) -> Tensor:
        """``n`` joint vectors ``[n, 7]`` uniform within the limits shrunk by ``margin`` rad on each side."""
        device = generator.device if generator is not None else torch.device("cpu")
        u = torch.rand(n, self.n, generator=generator, dtype=self.dtype, device=device).to(self.device)
        lo, hi = self.lower + margin, self.upper - margin
        return lo + u * (hi - lo)

    def turned_about_base(self, q: Tensor, from_xy: Tensor, to_xy: Tensor) -> Tensor:
        """``q`` [..., n] with the first joint turned by the azimuth change (about the base's vertical) from the points
        ``from_xy`` to ``to_xy`` [..., 2] (base frame, m): the same arm posture facing the other point. The turn is
        taken the other way round (±2π) where that stays within the joint's limits, else clipped to them. ``q``
        unchanged when the first joint's axis is not the base's vertical."""
        if not self.base_turns:
            return q
        turn = torch.atan2(to_xy[..., 1], to_xy[..., 0]) - torch.atan2(from_xy[..., 1], from_xy[..., 0])
        q0 = q[..., 0] + torch.remainder(turn + math.pi, 2 * math.pi) - math.pi
        lo, hi = self.lower[0], self.upper[0]
        other = q0 - 2 * math.pi * torch.sign(q0)
        q0 = torch.where((q0 >= lo) & (q0 <= hi), q0, torch.where((other >= lo) & (other <= hi), other, q0))
        return torch.cat([q0.clamp(lo, hi).unsqueeze(-1), q[..., 1:]], -1)

    def clamp(self, q: Tensor) -> Tensor:
        """``q`` [..., 7] projected onto the joint limits."""
        return torch.maximum(torch.minimum(q, self.upper), self.lower)

    def ik(
        self,
        target: Tensor,
        *,
        n_seeds: int = 8,
        generator: torch.Generator | None = None,
        q_seed: Tensor | None = None,
        max_iters: int = 100,
        pos_tol: float = 1e-3,
        rot_tol: float = math.radians(1.0),
        damping: float = 0.03,
        max_step: float = 0.4,
    ) -> IKResult:
        """Palm IK for ``target`` [B, 4, 4] (world frame): batched damped least squares.

        ``n_seeds`` starts per target, uniform within the limits (``generator``; a fixed seed 0 when
        None, so results are deterministic). ``q_seed`` [B, 7], if given (e.g. the previous solution),
        replaces the first start, and among the successful seeds the one nearest to it is kept;
        otherwise the seed with the smallest error is kept. Every step is limited to ``max_step`` rad
        (largest joint change) and projected onto the joint limits; halfway through, the unconverged
        seeds of unsolved targets restart from fresh random configurations. Success: palm position
        error ≤ ``pos_tol`` m and orientation error ≤ ``rot_tol`` rad (seeds are refined to a tenth of
        both before the iterations stop).
        """
        opts = _IKOptions(max_iters, (pos_tol, rot_tol), damping, max_step, n_seeds)
        target = target.to(device=self.device, dtype=self.dtype)
        n_targets = target.shape[0]
        seeds = self._ik_seeds(n_targets, 2 * n_seeds, generator, q_seed)
        first, fresh = seeds[:, :n_seeds].reshape(-1, self.n), seeds[:, n_seeds:].reshape(-1, self.n)
        q, err = self._dls(first, fresh, target.repeat_interleave(n_seeds, dim=0), opts)
        return self._pick_best(q.reshape(n_targets, n_seeds, self.n), err, q_seed, opts.tol)

    def _ik_seeds(
        self, n_targets: int, n_seeds: int, generator: torch.Generator | None, q_seed: Tensor | None
    ) -> Tensor:
        """Starting configurations ``[B, S, 7]``: random within limits, the first one ``q_seed`` if given."""
        if generator is None:
            generator = torch.Generator().manual_seed(0)
        seeds = self.random_q(n_targets * n_seeds, generator, margin=0.05).reshape(n_targets, n_seeds, self.n)
        if q_seed is not None:
            seeds[:, 0] = self.clamp(q_seed.to(device=self.device, dtype=self.dtype).reshape(n_targets, self.n))
        return seeds

    def _errors(self, q: Tensor, goal: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """Pose error [N, 6], its norms [N, 2] (m, rad) and the palm Jacobian [N, 6, 7] at ``q`` [N, 7]."""
        pose, jac = self.fk_and_jacobian(q)
        e = pose_error(goal, pose)
        return e, torch.stack([e[:, :3].norm(dim=-1), e[:, 3:].norm(dim=-1)], -1), jac

    def _dls(self, q: Tensor, fresh: Tensor, goal: Tensor, opts: _IKOptions) -> tuple[Tensor, Tensor]:
        """Damped least-squares iterations on ``q`` [N, 7] toward ``goal`` [N, 4, 4].

        Returns the final ``q`` and its error norms ``[N, 2]`` (m, rad). A target (a group of
        ``opts.n_seeds`` rows) leaves the batch once one of its seeds is refined to a tenth of the
        tolerance; refined rows stop moving. ``fresh`` [N, 7] replaces the unconverged rows of the
        targets still unsolved at ``opts.max_iters // 2``.
        """
        q, err = q.clone(), torch.full((q.shape[0], 2), math.inf, dtype=self.dtype, device=self.device)
        fine = (0.1 * opts.tol[0], 0.1 * opts.tol[1])
        active = torch.arange(q.shape[0], device=self.device)
        with torch.no_grad():
            for it in range(opts.max_iters + 1):
                qa, goal_a = q[active], goal[active]
                e, err_a, jac = self._errors(qa, goal_a)
                if it == opts.max_iters // 2 and it > 0:
                    swap = ~_within(err_a, opts.tol) & ~_solved(err_a, fine, opts.n_seeds)
                    qa = torch.where(swap.unsqueeze(-1), fresh[active], qa)
                    e, err_a, jac = self._errors(qa, goal_a)
                err[active] = err_a
                keep = ~_solved(err_a, fine, opts.n_seeds)
                if it == opts.max_iters or not bool(keep.any()):
                    break
                moving = keep & ~_within(err_a, fine)
                q[active] = self.clamp(qa + self._dls_step(e, jac, opts) * moving.unsqueeze(-1))
                active = active[keep]
        return q, err

    def _dls_step(self, e: Tensor, jac: Tensor, opts: _IKOptions) -> Tensor:
        """Joint step ``[N, 7]`` = Jᵀ (J Jᵀ + λ² I)⁻¹ e, scaled so no joint moves more than ``max_step``."""
        eye = torch.eye(6, dtype=self.dtype, device=self.device) * opts.damping**2
        jjt = jac @ jac.transpose(-1, -2) + eye
        dq = (jac.transpose(-1, -2) @ torch.linalg.solve(jjt, e.unsqueeze(-1))).squeeze(-1)
        return dq * (opts.max_step / dq.abs().amax(-1).clamp_min(1e-12)).clamp(max=1.0).unsqueeze(-1)

    def _pick_best(self, q: Tensor, err: Tensor, q_seed: Tensor | None, tol: tuple[float, float]) -> IKResult:
        """Keep one seed per target from ``q`` [B, S, 7] and error norms [B*S, 2] (see :meth:`ik`)."""
        n_targets, n_seeds, _ = q.shape
        err = err.reshape(n_targets, n_seeds, 2)
        ok = _within(err, tol)
        score = err[..., 0] / tol[0] + err[..., 1] / tol[1]
        if q_seed is not None:
            dist = (q - q_seed.to(q).reshape(n_targets, 1, self.n)).norm(dim=-1)
            score = torch.where(ok, dist, score)
        best = torch.where(ok, score, score + 1e9).argmin(-1)
        rows = torch.arange(n_targets, device=q.device)
        return IKResult(q=q[rows, best], pos_err=err[rows, best, 0], rot_err=err[rows, best, 1], success=ok[rows, best])


@dataclass(frozen=True)
class _IKOptions:
    max_iters: int
    tol: tuple[float, float]  # (m, rad)
    damping: float
    max_step: float
    n_seeds: int


def _within(err: Tensor, tol: tuple[float, float]) -> Tensor:
    """Bool ``[...]``: error norms ``[..., 2]`` (m, rad) within ``tol``."""
    return (err[..., 0] <= tol[0]) & (err[..., 1] <= tol[1])


def _solved(err: Tensor, tol: tuple[float, float], n_seeds: int) -> Tensor:
    """Bool ``[N]``, error norms ``[N, 2]`` in groups of ``n_seeds``: some row of the group is in ``tol``."""
    return _within(err, tol).reshape(-1, n_seeds).any(-1).repeat_interleave(n_seeds)


def _palm_terms(chain: pk.SerialChain, palm: int) -> tuple[Tensor, Tensor, Tensor, Tensor, Tensor]:
    """``(P, P·K, P·K², tail, axes)``: per revolute joint ``[7, 4, 4]`` the fixed offsets since the previous joint
    (times its axis' cross-product matrix ``K``, once and twice), the fixed offsets after the last joint, and the
    joints' axes ``[7, 3]`` in their own frames.
    The chain is serial (frame f's parent is f − 1) up to the palm frame."""
    offsets, types, axes = chain._static_offsets, chain.joint_type_indices, chain.axes
    if not all(int(p) == f - 1 for f, p in enumerate(chain._direct_parent_idx[: palm + 1].tolist())):
        raise ValueError("the arm chain is not serial up to the palm")
    pending, p0, pk_, pkk, ax = torch.eye(4, dtype=offsets.dtype, device=offsets.device), [], [], [], []
    for f in range(palm + 1):
        pending = pending @ offsets[f]
        if int(types[f]) == 1:  # revolute
            x, y, z = axes[int(chain._joint_indices_clamped[f])].tolist()
            k = offsets.new_zeros(4, 4)
            k[:3, :3] = offsets.new_tensor([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
            p0.append(pending)
            pk_.append(pending @ k)
            pkk.append(pending @ k @ k)
            ax.append(offsets.new_tensor([x, y, z]))
            pending = torch.eye(4, dtype=offsets.dtype, device=offsets.device)
        elif int(types[f]) != 0:
            raise ValueError(f"frame {f}: only revolute and fixed joints are supported")
    return torch.stack(p0), torch.stack(pk_), torch.stack(pkk), pending, torch.stack(ax)


def _without_contact(urdf: str) -> str:
    """The URDF without PyBullet's ``<contact>`` extension (kinematics does not need it, and the parser of
    pytorch-kinematics prints a warning per element)."""
    return re.sub(r"<contact>.*?</contact>", "", urdf, flags=re.DOTALL)


@functools.lru_cache(maxsize=4)
def arm_kinematics(spec: RobotSpec | None = None, device: str = "cpu") -> ArmKinematics:
    """The process's one float64 :class:`ArmKinematics` per robot and device (building one parses the URDF);
    ``spec`` None: the default robot."""
    return ArmKinematics(spec or load_robot(), device=device)
