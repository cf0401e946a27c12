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


#: some of a group's fragments: a slice or their indices
Rows = slice | np.ndarray


def kinks(m: Material, N: np.ndarray, V: np.ndarray, rows: Rows = slice(None)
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


def _params_of(term: Term, rows: Rows) -> dict[str, Any]:
    """A term's parameters at some of the fragments (a per-fragment array is cut)."""
    return {name: (np.asarray(v)[rows] if np.ndim(v) else v) for name, v in term.params.items()}


#: quadrature nodes an extended light's reference integrates at once. At its peak the BRDF
#: keeps some 130 float64 values per node (its temporaries), so 2^20 nodes bound it near
#: 1 GiB. All 64 fragments of a group at a doubled rule were 18 million nodes, padded to
#: the fragment with the most: 13 GiB (tests/test_rect_lights.py: test_reference_converges)
NODES_AT_ONCE = 1 << 20

Nodes = tuple[np.ndarray, np.ndarray, np.ndarray]


def _integrated(group: Group, light: Light, N: np.ndarray, V: np.ndarray, T: np.ndarray,
                precision: str
                ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]:
    """D and S integrated over an extended light's nodes, with the light's colour as the
    radiance; L: the nodes' mean direction.

    The light gives each fragment's nodes alone: a fragment's rule has as many pieces as
    its own planes cut, where a group's is padded to its worst fragment's (12,800 to 1.5
    million nodes per fragment at a doubled rule). The BRDF then takes them in batches of
    at least NODES_AT_ONCE nodes (one fragment more at most)."""
    ref = reference_of(light.module)
    P = group.camera_positions()
    parts: list[tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]] = []
    batch: list[tuple[int, Nodes]] = []
    held = 0
    for i in range(len(P)):
        rows = slice(i, i + 1)
        nodes = contract.call(light.module, "reference", ref, P[rows], light.params, N=N[rows],
                              planes=kinks(group.material, N[rows], V[rows], rows))
        batch.append((i, nodes))
        held += int(np.size(nodes[1]))
        if held >= NODES_AT_ONCE or i == len(P) - 1:
            parts.append(_integrated_batch(group.material, batch, N, V, T, precision))
            batch, held = [], 0
    if not parts:
        return (None if group.material.diffuse is None else np.zeros(0),
                None if group.material.specular is None else np.zeros(0),
                np.zeros((0, 3)), np.zeros((0, 3)))

    def joined(i: int) -> np.ndarray | None:
        return None if parts[0][i] is None else np.concatenate([q[i] for q in parts])
    L, radiance = joined(2), joined(3)
    assert L is not None and radiance is not None
    return joined(0), joined(1), L, radiance


def _integrated_batch(m: Material, batch: list[tuple[int, Nodes]], N: np.ndarray,
                      V: np.ndarray, T: np.ndarray, precision: str
                      ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray, np.ndarray]:
    """D and S integrated over some fragments' nodes (each fragment i's directions
    (1, k_i, 3), weights (1, k_i), colour (1, 3)), as sums of w f(L) over each one's own."""
    n = len(batch)
    Lk = np.concatenate([nodes[0].reshape(-1, 3) for _, nodes in batch])
    w = np.concatenate([nodes[1].reshape(-1) for _, nodes in batch])
    owner = np.repeat(np.arange(n), [np.size(nodes[1]) for _, nodes in batch])
    rows = np.array([i for i, _ in batch])[owner]  # each node's fragment in the group
    radiance = np.concatenate([nodes[2] for _, nodes in batch])

    def summed(values: np.ndarray) -> np.ndarray:
        return np.bincount(owner, weights=w * values, minlength=n)

    def integral(term: Term | None) -> np.ndarray | None:
        if term is None:
            return None
        params = _params_of(term, rows)
        kd = np.asarray(m.colours["kd"], dtype=np.float64)
        value = np.asarray(reference_of(term.module)(
            N[rows], Lk, V[rows], options=dict(term.options), precision=precision,
            **tangent(term.module, T[rows]), **base_colour(term.module, kd, len(w)), **params))
        if coloured(term.module):
            return np.stack([summed(value.reshape(-1, 3)[:, c]) for c in range(3)], axis=1)
        return summed(value.reshape(-1))

    L = unit_or_zero(np.stack([np.bincount(owner, weights=Lk[:, c], minlength=n)
                               for c in range(3)], axis=1))
    return integral(m.diffuse), integral(m.specular), L, radiance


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
