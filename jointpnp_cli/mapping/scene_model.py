"""The planner's model of a changing scene (paper §IV-C, contribution 4): one SDF grid per sensed object, built
once and *moved*, never rebuilt, as objects are picked and placed.

:class:`SceneModel` holds a :class:`~jointpnp_cli.mapping.scene_sdf.SceneSDF` member per object (the grid in the
object's own frame, from the first sensing), each object's box dims and its first cloud (in that frame). It is built
from an observation and the known tables only — no scene file, no true pose. After a step places an object,
:meth:`SceneModel.track` registers the object's kept cloud to a fresh sensing of it (ICP from the planned motion,
:mod:`jointpnp_cli.mapping.tracking`) and carries its grid by the registered motion (4×4, world): the grid's field
is shared, only its pose changes (cost ≈ a matrix product). :func:`agreement` measures how far the moved model is
from a full rebuild out of the fresh sensing, at what that sensing sees of the moved object.

:meth:`SceneModel.surroundings` gives the planner of one step what it needs around the pick object
(:class:`Surroundings`): the SDF of every other object, whether any stands on the pick table, and for a stack
the :class:`Support` the object will rest on (the last block placed, or the place table at the stack's spot).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from jointpnp_cli.config import SDFConfig
from jointpnp_cli.config.device import torch_device
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.mapping.scene_sdf import SceneSDF, TablePlane, observed_scene_sdf
from jointpnp_cli.mapping.sdf_grid import build_object_sdf
from jointpnp_cli.mapping.tracking import Registration, register
from jointpnp_cli.perception.cloud import PointCloud
from jointpnp_cli.perception.object_frame import object_frame
from jointpnp_cli.perception.sense import Observation


@dataclass(frozen=True)
class Support:
    """What a stack placement rests on: its top face's centre ``xy`` and height ``top`` (world, m), and — when it
    is an object, not the table — ``plane``, its top as a table plane (the axis-aligned box around its footprint,
    solid below ``top``) for the hand's clearance, and its ``name``."""

    xy: tuple[float, float]
    top: float
    plane: TablePlane | None = None
    name: str = ""


@dataclass(frozen=True, eq=False)
class Surroundings:
    """The scene around one step's pick object: ``env`` the SDF of the other objects (None: none),
    ``clutter_at_pick`` whether any of them stands on the pick table, ``support`` (stack tasks) and ``stack`` the
    objects already stacked (bottom first), which the placement may touch."""

    env: SceneSDF | None
    clutter_at_pick: bool
    support: Support | None = None
    stack: tuple[str, ...] = ()


class SceneModel:
    """Posed SDF grids of every sensed object, by name, with their box dims and first clouds; see the module
    docstring. ``tables``: the known tables as planes; ``stack``: the foot of the stack (stack tasks; None: none)."""

    def __init__(
        self, field: SceneSDF, dims: dict[str, np.ndarray], clouds: dict[str, np.ndarray], sdf_cfg: SDFConfig,
        tables: tuple[TablePlane, ...], stack: Support | None = None,
    ) -> None:  # fmt: skip
        self.field, self.dims, self.clouds, self.sdf_cfg = field, dims, clouds, sdf_cfg
        self.tables, self.stack = tables, stack
        self.placed: list[str] = []

    @classmethod
    def from_observation(
        cls, obs: Observation, cfg: Config, tables: Iterable[Any], stack: Support | None = None,
        exclude: Iterable[str] = (),
    ) -> SceneModel:  # fmt: skip
        """One grid per non-empty sensed cloud (but those of ``exclude``), in the cloud's object frame, extruded to
        the highest of ``tables`` (anything with ``center``, ``size``, ``top_z``) under the frame's origin. For a
        stack (``stack`` given) the grids are not clipped at the table: a block may later lie on what was its
        bottom face."""
        planes = tuple(TablePlane.from_spec(t) for t in tables)
        sdf_cfg = dataclasses.replace(cfg.sdf, clip_at_table=cfg.sdf.clip_at_table and stack is None)
        field, dims, clouds, skip = SceneSDF((), cfg.sdf.truncation), {}, {}, set(exclude)
        for name, cloud in obs.objects.items():
            if len(cloud) == 0 or name in skip:
                continue
            sensed = object_frame(cloud, cfg.perception.frame_yaw)
            frame = sensed.matrix()
            grid = build_object_sdf(cloud.points, frame, sdf_cfg, table_z=_table_under(planes, frame))
            field.add(grid.to(torch_device(cfg)), name=name)
            dims[name] = np.asarray(sensed.dims, dtype=np.float64)
            clouds[name] = (cloud.points - frame[:3, 3]) @ frame[:3, :3]
        return cls(field, dims, clouds, sdf_cfg, planes, stack)

    def pose(self, name: str) -> np.ndarray:
        """World ← object (4, 4) of ``name``'s grid now."""
        return self.field.grids[name].pose.detach().cpu().numpy().astype(np.float64)

    def cloud(self, name: str) -> PointCloud:
        """``name``'s first cloud carried to its grid's pose now (world, m)."""
        pose = self.pose(name)
        return PointCloud(self.clouds[name] @ pose[:3, :3].T + pose[:3, 3], name)

    def move(self, name: str, motion: np.ndarray) -> float:
        """Carry ``name``'s grid by the world-frame ``motion`` (4, 4): pose ← motion·pose. Returns seconds taken."""
        start = time.perf_counter()
        grid = self.field.remove(name)
        self.field.add(grid, np.asarray(motion) @ grid.pose.detach().cpu().numpy(), name=name)
        return time.perf_counter() - start

    def track(self, name: str, guess: np.ndarray, fresh: PointCloud) -> Registration:
        """Register ``name``'s cloud, carried by the ``guess`` motion (4, 4, world; e.g. the planned one), to its
        ``fresh`` sensed cloud and move its grid by the registered motion (:func:`register`)."""
        motion, reg = register(self.cloud(name), guess, fresh)
        update_s = self.move(name, motion)
        return dataclasses.replace(reg, time_s=reg.time_s + update_s)

    def top(self, name: str) -> float:
        """Height (m) of the top of ``name``'s box at its pose now."""
        pose = self.pose(name)
        return float(pose[2, 3] + 0.5 * np.abs(pose[2, :3]) @ self.dims[name])

    def footprint(self, name: str) -> TablePlane:
        """``name``'s top as a table plane: the axis-aligned rectangle around its box's footprint at its top."""
        pose = self.pose(name)
        half = 0.5 * np.abs(pose[:2, :3]) @ self.dims[name]
        return TablePlane((float(pose[0, 3]), float(pose[1, 3])), (2 * float(half[0]), 2 * float(half[1])),
                          self.top(name))  # fmt: skip

    def surroundings(self, pick: str, pick_table: TablePlane) -> Surroundings:
        """What the planner of the step that picks ``pick`` from ``pick_table`` (the table under its sensed cloud)
        needs (:class:`Surroundings`)."""
        stacking = self.stack is not None
        stack = tuple(self.placed) if stacking else ()
        env = self.without({pick, *stack})
        clutter = any(pick_table.covers(*self.pose(n)[:2, 3]) for n in env.grids)
        return Surroundings(env if len(env) else None, clutter, self._support() if stacking else None, stack)

    def without(self, names: Iterable[str]) -> SceneSDF:
        """A field of every member but ``names`` (the grids are shared, not copied)."""
        skip, out = set(names), SceneSDF((), self.field.truncation)
        for name, grid in self.field.grids.items():
            if name not in skip:
                out.add(grid, name=name)
        return out

    def _support(self) -> Support:
        """The last stacked block, or the foot of the stack when none is stacked yet."""
        assert self.stack is not None
        if not self.placed:
            return self.stack
        name = self.placed[-1]
        pose = self.pose(name)
        return Support((float(pose[0, 3]), float(pose[1, 3])), self.top(name), self.footprint(name), name)


def _table_under(tables: Iterable[TablePlane], frame: np.ndarray) -> float | None:
    """Top z of the highest table under the frame's origin (None: none)."""
    x, y = float(frame[0, 3]), float(frame[1, 3])
    under = [t.top_z for t in tables if t.covers(x, y)]
    return max(under) if under else None


# ----------------------------------------------------------------------------- checking the model


@dataclass(frozen=True)
class Agreement:
    """How the moved model compares with a rebuild from a fresh sensing, at what that sensing sees of the placed
    object ``name``: its ``n`` fresh cloud points. ``median_m``, ``p95_m``, ``max_m``: |model − rebuild| there;
    ``model_median_m``/``rebuild_median_m``: each field's own |value| there (0 for a perfect surface; the
    rebuild's is its discretisation error); the ``voxel`` (m); the seconds of the model's update (``update_s``)
    and of the rebuild (``rebuild_s``, all objects, sensing excluded); ``registration``: how the model was moved
    (the tracking's :class:`~jointpnp_cli.mapping.tracking.Registration`, None: moved by a given motion)."""

    name: str
    n: int
    median_m: float
    p95_m: float
    max_m: float
    model_median_m: float
    rebuild_median_m: float
    voxel: float
    update_s: float
    rebuild_s: float
    registration: Registration | None = None

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def agreement(
    model: SceneModel, obs: Observation, name: str, cfg: Config, update_s: float = float("nan"),
    registration: Registration | None = None,
) -> Agreement:  # fmt: skip
    """Compare ``model`` with :func:`~jointpnp_cli.mapping.scene_sdf.observed_scene_sdf` of the fresh ``obs``
    (built with the model's SDF settings, timed) at the fresh cloud points of ``name``."""
    start = time.perf_counter()
    fresh = observed_scene_sdf(obs, (), dataclasses.replace(cfg, sdf=model.sdf_cfg))
    rebuild_s = time.perf_counter() - start
    a, b = field_values((model.field, fresh), obs.objects[name].points, cfg)
    diff = np.abs(a - b) if len(a) else np.array([np.nan])
    return Agreement(name, len(a), float(np.median(diff)), float(np.percentile(diff, 95)), float(diff.max()),
                     float(np.median(np.abs(a))) if len(a) else np.nan, float(np.median(np.abs(b))) if len(b) else
                     np.nan, float(cfg.sdf.resolution), float(update_s), rebuild_s, registration)  # fmt: skip


def field_values(fields: Sequence[SceneSDF], points: np.ndarray, cfg: Config) -> list[np.ndarray]:
    """Each field's signed distance (m, float64) at world ``points (N, 3)``."""
    pts = torch.as_tensor(np.asarray(points), dtype=torch.float32, device=torch_device(cfg))
    with torch.no_grad():
        return [f.query(pts)[0].cpu().numpy().astype(np.float64) for f in fields]


def box_points(pose: np.ndarray, dims: np.ndarray, pad: float, step: float) -> np.ndarray:
    """World points (N, 3) of a regular grid (spacing ``step``) over the box ``dims`` at ``pose`` grown by ``pad``."""
    axes: Sequence[np.ndarray] = [np.arange(-d / 2 - pad, d / 2 + pad + 1e-9, step) for d in dims]
    local = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    return local @ pose[:3, :3].T + pose[:3, 3]
