"""Videos of what happened: frames of an execution from the fixed render camera (``sim.render``), written as MP4.

:class:`VideoRecorder` is an execution step hook (:data:`~jointpnp_cli.execution.execute.StepHook`): it renders one
frame every ``1 / fps`` simulated seconds (10 frames per simulated second by default: a 25 s pick and place is a
25 s video at 10 fps), each titled with the execution phase, and :meth:`VideoRecorder.write` encodes them with
imageio's ffmpeg (the ``imageio-ffmpeg`` wheel ships the binary; nothing is downloaded).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import imageio.v2 as imageio
import numpy as np

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import StepInfo
from jointpnp_cli.sim.camera import capture
from jointpnp_cli.viz.scene import render_camera

FPS = 10.0  # frames per simulated second
MACRO_BLOCK = 16  # H.264 wants frame sides divisible by this; frames are padded to it


class VideoRecorder:
    """Collects frames while an execution runs (pass :meth:`hook` to ``execute``), then writes them."""

    def __init__(self, cfg: Config, fps: float = FPS, size: tuple[int, int] | None = None) -> None:
        camera = render_camera(cfg.sim.render)
        self.camera = camera if size is None else replace(camera, width=size[0], height=size[1])
        self.renderer = cfg.sim.camera.renderer
        self.fps = float(fps)
        self.frames: list[np.ndarray] = []
        self.phases: list[str] = []
        self._next_s = 0.0

    def hook(self, info: StepInfo) -> None:
        """Render a frame when ``info.sim_s`` reaches the next frame time."""
        if info.sim_s + 1e-9 < self._next_s:
            return
        frame = capture(info.world.client, self.camera, renderer=self.renderer)
        self.frames.append(_padded(frame.rgb))
        self.phases.append(info.phase)
        self._next_s += 1.0 / self.fps

    def write(self, out: Path) -> Path | None:
        """The MP4 ``out`` of the collected frames (None when there are none)."""
        if not self.frames:
            return None
        out.parent.mkdir(parents=True, exist_ok=True)
        frames: list = list(self.frames)  # imageio's stubs want a list of ArrayLike
        imageio.mimwrite(out, frames, fps=self.fps, codec="libx264", quality=6, macro_block_size=MACRO_BLOCK)
        return out


def recorder_for(cfg: Config) -> VideoRecorder | None:
    """The recorder ``pipeline.video`` asks for (None: no video), at ``pipeline.video_*``."""
    pl = cfg.pipeline
    return None if pl.video == "none" else VideoRecorder(cfg, pl.video_fps, (pl.video_width, pl.video_height))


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
