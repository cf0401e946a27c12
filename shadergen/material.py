"""A material: which diffuse/specular/toon terms (structure) and their values."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from . import api_checks
from .errors import UserError, show, type_name, unknown_name
from .modules import BrdfModule, QuantizerModule, camel
from .params import INF_PARAM_RANGE, Param, Value
from .registry import DEFAULT_REGISTRY, Registry

KD_SOURCES = ("uniform", "texture", "vertex")

COLOUR_PARAMS = {
    "ka": Param("ka", "vec3", (1.0, 1.0, 1.0), *INF_PARAM_RANGE, "ambient colour Ka"),
    "kd": Param("kd", "vec3", (0.8, 0.8, 0.8), *INF_PARAM_RANGE, "diffuse colour Kd"),
    "ks": Param("ks", "vec3", (1.0, 1.0, 1.0), *INF_PARAM_RANGE, "specular colour Ks"),
}


@dataclass(frozen=True)
class Term:
    """One BRDF of a material: the module, its checked parameters, its formula variants."""

    module: type[BrdfModule]
    params: Mapping[str, Value]
    options: tuple[tuple[str, str], ...]

    @property
    def structure(self) -> tuple[str, tuple[tuple[str, str], ...]]:
        return (self.module.name, self.options)


@dataclass(frozen=True)
class MaterialStructure:
    """What decides the GLSL text of a material (the cache key's part)."""

    diffuse: tuple[str, tuple[tuple[str, str], ...]] | None
    specular: tuple[str, tuple[tuple[str, str], ...]] | None
    quantizer: str | None
    kd_source: str


@dataclass(frozen=True)
class Material:
    """Build with :func:`material`; every value here has been checked."""

    diffuse: Term | None
    specular: Term | None
    quantizer: type[QuantizerModule] | None
    quantizer_params: Mapping[str, Value]
    colours: Mapping[str, Value]
    kd_source: str = "uniform"
    texture: str | None = None
    registry: Registry = field(default=DEFAULT_REGISTRY, compare=False, repr=False)

    @property
    def structure(self) -> MaterialStructure:
        return MaterialStructure(
            self.diffuse.structure if self.diffuse else None,
            self.specular.structure if self.specular else None,
            self.quantizer.name if self.quantizer else None,
            self.kd_source,
        )

    def uniform_values(self) -> dict[str, Any]:
        """Every material uniform's value by GLSL name (the program ignores those it lacks)."""
        values: dict[str, Any] = {f"u{camel(k)}": v for k, v in self.colours.items()}
        for term in (self.diffuse, self.specular):
            if term is not None:
                for suffix, v in term.module.uniform_values(term.params).items():
                    values[f"u{term.module.prefix()}{suffix}"] = v
        if self.quantizer is not None:
            for suffix, v in self.quantizer.uniform_values(self.quantizer_params).items():
                values[f"u{self.quantizer.prefix()}{suffix}"] = v
        return values

    def with_params(self, **changes: object) -> Material:
        """A copy with parameter values changed (the structure, so the key, stays)."""
        diffuse, specular = self.diffuse, self.specular
        qparams = dict(self.quantizer_params)
        colours = dict(self.colours)
        for name, value in changes.items():
            if name in COLOUR_PARAMS:
                colours[name] = COLOUR_PARAMS[name].check("material", value)
            elif diffuse and name in diffuse.module.params_by_name():
                diffuse = _term(diffuse.module, {**diffuse.params, name: value}, dict(diffuse.options))
            elif specular and name in specular.module.params_by_name():
                specular = _term(specular.module, {**specular.params, name: value},
                                 dict(specular.options))
            elif self.quantizer and name in self.quantizer.params_by_name():
                qparams[name] = value
            else:
                raise UserError(f"material has no parameter '{name}'")
        if self.quantizer:
            qparams = self.quantizer.resolve_params(qparams)
        return Material(diffuse, specular, self.quantizer, qparams, colours, self.kd_source,
                        self.texture, self.registry)


def _term(module: type[BrdfModule], params: Mapping[str, object],
          options: Mapping[str, str] | None) -> Term:
    values = module.resolve_params(params)
    module.check_params(values)
    return Term(module, values, module.resolve_options(options))


def material(
    diffuse: str | None = "lambert",
    specular: str | None = None,
    *,
    toon: bool | str = False,
    ka: object = None,
    kd: object = None,
    ks: object = None,
    kd_source: str = "uniform",
    texture: str | None = None,
    diffuse_params: Mapping[str, object] | None = None,
    specular_params: Mapping[str, object] | None = None,
    toon_params: Mapping[str, object] | None = None,
    diffuse_options: Mapping[str, str] | None = None,
    specular_options: Mapping[str, str] | None = None,
    registry: Registry = DEFAULT_REGISTRY,
) -> Material:
    """A checked material. ``toon=True`` (or a quantizer name) adds the toon steps.

    ``texture`` is an image path and implies ``kd_source="texture"``.
    """
    # argument checks: a wrong type is a UserError naming the argument
    diffuse = api_checks.check_name_argument(diffuse, "material(diffuse)")
    specular = api_checks.check_name_argument(specular, "material(specular)")
    if not isinstance(toon, str):
        toon = api_checks.check_bool_argument(toon, "material(toon)")
    kd_source = api_checks.check_name_argument(kd_source, "material(kd_source)",
                                               allow_none=False) or "uniform"
    texture = api_checks.check_texture_argument(texture, "material(texture)")
    diffuse_params, specular_params, toon_params, diffuse_options, specular_options = (
        api_checks.check_mapping_argument(value, f"material({name})") for name, value in (
            ("diffuse_params", diffuse_params), ("specular_params", specular_params),
            ("toon_params", toon_params), ("diffuse_options", diffuse_options),
            ("specular_options", specular_options)))
    api_checks.check_registry_argument(registry, "material(registry)")
    if texture is not None:
        kd_source = "texture"
    if kd_source not in KD_SOURCES:
        raise unknown_name("kd source", str(kd_source), KD_SOURCES)
    d = _term(registry.brdf("diffuse", diffuse), diffuse_params or {}, diffuse_options) \
        if diffuse else None
    s = _term(registry.brdf("specular", specular), specular_params or {}, specular_options) \
        if specular else None
    for role, term, given in (("diffuse", d, diffuse_params or diffuse_options),
                              ("specular", s, specular_params or specular_options)):
        if term is None and given:
            raise UserError(f"{role} parameters given but the material has no {role} term")
    q = None
    if toon:
        q = registry.quantizer("toon" if toon is True else str(toon))
    elif toon_params:
        raise UserError("toon parameters given but the material has no toon")
    qparams = q.resolve_params(toon_params or {}) if q else {}
    colours = {}
    for name, given_value in (("ka", ka), ("kd", kd), ("ks", ks)):
        param = COLOUR_PARAMS[name]
        colours[name] = param.check("material", param.default if given_value is None
                                    else given_value)
    if d is None and kd_source != "uniform":
        raise UserError(f"kd_source = '{kd_source}' needs a diffuse term")
    return Material(d, s, q, qparams, colours, kd_source, texture, registry)


def check_material_argument(material: object, argument: str = "material"
                            ) -> Material | MaterialStructure:
    """A Material (from ``material(...)``) or a MaterialStructure."""
    if isinstance(material, (Material, MaterialStructure)):
        return material
    hint = f"; build one with material({material!r})" if isinstance(material, str) else \
        "; build one with material(...)"
    raise UserError(f"{argument} = {show(material)} must be a Material, not "
                    f"{type_name(material)}{hint}")
