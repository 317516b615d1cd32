"""The placement planned again for a grasp that turned in the hand (planning/plan.py ``replan_place``): what the
in-hand check falls back to when the planned placement has no release for the grasp as sensed."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jointpnp_cli.config.compose import compose
from jointpnp_cli.geometry import invert_transform
from jointpnp_cli.perception.sense import sense
from jointpnp_cli.planning.plan import plan_observed, replan_place
from jointpnp_cli.planning.request import PlanRequest
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.sim.world import World
from jointpnp_cli.trial.in_hand import landing_tilt

PACK = Path(__file__).resolve().parents[2] / "scenes" / "clutter_pack" / "clutter_pack_000.yaml"
FAST = ["planning.n_inits=2", "planning.solver.outer_iters=15", "planning.solver.inner_iters=25"]


@pytest.mark.sim
@pytest.mark.slow
def test_a_grasp_turned_in_the_hand_gets_an_upright_placement_carried_as_held() -> None:
    cfg = compose(FAST)
    scene = load_scene(PACK)
    with World.build(scene, cfg) as world:
        obs = sense(world, cfg, np.random.default_rng(0))
    request = PlanRequest.from_scene(scene)
    plan = plan_observed(request, obs, "sequential", cfg, 3)
    assert plan.feasible and plan.palm_in_object is not None and plan.object_place is not None
    turn = np.eye(4)
    turn[:3, :3] = Rotation.from_euler("x", 15.0, degrees=True).as_matrix()
    held = invert_transform(turn) @ plan.palm_in_object  # the object, at the planned palm, lands turned by 15°
    tilt = landing_tilt(plan.object_place, plan.palm_in_object, held)  # the plan's release tilts it by about 15°
    assert tilt == pytest.approx(15.0, abs=cfg.planning.upright_tol_deg + 1.5)

    moved = replan_place(request, obs, plan, held, cfg, 3)
    assert moved.feasible, moved.reason
    assert moved.palm_place is not None and moved.object_place is not None and moved.palm_in_object is not None
    np.testing.assert_allclose(moved.palm_in_object, held, atol=1e-9)  # the grasp as held
    np.testing.assert_allclose(moved.q_grasp, plan.q_grasp)  # the grasp itself is not planned again
    np.testing.assert_allclose(moved.object_pick, plan.object_pick)
    # the coupling carries the object as held, and the new placement stands it upright in the region
    np.testing.assert_allclose(moved.palm_place @ invert_transform(held), moved.object_place, atol=1e-9)
    tilt = math.degrees(math.acos(min(1.0, float(moved.object_place[2, 2]))))
    assert tilt <= cfg.planning.upright_tol_deg + 1.5
    x0, x1, y0, y1 = request.region
    assert x0 <= moved.object_place[0, 3] <= x1 and y0 <= moved.object_place[1, 3] <= y1
    assert not np.allclose(moved.q_place, plan.q_place, atol=1e-3)
