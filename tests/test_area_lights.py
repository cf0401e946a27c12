"""Sphere lights: the seam (per-term incidence, quadrature), the float64 reference and
its convergence, the GPU approximations against it, the point-light limit and the stiff
cases (no NaN/Inf, highp and mediump)."""

from __future__ import annotations

import numpy as np
import pytest

from shadergen import compose, light, material
from shadergen.accuracy import area
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.cases import all_pairs
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.reference import reference
from shadergen.errors import UserError
from shadergen.glslang import validate_sources
from shadergen.lights import _area
from shadergen.lights.sphere import SPHERE_LIGHTS
from shadergen.modules import Call, LightModule
from shadergen.registry import DEFAULT_REGISTRY, Registry
from shadergen.targets import TARGETS

KINDS = [m.name for m in SPHERE_LIGHTS]
FP32 = 2.0 ** -24


def test_pairs_without_area_lights_keep_their_keys():
    # the key of the project's reference pair, as it was before extended lights existed
    pair = compose(material("lambert", None), {"directional": 1}, "glsl330", "highp")
    assert pair.key == "2747b3517da552b0"
    # a BRDF with a lobe width under a point light: no lobe function, no specular incidence
    pair = compose(material("lambert", "cook_torrance"), {"positional": 2}, "glsl330", "highp")
    assert "cookTorranceWidth" not in pair.fragment and "shade(" in pair.fragment


def test_the_specular_term_takes_the_specular_incidence():
    pair = compose(material("lambert", "blinn_phong"), {"sphere": 1}, "glsl330", "highp")
    main = pair.fragment[pair.fragment.index("void main"):]
    # the diffuse term under the horizon-clipped L, the specular one under the nearest point
    assert "lambert(N, L)" in main.split("sphereSpecularL")[0]
    assert "blinnPhong(N, L, H" in main.split("sphereSpecularL")[1]
    assert "sphereSpecularRadiance(vPosition, blinnPhongWidth(uBlinnPhongNs)" in main
    # a diffuse-only material reads no specular code, nor V
    lam = compose(material("lambert", None), {"sphere": 1}, "glsl330", "highp")
    assert "sphereSpecularL" not in lam.fragment and "vec3 V" not in lam.fragment
    # quadrature: one loop over the samples, the whole BRDF in it
    quad = compose(material("lambert", "phong"), {"sphere_quad16": 1}, "glsl330", "highp")
    assert "for (int k = 0; k < 16; ++k)" in quad.fragment
    assert "sphereSpecularL" not in quad.fragment


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_sphere_pairs_are_valid_glsl(target):
    sources = []
    for kind in KINDS:
        for mat in all_pairs():
            for lights, loops in (({kind: 1}, False), ({kind: 2, "positional": 1}, True)):
                for prec in ("highp", "mediump") if TARGETS[target].es else ("highp",):
                    pair = compose(mat, lights, target, prec, light_loops=loops,
                                   allow_over_limits=True)
                    sources += [(f"{pair.name}.vert", pair.vertex),
                                (f"{pair.name}.frag", pair.fragment)]
    bad = [(r.path, r.messages) for r in validate_sources(sources) if not r.ok]
    assert not bad, bad[:2]


def test_declaration_checks():
    class Half(LightModule):
        name = "half"
        title = "Half"
        to_light = Call("halfL", "P")
        radiance = Call("halfRadiance", "P")
        specular_to_light = Call("halfSpecularL", "P", "N", "V")

    with pytest.raises(UserError, match="together"):
        Registry().register(Half, check_glsl=False)

    class NoK(LightModule):
        name = "nok"
        title = "No k"
        to_light = Call("nokL", "P", "k")
        radiance = Call("nokRadiance", "P")

    with pytest.raises(UserError, match="'k'"):
        Registry().register(NoK, check_glsl=False)


# -- the float64 reference ------------------------------------------------------------


def _fragments(n: int = 400, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    N = rng.normal(size=(n, 3))
    return np.zeros((n, 3)), N / np.linalg.norm(N, axis=1, keepdims=True)


@pytest.mark.parametrize("radius", [1e-6, 0.05, 0.5, 1.5, 1.99, 2.0, 3.0])
def test_form_factor_is_the_cap_integral(radius):
    """Lambert's D = N.L integrated over the cap is the clipped form factor / dist^2, at
    every angle to the horizon (random normals: above, across, below), inside too."""
    P, N = _fragments()
    centre = np.array([0.0, 0.0, -2.0])
    L, w = _area.cap_nodes(P, N, centre, radius)
    integral = np.einsum("nk,nk->n", w, np.maximum(np.einsum("nkj,nj->nk", L, N), 0.0))
    a, _, dist, s = _area.cap(P, centre, radius)
    closed = _area.form_factor(np.einsum("ij,ij->i", N, a), s) / dist ** 2
    assert np.max(np.abs(integral - closed)) < 1e-12
    if radius >= 0.5:  # sabotage: the point light at the centre is not the integral
        point = np.maximum(np.einsum("ij,ij->i", N, a), 0.0) / dist ** 2
        assert np.max(np.abs(integral - point)) > 1e-3


@pytest.mark.full  # the float64 reference at doubled resolution, per BRDF pair (minutes)
@pytest.mark.parametrize("mat", all_pairs(), ids=lambda m: "+".join(
    t.module.name for t in (m.diffuse, m.specular) if t))
def test_reference_converges(mat):
    """Doubling the rule's nodes (REFERENCE_RESOLUTION) changes the colour by < 1e-6
    relative, every BRDF at its default parameters, radii 0.05 to 0.5 at distances 0.6
    to 3.5 (inside the sphere too), the centre from above to below the horizon. (Radius 1,
    and Cook-Torrance's narrow lobe at grazing views, are checked in
    tests/accuracy/test_reference_convergence.py.)"""
    p = precision_of("highp")
    coarse, fine = [], []
    for g in area.groups(mat, "sphere", 64, grid=False, radii=area.RADII[:3]):
        coarse.append(reference(g, p))
        old = _area.REFERENCE_RESOLUTION
        try:
            _area.REFERENCE_RESOLUTION = 2 * old
            fine.append(reference(g, p))
        finally:
            _area.REFERENCE_RESOLUTION = old
    a, b = np.concatenate(coarse), np.concatenate(fine)
    assert np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-3)) < 1e-6
    # sabotage: an eighth of the nodes is not converged (a quarter can be, for a lobe of
    # H cut across as well as around R)
    _area.REFERENCE_RESOLUTION = old // 8
    try:
        rough = np.concatenate([reference(g, p) for g in area.groups(
            mat, "sphere", 64, grid=False, radii=area.RADII[:3])])
    finally:
        _area.REFERENCE_RESOLUTION = old
    assert np.max(np.abs(rough - b) / np.maximum(np.abs(b), 1e-3)) > 1e-6


# -- the GPU against the reference ----------------------------------------------------


def _errors_vs_scale(gl, kind: str, mat, target="glsl330", prec="highp"):
    """|GPU - reference| / (colour / dist^2) over the accuracy samples of ``kind``."""
    gs = area.groups(mat, kind, 512)
    gpu = ProbeCache(gl).evaluate(gs, target, prec)
    p = precision_of(prec)
    out = []
    for g, c in zip(gs, gpu):
        lt = g.lights[0]
        _, _, dist, _ = _area.cap(g.camera_positions(), np.asarray(lt.params["position"]),
                                  float(lt.params["radius"]))
        scale = 4.0 / dist ** 2
        out.append(np.abs(c - area.chunked(g, p)).max(axis=1) / scale)
    return np.concatenate(out)


def test_horizon_clipped_lambert_is_the_integral(gl):
    """The form factor is exact for Lambert: the GPU's error is rounding only, relative to
    the point light's value colour / dist^2. The series (z < 1/4) is within 2e-7; past it,
    atan(z) - z cos^2(sigma) cancels by up to z / (z - atan z) = 50 at z = 1/4, on an atan
    of a few ulp (llvmpipe): 50 x 4 x 2^-24 x pi = 4e-5, so 1e-4 bounds it."""
    lam = material("lambert", None, kd=(1.0, 1.0, 1.0))
    assert np.max(_errors_vs_scale(gl, "sphere", lam)) < 1e-4
    # sabotage: Karis's centre diffuse is off across the horizon by far more
    assert np.max(_errors_vs_scale(gl, "sphere_karis", lam)) > 1e-2


@pytest.mark.full  # the quadratures against the reference on the GPU (1-2 min)
def test_quadrature_converges(gl):
    """More samples, smaller error: the mean error falls from 4 to 16 to 64 samples."""
    for mat in (material("lambert", None, kd=(1.0,) * 3),
                material(None, "blinn_phong", ks=(1.0,) * 3)):
        means = [float(np.mean(_errors_vs_scale(gl, f"sphere_quad{n}", mat)))
                 for n in (4, 16, 64)]
        assert means[0] > means[1] > means[2], means


# -- limits and stiff cases -------------------------------------------------------------


def _group(mat, kind, P, N, position, radius, color=1.0):
    return Group(f32(P), N, mat, (light(kind, position=tuple(f32(position)), radius=radius,
                                        color=(color,) * 3),))


@pytest.mark.parametrize("kind", KINDS)
def test_radius_to_zero_is_the_point_light(gl, kind):
    """At radius 1e-6 the sphere is the positional light at its centre: in float64 within
    1e-6 relative, and on the GPU (highp) within 1e-6 relative too, beyond the one term that
    is the model's own: Karis's (alpha / alpha')^2, 1 - O(r / (d alpha)), computed here."""
    rng = np.random.default_rng(11)
    position = np.array([0.2, 0.5, -3.0])
    P = position + rng.normal(size=(64, 3))
    P[:, 2] = np.minimum(P[:, 2], -0.5)
    P = f32(P)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ld = (position - P) / np.linalg.norm(position - P, axis=1, keepdims=True)
    N = Ld + V + 0.5 * rng.normal(size=P.shape)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    p = precision_of("highp")
    cache = ProbeCache(gl)
    for mat in all_pairs():
        g = _group(mat, kind, P, N, position, 1e-6)
        point = Group(g.positions, N, mat, (light("positional", position=tuple(f32(position))),))
        ref_point = reference(point, p)
        # relative to the point light's colour / d^2 (a light at the horizon brings ~0)
        scale = 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)
        assert np.max(np.abs(reference(g, p) - ref_point) / scale) < 1e-6
        gpu, gpu_point = cache.evaluate([g, point], "glsl330", "highp")
        own = 0.0
        # the representative point's widening, on a term that takes it (a lobe width:
        # metallic-roughness, whose diffuse is inside its one term, takes none)
        if mat.specular is not None and mat.specular.module.lobe_width is not None \
                and g.lights[0].module.specular_to_light is not None:
            d = np.linalg.norm(position - P, axis=1)
            alpha = _alpha(mat)
            widen = alpha / np.minimum(alpha + 0.5e-6 / d, 1.0)
            own = np.abs(1.0 - widen ** 2)[:, None] * np.abs(ref_point)
        gap = np.abs(gpu.astype(np.float64) - gpu_point) - own
        assert np.all(np.isfinite(gpu))
        # 16 float32 roundings of each of two independently rounded results
        assert np.max(gap / scale) < 32 * FP32 * 16, mat


def _alpha(mat) -> float:
    term = mat.specular
    if term.module.name == "cook_torrance":
        return max(float(term.params["roughness"]) ** 2, 1e-4)
    ns = float(term.params["ns"])
    return float(np.sqrt(2.0 / ((4.0 * ns if term.module.name == "phong" else ns) + 2.0)))


def _stiff_groups(kind: str) -> list[Group]:
    """The shaded point inside the sphere (d = r / 2), touching it (d = r), an emitter
    straddling the horizon, one ten times larger than its distance, grazing views (N.V = 0)
    and a zero normal, under every BRDF pair."""
    out = []
    centre = np.array([0.0, 0.0, -4.0])
    for mat in all_pairs():
        for radius, offsets in ((1.0, (0.5, 1.0)), (0.5, (0.3, 0.5, 0.5001)), (20.0, (2.0,)),
                                (0.2, (1.0, 3.0))):
            for off in offsets:
                for normal in ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.6, 0.0, 0.8),
                               (0.0, 0.0, -1.0), (0.0, 0.0, 0.0)):
                    P = np.array([centre - np.array([0.0, 0.0, off]),
                                  centre + np.array([off, 0.0, 0.0]),
                                  centre + np.array([0.0, off * 0.6, off * 0.8])])
                    out.append(_group(mat, kind, P, np.array([normal] * 3), centre, radius))
        # on the emitter's surface, facing out (r * (1 / r) rounds either side of 1)
        u = np.random.default_rng(2).normal(size=(64, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        out.append(_group(mat, kind, centre + 0.6 * u, u, centre, 0.6))
        # grazing: the eye in the fragment's tangent plane
        P = np.array([[0.0, 0.0, -3.0], [1.0, 0.0, -3.0]])
        N = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        out.append(_group(mat, kind, P, N, centre + [0.0, 0.0, 1.5], 0.4))
    return out


@pytest.mark.full  # every sphere form's stiff cases on the GPU (15-20 s a case)
@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("target, prec", [("glsl330", "highp"), ("es300", "mediump"),
                                          ("es100", "mediump")])
def test_stiff_cases_are_finite(gl, kind, target, prec):
    gs = _stiff_groups(kind)
    gpu = np.concatenate(ProbeCache(gl).evaluate(gs, target, prec))
    assert np.all(np.isfinite(gpu)) and np.all(gpu >= 0.0)
    assert np.max(gpu) > 0.0  # not a black image
    # the float64 reference is SphereLight's, the same integral for every sphere kind and
    # both ES targets: checked once per precision, not fifteen times
    if kind == KINDS[0] and target != "es100":
        # at a quarter of the nodes per panel: a NaN or Inf would come from the cap, its
        # cuts and weights (the same at every resolution), not from how many nodes fill them
        old = _area.REFERENCE_RESOLUTION
        _area.REFERENCE_RESOLUTION = max(old // 4, 2)
        try:
            ref = np.concatenate([reference(g, precision_of(prec)) for g in gs])
        finally:
            _area.REFERENCE_RESOLUTION = old
        assert np.all(np.isfinite(ref)) and np.all(ref >= 0.0)


def test_area_kinds_are_listed():
    sphere = {k for k in area.area_kinds(DEFAULT_REGISTRY)
              if DEFAULT_REGISTRY.light(k).area_shape == "sphere"}
    assert sphere == set(KINDS)


@pytest.mark.full  # every area form x BRDF measured (1-2 min)
def test_every_area_kind_and_brdf_has_an_accuracy_row(gl):
    """`shadergen accuracy --cases area` has a row per area kind x BRDF (at 8 samples and
    no timing here: the rows, their finite errors, not the table's numbers)."""
    from shadergen.accuracy import area as area_table

    rows = area_table.measure(gl, n=8, frames=0, precisions=(("glsl330", "highp"),))
    want = {(k, name) for k in area_table.area_kinds(DEFAULT_REGISTRY)
            for name, _ in area_table.brdf_materials(DEFAULT_REGISTRY)}
    assert want and {(r.kind, r.brdf) for r in rows} == want
    assert all(np.isfinite(r.max_abs) and r.nonfinite == 0 for r in rows)


def test_accuracy_light_filter_takes_kinds_and_shapes():
    """`accuracy --cases area --light X`: a shape (which is also its first kind's name) is
    every kind of it, any other kind is itself, in the registry's order."""
    from shadergen.commands.accuracy import area_kinds as chosen

    every = area.area_kinds(DEFAULT_REGISTRY)
    shapes = {DEFAULT_REGISTRY.light(k).area_shape for k in every}
    for shape in shapes:
        assert chosen([shape]) == [k for k in every
                                   if DEFAULT_REGISTRY.light(k).area_shape == shape]
    single = [k for k in every if k not in shapes]
    assert single and chosen(single[::-1]) == single


def test_accuracy_area_takes_a_seed(monkeypatch):
    """`accuracy --cases area --seed N` measures another draw of the fragments (the tables'
    seed-stability claim rests on a second draw); without --seed, the tables' own seed."""
    from shadergen.cli import main

    seen: list[int] = []

    def measure(ctx, **kwargs):  # the command's call, without the minutes of measuring
        seen.append(kwargs["seed"])
        return []

    monkeypatch.setattr(area, "measure", measure)
    args = ["accuracy", "--cases", "area", "--light", "sphere", "--frames", "0", "--no-progress"]
    assert main([*args, "--seed", "7"]) == 0 and main(args) == 0
    assert seen == [7, area.SEED]
    mat = material("lambert", None, kd=(1.0, 1.0, 1.0))
    drawn = [np.concatenate([g.positions for g in area.groups(mat, "sphere", 64, seed=s)])
             for s in (area.SEED, 7, area.SEED)]
    assert not np.array_equal(drawn[0], drawn[1]) and np.array_equal(drawn[0], drawn[2])
