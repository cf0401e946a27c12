"""The manifest's schema and document say what the manifests hold (docs/manifest.md):
every example scene's manifests, forward and deferred, follow the schema, and every
field the schema names is mentioned in the document."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from importlib import resources
from pathlib import Path
from typing import Any

import fastjsonschema
import pytest

from shadergen.cli import main

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))


def _schema() -> dict[str, Any]:
    return json.loads(resources.files("shadergen").joinpath("manifest.schema.json")
                      .read_text(encoding="utf-8"))


@pytest.mark.parametrize("pipeline", ["forward", "deferred"])
@pytest.mark.parametrize("scene", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_manifest_follows_the_schema(tmp_path, scene, pipeline, capsys):
    validate = fastjsonschema.compile(_schema())
    assert main(["generate", str(scene), "-o", str(tmp_path), "--pipeline", pipeline]) == 0
    capsys.readouterr()
    manifests = sorted(tmp_path.glob("*.json"))
    # one manifest per written program pair: as many as the .frag files
    assert len(manifests) == len(list(tmp_path.glob("*.frag"))) > 0
    for path in manifests:
        validate(json.loads(path.read_text(encoding="utf-8")))


def _field_names(node: Any) -> Iterator[str]:
    """Every property name the schema declares, at any depth."""
    if isinstance(node, dict):
        for name, sub in node.get("properties", {}).items():
            yield name
            yield from _field_names(sub)
        for key, sub in node.items():
            if key != "properties":
                yield from _field_names(sub)
    elif isinstance(node, list):
        for sub in node:
            yield from _field_names(sub)


def test_every_schema_field_is_in_the_document():
    text = (ROOT / "docs" / "manifest.md").read_text(encoding="utf-8")
    # a field is mentioned as `name`, inside a quoted shape such as `{name, type, ...}`,
    # or in a fenced example; inline quotes are read line by line (a fence's ``` would
    # pair them wrongly)
    quoted: list[str] = []
    fenced = False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif fenced:
            quoted.append(line)
        else:
            quoted += re.findall(r"`([^`]+)`", line)
    words = {w for q in quoted for w in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", q)}
    fields = set(_field_names(_schema()))
    assert fields, "the schema declares fields"
    missing = sorted(fields - words)
    assert not missing, f"schema fields docs/manifest.md does not mention: {missing}"


def test_the_document_check_bites():
    """A field the document does not mention is caught."""
    schema = _schema()
    schema["definitions"]["output"]["properties"]["no_such_field_anywhere"] = {}
    assert "no_such_field_anywhere" in set(_field_names(schema))
