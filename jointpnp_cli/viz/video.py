"""Videos of what happened: frames of an execution from the fixed render camera (``sim.render``), written as MP4.

:class:`VideoRecorder` is an execution step hook (:data:`~jointpnp_cli.execution.execute.StepHook`): it keeps
a snapshot of the poses every ``1 / fps`` simulated seconds (``pipeline.video_fps``, 5 by default: a 25 s pick
and place is a 25 s video at 5 fps), drawn as frames only when the video is written, and :meth:`VideoRecorder.write`
encodes them with imageio's ffmpeg (the ``imageio-ffmpeg`` wheel ships the binary; nothing is downloaded).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import imageio.v2 as imageio
import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import StepInfo
from jointpnp_cli.scene.bullet import pybullet
from jointpnp_cli.sim.camera import capture
from jointpnp_cli.sim.world import World
from jointpnp_cli.viz.scene import render_camera

MACRO_BLOCK = 16  # H.264 wants frame sides divisible by this; frames are padded to it


@dataclass(frozen=True)
class Snapshot:
    """What a frame shows: every object's base pose (body id → (position, quat)) and the robot's joint angles."""

    phase: str
    poses: dict[int, tuple[tuple[float, ...], tuple[float, ...]]]
    joints: tuple[float, ...]


class VideoRecorder:
    """Keeps a :class:`Snapshot` every ``1 / fps`` simulated seconds while an execution runs (pass :meth:`hook` to
    ``execute``); :meth:`render` draws them afterwards (a frame costs ≈ 0.04 s at 320 × 240, a snapshot almost
    nothing, so a video that is not kept is never drawn) and :meth:`write` encodes them. The world must still be
    open then."""

    def __init__(self, cfg: Config, fps: float | None = None, size: tuple[int, int] | None = None) -> None:
        camera = render_camera(cfg.sim.render)
        self.camera = camera if size is None else replace(camera, width=size[0], height=size[1])
        self.renderer = cfg.sim.camera.renderer
        self.fps = float(cfg.pipeline.video_fps if fps is None else fps)
        self.snapshots: list[Snapshot] = []
        self._world: World | None = None
        self._joints: list[int] = []
        self._next_s = 0.0

    @property
    def phases(self) -> list[str]:
        return [s.phase for s in self.snapshots]

    def hook(self, info: StepInfo) -> None:
        """Keep a snapshot when ``info.sim_s`` reaches the next frame time."""
        if info.sim_s + 1e-9 < self._next_s:
            return
        world, c = info.world, info.world.client
        if self._world is not world:
            self._world, self._joints = world, _moving_joints(world)
        poses = {b: c.getBasePositionAndOrientation(b) for b in world.body_ids.values()}
        joints = tuple(s[0] for s in c.getJointStates(world.robot_id, self._joints)) if self._joints else ()
        self.snapshots.append(Snapshot(info.phase, poses, joints))
        self._next_s += 1.0 / self.fps

    def render(self) -> list[np.ndarray]:
        """The frames (H, W, 3) of the snapshots, drawn in their world, which is then restored."""
        world = self._world
        if world is None or not self.snapshots:
            return []
        state = world.save_state()
        try:
            return [self._frame(world, s) for s in self.snapshots]
        finally:
            world.restore_state(state)

    def _frame(self, world: World, snap: Snapshot) -> np.ndarray:
        c = world.client
        for body, (pos, quat) in snap.poses.items():
            c.resetBasePositionAndOrientation(body, pos, quat)
        for j, q in zip(self._joints, snap.joints, strict=True):
            c.resetJointState(world.robot_id, j, q)
        return _padded(capture(c, self.camera, renderer=self.renderer).rgb)

    def write(self, out: Path) -> Path | None:
        """The MP4 ``out`` of the snapshots' frames (None when there are none)."""
        frames: list = list(self.render())  # imageio's stubs want a list of ArrayLike
        if not frames:
            return None
        out.parent.mkdir(parents=True, exist_ok=True)
        imageio.mimwrite(out, frames, fps=self.fps, codec="libx264", quality=6, macro_block_size=MACRO_BLOCK)
        return out


def _moving_joints(world: World) -> list[int]:
    """The robot's non-fixed joints (all of them are set before a frame is drawn)."""
    c, rid = world.client, world.robot_id
    if rid is None:
        return []
    return [j for j in range(c.getNumJoints(rid)) if c.getJointInfo(rid, j)[2] != pybullet.JOINT_FIXED]


def recorder_for(cfg: Config) -> VideoRecorder | None:
    """The recorder ``pipeline.video`` asks for (None: no video), at ``pipeline.video_*``."""
    pl = cfg.pipeline
    return None if pl.video == "none" else VideoRecorder(cfg, size=(pl.video_width, pl.video_height))


def keep_video(cfg: Config, placed: bool) -> bool:
    """Whether a trial's video is written: ``all``, or ``failures`` and the object was not placed."""
    return cfg.pipeline.video == "all" or (cfg.pipeline.video == "failures" and not placed)


def _padded(rgb: np.ndarray) -> np.ndarray:
    """``rgb`` (H, W, 3) padded with black to sides divisible by :data:`MACRO_BLOCK`."""
    h, w = rgb.shape[:2]
    ph, pw = -h % MACRO_BLOCK, -w % MACRO_BLOCK
    return np.pad(rgb, ((0, ph), (0, pw), (0, 0))) if ph or pw else rgb


def read_video(path: Path) -> tuple[int, tuple[int, int]]:
    """(frame count, (height, width)) of a video file, read back by decoding every frame."""
    frames = imageio.mimread(path, memtest=False)
    return len(frames), (int(frames[0].shape[0]), int(frames[0].shape[1])) if frames else (0, 0)
