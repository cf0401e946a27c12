"""The runtime docs stay true: docs/scenes.md's complete scene example is the example file,
docs/runtime.md's code runs and names every flag."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "runtime.md").read_text()
SCENES = (ROOT / "docs" / "scenes.md").read_text()


def test_the_complete_scene_example_is_examples_course_toml():
    blocks = re.findall(r"```toml\n(.*?)```", SCENES, re.S)
    assert blocks == [(ROOT / "examples" / "course.toml").read_text()]


def test_the_python_example_runs(tmp_path, monkeypatch):
    (code,) = re.findall(r"```python\n(.*?)```", DOC, re.S)
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    exec(compile(code, "docs/runtime.md", "exec"), namespace)
    assert namespace["scene"].compilations == 1  # type: ignore[attr-defined]
    assert (tmp_path / "ball.png").stat().st_size > 0


def test_every_render_and_view_flag_is_documented():
    from shadergen.cli import build_parser

    sub = build_parser()._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    for command in ("render", "view"):
        for action in sub[command]._actions:
            for flag in action.option_strings:
                if flag not in ("-h", "--help"):
                    assert f"`{flag}" in DOC or f" {flag}" in DOC, f"{command} {flag}"
