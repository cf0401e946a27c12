"""Checks of a module's declaration, before anything is composed from it.

Every string of a declaration that reaches GLSL is checked here: names and
functions must be identifiers, and text that lands in a comment (titles,
meanings, units) must stay on its line. Snippet files are checked by glslang in
:mod:`shadergen.snippet_check`, a separate step that registration calls.
"""

from __future__ import annotations

import inspect
import math
import os
import unicodedata
from pathlib import Path

from .errors import UserError, show
from .expressions import check_expression
from .glsl import RESERVED
from .modules import (FRAGMENT_ARGUMENTS, IDENTIFIER, BrdfModule, Call, Derived, LightModule,
                      Module, Need, QuantizerModule, spelling)
from .params import COMPONENTS, FLOAT32_MAX, PARAM_KINDS, Param

GLSL_RESERVED = frozenset(
    "attribute const uniform varying layout centroid flat smooth noperspective break continue "
    "do for while switch case default if else in out inout float int void bool true false "
    "invariant discard return mat2 mat3 mat4 vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 "
    "bvec4 sampler2D samplerCube struct precision highp mediump lowp shade".split()
) | RESERVED

#: option names that would read as a precision form of a snippet file
_PRECISION_WORDS = frozenset({"highp", "mediump"})


def check_declaration(module: object) -> None:
    """Raise UserError naming the first thing wrong with ``module``'s declaration."""
    if not isinstance(module, type) or not issubclass(module, Module) or module in (
            Module, LightModule, BrdfModule, QuantizerModule):
        raise UserError(f"{module!r} is not a LightModule, BrdfModule or QuantizerModule "
                        "subclass")
    label = module.__name__
    for attr in ("name", "title"):
        if not isinstance(getattr(module, attr, None), str):
            raise UserError(f"module {label} must declare {attr} as a string")
    _check_text(label, "title", module.title)
    _check_text(label, "summary", module.summary)
    _check_shapes(module, label)
    if not isinstance(module.params, tuple) or not all(isinstance(p, Param)
                                                        for p in module.params):
        raise UserError(f"module {label}: params must be a tuple of Param, "
                        f"got {type(module.params).__name__}")
    if not isinstance(module.derived, tuple) or not all(isinstance(d, Derived)
                                                         for d in module.derived):
        raise UserError(f"module {label}: derived must be a tuple of Derived")
    identifiers = [("name", module.name)]
    identifiers += [(f"param {p.name}", p.name) for p in module.params]
    identifiers += [(f"derived {d.name}", d.name) for d in module.derived]
    if issubclass(module, LightModule):
        identifiers += _check_light(module, label)
    elif issubclass(module, BrdfModule):
        identifiers += _check_brdf(module, label)
    else:
        identifiers += [("diffuse_function", module.diffuse_function),
                        ("specular_function", module.specular_function)]
        _check_quantizer(module, label)
    for axis, choices in module.options.items():
        identifiers += [(f"variant axis {axis}", axis)]
        identifiers += [(f"{axis} option {c}", c) for c in choices]
        for c in choices:
            if c in _PRECISION_WORDS:
                raise UserError(f"module {label}: {axis} option {c!r} is a precision name")
    for what, ident in identifiers:
        if not isinstance(ident, str) or not IDENTIFIER.match(ident) or ident in GLSL_RESERVED \
                or ident.startswith("gl_") or "__" in ident:
            raise UserError(f"module {label}: {what} = {ident!r} is not a valid GLSL identifier "
                            "(letters, digits and single underscores, starting with a letter)")
    seen: set[str] = set()
    for name in [p.name for p in module.params] + [d.name for d in module.derived]:
        if name in seen:  # two uniforms of one name: a redefinition no driver compiles
            raise UserError(f"module {label}: the parameter name {name!r} is declared twice "
                            "(params and derived values share one set of uniform names)")
        seen.add(name)
    for p in module.params:
        _check_param(label, module.name, p)
    if not module.all_snippet_paths() and _needs_snippet(module):
        raise UserError(f"module {label}: no snippet file {module.stem or module.name}.glsl "
                        f"in {module.folder()}{_why_that_file(module)}")


#: a module name's length: it becomes file names (pairs, snippets) and GLSL identifiers
MAX_NAME_CHARS = 64


def _check_shapes(module: type[Module], label: str) -> None:
    """The declaration's containers have the types the composer reads: a wrong one
    registered, then failed in generate with a TypeError or an IndexError."""
    if len(module.name) > MAX_NAME_CHARS:
        raise UserError(f"module {label}: name is {len(module.name)} characters, more than "
                        f"{MAX_NAME_CHARS} (it names files and GLSL functions)")
    needs = module.needs
    if not isinstance(needs, (set, frozenset)) or not all(isinstance(n, Need) for n in needs):
        raise UserError(f"module {label}: needs = {needs!r} must be a frozenset of "
                        f"shadergen.Need ({', '.join(n.name for n in Need)})")
    options = module.options
    if not isinstance(options, dict):
        raise UserError(f"module {label}: options = {options!r} must be a dict of variant "
                        "axis -> tuple of option names")
    for axis, choices in options.items():
        if not isinstance(choices, (tuple, list)) or not choices or \
                not all(isinstance(c, str) for c in choices):
            raise UserError(f"module {label}: options[{axis!r}] = {choices!r} must be a "
                            "non-empty tuple of option names (a string is not one)")
    if module.snippet_dir is not None and not isinstance(module.snippet_dir, (str, os.PathLike)):
        raise UserError(f"module {label}: snippet_dir = {module.snippet_dir!r} must be a "
                        "path (str or pathlib.Path)")
    view_params = getattr(module, "view_params", ())
    if not isinstance(view_params, tuple) or not all(isinstance(n, str) for n in view_params):
        raise UserError(f"module {label}: view_params = {view_params!r} must be a tuple of "
                        "param names")


def _check_text(label: str, what: str, text: object) -> None:
    """Text that lands in a GLSL comment: one line, no control characters."""
    if not isinstance(text, str):
        raise UserError(f"module {label}: {what} must be a string, got {text!r}")
    # C0, DEL and C1 controls (category Cc), Unicode line and paragraph separators (a
    # GLSL comment ends there in some editors), and the bidirectional overrides that
    # reorder what a reader sees (U+202A-U+202E, U+2066-U+2069)
    bad = [c for c in text if unicodedata.category(c) in ("Cc", "Zl", "Zp")
           or 0x202A <= ord(c) <= 0x202E or 0x2066 <= ord(c) <= 0x2069]
    if bad:
        raise UserError(f"module {label}: {what} contains a control character "
                        f"({bad[0]!r}); it is written into a GLSL comment")


def _check_param(label: str, owner: str, p: Param) -> None:
    if p.glsl_type not in COMPONENTS:
        raise UserError(f"module {label}: param {p.name} has type {p.glsl_type!r}; "
                        f"choose from: {', '.join(COMPONENTS)}")
    for bound in (p.low, p.high):
        if isinstance(bound, bool) or not isinstance(bound, (int, float)) or (
                isinstance(bound, int) and abs(bound) > FLOAT32_MAX) or math.isnan(bound):
            raise UserError(f"module {label}: param {p.name} has a bound {show(bound)} that "
                            "is not a number within float32 (inf is one)")
    if p.low > p.high:
        raise UserError(f"module {label}: param {p.name} has low {p.low} > high {p.high}")
    if not isinstance(p.kind, str) or p.kind not in PARAM_KINDS:
        raise UserError(f"module {label}: param {p.name} has kind {p.kind!r}; choose from: "
                        f"{', '.join(k for k in PARAM_KINDS if k)} (or leave it empty)")
    if PARAM_KINDS[p.kind].glsl_type not in ("", p.glsl_type):
        # a float 'direction' went through the view matrix: a numpy matmul error
        raise UserError(f"module {label}: param {p.name} of kind {p.kind} must be a "
                        f"{PARAM_KINDS[p.kind].glsl_type}, "
                        f"not a {p.glsl_type}")
    _check_text(label, f"param {p.name} meaning", p.meaning)
    _check_text(label, f"param {p.name} unit", p.unit)
    p.check(owner, p.default)


def _why_that_file(module: type[Module]) -> str:
    """Why the snippet has that name: its ``stem``, else its ``name``, never the Python
    file's (a module renamed to ``lambert`` looks for lambert.glsl); and the .glsl file
    a ``stem`` could name instead: the Python file's namesake, or the folder's only one."""
    if module.stem:
        return f" (its stem = {module.stem!r} names it)"
    folder = module.folder()
    there = sorted(p.stem for p in folder.glob("*.glsl")) if folder.is_dir() else []
    try:
        source = inspect.getsourcefile(module)
    except TypeError:  # a class made where there is no file
        source = None
    own = Path(source).stem if source else ""
    hint = own if own in there else (there[0] if len(there) == 1 else "")
    why = (f" (a snippet is named after the module's name = {module.name!r}, or its stem, "
           "not after the Python file")
    if hint:
        return f"{why}; {hint}.glsl is there: declare stem = {hint!r})"
    return f"{why}; declare stem = 'FILE' to read FILE.glsl)"


def _needs_snippet(module: type[Module]) -> bool:
    if issubclass(module, LightModule):
        return any(isinstance(c, Call) for c in module.calls())
    return True


def _check_light(module: type[LightModule], label: str) -> list[tuple[str, object]]:
    if not isinstance(module.ambient, bool):
        raise UserError(f"module {label}: ambient must be True or False")
    radiance = getattr(module, "radiance", None)
    if radiance is None:
        raise UserError(f"module {label} must declare radiance: a Call or a colour parameter")
    if module.ambient and module.to_light is not None:
        raise UserError(f"module {label}: an ambient light has no to_light")
    if not module.ambient and module.to_light is None:
        raise UserError(f"module {label} must declare to_light: a Call or a direction "
                        "parameter")
    uniforms = {p.name for p in module.params if p.uniform} | {d.name for d in module.derived}
    out: list[tuple[str, object]] = []
    for what, call in (("to_light", module.to_light), ("radiance", radiance),
                       ("specular_to_light", module.specular_to_light),
                       ("specular_radiance", module.specular_radiance)):
        if call is None:
            continue
        if isinstance(call, str):
            if call not in uniforms:
                raise UserError(f"module {label}: {what} = {call!r} names no uniform "
                                f"parameter; choose from: {', '.join(sorted(uniforms))}")
            continue
        if not isinstance(call, Call):
            raise UserError(f"module {label}: {what} must be a Call or a parameter name, "
                            f"got {call!r}")
        out.append((f"{what} function", call.function))
        for arg in call.args:
            if arg == "L" and what.endswith("to_light"):
                raise UserError(f"module {label}: to_light cannot take L, it makes it")
            own = {"lobe"} if what.startswith("specular") else {"k"} if module.samples else set()
            if arg not in FRAGMENT_ARGUMENTS and arg not in uniforms and arg not in own:
                raise UserError(f"module {label}: {what} {call.function} takes {arg!r}, "
                                "which is neither a fragment quantity ("
                                f"{', '.join(FRAGMENT_ARGUMENTS)}) nor a uniform parameter")
            if module.ambient and arg == "L":
                raise UserError(f"module {label}: an ambient light has no L")
    if (module.specular_to_light is None) != (module.specular_radiance is None):
        raise UserError(f"module {label}: declare specular_to_light and specular_radiance "
                        "together (a specular incidence is a direction and its radiance)")
    _check_form(module, label)
    if isinstance(module.samples, bool) or not isinstance(module.samples, int) or \
            not 0 <= module.samples <= 256:  # True reached the GLSL as a literal
        raise UserError(f"module {label}: samples = {module.samples!r} must be 0 to 256")
    for d in module.derived:
        for name in d.inputs:
            if name not in module.params_by_name():
                raise UserError(f"module {label}: derived {d.name} reads unknown param "
                                f"'{name}'")
            if module.params_by_name()[name].glsl_type != "float":
                raise UserError(f"module {label}: derived {d.name} reads param '{name}', a "
                                f"{module.params_by_name()[name].glsl_type}: its formula "
                                "reads float parameters only")
        _check_text(label, f"derived {d.name} meaning", d.meaning)
        width = COMPONENTS.get(d.glsl_type, 0)
        if not isinstance(d.components, tuple) or len(d.components) != width:
            raise UserError(f"module {label}: derived {d.name} ({d.glsl_type}) must give "
                            f"{width} component expressions")
        for text in d.components:
            check_expression(text, d.inputs, f"module {label}: derived {d.name}")
    return out


def _check_form(module: type[LightModule], label: str) -> None:
    """A light form (modules.LightModule.kind): options of its kind's axes, not all the
    defaults (that is the kind itself), and named by its spelling, so that the name
    and the options say the same light."""
    if not isinstance(module.kind, str):
        raise UserError(f"module {label}: kind = {module.kind!r} must be a light kind's name")
    given = module.form_options
    if not isinstance(given, tuple) or not all(
            isinstance(x, tuple) and len(x) == 2 and all(isinstance(y, str) for y in x)
            for x in given):
        raise UserError(f"module {label}: form_options = {given!r} must be a tuple of "
                        "(axis, option) pairs")
    if not module.kind:
        if given:
            raise UserError(f"module {label}: form_options without kind: name the kind "
                            "these options are a form of")
        return
    chosen = module.chosen_options()
    defaults = module.resolve_options(None)
    if chosen == defaults:
        raise UserError(f"module {label}: form_options {dict(given)} are the defaults of "
                        f"{module.kind}: that light is the kind itself")
    spelled = spelling(module.kind, chosen, defaults)
    if module.name != spelled:
        raise UserError(f"module {label}: a form of {module.kind} with "
                        f"{', '.join(f'{a}={o}' for a, o in chosen)} is named {spelled!r}, "
                        f"not {module.name!r}")


def _check_brdf(module: type[BrdfModule], label: str) -> list[tuple[str, object]]:
    if module.role not in ("diffuse", "specular"):
        raise UserError(f"{module.name}.role = {module.role!r} must be 'diffuse' or 'specular'")
    out: list[tuple[str, object]] = [("function", module.function)]
    if not isinstance(module.departures, tuple):
        raise UserError(f"module {label}: departures must be a tuple of sentences")
    for text in module.departures:
        _check_text(label, "departure", text)
    if module.view_function:
        out += [("view_function", module.view_function), ("view_type", module.view_type)]
        missing = [n.name for n in (Need.N, Need.V) if n not in module.needs]
        if missing:
            raise UserError(f"module {label}: view_function {module.view_function!r} takes N "
                            f"and V, but needs lacks {', '.join(missing)}")
        names = {p.name for p in module.params}
        for name in module.view_params:
            if name not in names:
                raise UserError(f"module {label}: view_params names unknown param '{name}'")
    if module.lobe_width is not None:
        lobe = module.lobe_width
        if not isinstance(lobe, Call) or any(a not in module.params_by_name() for a in lobe.args):
            raise UserError(f"module {label}: lobe_width must be a Call of the module's "
                            f"params, got {lobe!r}")
        out.append(("lobe_width function", lobe.function))
    return out


def _check_quantizer(module: type[QuantizerModule], label: str) -> None:
    names = {p.name for p in module.params}
    for part in ("diffuse_params", "specular_params"):
        for name in getattr(module, part):
            if name not in names:
                raise UserError(f"module {label}: {part} names unknown param '{name}'")
