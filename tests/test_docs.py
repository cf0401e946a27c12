from __future__ import annotations

from pathlib import Path

from shadergen.docs import BEGIN, END, modules_markdown

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_module_table_is_generated_from_the_declarations():
    text = README.read_text(encoding="utf-8")
    start, end = text.index(BEGIN), text.index(END) + len(END)
    assert text[start:end] == modules_markdown(), "run: python -m shadergen.docs"


def test_readme_commands_exist():
    text = README.read_text(encoding="utf-8")
    root = README.parent
    for script in ("scripts/showcase.sh", "scripts/test.sh"):
        assert f"bash {script}" in text
        assert (root / script).is_file()
    assert "scripts/test.sh" in (root / ".ci" / "run").read_text()
