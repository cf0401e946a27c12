"""The browser client: ``shadergen.js`` (a WebGL runtime that binds a pair from its
manifest alone, written as ES modules beside it and bundled into one by :mod:`.bundle`)
and the static page ``shadergen web`` writes (:mod:`.page`)."""

from __future__ import annotations

from pathlib import Path

from .bundle import bundle

#: this folder: the runtime's modules, app.js and index.html ship in the package
HERE = Path(__file__).resolve().parent


def runtime_source() -> str:
    """The runtime as one ES module (its modules bundled), which a page inlines and
    writes beside it as shadergen.js."""
    return bundle(HERE)
