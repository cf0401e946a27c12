"""``shadergen generate --pipeline deferred``: the G-buffer and lighting programs."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable

from .. import scene_file
from . import compose_deferred
from ..errors import UserError
from ..files import check_file_name
from ..lightset import LightSet, light, no_lights
from ..material import MaterialStructure


def deferred_files(args: argparse.Namespace,
                   light_counts: Callable[[list[str]], dict[str, int]]
                   ) -> tuple[dict[str, str], str]:
    """File name -> text for every program of the deferred frame, and the layout's
    summary. Lights from flags get their kinds' default values (a bounded kind,
    ``positional_windowed`` or ``spot_windowed``, is drawn over its volume)."""
    if args.precision != "highp":
        raise UserError(f"--precision {args.precision}: the deferred pipeline is highp "
                        "(its G-buffer formats set the precision)")
    if args.allow_over_limits:
        raise UserError("--allow-over-limits: the deferred pipeline draws one light per "
                        "volume pass, so no lighting program is over a limit to allow")
    structures: list[MaterialStructure]
    if args.scene:
        for flag in ("diffuse", "specular", "kd_source", "light", "param", "variant"):
            if getattr(args, flag):
                raise UserError(f"--{flag.replace('_', '-')} cannot be combined with a "
                                "scene file: set it in the scene")
        scene = scene_file.load(args.scene)
        if not scene.objects:
            raise UserError(f"{args.scene}: no [[objects]]: nothing to generate")
        structures = [obj.material.structure for obj in scene.objects]
        lights, target = scene.lights, args.target or scene.target
    else:
        if not args.light:
            raise no_lights()
        table: dict[str, object] = {"diffuse": args.diffuse or "lambert",
                                    "specular": args.specular, "toon": args.toon}
        if args.kd_source:
            table["kd_source"] = args.kd_source
        from ..commands._common import key_values

        for name, value in key_values(args.param, "--param").items():
            table[name] = value
        variants = key_values(args.variant, "--variant")
        if variants:
            table["variants"] = variants
        structures = [scene_file.material_from_table(table, "--param",
                                                     variants_where="--variant").structure]
        counts = light_counts(args.light)
        lights = LightSet(tuple(light(kind) for kind, n in counts.items() for _ in range(n)))
        target = args.target or "glsl330"
    from ..commands._common import light_form_of

    programs = compose_deferred(structures, lights, target, args.gbuffer,
                                light_form=light_form_of(args, getattr(scene, "light_form",
                                                                       None)
                                                         if args.scene else None))
    files: dict[str, str] = {}
    for p in programs.programs:
        base = check_file_name(f"{args.name}-{p.name}" if args.name else p.name, "--name")
        files[f"{base}.vert"] = p.vertex
        files[f"{base}.frag"] = p.fragment
        files[f"{base}.json"] = json.dumps(programs.manifest(p), indent=2) + "\n"
    return files, programs.layout.summary()
