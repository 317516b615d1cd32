"""The problem's scene from sensing (issue 15): a pack's cluster is the sensed clouds' footprint (Eq. 8's L_E, W_E
from Z_E), the pick table the table under the pick object's cloud."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from jointpnp_cli.config.compose import compose
from jointpnp_cli.execution.footprint import extents
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.perception.support import table_under
from jointpnp_cli.planning.plan_scene import cluster_footprint, placement_task
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.sim.world import World

PACK = Path(__file__).resolve().parents[2] / "scenes" / "clutter_pack" / "clutter_pack_003.yaml"


@pytest.mark.sim
def test_the_pack_cluster_is_the_sensed_footprint_and_the_pick_table_is_under_the_cloud() -> None:
    cfg = compose([])
    scene = load_scene(PACK)
    request = PlanRequest.from_scene(scene)
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0))
        boxes = [extents(world.client, world.body_ids[n]) for n in request.task.cluster]
    task = placement_task(request, obs, [float(d) for d in obs.object_frame.dims])
    xy = np.asarray(task.cluster_xy)
    assert xy.shape == (4 * len(request.task.cluster), 2)
    assert np.array_equal(xy, np.asarray(cluster_footprint(obs, request.task.cluster)))
    true_lo = np.min([lo[:2] for lo, _ in boxes], axis=0)
    true_hi = np.max([hi[:2] for _, hi in boxes], axis=0)
    np.testing.assert_allclose(xy.min(0), true_lo, atol=0.01)  # the cloud's box is the cluster's, to a centimetre
    np.testing.assert_allclose(xy.max(0), true_hi, atol=0.01)
    centres = np.array([scene.object(n).xy for n in request.task.cluster])
    assert np.prod(xy.max(0) - xy.min(0)) > np.prod(centres.max(0) - centres.min(0)) + 0.005  # not the centres'
    assert table_under(obs.Z_O, request.tables).name == scene.object(scene.pick.name).on
