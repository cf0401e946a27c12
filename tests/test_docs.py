from __future__ import annotations

from pathlib import Path

from shadergen.docs import rewrite

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_generated_parts_are_current():
    """The module table (from the declarations) and the example of generated GLSL."""
    text = README.read_text(encoding="utf-8")
    assert rewrite(text) == text, "run: python -m shadergen.docs --write README.md"


def test_readme_commands_exist():
    text = README.read_text(encoding="utf-8")
    root = README.parent
    for script in ("scripts/showcase.sh", "scripts/test.sh"):
        assert f"bash {script}" in text
        assert (root / script).is_file()
    assert "scripts/test.sh" in (root / ".ci" / "run").read_text()
