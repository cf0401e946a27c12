"""The built-in modules' own stiff cases (each module's ``stiff_cases``, docs/accuracy.md).

A user module declares its cases on its class, as a classmethod. A built-in's are
here, in the harness: they are made of the harness's parts (materials holding the
module, light sets, probe groups), and the declarations in lights/ and materials/ sit
below the harness, which they do not import. :data:`BUILTIN_CASES` maps each built-in
class to its cases; cases.py's ``stiff_cases`` finds them through a module's MRO, so a
subclass of a built-in inherits them as it inherited the classmethod.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from shadergen.lightset import light
from shadergen.lights.bounded import PositionalWindowed, SpotWindowed
from shadergen.lights.spot import Spot
from shadergen.material import Material, material
from shadergen.materials.cook_torrance import CookTorrance
from shadergen.materials.metallic_roughness import MetallicRoughness
from shadergen.materials.minnaert import Minnaert
from shadergen.materials.oren_nayar import OrenNayar
from shadergen.materials.toon import Toon
from shadergen.modules import BrdfModule, LightModule, Module, QuantizerModule
from shadergen.registry import Registry

from .budget import Precision
from .case_parts import LIGHTS, VIEWS, Z, Case, brdf_case, groups_of, looking, pair_material, \
    pairs_with
from .inputs import Group, f32


def spot_cases(cls: type[LightModule]) -> tuple[Case, ...]:
    return (
        Case("spot-equal-angles", "angle_min = angle_max = 30 degrees",
             "a step at 30 degrees, 1/1024 wide in cosine (the cone's floor)",
             "derived: t = x scale + offset with scale = 1024 amplifies x's rounding "
             "1024 times",
             cone_case(cls.name, 30.0, 30.0, True)),
        Case("spot-90", "angle_max = 90 degrees (cos = 0), angle_min = 60", "smoothstep "
             "over [0, 0.5] in cosine", "derived", cone_case(cls.name, 60.0, 90.0, False)),
        Case("spot-cone-edges", "fragments on the inner and outer cone edges (20 and 35 "
             "degrees) and 1e-4 degree either side",
             "1 on the inner edge, 0 on the outer", "derived",
             cone_case(cls.name, 20.0, 35.0, True)),
    )


def cone_case(kind: str, angle_min: float, angle_max: float, on_edges: bool
              ) -> Callable[[Precision | None, Registry], list[Group]]:
    """A stiff case's build: a spot at the origin-side point (0, 0, -1) pointing down -z;
    fragments on the plane z = -3 at the angles around the cone's edges."""
    def build(p: Precision | None, registry: Registry) -> list[Group]:
        position = np.array([0.0, 0.0, -1.0])
        lt = light(kind, registry=registry, position=tuple(position),
                   direction=(0.0, 0.0, -1.0), angle_min=angle_min, angle_max=angle_max)
        angles = [0.0, 0.5 * (angle_min + angle_max), angle_min, angle_max,
                  max(angle_min - 1.0, 0.0), min(angle_max + 1.0, 89.9)]
        if on_edges:
            # just inside and outside each edge by one float32 step of the cosine
            angles += [angle_min - 1e-4, angle_min + 1e-4, angle_max - 1e-4, angle_max + 1e-4]
        pts = []
        for a in angles:
            a = min(max(a, 0.0), 89.9)
            r = 2.0 * math.tan(math.radians(a))
            pts.append(position + np.array([r, 0.0, -2.0]))
            pts.append(position + np.array([0.0, -r, -2.0]))
        P = f32(np.array(pts))
        N = np.broadcast_to(Z, P.shape)
        mats = [pair_material("lambert", None, "blinn_phong", None, registry)]
        return groups_of(mats, [(P, N, (lt,))])
    return build


def range_cases(kind: str) -> tuple[Case, ...]:
    return (
        Case(f"{kind}-at-range", "fragments at d = r (r = 2) and one float32 step either side",
             "0 at d = r, continuously (the window's slope is 0 there)",
             "derived: 1 - (d/r)^4 cancels near d = r, so its error is absolute (err_q^2 "
             "term)", range_case(kind, 2.0, (2.0 * (1 - 2.0 ** -23), 2.0, 2.0 * (1 + 2.0 ** -23),
                                             1.9, 1.0, 0.5))),
        Case(f"{kind}-past-range", "fragments at d = 1.01 r, 2 r, 100 r and 1e6 (r = 2)",
             "exactly 0: no light past its range", "derived",
             range_case(kind, 2.0, (2.02, 4.0, 200.0, 1e6)), expect=_unlit),
        Case(f"{kind}-range-0", "r = 1e-30 and 1e-3 (below the 1 cm floor), fragments at "
             "d = 0, 1e-3, 0.01 and 1", "r counts as 1 cm: 1 / (1 cm)^2 at d = 0, 0 from "
             "d = 1 cm on; no 0 / 0",
             "derived", lambda p, r: range_case(kind, 1e-30, (0.0, 1e-3, 0.01, 1.0))(p, r)
             + range_case(kind, 1e-3, (0.0, 1e-3, 0.01, 1.0))(p, r)),
    )


def _unlit(group: Group, p: Precision) -> np.ndarray:
    """No light reaches a fragment past the range, and the material has no ambient."""
    return np.zeros((len(group.positions), 3))


def range_case(kind: str, reach: float, distances: Sequence[float]
               ) -> Callable[[Precision | None, Registry], list[Group]]:
    """A build: one light of ``kind`` at (0, 0, -1), pointing down -z (spots), with
    range ``reach``; fragments facing it at each distance below it, the light's
    position and the fragments rounded to float32."""
    def build(p: Precision | None, registry: Registry) -> list[Group]:
        position = np.array([0.0, 0.0, -1.0])
        extra = {"direction": (0.0, 0.0, -1.0), "angle_min": 30.0,
                 "angle_max": 60.0} if kind.startswith("spot") else {}
        lt = light(kind, registry=registry, position=tuple(position), range=reach,
                   color=(1.0, 1.0, 1.0), **extra)
        far = [d for d in distances if p is None or p.name == "highp" or d < 256.0]
        P = f32(np.array([position + np.array([0.0, 0.0, -d]) for d in far]))
        N = np.broadcast_to(Z, P.shape)
        mats = [pair_material("lambert", None, "blinn_phong", None, registry),
                pair_material("oren_nayar", None, "cook_torrance", None, registry)]
        return groups_of(mats, [(P, N, (lt,))])
    return build


def cook_torrance_cases(cls: type[BrdfModule]) -> tuple[Case, ...]:
    return (
        Case("ggx-roughness-0-1", "roughness 0 and 1 at the peak (N.H = 1), at N.H < 1 "
             "and grazing",
             "roughness 0: alpha = the model's floor (0.002025 fp32 / 0.007921 fp16), so "
             "the peak is 1/(pi alpha^2) and the rest ~0",
             "derived: the plain form's 1 - NoH^2 (a^2 - 1) cancels near the peak: its "
             "relative error is 4 x 32u / d there (CookTorrance.relative_error), the "
             "Filament form's is not",
             brdf_case(lambda r: [m.with_params(roughness=v)
                                  for m in pairs_with(r, cls.name) for v in (0.0, 1.0)], Z,
                       np.vstack([VIEWS[:3], [[-0.6, 0.0, 0.8]]]),
                       [(0.6, 0.0, 0.8), (0.0, 0.0, 1.0), (0.99, 0.0, 0.141)])),
        Case("fresnel-f0-0-1", "F0 = 1 (a mirror, eta = inf) and F0 = 0 (eta = 1)",
             "F = 1 and F = 0 at every angle",
             "derived",
             brdf_case(lambda r: [m.with_params(f0=v) for m in pairs_with(r, cls.name)
                                  for v in (0.0, 1.0)], Z, VIEWS,
                       [(0.6, 0.0, 0.8), (0.99, 0.0, 0.141)])),
    )


def metallic_roughness_cases(cls: type[BrdfModule]) -> tuple[Case, ...]:
    """glTF's corners: metallic and roughness at 0 and 1, every form, a base colour of 0 and a
    coloured one, at grazing and normal views and lights, the mirror direction included."""
    def corners(r: Registry, base: tuple[float, float, float]) -> list[Material]:
        return [material(None, cls.name, kd=base, specular_options={"combine": form},
                         registry=r).with_params(metallic=m, roughness=rough)
                for form in cls.options["combine"] for m in (0.0, 1.0) for rough in (0.0, 1.0)]

    views = np.vstack([VIEWS, [[1.0, 0.0, 0.0]]])  # and a view along the surface (N.V = 0)
    return (
        Case("gltf-metallic-roughness-corners", "metallic 0 and 1 x roughness 0 and 1, each "
             "form, base colour (0.955, 0.638, 0.538), 8 views x 6 lights (grazing ones too)",
             "roughness 0: alpha = the GGX floor, the peak 1 / (pi alpha^2) times F; metallic "
             "1: no diffuse; a grazing view: F -> 1",
             "derived",
             brdf_case(lambda r: corners(r, (0.955, 0.638, 0.538)), Z, views,
                       [(1.0, 0.0, 0.0), *LIGHTS])),
        Case("gltf-base-colour-0", "a base colour of 0, metallic and roughness at 0 and 1, "
             "each form",
             "a dielectric keeps its 0.04 Fresnel highlight, a metal only the grazing "
             "(1 - V.H)^5 part; no diffuse", "derived",
             brdf_case(lambda r: corners(r, (0.0, 0.0, 0.0)), Z, views, LIGHTS)),
    )


def minnaert_cases(cls: type[BrdfModule]) -> tuple[Case, ...]:
    return (
        Case("minnaert-m0", "m = 0, with N.L N.V = 0 (grazing light, grazing view) and > 0",
             "D = x^1e-4 where x = N.L N.V > 0 (the exponent floor, the shader's and the "
             "reference's), 0 where it is 0",
             "derived",
             brdf_case(lambda r: [pair_material(cls.name, None, None, None, r, m=0.0)], Z,
                       np.vstack([VIEWS, [[1.0, 0.0, 0.0]]]), [(1.0, 0.0, 0.0), *LIGHTS])),
    )


def oren_nayar_cases(cls: type[BrdfModule]) -> tuple[Case, ...]:
    return (
        Case("oren-nayar-sigma", "sigma^2 = 0 and 1, at 7 views x 5 lights",
             "sigma^2 = 0: Lambert; sigma^2 = 1: a = 0.68, b = 0.41",
             "derived",
             brdf_case(lambda r: [pair_material(cls.name, {"form": o}, None, None, r,
                                                sigma2=s)
                                  for o in cls.options["form"]
                                  for s in (0.0, 1.0)], Z, VIEWS, LIGHTS)),
        Case("oren-nayar-view-below", "views below the horizon of N (N.V = -0.3, -0.9, "
             "-1 + 1e-6 and -1: V = -N), sigma^2 = 1, both forms, 5 lights",
             "the grazing view in V's azimuth (N.V' = 0); V = -N has none: D = a N.L",
             "derived",
             brdf_case(lambda r: [pair_material(cls.name, {"form": o}, None, None, r,
                                                sigma2=1.0)
                                  for o in cls.options["form"]], Z,
                       np.array([[0.9539, 0.0, -0.3], [0.0, 0.4359, -0.9],
                                 [0.0014142, 0.0, -0.999999], [0.0, 0.0, -1.0]]), LIGHTS)),
    )


def toon_cases(cls: type[QuantizerModule]) -> tuple[Case, ...]:
    return (
        Case("toon-edges", "D = step1, D = step2 exactly (D = N.L = a float32 threshold); "
             "S = specular_step = 1 at N.H = 1",
             "step(t, x) = 1 at x = t: the upper level", "derived: at the edge the step "
             "may take either level if D's error reaches the edge (N.L is exact here "
             "unless inversesqrt(1) is not 1)",
             lambda p, registry: toon_edges(cls.name, registry)),
    )


def toon_edges(quantizer: str, registry: Registry) -> list[Group]:
    """D = N.L exactly at the toon thresholds: N = +z and L = (s, 0, c) with c a
    float32 threshold, so dot(N, L) = c exactly (products with 0 and 1 are exact)."""
    mat = material("lambert", "blinn_phong", toon=quantizer, kd=(1.0, 0.0, 0.0),
                   ks=(0.0, 1.0, 0.0), registry=registry)
    q = mat.quantizer_params
    out = []
    for t in (q["diffuse_step1"], q["diffuse_step2"]):
        c = float(np.float32(t))  # type: ignore[arg-type]
        L = (math.sqrt(1.0 - c * c), 0.0, c)
        P, n = looking(Z, VIEWS)
        out.append(Group(P, n, mat, (light("directional", registry=registry, direction=L),)))
    # S = 1 exactly at N.H = 1 with specular_step = 1: the highlight's edge is its peak
    mat1 = mat.with_params(specular_step=1.0)
    P, n = looking(Z, [(-0.6, 0.0, 0.8)])
    out.append(Group(P, n, mat1, (light("directional", registry=registry,
                                        direction=(0.6, 0.0, 0.8)),)))
    return out


def _range_cases(cls: type[LightModule]) -> tuple[Case, ...]:
    return range_cases(cls.name)


#: each built-in class with cases of its own, and the function that makes them
BUILTIN_CASES: dict[type[Module], Callable[[type], tuple[Case, ...]]] = {
    Spot: spot_cases, PositionalWindowed: _range_cases, SpotWindowed: _range_cases,
    CookTorrance: cook_torrance_cases, MetallicRoughness: metallic_roughness_cases,
    Minnaert: minnaert_cases,
    OrenNayar: oren_nayar_cases, Toon: toon_cases,
}
