"""Rectangle lights: the seam, the half-axes' checks and camera-space move, the float64
reference (its Lambert closed form, its convergence), the GPU approximations against it,
the point-light limit and the stiff cases (no NaN/Inf, highp and mediump)."""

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
from shadergen.lights import _area, _rect
from shadergen.lights.rect import RECT_LIGHTS
from shadergen.registry import DEFAULT_REGISTRY
from shadergen.targets import TARGETS

KINDS = [m.name for m in RECT_LIGHTS]
FP32 = 2.0 ** -24


def _names(mat) -> str:
    return "+".join(t.module.name for t in (mat.diffuse, mat.specular) if t)


# -- the seam and the declaration -----------------------------------------------------


def test_each_term_reads_only_what_it_calls():
    pair = compose(material("lambert", "blinn_phong"), {"rect": 1}, "glsl330", "highp")
    main = pair.fragment[pair.fragment.index("void main"):]
    assert "lambert(N, L)" in main.split("rectSpecularL")[0]
    assert "rectHorizonL(vPosition, N" in main.split("rectSpecularL")[0]
    assert "rectSpecularRadiance(vPosition, blinnPhongWidth(uBlinnPhongNs)" in main
    # a diffuse-only pair reads neither the representative point nor the solid angle
    lam = compose(material("lambert", None), {"rect": 1}, "glsl330", "highp").fragment
    for absent in ("rectSpecularL", "rectNearestL", "rectSolidAngleRatio", "vec3 V"):
        assert absent not in lam
    # rect_karis's diffuse and specular share the representative point: defined once
    karis = compose(material("lambert", "phong"), {"rect_karis": 1}, "glsl330", "highp")
    assert karis.fragment.count("vec3 rectNearestL(") == 1
    quad = compose(material("lambert", "phong"), {"rect_quad16": 1}, "glsl330", "highp")
    assert "for (int k = 0; k < 16; ++k)" in quad.fragment
    assert "rectSpecularL" not in quad.fragment


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_rect_pairs_are_valid_glsl(target):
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


@pytest.mark.parametrize("changes, message", [
    ({"axis_u": (0.0, 0.0, 0.0)}, "rect.axis_u = [0, 0, 0] has no length"),
    ({"axis_v": (0.0, 0.0, 0.0)}, "rect.axis_v = [0, 0, 0] has no length"),
    ({"axis_v": (0.01, 0.0, 0.25)}, "is not perpendicular to axis_u"),
])
def test_axes_are_checked(changes, message):
    with pytest.raises(UserError, match=message.replace("[", r"\[").replace("]", r"\]")):
        light("rect", **changes)
    # a cosine of 1e-4 (rounded input) is a rectangle still
    light("rect", axis_u=(1.0, 0.0, 0.0), axis_v=(1e-4, 0.0, 1.0))


def test_half_axes_keep_their_length_in_camera_space():
    """axis_u and axis_v are vectors: matV rotates them and keeps their length (a
    direction would be re-normalised), the centre moves as a point."""
    mod = DEFAULT_REGISTRY.light("rect")
    a = np.radians(30.0)
    view = np.eye(4)
    view[:3, :3] = [[np.cos(a), 0.0, np.sin(a)], [0.0, 1.0, 0.0], [-np.sin(a), 0.0, np.cos(a)]]
    view[:3, 3] = (1.0, 2.0, 3.0)
    values = mod.uniform_values(light("rect", axis_u=(2.0, 0.0, 0.0)).params, view)
    assert np.allclose(values["AxisU"], view[:3, :3] @ (2.0, 0.0, 0.0))
    assert np.allclose(values["AxisV"], view[:3, :3] @ (0.0, 0.0, 0.25))
    assert np.allclose(values["Position"], view[:3, :3] @ (0.0, 2.0, 2.0) + view[:3, 3])
    pair = compose(material("lambert", None), {"rect": 1}, "es300", "highp")
    feeds = {u.name: u.feed["how"] for u in pair.uniforms}
    assert feeds["uRectAxisU"] == feeds["uRectAxisV"] == "vector"


# -- the float64 reference --------------------------------------------------------------


def _normals(n: int = 400, seed: int = 3) -> np.ndarray:
    N = np.random.default_rng(seed).normal(size=(n, 3))
    return N / np.linalg.norm(N, axis=1, keepdims=True)


#: (centre, u, v) seen from the origin: face on, tilted, touching (0.001 away), 20 times
#: larger than its distance, edge on, from behind
EMITTERS = [
    ((0.3, 0.2, -2.0), (0.5, 0.0, 0.0), (0.0, 0.3, 0.0)),
    ((1.5, 0.0, -1.0), (0.4, 0.1, 0.0), (-0.1, 0.4, 0.3)),
    ((0.2, -0.1, -0.001), (0.5, 0.0, 0.0), (0.0, 0.7, 0.0)),
    ((0.0, 0.0, -0.2), (3.0, 0.0, 0.0), (0.0, 4.0, 0.0)),
    ((0.0, 0.5, 0.0), (0.5, 0.0, 0.0), (0.0, 0.3, 0.0)),
    ((0.0, 0.0, -2.0), (0.0, 0.3, 0.0), (0.5, 0.0, 0.0)),
]


def _perpendicular(u, v) -> tuple[np.ndarray, np.ndarray]:
    u, v = np.asarray(u, float), np.asarray(v, float)
    return u, v - u * np.dot(u, v) / np.dot(u, u)


@pytest.mark.parametrize("emitter", EMITTERS, ids=["face on", "tilted", "touching", "large",
                                                   "edge on", "behind"])
def test_lambert_edge_sum_is_the_integral(emitter):
    """Lambert's D = N.L over the nodes is the edge sum over the horizon-clipped polygon
    (1/2 sum angle_i N.n_i), divided by the area: float64, every normal (the rectangle
    above, across and below the horizon). Within the rule's own error at its default
    resolution: ~1e-10, and 5e-8 for the fragment 1 mm from the rectangle (which it sees
    out to grazing angles): 1e-7, under the reference's promise of 1e-6."""
    centre, u, v = np.asarray(emitter[0]), *_perpendicular(*emitter[1:])
    N = _normals()
    P = np.zeros_like(N)
    L, w = _rect.rect_nodes(P, N, centre, u, v, _area.REFERENCE_RESOLUTION)
    integral = np.einsum("nk,nk->n", w, np.maximum(np.einsum("nkj,nj->nk", L, N), 0.0))
    closed = _rect.form_factor(P, N, centre, u, v) / _rect.frame(u, v)[3]
    assert np.all(np.isfinite(integral)) and np.all(integral >= 0.0)
    assert np.max(np.abs(integral - closed)) < 1e-7 * max(1.0, np.max(closed))
    if emitter[0][2] == -0.2:  # sabotage: the unclipped polygon is not the integral
        unclipped = _rect.form_factor(P, -np.tile(_rect.frame(u, v)[2], (len(N), 1)),
                                      centre, u, v)
        full = np.einsum("nj,nj->n", N, np.tile(-_rect.frame(u, v)[2], (len(N), 1)))
        assert np.max(np.abs(integral - np.maximum(full, 0) * unclipped
                             / _rect.frame(u, v)[3])) > 1e-2
    if emitter[0][1] == 0.5 or emitter[2][0] == 0.5:  # edge on, behind: dark
        assert np.all(w == 0.0) and np.all(closed == 0.0)


def _converges(mat, radii) -> float:
    p = precision_of("highp")
    coarse, fine = [], []
    old = _area.REFERENCE_RESOLUTION
    for g in area.groups(mat, "rect", 64, grid=False, radii=radii):
        coarse.append(reference(g, p))
        try:
            _area.REFERENCE_RESOLUTION = 2 * old
            fine.append(reference(g, p))
        finally:
            _area.REFERENCE_RESOLUTION = old
    a, b = np.concatenate(coarse), np.concatenate(fine)
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-3)))


@pytest.mark.full  # the float64 reference at doubled resolution, per BRDF pair (minutes)
@pytest.mark.parametrize("mat", all_pairs(), ids=_names)
def test_reference_converges(mat):
    """Doubling the rule's nodes changes the colour by < 1e-6 relative, every BRDF at its
    default parameters, squares as large as discs of radius 0.05 to 1 (0.05 only under
    Cook-Torrance) at distances 0.6 to 3.5, their centre from above to below the horizon.
    Cook-Torrance's larger emitters, whose lobe seen at a grazing view is N.V times
    narrower across the plane of incidence than along it, are checked at the hardest
    fragment of each accuracy group in tests/accuracy/test_reference_convergence.py (the
    rule cuts there: materials/_reference.half_vector_planes)."""
    radii = area.RADII[:1] if mat.specular.module.name == "cook_torrance" else area.RADII
    assert _converges(mat, radii) < 1e-6
    # sabotage: an eighth of the nodes is not converged (a quarter is, since the phi
    # panels take the full resolution)
    old = _area.REFERENCE_RESOLUTION
    p = precision_of("highp")
    gs = area.groups(mat, "rect", 64, grid=False, radii=radii)
    try:
        _area.REFERENCE_RESOLUTION = old // 8
        rough = np.concatenate([reference(g, p) for g in gs])
    finally:
        _area.REFERENCE_RESOLUTION = old
    fine = np.concatenate([reference(g, p) for g in gs])
    assert np.max(np.abs(rough - fine) / np.maximum(np.abs(fine), 1e-3)) > 1e-6


def test_two_sided_is_two_lights_back_to_back():
    """The back face: the same rectangle with its axes swapped lights the mirrored
    fragments as the front face lights the originals, and each lights one side only."""
    p = precision_of("highp")
    rng = np.random.default_rng(5)
    # on a 2^-10 grid, so that the mirrored points are as exact in float32 as these
    P = np.round((rng.normal(size=(32, 3)) * 0.5 + (0.0, 0.0, -1.0)) * 1024.0) / 1024.0
    N = rng.normal(size=(32, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    mirror = np.array([1.0, 1.0, -1.0])
    centre = (0.0, 0.0, -2.0)
    mat = material("lambert", "blinn_phong")
    front = light("rect", position=centre, axis_u=(0.5, 0.0, 0.0), axis_v=(0.0, 0.3, 0.0))
    back = light("rect", position=centre, axis_u=(0.0, 0.3, 0.0), axis_v=(0.5, 0.0, 0.0))
    # mirrored about the plane z = -2: V changes with P, so compare Lambert alone
    lam = material("lambert", None)
    a = reference(Group(P, N, lam, (front,)), p)
    b = reference(Group((P - centre) * mirror + centre, N * mirror, lam, (back,)), p)
    assert np.max(np.abs(a - b)) < 1e-12 * max(1.0, np.max(a)) and np.max(a) > 0.0
    both = reference(Group(P, N, mat, (front, back)), p)
    alone = [reference(Group(P, N, mat, (x,)), p) for x in (front, back)]
    assert np.all((alone[0] == 0.0) | (alone[1] == 0.0))  # one side each
    assert np.allclose(both, alone[0] + alone[1], rtol=1e-12, atol=0.0)


# -- the GPU against the reference ------------------------------------------------------


def _scaled_errors(gl, kind: str, mat, target="glsl330", prec="highp",
                   near: bool = True) -> np.ndarray:
    """|GPU - reference| / (colour / area) over the accuracy samples: in units of the
    emitter's radiance, the error of an integral over solid angle (sr); ``near``: with
    the near-emitter fragments."""
    gs = area.groups(mat, kind, 512, near=near)
    gpu = ProbeCache(gl).evaluate(gs, target, prec)
    p = precision_of(prec)
    out = []
    for g, c in zip(gs, gpu):
        lt = g.lights[0].params
        le = 4.0 / _rect.frame(lt["axis_u"], lt["axis_v"])[3]
        out.append(np.abs(c - area.chunked(g, p)).max(axis=1) / le)
    return np.concatenate(out)


def test_horizon_clipped_lambert_is_the_integral(gl):
    """The edge sum is exact for Lambert: on the GPU its error is rounding. Each of the
    (up to) five edges' angle x unit normal is (a x b) atan(s, c) / s of unit vertices:
    a few ulp of pi each (llvmpipe's atan and normalize: ~8 ulp), about 5 x 8 x 2^-24 x
    pi = 7.5e-6 sr, and the colour's product 3 more roundings: 1e-5 sr bounds it."""
    lam = material("lambert", None, kd=(1.0, 1.0, 1.0))
    assert np.max(_scaled_errors(gl, "rect", lam)) < 1e-5
    # sabotage: the representative point's diffuse is off by far more
    assert np.max(_scaled_errors(gl, "rect_karis", lam)) > 1e-2


@pytest.mark.full  # the quadratures against the reference on the GPU (40 s)
def test_quadrature_converges(gl):
    """More samples, smaller error: the mean error falls from 4 to 16 points, away from
    the emitter (beside it a fixed lattice does not converge: 1 cm under a 1 x 1 rectangle
    rect_quad16 stays 5 % off; docs/lights.md's region table says where each holds)."""
    for mat in (material("lambert", None, kd=(1.0,) * 3),
                material(None, "blinn_phong", ks=(1.0,) * 3)):
        means = [float(np.mean(_scaled_errors(gl, f"rect_quad{n}", mat, near=False)))
                 for n in (4, 16)]
        assert means[0] > 2.0 * means[1], means


# -- limits and stiff cases -------------------------------------------------------------


def _group(mat, kind, P, N, position, u, v, color=1.0) -> Group:
    return Group(f32(P), np.asarray(N, float), mat,
                 (light(kind, position=tuple(f32(position)), axis_u=tuple(f32(u)),
                        axis_v=tuple(f32(v)), color=(color,) * 3),))


@pytest.mark.full  # every BRDF pair, float64 and GPU (12 s)
def test_tiny_rectangle_is_the_point_light():
    """Half-axes of 1e-6: in float64 the rectangle is a point light of colour cos(t)
    at its centre (t: the angle from its normal, a Lambertian emitter), within 1e-6
    relative of colour / d^2, every BRDF; face on (on its axis), the positional light."""
    rng = np.random.default_rng(11)
    position = np.array([0.2, 0.5, -3.0])
    u, v = np.array([1e-6, 0.0, 0.0]), np.array([0.0, 1e-6, 0.0])  # facing +z
    P = position + rng.normal(size=(64, 3))
    P[:, 2] = np.maximum(P[:, 2], position[2] + 0.3)
    P[:8, :2] = position[:2]  # face on
    P = f32(P)
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ld = (position - P) / np.linalg.norm(position - P, axis=1, keepdims=True)
    N = Ld + V + 0.5 * rng.normal(size=P.shape)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    cos_e = -Ld[:, 2:3]
    p = precision_of("highp")
    scale = 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)
    for mat in all_pairs():
        g = _group(mat, "rect", P, N, position, u, v)
        point = Group(g.positions, N, mat, (light("positional", position=tuple(f32(position))),))
        ref, ref_point = reference(g, p), reference(point, p)
        assert np.max(np.abs(ref - cos_e * ref_point) / scale) < 1e-6, _names(mat)
        assert np.max(np.abs(ref[:8] - ref_point[:8]) / scale[:8]) < 1e-6
    # sabotage: a rectangle of 1e-2 is not the point light to 1e-6
    big = _group(mat, "rect", P, N, position, u * 1e4, v * 1e4)
    assert np.max(np.abs(reference(big, p) - cos_e * ref_point) / scale) > 1e-6


def _point_samples(position):
    rng = np.random.default_rng(7)
    P = position + rng.normal(size=(64, 3))
    P[:, 2] = np.maximum(P[:, 2], position[2] + 0.5)
    P = f32(P)
    Ld = (position - P) / np.linalg.norm(position - P, axis=1, keepdims=True)
    N = Ld + 0.3 * rng.normal(size=P.shape)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    return P, N, -Ld[:, 2:3], 1.0 / np.sum((position - P) ** 2, axis=1, keepdims=True)


def _point_error(cache, kind, half, target, prec, registry=DEFAULT_REGISTRY) -> float:
    """max |rectangle - cos(t) x positional light| / (colour / d^2) on the GPU, square
    half-axes ``half`` at distances 0.5 to 3, three BRDF pairs."""
    position = np.array([0.1, -0.2, -3.0])
    P, N, cos_e, scale = _point_samples(position)
    worst = 0.0
    for diffuse, specular in (("lambert", None), ("oren_nayar", "cook_torrance"),
                              ("minnaert", "blinn_phong")):
        mat = material(diffuse, specular, registry=registry)
        g = Group(P, N, mat, (light(kind, registry=registry, position=tuple(f32(position)),
                                    axis_u=(half, 0.0, 0.0), axis_v=(0.0, half, 0.0),
                                    color=(1.0,) * 3),))
        point = Group(P, N, mat, (light("positional", position=tuple(f32(position))),))
        gpu, gpu_point = cache.evaluate([g, point], target, prec)
        assert np.all(np.isfinite(gpu))
        worst = max(worst, float(np.max(np.abs(gpu - cos_e * gpu_point) / scale)))
    return worst


# (target, precision, half-axes, bound on the difference over colour / d^2):
# - highp, 1e-6: the limit, the point light within 1e-6 (17 fp32 units): below
#   POINT_EMITTER_SIZE the rectangle is shaded as colour cos / d^2 from its centre, the
#   point light's own arithmetic but for the cosine; rect_karis's representative points
#   are off the centre by up to |u| + |v|, moving cos / d^2 by up to 2 (|u| + |v|) / d more;
# - highp, 1e-3: the models' own terms, ~1e-3 / d (the specular lobe widening, 1 -
#   O(sqrt(omega) / alpha); the representative point's and the cells' offsets): 1e-2;
# - mediump, 1e-3 (fp16's normal numbers start at 6.1e-5: 1e-6 is not one): the two sides
#   differ by about 16 fp16 operations (the distance, the cosines, the products), each
#   within GLSL ES's relative 2^-10: 16 x 2^-10.
POINT_CASES = [("glsl330", "highp", 1e-6, {"rect_karis": 1e-6 + 2 * 2e-6 / 0.5}, 1e-6),
               ("glsl330", "highp", 1e-3, {}, 1e-2),
               ("es300", "mediump", 1e-3, {}, 16 * 2.0 ** -10)]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("target, prec, half, special, bound", POINT_CASES)
def test_point_sized_rectangle_on_the_gpu_is_the_point_light(gl, kind, target, prec, half,
                                                             special, bound):
    assert _point_error(ProbeCache(gl), kind, half, target, prec) < special.get(kind, bound)


def test_point_sized_rectangle_sabotaged(gl, tmp_path):
    """Without the point form (rectIsPoint always false) the edge sum of a point-sized
    rectangle cancels to rounding: far from the point light on highp at 1e-6 and on
    mediump at 1e-3, so the bounds above would catch its loss."""
    import shutil

    from shadergen.lights.rect import Rect

    for path in Rect.folder().glob("rect*.glsl"):
        shutil.copy(path, tmp_path / path.name)
    extent = tmp_path / "rect_extent.glsl"
    text = extent.read_text()
    assert "< POINT_EMITTER_SIZE" in text
    extent.write_text(text.replace("< POINT_EMITTER_SIZE", "< 0.0"))
    registry = DEFAULT_REGISTRY.copy()
    # unchecked: its copy of rect.glsl defines what rect_karis's does, which registration
    # refuses (a pair with both would not compile); these pairs hold the rectangle alone
    registry.register(type("Rect", (Rect,), {"snippet_dir": tmp_path,
                                             "__module__": __name__}), check_glsl=False)
    cache = ProbeCache(gl)
    for target, prec, half, _, bound in (POINT_CASES[0], POINT_CASES[2]):
        assert _point_error(cache, "rect", half, target, prec, registry) > 10 * bound


def _stiff_groups(kind: str) -> list[Group]:
    """Fragments in the rectangle's plane (edge on: inside it, on its edge, outside it),
    behind it, touching it (1e-4 in front), an emitter straddling the horizon, one 20
    times larger than its distance, a tiny one (1e-6), grazing views (N.V = 0) and a zero
    normal, under every BRDF pair."""
    out = []
    centre = np.array([0.0, 0.0, -4.0])
    u, v = np.array([0.5, 0.0, 0.0]), np.array([0.0, 0.3, 0.0])  # facing +z
    spots = [centre, centre + (0.5, 0.0, 0.0), centre + (2.0, 0.1, 0.0),  # in its plane
             centre + (0.1, 0.1, -1.0), centre + (0.0, 0.0, -1e-4),  # behind
             centre + (0.1, 0.05, 1e-4), centre + (0.5, 0.3, 1e-4),  # touching
             centre + (0.2, 0.0, 0.3), centre + (0.0, 0.0, 2.0)]
    normals = [(0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.6, 0.0, 0.8), (0.0, 0.0, -1.0),
               (0.0, 0.0, 0.0), (0.0, 0.6, -0.8)]
    for mat in all_pairs():
        for scale_uv in (1.0, 40.0, 2e-6):  # as it is, 20 x larger than its distance, tiny
            for N in normals:
                out.append(_group(mat, kind, np.array(spots), np.array([N] * len(spots)),
                                  centre, u * scale_uv, v * scale_uv))
        # grazing: the eye in the fragment's tangent plane
        P = np.array([[0.0, 0.0, -3.0], [1.0, 0.0, -3.0]])
        out.append(_group(mat, kind, P, np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
                          centre, u, v))
    return out


@pytest.mark.full  # every rectangle form's stiff cases on the GPU (up to 50 s a case)
@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("target, prec", [("glsl330", "highp"), ("es300", "mediump"),
                                          ("es100", "mediump")])
def test_stiff_cases_are_finite(gl, kind, target, prec):
    gs = _stiff_groups(kind)
    each = ProbeCache(gl).evaluate(gs, target, prec)
    gpu = np.concatenate(each)
    assert np.all(np.isfinite(gpu)) and np.all(gpu >= 0.0)
    assert np.max(gpu) > 0.0  # not a black image
    # behind the one-sided rectangle and in its plane: exactly 0 (spots 0 to 4; the
    # grazing groups have 2 fragments)
    spots = len(gs[0])
    assert all(np.all(c[:5] == 0.0) for g, c in zip(gs, each) if len(g) == spots)
    # the float64 reference is RectLight's, the same for every kind: checked once
    if kind == KINDS[0] and target != "es100":
        ref = [reference(g, precision_of(prec)) for g in gs]
        assert all(np.all(np.isfinite(r)) and np.all(r >= 0.0) for r in ref)
        assert all(np.all(r[:5] == 0.0) for g, r in zip(gs, ref) if len(g) == spots)


def test_every_rect_kind_and_brdf_has_an_accuracy_row(gl):
    """`shadergen accuracy --cases area --kinds rect...` has a row per kind x BRDF (at 8
    samples and no timing: the rows and their finite errors, not the numbers)."""
    rows = area.measure(gl, n=8, frames=0, precisions=(("glsl330", "highp"),), kinds=KINDS)
    want = {(k, name) for k in KINDS for name, _ in area.brdf_materials(DEFAULT_REGISTRY)}
    assert {(r.kind, r.brdf) for r in rows} == want
    assert all(np.isfinite(r.max_abs) and r.nonfinite == 0 for r in rows)
    assert set(KINDS) <= set(area.area_kinds(DEFAULT_REGISTRY))
