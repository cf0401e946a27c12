"""``shadergen web --runtime-only DIR``: the runtime as a user installs it, without a page.

DIR gets the runtime's ES modules (``shadergen.js`` and the modules it re-exports, the
three.js bridge among them), ``package.json`` (the npm package ``shadergen``) and
``shadergen.d.ts``, as they are in the package, and ``shadergen.bundle.js``: the same
runtime as one classic script that sets the global ``shadergen``, for a page opened from
``file://``, where a browser loads no ES module.
"""

from __future__ import annotations

import re
from pathlib import Path

from ..files import write_all
from . import runtime_files, runtime_source

BUNDLE = "shadergen.bundle.js"
#: the global a classic-script page reads the runtime from
GLOBAL = "shadergen"

# the bundle's exports: a declaration at column 0 (bundle.py's rule for every module)
_EXPORT = re.compile(r"^export ((?:async )?(?:function\*?|class|const) ([A-Za-z_$][\w$]*))")


def classic_bundle() -> str:
    """The runtime as one classic script: the ES-module bundle inside a function, its
    ``export`` keywords dropped, its exports frozen into ``globalThis.shadergen``."""
    lines, names = [], []
    for line in runtime_source().splitlines():
        m = _EXPORT.match(line)
        if m:
            names.append(m.group(2))
            line = line[len("export "):]
        lines.append(line)
    head = [f"// {BUNDLE}: shadergen.js as one classic script (<script src=\"{BUNDLE}\">), for a",
            "// page opened from file://, where a browser loads no ES module: its exports are",
            f"// the global `{GLOBAL}` (shadergen.{names[0]}, ...). Written by shadergen web",
            "// --runtime-only; served pages can import the ES modules beside it instead.",
            "(function () {", '"use strict";']
    tail = [f"globalThis.{GLOBAL} = Object.freeze({{ {', '.join(names)} }});", "})();", ""]
    return "\n".join(head + lines + tail)


def write_runtime(folder: str | Path) -> list[Path]:
    """Write the runtime's files into ``folder`` (made if new), all or none; files of the
    same names there are replaced, others are left alone. Returns the paths written."""
    files: dict[str, str | bytes] = dict(runtime_files())
    files[BUNDLE] = classic_bundle()
    return write_all(folder, files)
