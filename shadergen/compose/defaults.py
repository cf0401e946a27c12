"""The declared default of every uniform a pair has, for its manifest."""

from __future__ import annotations

from typing import Any

from ..maps import MAP_PARAMS
from ..material import ALPHA_PARAMS, COLOUR_PARAMS
from ..modules import Module
from .interface import Interface
from .plan import Plan


def _value(value: Any) -> Any:
    return [float(x) for x in value] if isinstance(value, tuple) else float(value)


def _module_default(module: type[Module], name: str) -> Any:
    params = module.params_by_name()
    if name in params:
        return _value(params[name].default)
    derived = next(d for d in module.derived if d.name == name)
    return _value(derived.value(module.name, *(params[i].default for i in derived.inputs)))


def defaults(p: Plan, io: Interface) -> dict[str, Any]:
    """Uniform name -> its default value (a list with one entry per light for arrays);
    ``NAME:inputs`` -> the default of each input of a derived uniform."""
    owners: dict[str, tuple[type[Module], int]] = {}
    for role, mod in (("diffuse", p.diffuse), ("specular", p.specular),
                      ("quantizer", p.quantizer)):
        if mod is not None:
            owners[role] = (mod, 0)
    for mod, count in p.lights:
        owners[mod.name] = (mod, count)
    out: dict[str, Any] = {}
    for v in io.uniforms:
        if v.param is None:
            continue
        owner, name = v.param
        if owner == "material":
            out[v.name] = _value({**COLOUR_PARAMS, **MAP_PARAMS, **ALPHA_PARAMS}[name].default)
            continue
        mod, count = owners[owner]
        value = _module_default(mod, name)
        out[v.name] = [value] * count if count > 1 else value
        derived = next((d for d in mod.derived if d.name == name), None)
        if derived is not None:  # the inputs' defaults, by input name (the feed names them)
            params = mod.params_by_name()
            out[f"{v.name}:inputs"] = {
                i: [_value(params[i].default)] * count if count > 1 else
                _value(params[i].default) for i in derived.inputs}
    return out
