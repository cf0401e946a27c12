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


#: the package's files that are not the runtime: the page's own code and template
PAGE_ONLY = frozenset({"app.js", "index.html"})


def runtime_files() -> dict[str, bytes]:
    """The runtime as a user installs it (``shadergen web --runtime-only DIR``): its ES
    modules, ``package.json`` and the TypeScript declarations, by file name."""
    names = sorted(p.name for p in HERE.iterdir() if p.is_file() and p.suffix in (".js", ".ts", ".json")
                   and p.name not in PAGE_ONLY)
    return {name: (HERE / name).read_bytes() for name in names}
