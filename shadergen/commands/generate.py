"""``shadergen generate``: write NAME.vert, NAME.frag and NAME.json."""

from __future__ import annotations

import argparse
from dataclasses import dataclass

from .. import scene_file
from ..api_checks import MAX_LIGHTS
from ..compose import ShaderPair, compose
from ..compose.pair import SceneObjectValues
from ..errors import UserError, show, show_path
from ..files import check_file_name, check_path_text, fit_name, write_all
from ..lightset import LightSet, light, no_lights
from ..material import Material
from ..output import Output
from ..registry import DEFAULT_REGISTRY
from ._output import add_output_flags, output_of
from ._common import (add_gltf_flags, load_scene, print_path, add_light_form_flags, add_target_flags, gbuffer_of, key_values,
                      light_form_of)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("generate", help="write the GLSL pair(s) of a material and light set",
                       description="Write NAME.vert, NAME.frag and NAME.json (the interface "
                       "manifest) for a scene file or for the material and lights given as "
                       "flags.")
    p.add_argument("scene", nargs="?", help="scene file (TOML) or glTF 2.0 file (.gltf, .glb); "
                   "one pair per distinct material")
    add_gltf_flags(p)
    p.add_argument("-o", "--output", default=".", metavar="DIR", help="output folder")
    p.add_argument("--name", help="base name of the files (default: from the structure)")
    p.add_argument("--diffuse", default=None, help="lambert, minnaert, oren_nayar or none")
    p.add_argument("--specular", default=None, help="phong, blinn_phong, cook_torrance or none")
    p.add_argument("--toon", action="store_true", help="toon steps on D and S")
    p.add_argument("--kd-source", default=None, help="uniform, texture or vertex")
    p.add_argument("--light", action="append", metavar="KIND[=COUNT]",
                   help="add COUNT (default 1) lights of KIND; repeatable")
    p.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="a material parameter or colour (ns=64, kd=0.8,0.2,0.2); repeatable")
    p.add_argument("--variant", action="append", metavar="AXIS=OPTION",
                   help="a formula variant (form=course, fresnel=exact); repeatable")
    p.add_argument("--allow-over-limits", action="store_true",
                   help="write a pair that needs more uniforms, varyings or samplers than "
                   "its target guarantees (for a device known to offer more)")
    add_light_form_flags(p, loops_flag=True, scene_default=True)
    p.add_argument("--pipeline", choices=("forward", "deferred"), default="forward",
                   help="forward: one pair per material (default); deferred: the G-buffer "
                   "programs (one per material structure) and the lighting programs")
    p.add_argument("--gbuffer", choices=("precise", "compact"), default=None,
                   help="the deferred G-buffer: precise (32-bit channels, default) or "
                   "compact (16-bit channels, the position rebuilt from depth)")
    add_target_flags(p, default=None)
    add_output_flags(p)  # --exposure, --tone-map, --encoding, --gamma (docs/output.md)
    p.set_defaults(run=run)


def _light_counts(items: list[str]) -> dict[str, int]:
    """``--light spot=2 --light ambient`` -> {"spot": 2, "ambient": 1}, bounded before
    anything is composed (api_checks.MAX_LIGHTS)."""
    counts: dict[str, int] = {}
    for item in items:
        kind, sep, count_text = item.partition("=")
        DEFAULT_REGISTRY.light(kind)
        shown = show_path(item)  # as written, escaped and shortened
        count = 1
        if sep:
            text = count_text.strip()
            if not (text.isascii() and text.lstrip("+-").isdigit()):
                raise UserError(f"--light {shown}: COUNT {show(count_text)} must be a whole "
                                "number")
            if len(text) > 9 or int(text) > MAX_LIGHTS:  # before anything per light
                told = text if len(text) <= 20 else f"{text[:12]}... ({len(text)} digits)"
                raise UserError(f"--light {shown}: {told} lights is more than a GL target "
                                f"can hold (at most {MAX_LIGHTS} in all)")
            count = int(text)
            if count < 1:
                raise UserError(f"--light {shown}: COUNT must be at least 1")
        counts[kind] = counts.get(kind, 0) + count
    total = sum(counts.values())
    if total > MAX_LIGHTS:
        raise UserError(f"--light: {total} lights in all is more than a GL target can hold "
                        f"(at most {MAX_LIGHTS})")
    return counts


@dataclass(frozen=True)
class Chosen:
    """What SCENE or the material and light flags choose, read once for either pipeline
    (each pipeline read the flags itself, and the deferred one dropped --toon with a
    scene file and took --param diffuse=... over --diffuse)."""

    #: the scene's objects' materials in order, or the one the flags give
    materials: tuple[Material, ...]
    #: the scene's lights, with their values; None when --light gives counts
    scene_lights: LightSet | None
    #: --light's kinds and counts (empty with a scene file)
    counts: dict[str, int]
    target: str
    light_form: str
    #: the scene's [output] stage (docs/output.md); None without one or a scene
    output: Output | None = None
    #: the scene's objects' names, in the order of ``materials``; None without a scene
    names: tuple[str, ...] | None = None

    def light_set(self) -> LightSet:
        """The lights as a set: the scene's, or each counted kind at its default values."""
        if self.scene_lights is not None:
            return self.scene_lights
        return LightSet(tuple(light(kind) for kind, n in self.counts.items()
                              for _ in range(n)))


#: flags that choose the material or lights, which a scene file sets itself
MATERIAL_FLAGS = ("diffuse", "specular", "kd_source", "light", "param", "variant", "toon")


def choose(args: argparse.Namespace) -> Chosen:
    """The materials, lights, target and light form of ``generate``'s SCENE or flags."""
    return _from_scene(args) if args.scene else _from_flags(args)


def _from_flags(args: argparse.Namespace) -> Chosen:
    if not args.light:
        raise no_lights()
    table: dict[str, object] = {"diffuse": args.diffuse or "lambert",
                                "specular": args.specular, "toon": args.toon}
    if args.kd_source:
        table["kd_source"] = args.kd_source
    for name, value in key_values(args.param, "--param").items():
        if name in ("diffuse", "specular", "toon", "variants"):
            raise UserError(f"--param {name}: use --{name} instead")
        role_table, dot, inner = name.partition(".")
        if dot and role_table in scene_file.PARAM_TABLES.values():
            # --param specular_params.ns=50: a scene's specular_params = { ns = 50 }
            table.setdefault(role_table, {})[inner] = value  # type: ignore[union-attr]
            continue
        table[name] = value
    variants = key_values(args.variant, "--variant")
    if variants:
        table["variants"] = variants
    mat = scene_file.material_from_table(table, "--param", variants_where="--variant")
    return Chosen((mat,), None, _light_counts(args.light), args.target or "glsl330",
                  light_form_of(args))


def _from_scene(args: argparse.Namespace) -> Chosen:
    for flag in MATERIAL_FLAGS:
        if getattr(args, flag):
            raise UserError(f"--{flag.replace('_', '-')} cannot be combined with a scene "
                            "file: set it in the scene")
    scene = load_scene(args.scene, args.gltf_brdf, args.gltf_ambient)
    if not scene.objects:
        raise UserError(f"{args.scene}: no [[objects]]: nothing to generate")
    return Chosen(tuple(obj.material for obj in scene.objects), scene.lights, {},
                  args.target or scene.target, light_form_of(args, scene.light_form),
                  scene.output, tuple(obj.name for obj in scene.objects))


def _forward_files(args: argparse.Namespace, chosen: Chosen) -> dict[str, str]:
    """NAME.vert, NAME.frag and NAME.json per distinct material structure."""
    lights = chosen.scene_lights if chosen.scene_lights is not None else chosen.counts
    pairs: dict[str, tuple[ShaderPair, list[SceneObjectValues]]] = {}
    output = output_of(args, chosen.output)  # a pair for the screen: its output stage
    names = chosen.names or ("",) * len(chosen.materials)
    for index, (mat, name) in enumerate(zip(chosen.materials, names)):
        pair = compose(mat, lights, chosen.target, args.precision,
                       light_form=chosen.light_form, allow_over_limits=args.allow_over_limits,
                       output=output)
        # the objects that share the pair, each with its own values (docs/manifest.md)
        pairs.setdefault(pair.key, (pair, []))[1].append((index, name, mat))
    if args.name and len(pairs) > 1:
        raise UserError(f"--name {args.name}: the scene has {len(pairs)} distinct materials; "
                        "leave --name out to use the structural names")
    files: dict[str, str] = {}
    for pair, objects in pairs.values():
        # the structure's own name can pass the file-name rule's length: its head and a
        # hash then (nobody wrote it; with two materials, --name is no way out)
        base = check_file_name(args.name, "--name") if args.name else fit_name(pair.name)
        files[f"{base}.vert"] = pair.vertex
        files[f"{base}.frag"] = pair.fragment
        # a scene's objects each have their values in `objects`; the flags' one material
        # gives the uniforms' `value`s
        files[f"{base}.json"] = (
            pair.manifest_json(lights=chosen.scene_lights, objects=objects)
            if chosen.names is not None else pair.manifest_json(objects[0][2]))
    return files


def _check_deferred_flags(args: argparse.Namespace) -> None:
    """The forward-only flags, refused with the deferred pipeline before anything is read."""
    if args.precision != "highp":
        raise UserError(f"--precision {args.precision}: the deferred pipeline is highp "
                        "(its G-buffer formats set the precision)")


def run(args: argparse.Namespace) -> int:
    light_form_of(args)  # a wrong --light-form before anything is read
    output_of(args)  # contradicting output flags before anything is read
    args.gbuffer = gbuffer_of(args)  # --gbuffer alone was ignored: it needs the pipeline
    if args.name is not None:
        check_file_name(args.name, "--name")
    check_path_text(args.output, "-o")
    if args.pipeline == "deferred":
        # here, not at the top: every CLI start imports each command (validate.py says so)
        from ..deferred.files import deferred_files

        _check_deferred_flags(args)
        if output_of(args) is not None:
            raise UserError("--exposure, --tone-map, --encoding, --dither, --gamma: the deferred "
                            "programs write floats for a later pass and carry no output "
                            "stage (a runtime's final copy runs it: docs/output.md)")
        chosen = choose(args)
        files, summary = deferred_files([m.structure for m in chosen.materials],
                                        chosen.light_set(), chosen.target, args.gbuffer,
                                        chosen.light_form, args.name,
                                        args.allow_over_limits)
        print(summary)
    else:
        files = _forward_files(args, choose(args))
    for path in write_all(args.output, files):
        print_path(path)
    return 0
