"""`pnp plan` end to end with execution and the SHIPPED grasp checkpoint: sense → plan → OMPL motion → physics →
outcome, the quickstart with the joint method and a pudding box with every method; and a motion failure becomes a
typed trial failure after the configured number of plans was tried."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.config.compose import compose
from jointpnp_cli.planning.methods.registry import METHOD_NAMES
from jointpnp_cli.scene.spec import load_scene
from jointpnp_cli.trial.record import COLUMNS
from jointpnp_cli.trial.run import trial
from jointpnp_cli.viz.video import read_video

QUICKSTART = Path(__file__).resolve().parents[2] / "scenes" / "examples" / "quickstart.yaml"
PUDDING = Path(__file__).resolve().parents[1] / "data" / "quickstart_pudding.yaml"
SMALL = ["sim.render.width=320", "sim.render.height=240"]
PICTURES = ("scene.png", "grasp.png", "place.png", "final.png")
runner = CliRunner()

pytestmark = pytest.mark.sim


CASES = [(QUICKSTART, "joint"), *((PUDDING, m) for m in METHOD_NAMES if m != "joint")]
# The quickstart's tall sugar box (joint) fell over as the fingers opened from 138cd3a (the posture-keeping IK
# seeds) to 5aa64a3, whose faster held transfer (0.6 rad/s) leaves it standing: its grasp pivots in the hand, and
# the two in-hand checks re-plan its release (issue 14).


@pytest.mark.slow
@pytest.mark.parametrize(("scene", "method"), CASES, ids=[f"{s.stem.split('_')[-1]}-{m}" for s, m in CASES])
def test_a_box_is_grasped_carried_and_released(scene: Path, method: str, tmp_path: Path) -> None:
    """The quickstart (`make run`: its tall thin sugar box, joint), and a pudding box in the same scene with the
    baselines: sensed, planned, moved, carried to the place (the grasp checked in the hand before the descent) and
    released in physics; placed upright near the target. (At 3a39fc4, before the in-hand check, the pudding box with
    sequential fell over.)"""
    video = ["--video", "pipeline.video_width=160", "pipeline.video_height=120"] if scene == QUICKSTART else []
    result = runner.invoke(app, ["plan", str(scene), "--method", method, "--out", str(tmp_path), *video, *SMALL])
    assert result.exit_code == 0, result.output
    outcome = json.loads((tmp_path / "outcome.json").read_text())
    assert outcome["status"] == "ok"
    assert outcome["grasp_success"] and outcome["place_success"]
    assert (outcome["failure_stage"], outcome["failure_reason"]) == ("", "")
    assert 0.5 < outcome["planned_likelihood"] <= 1.0 and outcome["placement_likelihood"] > 0.5
    assert set(COLUMNS) <= set(outcome)
    judged = outcome["outcome"]
    assert judged["lifted_m"] >= 0.05 and judged["tilt_deg"] < 20.0
    checks = outcome["in_hand_checks"]  # the object was seen in the hand and its landing estimated
    assert 1 <= len(checks) <= 2 and all(c["adjusted"] for c in checks[:-1]), checks
    for check in checks:
        assert check["n_points"] >= 100 and check["fitness"] > 0.5 and check["landing_deg"] >= 0.0, check
        assert check["adjusted"] == (check["reason"] == ""), check
    adjusts = [p["name"] for p in outcome["execution"]["phases"]].count("adjust")
    assert adjusts == sum(c["adjusted"] for c in checks)
    phases = [p["name"] for p in outcome["execution"]["phases"]]
    assert phases[:4] == ["to_pregrasp", "approach", "close", "lift"] and {"open", "retract"} <= set(phases)
    for name in (*PICTURES, "plan.json", "config.yaml"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert "place success" in result.output
    if video:  # the whole execution at 5 frames per simulated second, padded to 16-pixel blocks
        frames, size = read_video(tmp_path / "execution.mp4")
        assert size == (128, 160) and abs(frames - 5 * outcome["execution"]["sim_s"]) <= 6


def test_no_motion_is_a_typed_failure_after_every_plan_was_tried(tmp_path: Path) -> None:
    # obstacles inflated by 0.4 m: the home configuration itself is in collision in the perceived world
    cfg = compose(["motion.margin=0.4", "pipeline.motion_retries=2", "planning.n_inits=3", *SMALL])
    out = trial(load_scene(QUICKSTART), "joint", cfg, seed=0, out_dir=tmp_path)
    rec = out.record
    assert rec.status == "motion_failed" and rec.failure_stage == "motion"
    assert rec.failure_reason == "start_in_collision"
    assert 1 <= rec.plans_tried <= 2 and len(out.motion_failures) == rec.plans_tried
    assert not rec.grasp_success and not rec.place_success and rec.placement_likelihood == 0.0
    saved = json.loads((tmp_path / "outcome.json").read_text())
    assert saved["status"] == "motion_failed" and saved["motion_failures"][0]["reason"] == "start_in_collision"
    assert (tmp_path / "scene.png").exists() and (tmp_path / "plan.json").exists()


def test_pipeline_pictures_chooses_the_pngs_a_trial_renders() -> None:
    from jointpnp_cli.trial.stages import wants_picture

    def wanted(setting: str) -> list[str]:
        return [n for n in PICTURES if wants_picture(compose([f"pipeline.pictures={setting}"]), n)]

    assert wanted("all") == list(PICTURES)
    assert wanted("final") == ["final.png"]
    assert wanted("none") == []
