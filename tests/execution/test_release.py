"""The release in physics (execution/execute.py, execution/runner.py), on the scripted motions of
``execution_scripted``: a box put down tilted falls over, a tall box between two neighbours is released quietly, the
squeeze is let go once the table carries the box, an adjusted release replaces the descent and the retract.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch
from execution_scripted import (
    BOX_HALF,
    BOX_TOP,
    GAP,
    OFFSET,
    PHASES,
    PLACE_XY,
    QUICKSTART,
    executed,
    ik_path,
    line,
    palm_down,
    raised,
    scripted_motion,
    straight,
)
from scipy.spatial.transform import Rotation

from jointpnp_cli.config.schema.root import Config
from jointpnp_cli.execution.execute import StepInfo
from jointpnp_cli.execution.runner import Runner
from jointpnp_cli.geometry import Pose
from jointpnp_cli.motion.trajectory import PickPlaceMotion, ReleaseMotion, Segment
from jointpnp_cli.robot.kinematics import ArmKinematics
from jointpnp_cli.scene.spec import ObjectSpec, load_scene
from jointpnp_cli.sim.hand import HandController
from jointpnp_cli.sim.world import World


@pytest.mark.sim
def test_a_box_put_down_tilted_falls_over(kin: ArmKinematics, cfg: Config) -> None:
    """Tilted 35° about world x (its 0.04 m axis is y: it tips past 13°), lowest edge 5 mm above the table."""
    theta = np.radians(35.0)
    box = np.eye(4)
    box[:3, :3] = Rotation.from_euler("x", theta).as_matrix()
    box[:3, 3] = [*PLACE_XY, BOX_HALF[1] * np.sin(theta) + BOX_HALF[2] * np.cos(theta) + 0.005]
    palm_in_box = palm_down((0.0, 0.0), BOX_HALF[2] + GAP)
    with executed(scripted_motion(kin, cfg, box @ palm_in_box), cfg) as r:
        out = r.outcome
        assert r.execution.completed and out.grasp_success and not out.place_success
        assert (out.failure_stage, out.failure_reason) == ("place", "fell_over")
        assert out.tilt_deg > 60.0 and out.placement_likelihood == 0.0


@pytest.mark.sim
def test_a_tall_box_between_two_neighbours_is_released_without_disturbing_it(kin: ArmKinematics, cfg: Config) -> None:
    """The sugar box (0.175 m tall, 0.04 m thin) held with the palm on its top (it does not turn in the hand) and set
    down between two chips cans 1.75 cm from its sides: the release (touchdown → relax → unload → ease → open →
    retract → settle) leaves it standing where it was put, never faster than 5 cm/s."""
    motion = scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + 0.004), gap=0.0)
    scene = load_scene(QUICKSTART)
    cans = tuple(
        ObjectSpec(f"can{k}", "ycb/chips_can", "place_table", (PLACE_XY[0] + dx, PLACE_XY[1]), 0.0, "clutter")
        for k, dx in enumerate((-0.10, 0.10))
    )
    scene = replace(scene, objects=(*(o for o in scene.objects if o.role == "pick"), *cans))
    with executed(motion, cfg, scene) as r:
        ex, out = r.execution, r.outcome
        assert out.place_success and out.knocked_over == (), out
        assert ex.release_peak_speed <= 0.05, [(p.name, p.pick_peak_speed) for p in ex.phases]
        assert ex.release_shift < 0.01 and out.tilt_deg < 5.0


@pytest.mark.sim
def test_the_squeeze_is_let_go_quietly_after_the_level_turn(kin: ArmKinematics, cfg: Config) -> None:
    """The sugar box held with the palm on its top, set down, its squeeze let go over 0.3 s
    (``execution.relax_ramp_s``). With the level turn (``execution.level_rate_deg_s`` 6, the default) the release
    is quiet: the turn first goes on down to where the table pushes back, then turns the box flat. Without it, it
    is not, whether let go at first contact (``execution.touchdown_load`` 0; measured every physics step: 0.106 m/s,
    in the retract) or pressed on until the table carries its weight (load 1: it does, and the box still rocks as
    the fingers ease off, 0.078 m/s; sampled at 20 Hz this read quiet)."""
    motion = scripted_motion(kin, cfg, palm_down(PLACE_XY, BOX_TOP + 0.004), gap=0.0)
    for load, rate, quiet in ((1.0, 0.0, False), (0.0, 0.0, False), (0.0, 6.0, True)):
        support: list[float] = []

        def hook(info: StepInfo, support: list[float] = support) -> None:
            if info.phase == "relax" and not support:
                body = info.world.body_ids["pick"]
                contacts = info.world.client.getContactPoints(bodyA=body)
                support.append(sum(c[9] for c in contacts if c[2] != info.world.robot_id))

        loaded = replace(cfg, execution=replace(cfg.execution, touchdown_load=load, relax_ramp_s=0.3, relax_s=0.0,
                                                level_rate_deg_s=rate))  # fmt: skip
        with executed(motion, loaded, hook=hook) as r:
            weight = 9.81 * r.world.client.getDynamicsInfo(r.world.body_ids["pick"], -1)[0]
            assert r.outcome.place_success, r.outcome
            assert support[0] >= 0.8 * weight or load == 0, (load, support, weight)  # as the relax begins
            assert (r.execution.release_peak_speed <= 0.05) == quiet, [(p.name, p.pick_peak_speed) for p in
                                                                      r.execution.phases]  # fmt: skip


@pytest.mark.sim
def test_an_adjusted_release_replaces_the_descent_and_the_retract(
    quickstart: PickPlaceMotion, kin: ArmKinematics, cfg: Config
) -> None:
    """After the transfer the execution asks ``adjust`` (with the commanded q and the palm's poses at the close and
    now) for a new release; the one returned here moves the box 4 cm back along y before the descent: it runs as
    phase ``adjust``. Asked again at its end, a second one moves it 2 cm further; asked a third time and given None,
    the second release runs and the box is placed where it put it. Given None at once, the motion's own runs."""
    asked: list[tuple[np.ndarray, Pose, Pose]] = []
    start = quickstart.transfer.end
    first = release_to(kin, start, quickstart_place(kin, quickstart), -0.04)
    second = release_to(kin, first.adjust.end, kin.fk(torch.as_tensor(first.descend.end)).numpy(), -0.06)

    def ask(q: np.ndarray, palm_close: Pose, palm_now: Pose) -> ReleaseMotion | None:
        asked.append((q, palm_close, palm_now))
        return (first, second, None)[len(asked) - 1]

    with executed(quickstart, cfg, adjust=ask) as r:
        ex, out = r.execution, r.outcome
        names = [p.name for p in ex.phases]
        assert names[names.index("transfer") + 1 :][:3] == ["adjust", "adjust", "descend"], names
        assert ex.completed and out.place_success, out
        assert abs(out.object_pose[1, 3] - (PLACE_XY[1] - 0.06)) < 0.02  # where the last release put it
        (q, palm_close, palm_now), close = asked[0], ex.phase("close")
        assert len(asked) == 3 and np.array_equal(q, start) and close is not None and close.palm is not None
        np.testing.assert_array_equal(asked[1][0], first.adjust.end)
        np.testing.assert_allclose(palm_close.position, close.palm.position)
        np.testing.assert_allclose(palm_now.position, kin.fk(torch.as_tensor(start)).numpy()[:3, 3], atol=0.003)
    with executed(quickstart, cfg, adjust=lambda *_: None) as r:
        assert [p.name for p in r.execution.phases] == PHASES and r.outcome.place_success


def release_to(kin: ArmKinematics, start: np.ndarray, palm_from: np.ndarray, dy: float) -> ReleaseMotion:
    """A release from ``start`` (the palm at ``palm_from``'s pre-place) to the box placed ``dy`` m along y from
    the quickstart's place: an adjust at the pre-place height, the straight descent, the retract."""
    place = palm_down((PLACE_XY[0], PLACE_XY[1] + dy), BOX_TOP + GAP + 0.004)
    moved = ik_path(kin, line(raised(palm_from, OFFSET), raised(place, OFFSET), 0.01), start)
    adjust = Segment("adjust", np.vstack([start, moved]))
    descend = straight("descend", kin, adjust.end, raised(place, OFFSET), place)
    back = place.copy()
    back[:3, 3] -= OFFSET * place[:3, 0]
    return ReleaseMotion(adjust, descend, straight("retract", kin, descend.end, place, back))


def quickstart_place(kin: ArmKinematics, motion: PickPlaceMotion) -> np.ndarray:
    """The palm pose (4, 4) at the end of ``motion``'s descent."""
    return kin.fk(torch.as_tensor(motion.descend.end)).numpy()


@pytest.mark.sim
def test_an_object_rests_on_its_support_only_once_it_touches_it(cfg: Config) -> None:
    """``Runner.supported`` (where the guarded descent and the touchdown stop): the quickstart's box resting on its
    table is supported; 1 or 2 mm above it, where Bullet already reports contact points (within its contact margin,
    at a positive distance), it is not — a touchdown that stopped there dropped the object when the squeeze went."""
    with World.build(load_scene(QUICKSTART), cfg) as world:
        assert world.robot_id is not None
        hand = HandController(world.client, world.robot_id, world.cfg.sim.physics, robot=world.robot_spec)
        run, c, body = Runner(world, hand, cfg.execution, "pick", None, 8), world.client, world.body_ids["pick"]
        rest = world.object_pose("pick")
        for lift, supported in ((0.0, True), (0.001, False), (0.002, False)):
            c.resetBasePositionAndOrientation(body, (rest.position + [0.0, 0.0, lift]).tolist(), rest.quat.tolist())
            c.performCollisionDetection()
            assert c.getContactPoints(bodyA=body) and run.supported() == supported, lift
