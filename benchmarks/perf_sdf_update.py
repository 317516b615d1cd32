"""SDF update after a placement (issue #8): moving a placed object's grid in the kept scene model, against a
full rebuild of the scene SDF from a fresh sensing, in the same run.

Scene: ``scenes/inline/inline_000.yaml`` (4 cups) sensed by the simulated cameras. Each of its cups in turn is
moved by physics-free teleport to a spot on the place table (on the line of the task, 12 cm apart), as a
placement leaves it; then

* update: :meth:`SceneModel.move` of that cup's grid by its motion, plus :meth:`SceneModel.surroundings` of the
  next pick (what the planner of the next step gets) — the whole cost of "the scene SDF after a placement";
* rebuild: a fresh sensing's :func:`observed_scene_sdf` (every object's grid built again from its cloud),
  without the sensing itself (render + segmentation, printed separately);
* agreement: |model − rebuild| in the touched region (the cup's box + 2 cm, points within 2 voxels of a
  surface), median / p95 / max, against the voxel size.

Usage: ``.venv/bin/python benchmarks/perf_sdf_update.py [--reps N]``. The last line is ``sdf_update:
update_ms=<median> rebuild_ms=<median> ratio=<rebuild / update> p95_mm=<worst cup> voxel_mm=<voxel>``.
Target: update ≤ 20 ms.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from pathlib import Path

import numpy as np

from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import Pose, yaw_quat
from jointpnp_cli.mapping.scene_model import agreement
from jointpnp_cli.mapping.scene_sdf import TablePlane, observed_scene_sdf
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.perception.support import table_under
from jointpnp_cli.planning.plan_scene import scene_model
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.sim.world import World

REPO = Path(__file__).resolve().parents[1]
SCENE = REPO / "scenes" / "inline" / "inline_000.yaml"
SPACING = 0.12  # m between the cups put on the line


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=20, help="timing repetitions per placement")
    args = parser.parse_args()
    cfg = compose(["sim.camera.renderer=tiny"])
    scene = load_scene(SCENE)
    line = scene.task.extra["line"]
    point, angle = np.asarray(line["point"], dtype=float), float(line["angle"])
    rng = np.random.default_rng(0)
    updates, rebuilds, senses, rows = [], [], [], []
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, rng, pick=scene.task.sequence[0])
        request = PlanRequest.from_scene(scene)
        model = scene_model(request, obs, cfg)
        tables = {n: TablePlane.from_spec(table_under(obs.objects[n], request.tables)) for n in scene.task.sequence}
        for k, name in enumerate(scene.task.sequence):
            before = world.object_pose(name)
            xy = point + k * SPACING * np.array([math.cos(angle), math.sin(angle)])
            after = Pose(np.array([xy[0], xy[1], before.position[2]]), yaw_quat(0.3 * k))
            world.client.resetBasePositionAndOrientation(world.body_ids[name], after.position.tolist(),
                                                         after.quat.tolist())  # fmt: skip
            motion = after.matrix() @ np.linalg.inv(before.matrix())
            nxt = scene.task.sequence[min(k + 1, len(scene.task.sequence) - 1)]
            times = []
            for rep in range(args.reps):  # move there and back: the model ends where the cup is
                t0 = time.perf_counter()
                model.move(name, motion if rep % 2 == 0 else np.linalg.inv(motion))
                model.surroundings(nxt, tables[nxt])
                times.append(time.perf_counter() - t0)
            model.move(name, motion)
            model.placed.append(name)
            updates.append(statistics.median(times))
            t0 = time.perf_counter()
            fresh = sense(world, cfg, rng, pick=nxt)
            senses.append(time.perf_counter() - t0)
            rebuild = []
            for _ in range(max(3, args.reps // 5)):
                t0 = time.perf_counter()
                observed_scene_sdf(fresh, (), cfg)
                rebuild.append(time.perf_counter() - t0)
            rebuilds.append(statistics.median(rebuild))
            rows.append(agreement(model, fresh, name, cfg, updates[-1]))
    print(f"{'cup':8s} {'update ms':>10s} {'rebuild ms':>11s} {'points':>7s} {'median mm':>10s} {'p95 mm':>7s} "
          f"{'max mm':>7s}")  # fmt: skip
    for up, rb, a in zip(updates, rebuilds, rows, strict=True):
        print(f"{a.name:8s} {up * 1e3:10.3f} {rb * 1e3:11.1f} {a.n:7d} {a.median_m * 1e3:10.2f} {a.p95_m * 1e3:7.2f} "
              f"{a.max_m * 1e3:7.2f}")  # fmt: skip
    print(f"sensing (render + segmentation) median {statistics.median(senses) * 1e3:.0f} ms, not in the rebuild")
    up, rb = statistics.median(updates), statistics.median(rebuilds)
    worst = max(a.p95_m for a in rows)
    print(f"sdf_update: update_ms={up * 1e3:.3f} rebuild_ms={rb * 1e3:.1f} ratio={rb / up:.0f} "
          f"p95_mm={worst * 1e3:.2f} voxel_mm={rows[0].voxel * 1e3:.1f}")  # fmt: skip


if __name__ == "__main__":
    main()
