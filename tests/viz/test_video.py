"""Videos of an execution: the recorder renders one frame per 1/fps simulated seconds from the render camera and
the MP4 it writes decodes back to those frames at their size."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.execution.execute import StepInfo
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.sim.hand import HandController
from jointpnp_cli.sim.world import World
from jointpnp_cli.viz.video import VideoRecorder, read_video


@pytest.mark.sim
def test_a_short_video_is_written_and_reads_back(tmp_path: Path) -> None:
    cfg = compose(["sim.render.width=200", "sim.render.height=150"])
    with World.build(load_scene(REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"), cfg) as world:
        assert world.robot_id is not None
        hand = HandController(world.client, world.robot_id, cfg.sim.physics)
        rec = VideoRecorder(cfg, fps=10.0)
        dt = cfg.sim.physics.time_step
        for step in range(0, 240, 8):  # 1 simulated second, the hook every 8th step as in execute()
            world.client.stepSimulation()
            rec.hook(StepInfo("settle", step, step * dt, world, hand))
        poses = world.object_poses()
        frames = rec.render()  # drawn from the snapshots afterwards; the world is left as it was
        assert all(np.array_equal(poses[n].position, p.position) for n, p in world.object_poses().items())
        path = rec.write(tmp_path / "execution.mp4")
    assert len(frames) == 10 and set(rec.phases) == {"settle"}
    assert frames[0].shape == (160, 208, 3)  # padded to multiples of 16 for H.264
    assert not np.array_equal(frames[0], np.zeros_like(frames[0]))  # the scene, not black
    assert path is not None and path.stat().st_size > 1000
    assert read_video(path) == (10, (160, 208))
    assert VideoRecorder(cfg).write(tmp_path / "empty.mp4") is None
