"""A synthetic planning scene for the problem and init tests: analytic fields (spheres), two tables, a box object,
a small random grasp model. Everything is smooth, so autograd and finite differences can be compared exactly."""

from __future__ import annotations

import math

import numpy as np
import torch

from jointpnp_cli.config import GraspModelConfig
from jointpnp_cli.config.schema.planning import PlanningConfig
from jointpnp_cli.grasp.model import GraspModel
from jointpnp_cli.mapping.scene_sdf import TablePlane
from jointpnp_cli.planning.costs import PlacementTask
from jointpnp_cli.planning.grasp_scorer import GraspScorer
from jointpnp_cli.planning.problem import PlanScene
from jointpnp_cli.planning.smooth import softmin
from jointpnp_cli.robot.hand_geometry import HandGeometry, make_hand_geometry
from jointpnp_cli.robot.kinematics import ArmKinematics

F64 = torch.float64
DIMS = (0.06, 0.09, 0.2)
PICK_TABLE = TablePlane((0.55, -0.45), (0.6, 0.5), 0.0)
PLACE_TABLE = TablePlane((0.7, 0.45), (0.8, 0.6), 0.0)
OBSTACLES = ((0.75, 0.45, 0.08, 0.06), (0.5, 0.6, 0.1, 0.07))  # place-table spheres: x, y, z, radius


class SphereField:
    """Union of spheres: the signed distance (min, or soft-min at a temperature) of points ``(..., 3)``."""

    def __init__(self, spheres: tuple[tuple[float, float, float, float], ...]) -> None:
        s = torch.tensor(spheres, dtype=F64)
        self.centres, self.radii = s[:, :3], s[:, 3]

    def query(self, points: torch.Tensor, temperature: float | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        d = (points[..., None, :] - self.centres.to(points)).norm(dim=-1) - self.radii.to(points)
        value = d.amin(-1) if temperature is None else softmin(d, temperature, dim=-1)
        return value, torch.zeros_like(points)


def object_pose(yaw: float = 0.3) -> torch.Tensor:
    c, s = math.cos(yaw), math.sin(yaw)
    return torch.tensor([[c, -s, 0, 0.6], [s, c, 0, -0.4], [0, 0, 1, DIMS[2] / 2], [0, 0, 0, 1]], dtype=F64)


def box_surface(dims: tuple[float, float, float], n: int, seed: int = 0) -> torch.Tensor:
    """``n`` points on the surface of a box centred at the origin."""
    rng = np.random.default_rng(seed)
    pts = (rng.random((n, 3)) - 0.5) * np.asarray(dims)
    axis = rng.integers(0, 3, n)
    pts[np.arange(n), axis] = np.sign(rng.random(n) - 0.5) * np.asarray(dims)[axis] / 2
    return torch.tensor(pts, dtype=F64)


def make_scene(obstacles: tuple[tuple[float, float, float, float], ...] = OBSTACLES, clutter: bool = True) -> PlanScene:
    pose = object_pose()
    cx, cy, cz = (float(v) for v in pose[:3, 3])
    spheres = obstacles + (((0.62, -0.56, 0.06, 0.05),) if clutter else ())
    return PlanScene(
        object_pose=pose,
        object_dims=DIMS,
        object_points=box_surface(DIMS, 40),
        rest_height=DIMS[2] / 2,
        pick_field=SphereField(((cx, cy, cz, 0.045),)),
        env_field=SphereField(spheres),
        tables=(PICK_TABLE, PLACE_TABLE),
        region=(0.3, 1.1, 0.15, 0.75),
        place_top=0.0,
        clutter_at_pick=clutter,
        task=PlacementTask("target", object_dims=DIMS, target_xy=(1.1, 0.75), target_yaw=0.2),
    )


def make_scorer(seed: int = 0) -> GraspScorer:
    torch.manual_seed(seed)
    cfg = GraspModelConfig(channels=[2, 4], feature_dim=8, object_hidden=16, grasp_hidden=16, head_hidden=16,
                           prior_hidden=16, dropout=0.0)  # fmt: skip
    model = GraspModel(cfg)
    model.norm.mean.copy_(torch.tensor([0.0, 0.0, 0.1, 0.0, 0.8, 0.0, 0.7]))
    model.norm.std.copy_(torch.tensor([0.05, 0.05, 0.05, 1.5, 0.6, 1.5, 0.5]))
    voxels = np.zeros((32, 32, 32), dtype=np.uint8)
    voxels[10:22, 8:24, 3:29] = 1
    return GraspScorer.prepare(model, voxels, DIMS, w_prior=0.5, device=torch.device("cpu"))


def make_hand() -> HandGeometry:
    return make_hand_geometry(0.04, 0.05, 0.03, dtype=F64)


def side_grasp_q(kin: ArmKinematics, gap: float = 0.05) -> torch.Tensor:
    """An IK solution ``(7,)`` of a side grasp of the object, approaching from the robot, palm ``gap`` off it."""
    pose = object_pose()
    centre = pose[:3, 3]
    approach = torch.cat([centre[:2], centre.new_zeros(1)]) / centre[:2].norm()
    z_axis = torch.tensor([0.0, 0.0, 1.0], dtype=F64)
    palm = torch.eye(4, dtype=F64)
    palm[:3, :3] = torch.stack([approach, torch.linalg.cross(z_axis, approach), z_axis], dim=1)
    palm[:3, 3] = centre - approach * (DIMS[0] / 2 + gap)
    ik = kin.ik(palm[None], n_seeds=8)
    assert bool(ik.success[0])
    return ik.q[0]


def planning_config(**kw: float) -> PlanningConfig:
    return PlanningConfig(**kw)  # type: ignore[arg-type]
