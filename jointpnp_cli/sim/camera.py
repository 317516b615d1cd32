"""Simulated depth cameras: pinhole model, PyBullet rendering, depth → world points.

Conventions (world frame of DESIGN §3, z up, metres):

- A :class:`Camera` looks from ``eye`` at ``target``; ``fov_deg`` is the *vertical* field of view and pixels
  are square. The camera frame is OpenGL's: x right, y up, looking along −z.
- Pixel ``(u, v)`` is column ``u`` and row ``v`` (row 0 at the top of the image). :meth:`Camera.project`
  returns continuous image coordinates in which pixel ``(u, v)`` is the square ``[u, u+1) × [v, v+1)``.
- Where a renderer samples a pixel differs (measured against analytic planes to < 0.01 mm): PyBullet's
  TinyRenderer samples pixel ``(u, v)`` at the corner ``(u, v + 1)``; the EGL (OpenGL) plugin at the centre
  ``(u + 0.5, v + 0.5)``. A :class:`DepthFrame` records its ``sample_offset`` and back-projects with it; using
  pixel centres for TinyRenderer frames would bias points by ≈ 0.13 % of their range (1.6 mm at 1.2 m).
- The EGL plugin renders only bodies created *after* it was loaded, and once loaded it serves every
  ``getCameraImage`` call of that client whatever the renderer flag. Call :func:`load_egl` right after
  connecting; :func:`capture` refuses to load it into a client that already has bodies (tiny + warning).
- ``DepthFrame.depth_m`` is metric *z-depth* along the optical axis (not the range along the ray); pixels
  whose ray hit nothing are ``inf``.
- Segmentation holds PyBullet body ids (the link bits PyBullet may pack above bit 24 are masked off), ``-1``
  for background.
"""

from __future__ import annotations

import functools
import importlib.util
import math
import warnings
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from jointpnp_cli.config import CameraConfig
from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.scene.bullet import pybullet

if TYPE_CHECKING:
    from jointpnp_cli.scene.spec import CameraSpec, SceneSpec, TableSpec

BODY_MASK = (1 << 24) - 1  # segmentation value & BODY_MASK = body id
FAR_EPS = 1e-6  # depth-buffer values ≥ 1 − FAR_EPS are the far plane (no hit)
_EGL_ATTR = "_jointpnp_egl_plugin"  # set on a client once the EGL plugin is loaded (-1: failed)
TINY_OFFSET = (0.0, 1.0)  # where TinyRenderer samples pixel (u, v), relative to its top-left corner
EGL_OFFSET = (0.5, 0.5)  # where the EGL plugin samples it


@dataclass(frozen=True)
class Camera:
    """A pinhole camera in the world frame (m); ``fov_deg`` vertical; image ``width`` × ``height`` px."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov_deg: float = 55.0
    width: int = 320
    height: int = 240
    near: float = 0.05
    far: float = 4.0

    def view_matrix(self) -> np.ndarray:
        """(4, 4) world → camera transform (OpenGL camera frame: x right, y up, looking along −z)."""
        eye, target, up = (np.asarray(v, dtype=float) for v in (self.eye, self.target, self.up))
        fwd = target - eye
        fwd /= np.linalg.norm(fwd)
        right = np.cross(fwd, up)
        if np.linalg.norm(right) < 1e-9:
            raise ValueError(f"camera up {self.up} is parallel to the viewing direction")
        right /= np.linalg.norm(right)
        true_up = np.cross(right, fwd)
        view = np.eye(4)
        view[:3, :3] = np.stack([right, true_up, -fwd])
        view[:3, 3] = -view[:3, :3] @ eye
        return view

    def projection_matrix(self) -> np.ndarray:
        """(4, 4) OpenGL perspective projection (camera frame → clip coordinates), as gluPerspective."""
        f = 1.0 / math.tan(math.radians(self.fov_deg) / 2.0)
        n, fa = self.near, self.far
        proj = np.zeros((4, 4))
        proj[0, 0] = f * self.height / self.width
        proj[1, 1] = f
        proj[2, 2] = (fa + n) / (n - fa)
        proj[2, 3] = 2.0 * fa * n / (n - fa)
        proj[3, 2] = -1.0
        return proj

    def intrinsics(self) -> np.ndarray:
        """(3, 3) pinhole matrix K (px) from the optical frame (x right, y down, z forward) to continuous
        image coordinates (pixel (u, v) is the square [u, u+1) × [v, v+1); principal point (W/2, H/2))."""
        fy = self.height / 2.0 / math.tan(math.radians(self.fov_deg) / 2.0)
        return np.array([[fy, 0.0, self.width / 2.0], [0.0, fy, self.height / 2.0], [0.0, 0.0, 1.0]])

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (N, 3) → continuous pixel coordinates (N, 2) as (u, v), and z-depth (N,) in m.

        Points behind the camera get a depth ≤ 0; their pixel coordinates are meaningless.
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        view = self.view_matrix()
        cam = pts @ view[:3, :3].T + view[:3, 3]
        depth = -cam[:, 2]
        k = self.intrinsics()
        with np.errstate(divide="ignore", invalid="ignore"):
            u = k[0, 2] + k[0, 0] * cam[:, 0] / depth
            v = k[1, 2] - k[1, 1] * cam[:, 1] / depth
        return np.stack([u, v], axis=1), depth

    @staticmethod
    def from_spec(spec: CameraSpec, cam_cfg: CameraConfig) -> Camera:
        """A camera from a scene file entry; near/far come from the config."""
        return Camera(
            eye=_vec3(spec.eye),
            target=_vec3(spec.target),
            up=_vec3(spec.up),
            fov_deg=spec.fov,
            width=spec.width,
            height=spec.height,
            near=cam_cfg.near,
            far=cam_cfg.far,
        )


def _vec3(v: Any) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


# ----------------------------------------------------------------------------- camera placement


def default_cameras(scene: SceneSpec, cam_cfg: CameraConfig) -> list[Camera]:
    """``cam_cfg.per_table`` cameras per table, ``distance`` m from its centre, ``height_above`` its top.

    They look at the table centre (on its top surface) from azimuths spread over ``arc_deg`` and centred on
    the direction from the robot base (world origin) to the table, i.e. from the table's far side, so that
    the robot is never between a camera and its table.
    """
    return [cam for table in scene.tables for cam in table_cameras(table, cam_cfg)]


def table_cameras(table: TableSpec, cam_cfg: CameraConfig) -> list[Camera]:
    """The default cameras of one table (see :func:`default_cameras`)."""
    cx, cy = table.center
    away = math.atan2(cy, cx) if math.hypot(cx, cy) > 1e-6 else 0.0
    n = cam_cfg.per_table
    arc = cam_cfg.arc_deg
    offsets = np.linspace(-arc / 2, arc / 2, n) if n > 1 else np.zeros(1)
    cams = []
    for off in np.radians(offsets):
        az = away + off
        eye = (cx + cam_cfg.distance * math.cos(az), cy + cam_cfg.distance * math.sin(az))
        cams.append(
            Camera(
                eye=(eye[0], eye[1], table.top_z + cam_cfg.height_above),
                target=(cx, cy, table.top_z),
                fov_deg=cam_cfg.fov_deg,
                width=cam_cfg.width,
                height=cam_cfg.height,
                near=cam_cfg.near,
                far=cam_cfg.far,
            )
        )
    return cams


def scene_cameras(scene: SceneSpec, cfg: Config | CameraConfig) -> list[Camera]:
    """The scene's explicit cameras, or :func:`default_cameras` for ``cameras: default``."""
    cam_cfg = cfg.sim.camera if isinstance(cfg, Config) else cfg
    if scene.cameras is None:
        return default_cameras(scene, cam_cfg)
    return [Camera.from_spec(spec, cam_cfg) for spec in scene.cameras]


# ----------------------------------------------------------------------------- rendering


@dataclass(frozen=True)
class DepthFrame:
    """One rendered view: ``rgb`` (H, W, 3) uint8, ``depth_m`` (H, W) float32 metric z-depth (inf: no hit),
    ``seg`` (H, W) int32 body ids (−1: background), the ``camera`` that took it, and the renderer's
    ``sample_offset`` (where in pixel (u, v) the renderer sampled, (du, dv) from its top-left corner)."""

    rgb: np.ndarray
    depth_m: np.ndarray
    seg: np.ndarray
    camera: Camera
    sample_offset: tuple[float, float] = TINY_OFFSET

    def pixel_coords(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (N, 3) → image coordinates (N, 2) float (u, v) in which pixel (u, v)'s sample lies at
        the integers (``round`` gives the nearest pixel; matplotlib ``imshow`` draws pixel centres there),
        and z-depth (N,) in m."""
        uv, depth = self.camera.project(points)
        return uv - np.asarray(self.sample_offset), depth


def capture(
    client: Any,
    cam: Camera,
    renderer: str = "tiny",
    rng: np.random.Generator | None = None,
    noise_std: float = 0.0,
) -> DepthFrame:
    """Render ``cam`` in PyBullet ``client`` (a BulletClient); Gaussian depth noise (m) if ``noise_std`` > 0.

    ``renderer``: ``"tiny"`` (TinyRenderer, CPU) or ``"opengl"`` (EGL plugin, headless; falls back to tiny
    with a warning when the plugin does not load, see :func:`load_egl`). Noise needs ``rng``; it is added to
    the metric depth of hit pixels only.
    """
    flag = _renderer_flag(client, renderer)
    offset = EGL_OFFSET if egl_loaded(client) else TINY_OFFSET
    _, _, rgba, depth_buf, seg = client.getCameraImage(
        cam.width,
        cam.height,
        viewMatrix=cam.view_matrix().flatten(order="F").tolist(),
        projectionMatrix=cam.projection_matrix().flatten(order="F").tolist(),
        renderer=flag,
    )
    rgba = np.asarray(rgba, dtype=np.uint8).reshape(cam.height, cam.width, 4)
    depth_buf = np.asarray(depth_buf, dtype=np.float64).reshape(cam.height, cam.width)
    seg = np.asarray(seg, dtype=np.int64).reshape(cam.height, cam.width)
    depth = metric_depth(depth_buf, cam.near, cam.far)
    if noise_std > 0:
        if rng is None:
            raise ValueError("depth noise needs an explicit numpy Generator (rng)")
        hit = np.isfinite(depth)
        depth[hit] += rng.normal(0.0, noise_std, size=int(hit.sum()))
    seg_ids = np.where(seg < 0, -1, seg & BODY_MASK).astype(np.int32)
    rgb = np.ascontiguousarray(rgba[..., :3])
    depth32 = depth.astype(np.float32)
    return DepthFrame(rgb=rgb, depth_m=depth32, seg=seg_ids, camera=cam, sample_offset=offset)


def metric_depth(depth_buf: np.ndarray, near: float, far: float) -> np.ndarray:
    """OpenGL depth-buffer values in [0, 1] → metric z-depth (m); far-plane values → inf. Any shape."""
    d = np.asarray(depth_buf, dtype=np.float64)
    with np.errstate(divide="ignore"):
        z = far * near / (far - (far - near) * d)
    return np.where(d >= 1.0 - FAR_EPS, np.inf, z)


def _renderer_flag(client: Any, renderer: str) -> int:
    if renderer == "tiny":
        return int(pybullet.ER_TINY_RENDERER)
    if renderer != "opengl":
        raise ValueError(f"renderer must be 'tiny' or 'opengl', got {renderer!r}")
    return int(pybullet.ER_BULLET_HARDWARE_OPENGL) if load_egl(client) else int(pybullet.ER_TINY_RENDERER)


def load_egl(client: Any) -> bool:
    """Load PyBullet's headless EGL renderer plugin into ``client`` once; False (with a warning) if it fails.

    Call it before creating any body: the plugin does not see bodies that existed when it was loaded, so it is
    not loaded (False) into a client that already has bodies.
    """
    plugin = getattr(client, _EGL_ATTR, None)
    if plugin is None:
        plugin, why = -1, "did not load"
        spec = importlib.util.find_spec("eglRenderer")
        if client.getNumBodies() > 0:
            why = "must be loaded before any body is created (see camera.load_egl)"
        elif spec is not None and spec.origin:
            plugin = int(client.loadPlugin(spec.origin, "_eglRendererPlugin"))
        setattr(client, _EGL_ATTR, plugin)
        if plugin < 0:
            warnings.warn(f"EGL renderer plugin {why}; using TinyRenderer", RuntimeWarning, stacklevel=3)
    return bool(plugin >= 0)


def egl_loaded(client: Any) -> bool:
    """Whether :func:`load_egl` loaded the EGL plugin into ``client`` (it then renders every image)."""
    return bool(getattr(client, _EGL_ATTR, -1) >= 0)


@contextmanager
def hidden(client: Any, bodies: Iterable[int]) -> Iterator[None]:
    """Make ``bodies`` invisible (alpha 0: TinyRenderer skips them) inside the block; colours restored after.

    Sensing hides what no cloud needs (the floor: a textured plane filling most pixels, ≈ 2/3 of the render
    time of a 320 × 240 view).
    """
    saved = [(body, shape[1], shape[7]) for body in bodies for shape in client.getVisualShapeData(body)]
    try:
        for body, link, rgba in saved:
            client.changeVisualShape(body, link, rgbaColor=[*rgba[:3], 0.0])
        yield
    finally:
        for body, link, rgba in saved:
            client.changeVisualShape(body, link, rgbaColor=list(rgba))


# ----------------------------------------------------------------------------- back-projection


@functools.lru_cache(maxsize=64)
def pixel_rays(cam: Camera, offset: tuple[float, float] = TINY_OFFSET) -> np.ndarray:
    """(H, W, 3) camera-frame points at unit z-depth (OpenGL frame, z = −1) through every pixel's sample point
    ``(u + offset[0], v + offset[1])``. Cached per camera; the returned array is read-only."""
    k = cam.intrinsics()
    u = (np.arange(cam.width) + offset[0] - k[0, 2]) / k[0, 0]
    v = -(np.arange(cam.height) + offset[1] - k[1, 2]) / k[1, 1]
    rays = np.empty((cam.height, cam.width, 3))
    rays[..., 0] = u[None, :]
    rays[..., 1] = v[:, None]
    rays[..., 2] = -1.0
    rays.flags.writeable = False
    return rays


def frame_points(frame: DepthFrame, mask: np.ndarray | None = None) -> np.ndarray:
    """World points (N, 3) float64 of the hit pixels of ``frame`` (only where ``mask`` (H, W) is true)."""
    keep = np.isfinite(frame.depth_m)
    if mask is not None:
        keep &= mask
    cam = frame.camera
    local = pixel_rays(cam, frame.sample_offset)[keep] * frame.depth_m[keep].astype(np.float64)[:, None]
    cam_to_world = np.linalg.inv(cam.view_matrix())
    return local @ cam_to_world[:3, :3].T + cam_to_world[:3, 3]
