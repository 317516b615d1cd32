"""`pnp benchmark --scenes PATH[,PATH…]`: files, folders and globs become suites by their `suite` field (or their
folder's name); every bad file is reported at once (exit 2) and nothing starts."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from jointpnp_cli.cli.main import app
from jointpnp_cli.config.paths import REPO_ROOT
from jointpnp_cli.scene.files import scene_files, user_suites

QUICKSTART = REPO_ROOT / "scenes" / "examples" / "quickstart.yaml"


def _write(folder: Path, name: str, suite: str | None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    text = QUICKSTART.read_text().replace("name: quickstart", f"name: {name}")
    text = text.replace("suite: examples\n", "" if suite is None else f"suite: {suite}\n")
    path = folder / f"{name}.yaml"
    path.write_text(text)
    return path


def test_files_folders_and_globs_become_suites(tmp_path: Path) -> None:
    a = _write(tmp_path / "one", "a", "mine")
    _write(tmp_path / "one", "b", "mine")
    _write(tmp_path / "two" / "deep", "c", "theirs")
    files, missing = scene_files([a, tmp_path / "one", tmp_path / "two", tmp_path / "t*o/**/*.yaml"])
    assert [f.name for f in files] == ["a.yaml", "b.yaml", "c.yaml"] and missing == []  # each once
    suites = user_suites([tmp_path / "one", tmp_path / "two"])
    assert {k: [s.name for s in v] for k, v in suites.items()} == {"mine": ["a", "b"], "theirs": ["c"]}


def test_every_bad_file_is_reported_and_nothing_starts(tmp_path: Path) -> None:
    _write(tmp_path / "s", "good", "mine")
    (tmp_path / "s" / "broken.yaml").write_text(QUICKSTART.read_text().replace("xy: [0.45, -0.32]", "xy: north"))
    (tmp_path / "s" / "unknown.yaml").write_text(
        QUICKSTART.read_text().replace("model: ycb/sugar_box", "model: ycb/no_such_thing")
    )
    run = tmp_path / "run"
    result = CliRunner().invoke(app, ["benchmark", "--scenes", f"{tmp_path / 's'},{tmp_path / 'nope'}", "--out",
                                      str(run), "--video", "none"])  # fmt: skip
    assert result.exit_code == 2, result.output
    assert "broken.yaml" in result.output and "unknown.yaml" in result.output and "nope" in result.output
    assert "Traceback" not in result.output and not (run / "trials.csv").exists()


def test_scenes_and_suite_together_is_exit_2(tmp_path: Path) -> None:
    path = _write(tmp_path, "a", "mine")
    result = CliRunner().invoke(app, ["benchmark", "--scenes", str(path), "--suite", "clutter_pack"])
    assert result.exit_code == 2 and "--scenes" in result.output
