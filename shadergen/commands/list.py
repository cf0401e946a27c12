"""``shadergen list``: lights, BRDFs, their parameters, formula variants and targets."""

from __future__ import annotations

import argparse

from ..modules import Module
from ..registry import DEFAULT_REGISTRY, aliases
from ..targets import TARGETS


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("list", help="show lights, BRDFs, parameters and targets")
    p.set_defaults(run=run)


def _default(value: object) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(f"{v:g}" for v in value) + "]"
    return f"{value:g}" if isinstance(value, float) else str(value)


def describe(module: type[Module]) -> list[str]:
    lines = [f"  {module.name:<14} {module.summary}"]
    for p in module.params:
        lines.append(f"      {p.name:<16} {p.glsl_type:<5} default {_default(p.default):<16} "
                     f"range {p.range_text()}{p.unit}  {p.meaning}")
    for axis, options in module.options.items():
        lines.append(f"      variant {axis}: {' | '.join(options)} (default {options[0]})")
    return lines


def run(args: argparse.Namespace) -> int:
    r = DEFAULT_REGISTRY
    sections = [("Lights", r.lights), ("Diffuse BRDFs (--diffuse)", r.diffuse),
                ("Specular BRDFs (--specular)", r.specular), ("Non-realistic (--toon)",
                                                             r.quantizers)]
    out: list[str] = []
    for title, table in sections:
        out.append(f"{title}:")
        for module in table.values():
            out += describe(module)
        out.append("")
    named = [f"  {alias:<14} = {name} ({what})" for what, table in
             (("light", r.light_forms()), ("diffuse", r.diffuse), ("specular", r.specular))
             for alias, name in aliases(what, table).items()]
    if named:
        out.append("Aliases (the names three.js and glTF use; accepted wherever a name is "
                   "read):")
        out += [*named, ""]
    out.append("Material colours: ka, kd, ks (vec3, linear RGB, >= 0); kd_source: uniform | "
               "texture | vertex")
    out.append("")
    out.append("Targets (--target):")
    out += [f"  {t.name:<8} {t.summary}" for t in TARGETS.values()]
    print("\n".join(out))
    return 0
