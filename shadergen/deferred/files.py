"""``shadergen generate --pipeline deferred``: the G-buffer and lighting programs as files.

The command reads SCENE or its flags once for both pipelines (commands/generate.py's
``choose``); this module only writes what the deferred frame runs.
"""

from __future__ import annotations

import json
from collections.abc import Sequence

from . import compose_deferred
from ..files import fit_name
from ..lightset import LightSet
from ..material import MaterialStructure


def deferred_files(structures: Sequence[MaterialStructure], lights: LightSet, target: str,
                   gbuffer: str, light_form: str, name: str | None = None,
                   allow_over_limits: bool = False) -> tuple[dict[str, str], str]:
    """File name -> text for every program of the deferred frame of ``structures`` under
    ``lights`` (a bounded kind, ``positional_windowed`` or ``spot_windowed``, is drawn over
    its volume), and the layout's summary. ``name`` prefixes every program's name."""
    programs = compose_deferred(structures, lights, target, gbuffer, light_form=light_form,
                                allow_over_limits=allow_over_limits)
    files: dict[str, str] = {}
    for p in programs.programs:
        # --name is a prefix here: the structures' names after it can pass the file-name
        # rule's length, and nobody wrote those: their head and a hash then
        base = fit_name(f"{name}-{p.name}" if name else p.name)
        files[f"{base}.vert"] = p.vertex
        files[f"{base}.frag"] = p.fragment
        files[f"{base}.json"] = json.dumps(programs.manifest(p), indent=2) + "\n"
    return files, programs.layout.summary()
