"""Which light kinds, BRDFs and quantizers exist: the built-ins plus the user's own."""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import UserError, unknown_name
from .modules import IDENTIFIER, BrdfModule, LightModule, Module, Need, QuantizerModule
from .params import COMPONENTS

GLSL_RESERVED = frozenset(
    "attribute const uniform varying layout centroid flat smooth noperspective break continue "
    "do for while switch case default if else in out inout float int void bool true false "
    "invariant discard return mat2 mat3 mat4 vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 "
    "bvec4 sampler2D samplerCube struct precision highp mediump lowp main shade "
    "safeNormalize".split()
)


@dataclass(eq=False)
class Registry:
    lights: dict[str, type[LightModule]] = field(default_factory=dict)
    diffuse: dict[str, type[BrdfModule]] = field(default_factory=dict)
    specular: dict[str, type[BrdfModule]] = field(default_factory=dict)
    quantizers: dict[str, type[QuantizerModule]] = field(default_factory=dict)

    def register(self, module: type[Module], check_glsl: bool = True) -> type[Module]:
        """Add a module class (usable as a decorator). Its declaration is checked, and
        its snippets are compiled by glslang unless ``check_glsl`` is false (the
        built-ins are checked by ``validate --all`` instead)."""
        if not isinstance(module, type) or not issubclass(module, Module):
            raise UserError(f"{module!r} is not a LightModule, BrdfModule or QuantizerModule "
                            "subclass")
        _check_declaration(module)
        if check_glsl:
            from .snippet_check import check_module

            check_module(module)
        if issubclass(module, LightModule):
            table: dict = self.lights
        elif issubclass(module, BrdfModule):
            if module.role not in ("diffuse", "specular"):
                raise UserError(f"{module.name}.role = {module.role!r} must be "
                                "'diffuse' or 'specular'")
            table = self.diffuse if module.role == "diffuse" else self.specular
        elif issubclass(module, QuantizerModule):
            table = self.quantizers
        else:
            raise UserError(f"{module.__name__} is not a LightModule, BrdfModule or "
                            "QuantizerModule subclass")
        table[module.name] = module
        return module

    def light(self, name: str) -> type[LightModule]:
        return _pick(self.lights, "light", name)

    def brdf(self, role: str, name: str) -> type[BrdfModule]:
        return _pick(self.diffuse if role == "diffuse" else self.specular, role, name)

    def quantizer(self, name: str) -> type[QuantizerModule]:
        return _pick(self.quantizers, "quantizer", name)

    def light_order(self, name: str) -> int:
        return list(self.lights).index(name)


def _pick(table: dict, what: str, name: str):  # type: ignore[no-untyped-def]
    if not isinstance(name, str):
        raise UserError(f"{what} must be a name, got {name!r}")
    try:
        return table[name]
    except KeyError:
        raise unknown_name(what, name, table) from None


def _check_declaration(module: type[Module]) -> None:
    label = getattr(module, "__name__", repr(module))
    for attr in ("name", "title", "function"):
        if not isinstance(getattr(module, attr, None), str):
            raise UserError(f"module {label} must declare {attr} as a string")
    identifiers = [("name", module.name)]
    if module.function or not issubclass(module, QuantizerModule):
        identifiers.append(("function", module.function))
    if issubclass(module, LightModule) and not module.ambient:
        identifiers.append(("radiance_function", getattr(module, "radiance_function", None)))
    if issubclass(module, QuantizerModule):
        identifiers += [("diffuse_function", module.diffuse_function),
                        ("specular_function", module.specular_function)]
    if issubclass(module, BrdfModule) and module.view_function:
        identifiers += [("view_function", module.view_function),
                        ("view_type", module.view_type)]
        _check_view(module, label)
    identifiers += [(f"param {p.name}", p.name) for p in module.params]
    identifiers += [(f"uniform {u.name}", u.name) for u in module.uniforms()]
    for axis, choices in module.options.items():
        identifiers += [(f"variant axis {axis}", axis)]
        identifiers += [(f"{axis} option {c}", c) for c in choices]
    for what, ident in identifiers:
        if not isinstance(ident, str) or not IDENTIFIER.match(ident) or ident in GLSL_RESERVED \
                or ident.startswith("gl_") or "__" in ident:
            raise UserError(f"module {label}: {what} = {ident!r} is not a valid GLSL identifier "
                            "(letters, digits and single underscores, starting with a letter)")
    for p in module.params:
        if p.glsl_type not in COMPONENTS:
            raise UserError(f"module {label}: param {p.name} has type {p.glsl_type!r}; "
                            f"choose from: {', '.join(COMPONENTS)}")
        p.check(module.name, p.default)
    if issubclass(module, QuantizerModule):
        names = {p.name for p in module.params}
        for part in ("diffuse_params", "specular_params"):
            for name in getattr(module, part):
                if name not in names:
                    raise UserError(f"module {label}: {part} names unknown param '{name}'")
        paths = [module.part_path("diffuse"), module.part_path("specular")]
    else:
        paths = module.snippet_paths(module.resolve_options(None))
        for axis, choices in module.options.items():
            paths += module.snippet_paths(tuple((a, c) for a in [axis] for c in choices))
    for path in paths:
        if not path.is_file():
            raise UserError(f"module {label}: snippet file {path} does not exist")


def _check_view(module: type[BrdfModule], label: str) -> None:
    """A view function takes N and V: the module must need both, and its view_params
    must be params of its own."""
    missing = [n.name for n in (Need.N, Need.V) if n not in module.needs]
    if missing:
        raise UserError(f"module {label}: view_function {module.view_function!r} takes N and V, "
                        f"but needs lacks {', '.join(missing)}")
    names = {p.name for p in module.params}
    for name in module.view_params:
        if name not in names:
            raise UserError(f"module {label}: view_params names unknown param '{name}'")


def _builtin() -> Registry:
    from .lights import BUILTIN_LIGHTS
    from .materials import BUILTIN_DIFFUSE, BUILTIN_QUANTIZERS, BUILTIN_SPECULAR

    registry = Registry()
    for module in (*BUILTIN_LIGHTS, *BUILTIN_DIFFUSE, *BUILTIN_SPECULAR, *BUILTIN_QUANTIZERS):
        registry.register(module, check_glsl=False)
    return registry


#: the registry every API call uses unless given another one
DEFAULT_REGISTRY = _builtin()


def register(module: type[Module]) -> type[Module]:
    """Register a user module in the default registry (also a class decorator).

    Registering a name again replaces the earlier module of that name."""
    return DEFAULT_REGISTRY.register(module)
