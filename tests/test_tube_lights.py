"""Tube lights: valid GLSL, the float64 reference (the sphere at a = b, a brute-force
count of rays, convergence on doubling), the GPU approximations against it, the sphere
and point-light limits and the stiff cases (no NaN/Inf, highp and mediump)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from shadergen import compose, light, material
from shadergen.accuracy import area
from shadergen.accuracy.budget import precision as precision_of
from shadergen.accuracy.cases import all_pairs
from shadergen.accuracy.inputs import Group, f32
from shadergen.accuracy.probe import ProbeCache
from shadergen.accuracy.reference import reference
from shadergen.glslang import validate_sources
from shadergen.lights import _area, _tube
from shadergen.lights.tube import TUBE_LIGHTS
from shadergen.targets import TARGETS

KINDS = [m.name for m in TUBE_LIGHTS]
FP32 = 2.0 ** -24


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_tube_pairs_are_valid_glsl(target):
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


def test_the_terms_take_their_incidences():
    pair = compose(material("lambert", "blinn_phong"), {"tube": 1}, "glsl330", "highp")
    main = pair.fragment[pair.fragment.index("void main"):]
    assert "lambert(N, L)" in main.split("tubeSpecularL")[0]
    assert "tubeSpecularRadiance(vPosition, blinnPhongWidth(uBlinnPhongNs)" in main
    lam = compose(material("lambert", None), {"tube_karis": 1}, "glsl330", "highp")
    assert "tubeSpecularL" not in lam.fragment and "vec3 V" not in lam.fragment
    quad = compose(material("lambert", "phong"), {"tube_quad16": 1}, "glsl330", "highp")
    assert "for (int k = 0; k < 16; ++k)" in quad.fragment
    assert "tubeSpecularL" not in quad.fragment


_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)
_DEFINITION = re.compile(r"^\w+\s+(\w+)\s*\([^;{)]*\)\s*\{", re.MULTILINE)


def _uncalled(source: str) -> list[str]:
    """The functions a GLSL source defines (at the start of a line) and never calls."""
    code = _COMMENTS.sub(" ", source)
    names = [n for n in _DEFINITION.findall(code) if n != "main"]
    return [n for n in names if len(re.findall(rf"\b{n}\s*\(", code)) < 2]


def test_tube_pairs_define_only_what_they_call():
    """Every function a tube pair's fragment defines is called (the names read from the
    source): no helper of another light kind rides along. Sabotage: a function appended
    to a pair is found uncalled."""
    checked = 0
    for kind in KINDS:
        for mat in all_pairs():
            for lights, loops in (({kind: 1}, False), ({kind: 2, "positional": 1}, True)):
                for target, prec in (("glsl330", "highp"), ("es300", "mediump")):
                    frag = compose(mat, lights, target, prec, light_loops=loops,
                                   allow_over_limits=True).fragment
                    assert _uncalled(frag) == [], (kind, mat.structure, _uncalled(frag))
                    checked += len(_DEFINITION.findall(_COMMENTS.sub(" ", frag)))
    assert checked > 0
    frag = compose(material("lambert", None), {"tube": 1}, "glsl330", "highp").fragment
    spare = "float spare(float x) { return x; }\n"
    assert _uncalled(frag.replace("void main", spare + "void main")) == ["spare"]


def test_tube_end_form_factor_is_the_spheres():
    """The tube's ends use the sphere light's horizon-clipped cap form factor, kept in the
    tube's own file so that a tube pair carries no other sphere function: the two bodies
    are the same code (comments aside), so a fix to one cannot miss the other."""
    def body(path: Path, name: str) -> str:
        code = _COMMENTS.sub(" ", path.read_text(encoding="utf-8"))
        start = code.index(f"float {name}(")
        end = code.index("\n}", start)
        return " ".join(code[start:end].replace(name, "F").split())

    folder = Path(_tube.__file__).parent
    assert body(folder / "tube_ends.glsl", "tubeEndFormFactor") == \
        body(folder / "sphere_horizon.glsl", "sphereFormFactor")


# -- the float64 reference ------------------------------------------------------------


def _normals(n: int = 300, seed: int = 3) -> np.ndarray:
    N = np.random.default_rng(seed).normal(size=(n, 3))
    return N / np.linalg.norm(N, axis=1, keepdims=True)


def _integral(L: np.ndarray, w: np.ndarray, N: np.ndarray, power: float) -> np.ndarray:
    return np.einsum("nk,nk->n", w, np.maximum(np.einsum("nkj,nj->nk", L, N), 0.0) ** power)


@pytest.mark.parametrize("radius", [1e-6, 0.05, 0.5, 1.5, 1.99])
def test_reference_at_a_equals_b_is_the_sphere(radius):
    """At a = b the capsule is the ball: its nodes integrate what the sphere's cap nodes
    do (N.L and a peaked (N.L)^8, at every angle to the horizon), within 1e-8 of the
    largest value: far below the 1e-6 both rules converge to on doubling, far above the
    rounding of angles (~1e-16) relative to a cap of half-angle down to 5e-7 (radius 1e-6
    at distance 2). Nearly touching
    (radius 1.99) the cap reaches within 6 degrees of the poles of the capsule's (alpha,
    beta) coordinates, where its rule needs twice the nodes to be as converged."""
    N = _normals()
    P = np.zeros_like(N)
    c = np.array([0.0, 0.0, -2.0])
    nodes = _area.REFERENCE_RESOLUTION * (2 if radius > 1.9 else 1)
    L, w = _tube.capsule_nodes(P, N, c, c, radius, nodes)
    Ls, ws = _area.cap_nodes(P, N, c, radius)
    for power in (1.0, 8.0):
        ref = _integral(Ls, ws, N, power)
        assert np.max(np.abs(_integral(L, w, N, power) - ref)) < 1e-8 * ref.max()
    if radius >= 0.5:  # sabotage: a capsule of length r / 4 is not the ball
        L2, w2 = _tube.capsule_nodes(P, N, c - [0.125 * radius, 0, 0], c, radius)
        assert np.max(np.abs(_integral(L2, w2, N, 1.0) - _integral(Ls, ws, N, 1.0))) > 1e-4


def _ray_count(P: np.ndarray, N: np.ndarray, A: np.ndarray, B: np.ndarray, r: float,
               rays: int, seed: int) -> tuple[float, float]:
    """Lambert's integral of (N.L)+ over the capsule by counting random rays that pass
    within r of the segment (the capsule's definition, nothing of _tube), and its
    standard error."""
    L = np.random.default_rng(seed).normal(size=(rays, 3))
    L /= np.linalg.norm(L, axis=1, keepdims=True)
    d = B - A
    # the ray P + t L (t >= 0) and the segment A + s d (s in [0, 1]): the nearest pair
    # over s on a fine grid, t = max(L.(X - P), 0) exact for each X
    s = np.linspace(0.0, 1.0, 1501)
    X = A + s[:, None] * d - P
    hit = np.zeros(rays, bool)
    for i in range(0, rays, 8192):
        t = np.maximum(L[i:i + 8192] @ X.T, 0.0)
        gap = np.sum(X * X, axis=1)[None, :] - 2.0 * t * (L[i:i + 8192] @ X.T) + t * t
        hit[i:i + 8192] = np.min(gap, axis=1) <= r * r
    f = hit * np.maximum(L @ N, 0.0) * 4.0 * np.pi
    return float(np.mean(f)), float(np.std(f) / np.sqrt(rays))


@pytest.mark.full  # the float64 capsule reference at two resolutions (30 s)
def test_reference_counts_the_capsules_rays():
    """The reference's Lambert integral / Le equals an independent count of the rays that
    meet the capsule, within 5 standard errors (a 1501-point grid along a segment of
    length 1.8 moves the outline by < (1.8 / 1500)^2 / (8 r) = 6e-7, far below them), from
    a near point at the side, one past an end near the axis, one across the horizon.
    Sabotage: the capsule 25 % thicker is many standard errors off."""
    A, B, r = np.array([-0.8, 0.3, -2.0]), np.array([0.9, -0.2, -2.6]), 0.3
    cases = [([0.0, 0.0, 0.0], [0.3, 0.2, -0.9]), ([-1.5, 0.55, -1.85], [1.0, -0.1, 0.05]),
             ([0.0, -0.6, -2.2], [0.0, 1.0, 0.3])]
    for i, (p, n) in enumerate(cases):
        P, N = np.array(p), np.array(n) / np.linalg.norm(n)
        L, w = _tube.capsule_nodes(P[None], N[None], A, B, r)
        got = float(_integral(L, w, N[None], 1.0)[0]) * _tube.mean_area(r, np.linalg.norm(B - A))
        count, se = _ray_count(P, N, A, B, r, 120_000, i)
        assert abs(got - count) < 5.0 * se, (i, got, count, se)
        thicker, _ = _ray_count(P, N, A, B, 1.25 * r, 120_000, i)
        assert abs(got - thicker) > 5.0 * se


@pytest.mark.full  # the float64 reference at doubled resolution, per BRDF pair (minutes)
@pytest.mark.parametrize("mat", all_pairs(), ids=lambda m: "+".join(
    t.module.name for t in (m.diffuse, m.specular) if t))
def test_reference_converges(mat):
    """Doubling the rule's nodes (REFERENCE_RESOLUTION) changes the colour by < 1e-6
    relative, every BRDF at its default parameters, the accuracy samples' tubes of radius
    0.025 to 0.25 (length 4 r) at 0.6 to 3.5 from their centre, inside the capsule too,
    from above to below the horizon. (The largest tubes, and Cook-Torrance's narrow lobe at
    grazing views, are checked in tests/accuracy/test_reference_convergence.py.)"""
    p = precision_of("highp")
    groups = area.groups(mat, "tube", 32, grid=False, radii=area.RADII[:3])
    coarse, fine = [], []
    old = _area.REFERENCE_RESOLUTION
    for g in groups:
        coarse.append(reference(g, p))
        try:
            _area.REFERENCE_RESOLUTION = 2 * old
            fine.append(reference(g, p))
        finally:
            _area.REFERENCE_RESOLUTION = old
    a, b = np.concatenate(coarse), np.concatenate(fine)
    assert np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-3)) < 1e-6
    # sabotage: an eighth of the nodes is not converged (a quarter can be, for the
    # smoothest pairs)
    try:
        _area.REFERENCE_RESOLUTION = old // 8
        rough = np.concatenate([reference(g, p) for g in groups])
    finally:
        _area.REFERENCE_RESOLUTION = old
    assert np.max(np.abs(rough - b) / np.maximum(np.abs(b), 1e-3)) > 1e-6


# -- limits ---------------------------------------------------------------------------


def _tube_group(mat, kind, P, N, a, b, radius, color=1.0):
    return Group(f32(P), N, mat, (light(kind, a=tuple(f32(a)), b=tuple(f32(b)), radius=radius,
                                        color=(color,) * 3),))


def _near_fragments(position: np.ndarray, n: int = 64, seed: int = 11):
    rng = np.random.default_rng(seed)
    P = position + rng.normal(size=(n, 3))
    P[:, 2] = np.minimum(P[:, 2], -0.5)
    P = f32(P)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ld = (position - P) / np.linalg.norm(position - P, axis=1, keepdims=True)
    N = Ld + V + 0.5 * rng.normal(size=P.shape)
    return P, N / np.linalg.norm(N, axis=1, keepdims=True)


def test_small_tube_is_a_point_light():
    """float64, radius 1e-6: at a = b the tube is the positional light within 1e-6
    relative; at length 1e-6 it is the positional light of colour colour (pi r^2 + 2 r l
    sin theta) / (pi r^2 + pi r l / 2), theta the angle to its axis (the convention in
    lights/tube.py), within 1e-6 relative too. Sabotage: the length-1e-6 tube is not the
    plain positional light (its projected area differs by up to 27 %)."""
    position = np.array([0.2, 0.5, -3.0])
    P, N = _near_fragments(position)
    p = precision_of("highp")
    r, axis = 1e-6, np.array([0.6, 0.0, 0.8])
    for mat in all_pairs():
        point = Group(P, N, mat, (light("positional", position=tuple(f32(position))),))
        ref_point = reference(point, p)
        scale = 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)
        dot = _tube_group(mat, "tube", P, N, position, position, r)
        assert np.max(np.abs(reference(dot, p) - ref_point) / scale) < 1e-6
        a, b = position - 0.5e-6 * axis, position + 0.5e-6 * axis
        g = Group(P, N, mat, (light("tube", a=tuple(a), b=tuple(b), radius=r),))
        to_p = g.camera_positions() - position
        sin_t = np.linalg.norm(np.cross(to_p, axis), axis=1) / np.linalg.norm(to_p, axis=1)
        share = (np.pi * r * r + 2.0 * r * 1e-6 * sin_t) / _tube.mean_area(r, 1e-6)
        got = reference(g, p)
        assert np.max(np.abs(got - share[:, None] * ref_point) / scale) < 1e-6
        if mat.diffuse is not None:
            assert np.max(np.abs(got - ref_point) / scale) > 1e-2


@pytest.mark.parametrize("kind", KINDS)
def test_small_ball_on_the_gpu_is_the_point_light(gl, kind):
    """a = b, radius 1e-6, highp: every kind is the positional light within 1e-6 of
    colour / d^2, plus, for the quadrature kinds, its samples' own term: each direction is
    off the centre by at most the ball's angular radius r / d, which moves a diffuse BRDF's
    N.L-like factors by as much (slopes <= 2 counted). Diffuse BRDFs: a glossy
    lobe's slope grows with its exponent. (Quadrature rows of equal width summed a ball's
    solid angle 3-4 % off at any size, and GLSL's sin, held to an absolute 2^-11, lost a small
    ball's rim: 5 % off at r = 1e-6.)"""
    position = np.array([0.2, 0.5, -3.0])
    P, N = _near_fragments(position)
    scale = 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)
    r = 1e-6
    nearest = float(np.min(np.linalg.norm(position - P, axis=1)))
    own = 2.0 * r / nearest if TUBE_LIGHTS[KINDS.index(kind)].samples else 0.0
    cache = ProbeCache(gl)
    for mat in (material("lambert", None), material("minnaert", None),
                material("oren_nayar", None)):
        g = _tube_group(mat, kind, P, N, position, position, r)
        point = Group(g.positions, N, mat, (light("positional", position=tuple(f32(position))),))
        gpu, gpu_point = cache.evaluate([g, point], "glsl330", "highp")
        assert np.all(np.isfinite(gpu))
        assert np.max(np.abs(gpu - gpu_point) / scale) < 1e-6 + own, (kind, mat.diffuse.module.name)


def _alpha(mat) -> float:
    term = mat.specular
    if term.module.name == "cook_torrance":
        return max(float(term.params["roughness"]) ** 2, 1e-4)
    ns = float(term.params["ns"])
    return float(np.sqrt(2.0 / ((4.0 * ns if term.module.name == "phong" else ns) + 2.0)))


@pytest.mark.parametrize("kind, sphere", [("tube", "sphere"), ("tube_karis", "sphere_karis")])
def test_tube_at_a_equals_b_is_the_sphere_light(gl, kind, sphere):
    """On the GPU (highp) the closed-form kinds at a = b are their sphere kinds: the same
    formulas, the line's terms exactly 0 (x0 = x1) and the ends' two halves summed, so
    within a few float32 roundings (16 x 2^-24 relative to colour / d^2 for each of two
    independently rounded results). Sabotage: a length of r / 4 is far more."""
    position = np.array([0.2, 0.5, -3.0])
    P, N = _near_fragments(position)
    cache = ProbeCache(gl)
    scale = 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)
    for radius in (0.05, 0.6):
        for mat in all_pairs():
            g = _tube_group(mat, kind, P, N, position, position, radius)
            s = Group(g.positions, N, mat, (light(sphere, position=tuple(f32(position)),
                                                  radius=radius),))
            long = _tube_group(mat, kind, P, N, position - [0.25 * radius, 0, 0], position,
                               radius)
            got, want, off = cache.evaluate([g, s, long], "glsl330", "highp")
            assert np.max(np.abs(got - want) / scale) < 2 * 16 * FP32 * 16, mat
            if radius > 0.5:
                assert np.max(np.abs(off - want) / scale) > 1e-3


def _errors_vs_scale(gl, kind: str, mat, n: int = 384, prec: str = "highp"):
    """|GPU - reference| / (colour / dist^2) over the accuracy samples, outside the
    capsule (inside, every approximation is its own convention)."""
    gs = area.groups(mat, kind, n)
    gpu = ProbeCache(gl).evaluate(gs, "glsl330" if prec == "highp" else "es300", prec)
    p = precision_of(prec)
    out = []
    for g, c in zip(gs, gpu):
        lt = g.lights[0].params
        f = _tube.Frame(g.camera_positions(), np.asarray(lt["a"]), np.asarray(lt["b"]),
                        float(lt["radius"]))
        scale = 4.0 / np.maximum(f.q, float(lt["radius"])) ** 2
        err = np.abs(c - area.chunked(g, p)).max(axis=1) / scale
        out.append(err[~f.inside])
    return np.concatenate(out)


@pytest.mark.full  # float64 and GPU over the accuracy samples (45 s)
def test_horizon_clipped_diffuse_beats_the_nearest_point(gl):
    """Lambert: the horizon-clipped line and ends (tube) are closer to the integral than
    the nearest point (tube_karis), in mean and max over the accuracy samples; and the
    quadrature's mean error falls from 4 to 16 points, under Lambert and Blinn-Phong."""
    lam = material("lambert", None, kd=(1.0, 1.0, 1.0))
    clipped, nearest = _errors_vs_scale(gl, "tube", lam), _errors_vs_scale(gl, "tube_karis", lam)
    assert np.mean(clipped) < 0.5 * np.mean(nearest) and np.max(clipped) < np.max(nearest)
    for mat in (lam, material(None, "blinn_phong", ks=(1.0,) * 3)):
        means = [float(np.mean(_errors_vs_scale(gl, f"tube_quad{n}", mat))) for n in (4, 16)]
        assert means[0] > means[1], means


QUAD_KINDS = [m.name for m in TUBE_LIGHTS if m.samples]


def _quad_errors(gl, mat, groups_by_kind, prec: str = "highp") -> list[np.ndarray]:
    """Per quadrature kind, |GPU - reference| per fragment (max over RGB), the groups of
    every kind at the same fragments and emitters (so one float64 reference serves all)."""
    cache = ProbeCache(gl)
    target = "glsl330" if prec == "highp" else "es300"
    ref = [area.chunked(g, precision_of(prec)) for g in groups_by_kind[0]]
    out = []
    for gs in groups_by_kind:
        gpu = cache.evaluate(gs, target, prec)
        out.append(np.concatenate([np.abs(c - r).max(axis=1) for c, r in zip(gpu, ref)]))
    return out


@pytest.mark.full  # each quadrature over the accuracy samples (5-20 s a BRDF)
@pytest.mark.parametrize("brdf", ["lambert", "oren_nayar", "blinn_phong", "cook_torrance"])
def test_quadrature_converges_over_the_accuracy_samples(gl, brdf):
    """The quadrature samples directions over the capsule's solid angle (rows across its
    meridians, one lattice point each): a Riemann sum of the integral, so with four times
    the rows both the mean and the largest error against the float64 reference fall, over
    every accuracy sample (inside the capsule too), for diffuse and glossy BRDFs; the mean
    falls by more than 2x (a midpoint rule in the row direction is first order or better,
    a factor 4 for 4x the rows, here halved for the lattice's coarser second direction)."""
    mat = dict(area.brdf_materials())[brdf]
    # away from the emitter: beside it a fixed lattice does not converge (docs/lights.md's
    # region table)
    groups_by_kind = [area.groups(mat, kind, 192, near=False) for kind in QUAD_KINDS]
    e4, e16 = _quad_errors(gl, mat, groups_by_kind)
    assert np.all(np.isfinite(e4)) and np.all(np.isfinite(e16))
    assert np.mean(e16) < 0.5 * np.mean(e4), (np.mean(e4), np.mean(e16))
    assert np.max(e16) < np.max(e4), (np.max(e4), np.max(e16))


def _inside_groups(mat, kind: str, n: int = 48, seed: int = 5) -> list[Group]:
    """Fragments inside the capsule (a point of the segment plus an offset shorter than r)
    and, the last quarter, on its surface (touching), random normals."""
    a, b, r = np.array([-1.0, 0.0, -4.0]), np.array([1.0, 0.0, -4.0]), 0.3
    rng = np.random.default_rng(seed)
    s = np.clip(rng.uniform(-0.2, 1.2, n), 0.0, 1.0)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    depth = np.where(np.arange(n) < 3 * n // 4, r * rng.uniform(0.05, 0.95, n), r)
    P = a + s[:, None] * (b - a) + depth[:, None] * d
    N = rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    return [_tube_group(mat, kind, P, N, a, b, r)]


@pytest.mark.parametrize("prec", ["highp", "mediump"])
def test_inside_the_capsule_is_lit(gl, prec):
    """A fragment inside or touching the capsule sees the hemisphere towards the segment's
    nearest point (the reference's convention, as the sphere's): under Lambert every
    fragment the reference lights (above 1e-3 of the largest value) is lit by both
    quadrature kinds, every value finite, and the error against the reference falls from
    4 to 16 directions, in mean and max. (Samples over the surface, weighted by cos / d^2,
    left these fragments black.)"""
    mat = material("lambert", None, kd=(1.0, 1.0, 1.0))
    groups_by_kind = [_inside_groups(mat, kind) for kind in QUAD_KINDS]
    ref = area.chunked(groups_by_kind[0][0], precision_of(prec))
    lit = ref.max(axis=1) > 1e-3 * ref.max()
    assert np.sum(lit) > len(ref) // 2  # the check has fragments to look at
    cache = ProbeCache(gl)
    for gs in groups_by_kind:
        got = cache.evaluate(gs, "glsl330" if prec == "highp" else "es300", prec)[0]
        assert np.all(np.isfinite(got)) and np.all(got >= 0.0)
        assert np.all(got.max(axis=1)[lit] > 0.0), gs[0].lights[0].kind
    e4, e16 = _quad_errors(gl, mat, groups_by_kind, prec)
    assert np.mean(e16) < np.mean(e4) and np.max(e16) < np.max(e4), (e4, e16)


# -- stiff cases ----------------------------------------------------------------------


def _stiff_groups(kind: str) -> list[Group]:
    """The shaded point inside the capsule, touching it, on its axis past an end, on the
    segment itself; a tube straddling the horizon; one 40 times longer than its distance;
    a = b; grazing views (N.V = 0) and a zero normal, under every BRDF pair."""
    out = []
    a, b = np.array([-1.0, 0.0, -4.0]), np.array([1.0, 0.0, -4.0])
    mid = 0.5 * (a + b)
    normals = ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.6, 0.0, 0.8), (0.0, 0.0, -1.0),
               (0.0, 0.0, 0.0))
    offsets = [[0.0, 0.0, 0.1], [0.0, 0.0, 0.3], [0.0, 0.0, 0.30001], [1.5, 0.0, 0.0],
               [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.2, 0.0, 2.0],
               [3.0, 0.1, 0.0]]
    for mat in all_pairs():
        for ends, radius in (((a, b), 0.3), ((a, b), 1e-6), ((mid, mid), 0.3),
                             ((a - [40.0, 0, 0], b + [40.0, 0, 0]), 0.05)):
            P = np.array([mid + o for o in offsets])
            for normal in normals:
                out.append(_tube_group(mat, kind, P, np.array([normal] * len(P)), *ends,
                                       radius))
        # on the surface, facing out
        u = np.random.default_rng(2).normal(size=(64, 3))
        u[:, 0] = 0.0
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        x = np.linspace(-1.0, 1.0, 64)[:, None] * [1.0, 0.0, 0.0]
        out.append(_tube_group(mat, kind, mid + x + 0.3 * u, u, a, b, 0.3))
        # grazing: the eye in the fragment's tangent plane
        P = np.array([[0.0, 0.0, -3.0], [1.0, 0.0, -3.0]])
        N = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        out.append(_tube_group(mat, kind, P, N, a + [0.0, 0.0, 1.5], b + [0.0, 0.0, 1.5], 0.4))
    return out


@pytest.mark.full  # every tube form's stiff cases on the GPU (up to 60 s a case)
@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("target, prec", [("glsl330", "highp"), ("es300", "mediump"),
                                          ("es100", "mediump")])
def test_stiff_cases_are_finite(gl, kind, target, prec):
    gs = _stiff_groups(kind)
    gpu = np.concatenate(ProbeCache(gl).evaluate(gs, target, prec))
    assert np.all(np.isfinite(gpu)) and np.all(gpu >= 0.0)
    assert np.max(gpu) > 0.0  # not a black image
    # the float64 reference is TubeLight's, one for every tube kind and precision (mediump
    # only clamps it): checked once, under the pairs whose kinks cut it most (Phong's lobe
    # and R.L = 0 planes, Oren-Nayar's two and Cook-Torrance's lobe)
    if kind == KINDS[0] and target == "glsl330":
        names = {repr(m.structure) for m in (all_pairs()[0], all_pairs()[-1])}
        ref = np.concatenate([reference(g, precision_of(prec)) for g in gs
                              if repr(g.material.structure) in names])
        assert np.all(np.isfinite(ref)) and np.all(ref >= 0.0)


def test_tube_kinds_are_area_kinds():
    assert set(KINDS) <= set(area.area_kinds())
    assert {m.area_shape for m in TUBE_LIGHTS} == {"tube"}


def test_a_tube_wider_than_a_right_angle_is_sampled(gl):
    """Seen from P, the ends of a long tube 127 degrees apart: the quadrature's angle from
    a's meridian to b's went through tubeAtan's small-angle series, which holds for x > 0
    only, and drew nothing (0 against 1.34 on an accuracy sample). Every approximation is
    lit and the quadratures within 5 % of the reference (their error on such a sample
    before the series: 8 % for 4 rows, 0.8 % for 16)."""
    mat = material("lambert", None, kd=(1.0,) * 3)
    P = np.array([[0.0, 0.0, 0.0], [0.3, 0.2, 0.0]])
    N = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, -1.0]])
    a, b, radius = np.array([-2.0, 0.0, -1.0]), np.array([2.0, 0.0, -1.0]), 0.1
    cache = ProbeCache(gl)
    groups = [_tube_group(mat, kind, P, N, a, b, radius) for kind in ["tube", *QUAD_KINDS]]
    want = area.chunked(groups[0], precision_of("highp"))
    assert np.all(want > 0.1)
    for g, got in zip(groups, cache.evaluate(groups, "glsl330", "highp")):
        kind = g.lights[0].kind
        assert np.all(got > 0.5 * want), (kind, got, want)
        if kind in QUAD_KINDS and kind.endswith("16"):
            assert np.max(np.abs(got - want) / want) < 0.05, (kind, got, want)
