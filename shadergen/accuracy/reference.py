"""The float64 reference of a whole composed pair, from each module's ``reference``.

The harness knows no model: it asks each light module for (L, radiance) and
each BRDF module for D or S, and sums them as the fragment template does:
colour = sum over lights of radiance (Kd D + Ks S), plus Ka x ambient.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from shadergen.lightset import Light
from shadergen.material import Material, Term
from shadergen.materials._reference import unit_or_zero
from shadergen.modules import Need

from . import contract, hooks
from .budget import MEDIUMP, Precision
from .inputs import Group


@dataclass
class LightTerms:
    """One incident light at every sample: its radiance and the material's D and S."""

    radiance: np.ndarray  # (n, 3)
    L: np.ndarray  # (n, 3)
    D: np.ndarray | None  # (n,) before any toon step
    S: np.ndarray | None  # (n,), or (n, 3) for a coloured term


@dataclass
class Terms:
    """Everything the reference colour is made of, at exact (or perturbed) inputs."""

    P: np.ndarray
    N: np.ndarray
    V: np.ndarray
    #: the unit tangent (n, 3), perpendicular to N (a BRDF that needs it gets it)
    T: np.ndarray
    ambient: np.ndarray  # (n, 3): Ka x the ambient colours
    lights: list[LightTerms]


def reference_of(module: type) -> Callable[..., Any]:
    """A module's float64 ``reference`` (hooks.py: a UserError naming a module that
    declares none)."""
    return hooks.reference(module)


def tangent(module: type, T: np.ndarray) -> dict[str, np.ndarray]:
    """``{"T": T}`` for a module that needs the tangent (its hooks take ``T=``), else
    nothing: a module without the need is called as it always was."""
    return {"T": T} if Need.TANGENT in getattr(module, "needs", ()) else {}


def base_colour(module: type, kd: np.ndarray, n: int) -> dict[str, np.ndarray]:
    """``{"base": Kd per sample}`` for a coloured term (BrdfModule.returns "vec3"), whose
    hooks take its base colour, else nothing."""
    return {"base": np.broadcast_to(kd, (n, 3))} if coloured(module) else {}


def coloured(module: type) -> bool:
    return getattr(module, "returns", "float") == "vec3"


def term_value(term: Term, N: np.ndarray, L: np.ndarray, V: np.ndarray,
               precision: str, T: np.ndarray, kd: np.ndarray) -> np.ndarray:
    """The term's D or S (n,), or its colour (n, 3) for a coloured term."""
    ref = reference_of(term.module)
    n = len(N)
    value = contract.call(term.module, "reference", ref, N, L, V, options=dict(term.options),
                          precision=precision, **tangent(term.module, T),
                          **base_colour(term.module, kd, n), **term.params)
    return contract.values(term.module, "reference", value, n,
                           3 if coloured(term.module) else None)


def _incident(module: type, given: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """A light reference's (L, radiance), each (n, 3)."""
    if not (isinstance(given, tuple) and len(given) == 2):
        return contract.values(module, "reference (L, radiance)", given, n, 6), \
            np.zeros((n, 3))  # raises for a user module: not a pair
    L, radiance = given
    return (contract.values(module, "reference's L", L, n, 3),
            contract.values(module, "reference's radiance", radiance, n, 3))


def terms(group: Group, precision: str, *, dP: np.ndarray | None = None,
          dN: np.ndarray | None = None, dV: np.ndarray | None = None,
          dL: np.ndarray | None = None, dT: np.ndarray | None = None) -> Terms:
    """The reference's parts for ``group``; ``d*`` perturb the camera-space position,
    the unit normal, view, light and tangent vectors (what the tolerance explores)."""
    P = group.camera_positions()
    if dP is not None:
        P = P + dP
    N = unit_or_zero(group.camera_normals())
    if dN is not None:
        N = N + dN
    V = -unit_or_zero(P)
    if dV is not None:
        V = V + dV
    T = unit_or_zero(group.camera_tangents())
    if dT is not None:
        T = T + dT
    m = group.material
    n = len(P)
    ka = np.asarray(m.colours["ka"], dtype=np.float64)
    kd = np.asarray(m.colours["kd"], dtype=np.float64)
    ambient = np.zeros((n, 3))
    lights: list[LightTerms] = []
    reflects = reflects_ambient(m)
    for light in group.lights:
        ref = reference_of(light.module)
        if light.module.ambient:
            E = contract.values(light.module, "reference", contract.call(
                light.module, "reference", ref, P, light.params), n, 3)
            ambient += ka * E if reflects is None else E * reflects.module.ambient_reference(
                kd, **{k: reflects.params[k] for k in reflects.module.ambient_params})
            continue
        if extended(light.module):
            D, S, L, radiance = _integrated(group, light, N, V, T, precision)
        else:
            L, radiance = _incident(light.module, contract.call(
                light.module, "reference", ref, P, light.params), n)
            if dL is not None:
                L = L + dL
            D = term_value(m.diffuse, N, L, V, precision, T, kd) if m.diffuse else None
            S = term_value(m.specular, N, L, V, precision, T, kd) if m.specular else None
        if precision == "mediump":
            # fp16 saturates: the guards stop radiance, D and S at 65504 (MAX_VALUE)
            radiance = np.minimum(radiance, MEDIUMP.max)
            D = None if D is None else np.minimum(D, MEDIUMP.max)
            S = None if S is None else np.minimum(S, MEDIUMP.max)
        lights.append(LightTerms(radiance, L, D, S))
    if reflects is not None and any(light.module.ambient for light in group.lights):
        ambient += ka  # its Ka is its emission, added once
    return Terms(P, N, V, T, ambient, lights)


def reflects_ambient(m: Material) -> Term | None:
    """The coloured term that reflects an ambient light by its own function (its Ka then
    its emission), or None (Ka x the ambient colour)."""
    s = m.specular
    return s if s is not None and getattr(s.module, "ambient_function", "") else None


def extended(module: type) -> bool:
    """An extended light: its reference is quadrature nodes over the emitter."""
    return bool(getattr(module, "samples", 0) or getattr(module, "specular_to_light", None))


def kinks(m: Material, N: np.ndarray, V: np.ndarray, rows: slice = slice(None)
          ) -> list[tuple[np.ndarray, np.ndarray]]:
    """The planes c.L = value across which the material's terms are not smooth in L (a
    BRDF's optional ``kinks(N, V, **params)``), where an integral over L is cut; with
    ``rows``, for those of the fragments whose N and V are given."""
    out = []
    for term in (m.diffuse, m.specular):
        hook = getattr(term.module, "kinks", None) if term is not None else None
        if hook is not None:
            out += hook(N, V, **_params_of(term, rows))
    return out


#: quadrature nodes (fragments x nodes per fragment) an extended light's reference holds
#: at once. At its peak it keeps a few dozen float64 arrays of that many values (the
#: light's rule, then the BRDF's temporaries), so 2^20 nodes bound it near 1 GiB: a
#: doubled rule over 64 fragments is 18 million nodes, 13 GiB at once
#: (tests/test_rect_lights.py: test_reference_converges)
NODES_AT_ONCE = 1 << 20


def _params_of(term: Term, rows: slice) -> dict[str, Any]:
    """A term's parameters at some of the fragments (a per-fragment array is cut)."""
    return {name: (np.asarray(v)[rows] if np.ndim(v) else v) for name, v in term.params.items()}


def _integrated(group: Group, light: Light, N: np.ndarray, V: np.ndarray, T: np.ndarray,
                precision: str
                ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]:
    """D and S integrated over an extended light's nodes, with the light's colour as the
    radiance; L: the nodes' mean direction. The fragments go in runs of about
    NODES_AT_ONCE nodes, each run's length set by the nodes per fragment of the last."""
    ref = reference_of(light.module)
    P = group.camera_positions()
    parts: list[tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]] = []
    start, run = 0, 1
    while start < len(P):
        rows = slice(start, min(start + run, len(P)))
        nodes = contract.call(light.module, "reference", ref, P[rows], light.params, N=N[rows],
                              planes=kinks(group.material, N[rows], V[rows], rows))
        parts.append(_integrated_rows(group.material, nodes, N[rows], V[rows], T[rows],
                                      rows, precision))
        start = rows.stop
        run = max(1, NODES_AT_ONCE // max(1, np.shape(nodes[1])[1]))

    def joined(i: int) -> np.ndarray | None:
        return None if parts[0][i] is None else np.concatenate([q[i] for q in parts])
    L, radiance = joined(2), joined(3)
    assert L is not None and radiance is not None
    return joined(0), joined(1), L, radiance


def _integrated_rows(m: Material, nodes: tuple[np.ndarray, np.ndarray, np.ndarray],
                     N: np.ndarray, V: np.ndarray, T: np.ndarray, rows: slice, precision: str
                     ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]:
    """D and S integrated over one run's nodes (directions (n, k, 3), weights (n, k),
    colour (n, 3)), the fragments ``rows`` of the group."""
    Lk, w, radiance = nodes
    n, k = w.shape
    flat = Lk.reshape(-1, 3)
    Nk, Vk, Tk = np.repeat(N, k, axis=0), np.repeat(V, k, axis=0), np.repeat(T, k, axis=0)

    def integral(term: Term | None) -> np.ndarray | None:
        if term is None:
            return None
        params = {name: (np.repeat(v, k) if np.ndim(v) else v)
                  for name, v in _params_of(term, rows).items()}
        ref = reference_of(term.module)
        kd = np.asarray(m.colours["kd"], dtype=np.float64)
        value = ref(Nk, flat, Vk, options=dict(term.options), precision=precision,
                    **tangent(term.module, Tk), **base_colour(term.module, kd, n * k), **params)
        if coloured(term.module):
            return np.einsum("nk,nkc->nc", w, np.asarray(value).reshape(n, k, 3))
        return np.einsum("nk,nk->n", w, np.asarray(value).reshape(n, k))

    return integral(m.diffuse), integral(m.specular), unit_or_zero(Lk.mean(axis=1)), radiance


def lit(material: Material) -> bool:
    return material.diffuse is not None or material.specular is not None


def colour(group: Group, t: Terms, p: Precision) -> np.ndarray:
    """Assemble the fragment colour from its parts, as fragment.glsl.j2 does."""
    m = group.material
    kd = np.asarray(m.colours["kd"], dtype=np.float64)
    ks = np.asarray(m.colours["ks"], dtype=np.float64)
    out = t.ambient.copy()
    for lt in t.lights:
        D, S = lt.D, lt.S
        if m.quantizer is not None:
            D, S = quantize(m, D, S)
        shade = np.zeros_like(out)
        if D is not None:
            shade += kd * D[:, None]
        if S is not None:
            shade += S if S.ndim == 2 else ks * S[:, None]  # a coloured term is its colour
        if m.diffuse is not None or m.specular is not None:
            out += lt.radiance * shade
    if p.name == "mediump":
        # the template saturates mediump outputs at 65504 (Filament's saturateMediump)
        out = np.minimum(out, p.max)
    return out


def quantize(m: Material, D: np.ndarray | None, S: np.ndarray | None
             ) -> tuple[np.ndarray | None, np.ndarray | None]:
    q = m.quantizer
    assert q is not None
    zeros = np.zeros_like(D if D is not None else S)
    qd, qs = reference_of(q)(D if D is not None else zeros, S if S is not None else zeros,
                             **m.quantizer_params)
    return (qd if D is not None else None), (qs if S is not None else None)


def reference(group: Group, p: Precision) -> np.ndarray:
    """The float64 colour at every sample of ``group``."""
    return colour(group, terms(group, p.name), p)
