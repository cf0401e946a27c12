"""The fragment shader's code as data: which snippets, which calls, in which order.

Nothing here writes GLSL syntax: calls are :class:`Expr` trees of names, and the
template (``templates/fragment.glsl.j2``) spells them. The BRDF of a pair is
written once: inline in ``main`` when a single light (or one loop) evaluates it,
else as ``shade()``, which each light calls. Which statement declares ``L``, ``H`` and
``color`` and which assigns them is decided here too (:func:`_sequence`), so that the
template only spells what each evaluation says. The data it builds is :mod:`.code`.
"""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

from ..glsl import library_for
from ..maps import METALLIC_ROUGHNESS
from ..modules import VECTOR_ORDER, BrdfModule, Call, LightModule, Module, Need
from ..templating import read_snippet
from .code import Block, Brdf, Expr, Fragment, Light, Snippet, Term, View, call, ref
from .plan import Plan, takes_specular

#: what each fragment quantity is called in main() and shade()
NAMES = {Need.N: "N", Need.TANGENT: "T", Need.L: "L", Need.V: "V", Need.H: "H",
         Need.POSITION: "vPosition", Need.TEXCOORD: "vTexcoord"}
_ARGUMENT_NAMES = {"P": "vPosition", "N": "N", "T": "T", "V": "V", "L": "L", "uv": "vTexcoord"}


def origin(path: Path) -> str:
    """``materials/lambert.glsl`` for built-ins, the file name for user modules."""
    parts = path.parts
    for folder in ("lights", "materials", "templates"):
        if folder in parts:
            i = len(parts) - 1 - parts[::-1].index(folder)
            return "/".join(parts[i:])
    return path.name


def _snippets(p: Plan) -> list[Snippet]:
    precision = p.spec.precision
    out: list[Snippet] = []

    def add(title: str, paths: list[Path]) -> None:
        # a file two light kinds share (a bounded kind reads its unbounded kind's) once
        seen = {s.origin for s in out}
        out.extend(Snippet(title, origin(path), read_snippet(path)) for path in paths
                   if origin(path) not in seen)

    for mod, _ in p.lights:
        add(f"{mod.title} light", mod.snippet_paths((), precision))
        if p.lit and takes_specular(p.specular) and mod.specular_to_light is not None:
            # an extended light's specular incidence, where a term takes it
            add(f"{mod.title} light", mod.specular_paths())
    if (term := p.reflects_ambient) is not None:
        add(f"{term.title} under an ambient light",
            [term.folder() / f"{term.stem or term.name}_ambient.glsl"])
    if p.lit:
        for mod, options in ((p.diffuse, p.diffuse_options), (p.specular, p.specular_options)):
            if mod is not None:
                label = f"{mod.title} {mod.role}"
                if options:
                    label += " (" + ", ".join(f"{a}: {o}" for a, o in options) + ")"
                add(label, mod.snippet_paths(options, precision))
        spec = p.specular
        if spec is not None and spec.lobe_width is not None and any(
                m.specular_to_light for m, _ in p.incident):
            add(f"{spec.title} lobe width", [spec.folder() / f"{spec.stem or spec.name}_lobe.glsl"])
        q = p.quantizer
        if q is not None:
            for part, present in (("diffuse", p.diffuse), ("specular", p.specular)):
                if present:
                    add(f"{q.title} {part}", q.part_paths(part, precision))
    return out


def _light_arg(mod: Module, arg: str, index: int | str | None) -> Expr:
    if arg in _ARGUMENT_NAMES:
        return ref(_ARGUMENT_NAMES[arg])
    return ref(mod.uniform_name(arg), index)


def _light_expr(mod: LightModule, what: Call | str, index: int | str | None) -> Expr:
    if isinstance(what, str):
        return ref(mod.uniform_name(what), index)
    return call(what.function, *(_light_arg(mod, a, index) for a in what.args))


def _view_call(mod: type[BrdfModule]) -> Expr:
    return call(mod.view_function, ref("N"), ref("V"),
                *(ref(mod.uniform_name(n)) for n in mod.view_params))


def parameter_names(function: str, sources: list[str]) -> set[str] | None:
    """The parameter names of ``function``'s definition in ``sources`` (None: not found)."""
    pattern = re.compile(rf"^\s*\w+\s+{re.escape(function)}\s*\(([^)]*)\)\s*(?:\{{|$)", re.M)
    for source in sources:
        m = pattern.search(source)
        if m:
            return {part.split()[-1] for part in m.group(1).split(",") if part.split()}
    return None


def _brdf_call(mod: type[BrdfModule], loops: bool, sources: list[str], kd: Expr) -> Expr:
    # the vectors the module needs, in VECTOR_ORDER, but one its function does not take: a
    # module with a view function may read V there alone (Oren-Nayar's view holds the
    # view its lobe sees), and its function then has no V
    takes = parameter_names(mod.function, sources) if mod.view_function else None
    args = [ref(NAMES[n]) for n in VECTOR_ORDER if n in mod.needs
            and (takes is None or NAMES[n] in takes)]
    if mod.view_function:
        args.append(ref(f"view{mod.prefix()}") if loops else _view_call(mod))
    if mod.coloured():
        args.append(kd)  # its base colour
    in_view = set(mod.view_params)
    # each uniform by its declared name (a derived one has no parameter: it was u<Prefix>)
    args += [ref(f"u{mod.prefix()}{u.name}") for u in mod.uniforms()
             if u.kind == "derived" or u.param not in in_view]
    return call(mod.function, *args)


def _terms(p: Plan, kd: Expr, sources: list[str]) -> tuple[Term, ...]:
    q = p.quantizer
    terms = []
    for mod, colour, part in ((p.diffuse, kd, "diffuse"), (p.specular, ref("uKs"), "specular")):
        if mod is None:
            continue
        value = _brdf_call(mod, p.spec.light_loops, sources, kd)
        if q is not None:
            names = q.diffuse_params if part == "diffuse" else q.specular_params
            fn = q.diffuse_function if part == "diffuse" else q.specular_function
            value = call(fn, value, *(ref(q.uniform_name(n)) for n in names))
        # a coloured term is its own colour: nothing multiplies it
        terms.append(Term(None if mod.coloured() else colour, value, f"{mod.title} {mod.role}"))
    return tuple(terms)


def fragment(p: Plan, output_sources: tuple[str, ...] | list[str] = ()) -> Fragment:
    """``output_sources``: the output stage's snippets, whose library names count too."""
    loops = p.spec.light_loops
    kd_source = p.kd_source
    kd_main = kd_source if kd_source not in (None, "uniform") else None
    kd = ref("uKd") if kd_source == "uniform" else ref("Kd")
    step = p.spec.light_step
    evaluations = sum(step + n % step if p.loop(n) else n for _, n in p.incident) \
        if p.lit else 0
    inline = evaluations == 1 or p.extended
    brdf: Brdf | None = None
    views: tuple[View, ...] = ()
    snippets = _snippets(p)
    map_locals = _map_locals(p)
    if p.lit:
        half = any(Need.H in m.needs for m in p.terms)
        if loops:
            views = tuple(View(m.view_type, f"view{m.prefix()}", _view_call(m),
                               f"the {m.title} terms that do not depend on the light")
                          for m in p.terms if m.view_function)
        params: tuple[tuple[str, str], ...] = ()
        if not inline:
            # T only where a term reads it (a normal map's frame reads it in main alone)
            terms_read = set().union(*(m.needs for m in p.terms))
            names = [NAMES[n] for n in (Need.N, Need.TANGENT, Need.L, Need.V) if n in p.needs
                     and (n != Need.TANGENT or n in terms_read)]
            params = tuple(("vec3", n) for n in names)
            if kd_main is not None:
                params += (("vec3", "Kd"),)
            params += tuple((v.type, v.var) for v in views)
        title = " + ".join(f"{m.title} {m.role}" for m in p.terms)
        if p.quantizer is not None:
            title += f", {p.quantizer.title}"
        terms = _terms(p, kd, [sn.source for sn in snippets])
        for uniform, local in map_locals:
            terms = tuple(replace(t, value=t.value.substitute(uniform, ref(local)))
                          for t in terms)
            views = tuple(replace(v, value=v.value.substitute(uniform, ref(local)))
                          for v in views)
        if not inline:  # shade() takes the locals its terms read
            read = set().union(*(t.value.names() for t in terms))
            params += tuple(("float", local) for _, local in map_locals if local in read)
        brdf = Brdf(terms, half, params, title)
    response = _ambient_response(p, kd, map_locals)
    blocks = []
    for mod, count in p.lights:
        title = f"{mod.title} light" + ("s" if count > 1 else "")
        if mod.ambient:
            emits = response is not None and not any(b.ambient for b in blocks)
            blocks.append(Block(title, ambient=tuple(
                _light_expr(mod, mod.radiance, i if count > 1 else None) for i in range(count)),
                response=response, emits=emits, occluded="occlusion" in p.maps))
            continue
        loop = p.loop(count)
        step = p.spec.light_step if loop else 1
        lights = []
        for i in range(step if loop else count):
            index: int | str | None = (f"i + {i}" if i else "i") if loop else \
                i if count > 1 else None
            assert mod.to_light is not None
            to_light = _light_expr(mod, mod.to_light, index)
            direct = isinstance(mod.to_light, str)
            L = to_light if direct else ref("L")
            shade = None
            if brdf is not None and brdf.params:
                shade = call("shade", *(L if name == "L" else ref(name)
                                        for _, name in brdf.params))
            radiance = _light_expr(mod, mod.radiance, index).substitute("L", L)
            terms: tuple[Term, ...] = ()
            if brdf is not None and p.extended:
                lights += _extended(p, mod, index, brdf)
                continue
            if brdf is not None and shade is None:
                terms = tuple(replace(t, value=t.value.substitute("L", L)) for t in brdf.terms)
            lights.append(Light(None if direct else to_light, L, radiance, shade, terms,
                                brdf is not None and brdf.half_vector))
        passes = count - count % step
        blocks.append(Block(title, loop=passes if loop else 0, step=step,
                            lights=tuple(lights)))
        if passes < count:  # the lights after the loop's last pass, unrolled
            first = lights[:len(lights) // step]
            blocks.append(Block(f"{title} after the loop", lights=tuple(
                _at(light, i) for i in range(passes, count) for light in first)))
    named = {"safeNormalize"} if p.needs & {Need.N, Need.V, Need.TANGENT, Need.H} else set()
    named.add("MAX_VALUE")  # main clamps the output (inf past the largest float)
    if "normal" in p.maps:
        named.add("tangentNormal" if p.tangent_frame else "perturbNormal")
    library = library_for([s.source for s in snippets] + list(output_sources)
                          + [" ".join(sorted(named))],
                          p.spec.precision)
    sequenced, writes_color = _sequence(tuple(blocks))
    return Fragment(library, tuple(snippets), brdf, views, sequenced, kd_main, writes_color,
                    p.maps, map_locals, p.alpha_mode, p.alpha_texture, p.tangent_frame,
                    tuple((name, p.texcoord(name)) for name in p.maps))


def _map_locals(p: Plan) -> tuple[tuple[str, str], ...]:
    """The uniforms a metallic-roughness map turns into main's locals (the factors times
    the texels), as (uniform, local): those its term reads where it is lit, else those
    its reflection of the ambient lights reads."""
    if METALLIC_ROUGHNESS not in p.maps or p.specular is None:
        return ()
    names = ("roughness", "metallic") if p.lit else p.specular.ambient_params
    return tuple((p.specular.uniform_name(name), name) for name in names)


def _ambient_response(p: Plan, kd: Expr, map_locals: tuple[tuple[str, str], ...]
                      ) -> Expr | None:
    """The call of what a coloured term reflects of an ambient light per unit of its
    irradiance (metallicRoughnessAmbient(Kd, metallic)), or None (the course's Ka)."""
    term = p.reflects_ambient
    if term is None:
        return None
    locals_ = dict(map_locals)
    return call(term.ambient_function, kd, *(
        ref(locals_.get(term.uniform_name(n), term.uniform_name(n)))
        for n in term.ambient_params))


def _sequence(blocks: tuple[Block, ...]) -> tuple[tuple[Block, ...], bool]:
    """Which statement declares ``color``, ``L`` and ``H`` and which assigns them, in the
    order main writes the blocks; and whether main ends by writing ``color`` out. A pair
    with one contribution (one ambient or one incident light, unrolled, not sampled)
    writes it straight out, with no ``color`` at all. A loop body and a sum over samples
    declare their own ``L`` and ``H`` (their own scope); ``color`` is declared once."""
    lights = [light for b in blocks for light in b.lights]
    single = (len(blocks) == 1 and not blocks[0].loop and not any(x.samples for x in lights)
              and len(blocks[0].ambient) + len(lights) == 1)
    color = declared_L = declared_H = False
    out = []
    for block in blocks:
        if block.ambient:
            out.append(replace(block, into="output" if single else "add" if color
                               else "declare"))
            color = True
            continue
        if block.loop:
            out.append(replace(block, declares_color=not color, lights=_body(block.lights)))
            color = True
            continue
        done = []
        for light in block.lights:
            if light.samples:
                done.append(replace(light, declares_color=not color))
            else:
                done.append(replace(light, declares_L=not declared_L, declares_H=not declared_H,
                                    into="output" if single else "add" if color
                                    else "declare"))
                declared_L |= light.to_light is not None
                declared_H |= bool(light.terms) and light.half
            color = True
        out.append(replace(block, lights=tuple(done)))
    return tuple(out), not single


def _body(lights: tuple[Light, ...]) -> tuple[Light, ...]:
    """A loop body's evaluations: each adds to ``color``; ``L`` and ``H`` are declared
    at their first assignment in the body."""
    out = []
    declared_L = declared_H = False
    for light in lights:
        out.append(replace(light, declares_L=not declared_L, declares_H=not declared_H))
        if not light.samples:
            declared_L |= light.to_light is not None
            declared_H |= bool(light.terms) and light.half
    return tuple(out)


def _indexed(e: Expr, index: int) -> Expr:
    """``e`` with the loop index ``i`` replaced by the constant ``index``."""
    if e.args is None:
        return replace(e, index=index) if e.index == "i" else e
    return replace(e, args=tuple(_indexed(a, index) for a in e.args))


def _at(light: Light, index: int) -> Light:
    """A loop body's evaluation of light ``i``, written for light ``index``."""
    return replace(light, to_light=light.to_light and _indexed(light.to_light, index),
                   L=_indexed(light.L, index), radiance=_indexed(light.radiance, index),
                   shade=light.shade and _indexed(light.shade, index),
                   terms=tuple(replace(t, value=_indexed(t.value, index))
                               for t in light.terms))


def _area_expr(mod: LightModule, what: Call, index: int | str | None, lobe: Expr | None) -> Expr:
    """A call of an extended light: ``lobe`` is the term's width, ``k`` the sample index."""
    def arg(a: str) -> Expr:
        if a == "lobe" and lobe is not None:
            return lobe
        return ref("k") if a == "k" else _light_arg(mod, a, index)
    return call(what.function, *(arg(a) for a in what.args))


def _extended(p: Plan, mod: type[LightModule], index: int | str | None, brdf: Brdf
              ) -> list[Light]:
    """The evaluations of one light in a pair with extended lights, the BRDF in place: one
    per incidence (the specular term apart where it takes the light's specular one), or
    one summed over the light's samples."""
    assert isinstance(mod.to_light, (Call, str))
    L = ref("L") if isinstance(mod.to_light, Call) else _light_expr(mod, mod.to_light, index)
    to_light = None if isinstance(mod.to_light, str) else _area_expr(mod, mod.to_light, index,
                                                                       None)
    radiance = (_light_expr(mod, mod.radiance, index) if isinstance(mod.radiance, str)
                else _area_expr(mod, mod.radiance, index, None)).substitute("L", L)

    def place(terms: tuple[Term, ...]) -> tuple[Term, ...]:
        return tuple(replace(t, value=t.value.substitute("L", L)) for t in terms)

    spec = p.specular
    if spec is None or spec.lobe_width is None or mod.specular_to_light is None:
        return [Light(to_light, L, radiance, None, place(brdf.terms), brdf.half_vector,
                      mod.samples)]
    assert mod.specular_radiance is not None
    lobe = call(spec.lobe_width.function,
                *(ref(spec.uniform_name(a)) for a in spec.lobe_width.args))
    split = 1 if p.diffuse is not None else 0
    out = []
    if split:
        out.append(Light(to_light, L, radiance, None, place(brdf.terms[:split]),
                         Need.H in p.diffuse.needs))  # type: ignore[union-attr]
    out.append(Light(_area_expr(mod, mod.specular_to_light, index, lobe), L,
                     _area_expr(mod, mod.specular_radiance, index, lobe).substitute("L", L),
                     None, place(brdf.terms[split:]), Need.H in spec.needs))
    return out
