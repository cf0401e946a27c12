"""Deferred shading against forward, pixel by pixel, on every example and the showcase.

The bound is the G-buffer format's: shadergen/deferred/accuracy.py derives what
storing P, N, the colours and the parameters (32-bit channels; or half floats, a
16-bit unorm normal and a position rebuilt from 24-bit depth) can do to the colour,
through the float64 reference, and adds it to the forward tolerance of the
accuracy harness. Deferred must stay within forward's tolerance plus its own of
forward at every interior pixel, and within its own of the reference wherever
forward is within its own (the harness's reference has known departures, e.g.
Minnaert at m = 0, where neither pipeline is compared with it).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import shadergen as s
from shadergen import scene_file
from shadergen.deferred import compose_deferred
from shadergen.errors import UserError
from shadergen.runtime.assemble import build_scene
from shadergen.runtime.deferred_check import compare
from shadergen.runtime.render import render_linear
from tiers import full

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted(p.name for p in (ROOT / "examples").glob("*.toml"))
SCENES = ["showcase", *EXAMPLES]


def _description(name: str) -> scene_file.SceneDescription:
    if name == "showcase":
        from shadergen.runtime import showcase

        return showcase.description()
    return scene_file.load(ROOT / "examples" / name)


def _size(name: str) -> tuple[int, int]:
    return (96, 120) if name == "showcase" else (120, 90)


def _check(c, name: str) -> None:
    assert c.pixels > 0, name
    d_f = np.abs(c.deferred - c.forward)
    over = d_f > c.forward_tolerance + c.deferred_tolerance
    assert not over.any(), (name, int(over.any(axis=1).sum()), c.worst())
    allowed = np.all(np.abs(c.forward - c.reference) <= c.forward_tolerance, axis=1)
    assert allowed.mean() > 0.5, name  # the reference judges most pixels
    d_r = np.abs(c.deferred - c.reference)[allowed]
    assert np.all(d_r <= c.deferred_tolerance[allowed]), (name, c.worst())


def _has_area_light(name: str) -> bool:
    return any(getattr(item.module, "area_shape", "") for item in _description(name).lights.lights)


# the scenes with an area light in the full tier: their programs take llvmpipe 10-40 s to
# compile; the others (one of each point kind, the showcase) stay in the fast tier
@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
@pytest.mark.parametrize("name", [full(n) if _has_area_light(n) else n for n in SCENES])
def test_deferred_matches_forward_within_the_formats_bound(gl, name, gbuffer):
    scene = build_scene(gl, _description(name))
    stage = scene.output  # the showcase's recommended one: compared before it, then restored
    try:
        c = compare(scene, _size(name), gbuffer)
    except UserError as exc:  # a module without a float64 reference or error budget
        pytest.skip(f"the accuracy harness gives no tolerance here: {exc}")
    finally:
        after = scene.output
        scene.release()
    assert after == stage
    _check(c, f"{name} {gbuffer}")
    assert np.isfinite(c.deferred).all()


@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
def test_proxy_spheres_match_forward_too(gl, gbuffer):
    scene = build_scene(gl, _description("bounded.toml"))
    scene.deferred.volumes = "sphere"
    drawn = []
    real = scene.deferred._light_pass
    scene.deferred._light_pass = lambda p, *a, **k: (drawn.append(len(a) > 3 or "mesh" in k),
                                                     real(p, *a, **k))
    try:
        c = compare(scene, _size("bounded.toml"), gbuffer)
    finally:
        scene.release()
    assert any(drawn), "no light was drawn over a proxy sphere"
    _check(c, f"bounded.toml spheres {gbuffer}")


def _sabotaged(set_, role: str, old: str, new: str):
    """``set_`` with ``old`` replaced by ``new`` in the programs of ``role``."""
    def patch(p):
        if p is None or p.role != role or old not in p.fragment:
            return p
        return replace(p, fragment=p.fragment.replace(old, new), key=p.key + "-sabotaged")

    return replace(set_, geometry=tuple(patch(p) for p in set_.geometry),
                   screen=tuple(patch(p) for p in set_.screen),
                   volumes={k: tuple(patch(p) for p in v) for k, v in set_.volumes.items()})


SABOTAGES = [
    # normals in 8 bits where the format promises 16 (or 32)
    ("geometry", "octEncode(N)", "floor(octEncode(N) * 127.0) / 127.0", "precise"),
    ("geometry", "octEncode(N)", "floor(octEncode(N) * 127.0) / 127.0", "compact"),
    # Kd through 8 bits
    ("geometry", "vec4(uKd,", "vec4(floor(uKd * 255.0) / 255.0,", "precise"),
    ("geometry", "vec4(min(uKd, MAX_HALF),", "vec4(floor(uKd * 255.0) / 255.0,", "compact"),
    # the position rebuilt from the pixel's corner instead of its centre
    ("lighting", "gl_FragCoord.xy / uViewportSize", "(gl_FragCoord.xy - 0.5) / uViewportSize",
     "compact"),
]


@pytest.mark.parametrize("role,old,new,gbuffer", SABOTAGES)
def test_a_sabotaged_gbuffer_is_caught(gl, monkeypatch, role, old, new, gbuffer):
    import shadergen.runtime.deferred as runtime

    real = runtime.compose_deferred
    touched = []

    def compose(structures, lights, target, format, *args, **kwargs):
        out = real(structures, lights, target, format, *args, **kwargs)
        if format != gbuffer:
            return out  # compare()'s precise read-back of P and N stays honest
        sabotaged = _sabotaged(out, role, old, new)
        touched.append(sabotaged != out)
        return sabotaged

    monkeypatch.setattr(runtime, "compose_deferred", compose)
    scene = build_scene(gl, _description("course.toml"))
    try:
        c = compare(scene, _size("course.toml"), gbuffer)
    finally:
        scene.release()
    assert touched and all(touched), f"nothing to sabotage: {old!r}"
    with pytest.raises(AssertionError):
        _check(c, "sabotaged")


# -- leave-out ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", SCENES)
def test_every_declared_uniform_and_attribute_is_active(gl, name):
    d = _description(name)
    structures = [o.material.structure for o in d.objects]
    for gbuffer in ("precise", "compact"):
        # the scissor programs and the proxy spheres' (volumes="sphere" has both)
        programs = compose_deferred(structures, d.lights, "glsl330", gbuffer,
                                    volumes="sphere").programs
        assert programs
        for p in programs:
            prog = gl.program(vertex_shader=p.vertex, fragment_shader=p.fragment)
            try:
                active = set(prog)
            finally:
                prog.release()
            declared = {v.name for v in p.uniforms} | {v.name for v in p.attributes}
            assert declared <= active, (p.name, declared - active)


def _layout(*materials, lights=("ambient", "directional"), gbuffer="precise"):
    ls = s.LightSet(tuple(s.light(k) for k in lights))
    return compose_deferred([m.structure for m in materials], ls, "glsl330", gbuffer)


def test_the_layout_holds_only_what_the_materials_read():
    lambert = _layout(s.material("lambert"), lights=("directional",)).layout
    assert {sl.field.name for sl in lambert.slots} == {"N", "Kd"}  # no P, Ks, Ka, id
    specular = _layout(s.material("lambert", "blinn_phong"), lights=("positional",)).layout
    assert {sl.field.name for sl in specular.slots} == {"P", "N", "Kd", "Ks", "param0"}
    assert specular.params == (tuple(f for f in specular.params[0]),)
    assert [f.name for f in specular.params[0]] == ["blinnPhongNs"]
    minnaert = _layout(s.material("minnaert")).layout
    assert [f.name for f in minnaert.params[0]] == ["minnaertM"]
    assert minnaert.has("Ka") and not minnaert.has("Ks")
    two = _layout(s.material("lambert"), s.material("minnaert")).layout
    assert two.material_id and not lambert.material_id
    compact = _layout(s.material("lambert", "phong"), lights=("positional",),
                      gbuffer="compact").layout
    assert not compact.stores_position and compact.rebuilt  # from depth
    assert compact.bytes_per_pixel < specular.bytes_per_pixel


def test_textured_kd_is_sampled_by_the_geometry_pass(gl, tmp_path):
    from PIL import Image

    Image.new("RGB", (4, 4), (200, 30, 30)).save(tmp_path / "kd.png")
    textured = s.material("lambert", texture=str(tmp_path / "kd.png"))
    d = _layout(textured, lights=("directional",))
    geometry, = d.geometry
    assert "vTexcoord" in geometry.vertex
    assert "uniform sampler2D uKdMap;" in geometry.fragment  # declared, not only read
    assert not any("exc" in sl.field.name.lower() for sl in d.layout.slots)
    assert {sl.field.name for sl in d.layout.slots} == {"N", "Kd"}
    assert all("Texcoord" not in p.fragment for p in d.programs if p.role == "lighting")


# -- stiff values --------------------------------------------------------------------------


def _stiff_image(gl, gbuffer: str) -> np.ndarray:
    from shadergen.runtime.primitives import plane, uv_sphere

    lights = s.LightSet((
        s.light("ambient", color=(1e30, 1e30, 1e30)),
        s.light("positional", position=(0.0, 1.0, 0.0), color=(1e30, 1.0, 0.0)),  # on the sphere
        s.light("spot", position=(0.0, 0.0, 0.0), angle_min=30, angle_max=30),  # inside it
        s.light("directional", direction=(0.0, 0.0, 1.0), color=(0.0, 0.0, 0.0)),
    ))
    scene = s_scene(gl, lights, gbuffer)
    scene.add(uv_sphere(), s.material("lambert", "blinn_phong", kd=(1e30, 0.0, 0.5),
                                   specular_params={"ns": 1e6}))
    scene.add(plane(), s.material("oren_nayar", "cook_torrance", ka=(0.0, 0.0, 0.0),
                                  specular_params={"roughness": 0.0, "f0": 1.0}),
              np.diag([10.0, 1.0, 10.0, 1.0]) @ np.eye(4))
    try:
        return render_linear(scene, (64, 48), samples=0)
    finally:
        scene.release()


@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
def test_no_nan_or_inf_on_stiff_values(gl, gbuffer):
    image = _stiff_image(gl, gbuffer)
    assert np.isfinite(image).all()
    assert image.max() > 0.0


def s_scene(gl, lights, gbuffer):
    from shadergen.runtime.scene import Scene
    from shadergen.scene_file import Camera

    return Scene(gl, lights, Camera(position=(0.0, 2.0, 4.0)), pipeline="deferred",
                 gbuffer=gbuffer)


# a G-buffer of one attachment: ambient light alone reads Ka and nothing else (the
# single-attachment colour mask was restored in moderngl's state only, so the geometry
# pass wrote nothing and the frame was black, exit 0)
ONE_ATTACHMENT = {
    "lambert under ambient": {"diffuse": "lambert"},
    "phong alone under ambient": {"diffuse": "none", "specular": "phong"},
}


@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
@pytest.mark.parametrize("material", ONE_ATTACHMENT)
def test_an_ambient_only_scene_renders_deferred_as_forward(gl, material, gbuffer):
    description = scene_file.parse({"lights": [{"kind": "ambient"}],
                                    "objects": [{"material": ONE_ATTACHMENT[material]}]})
    scene = build_scene(gl, description)
    try:
        assert len(scene.deferred.programs.layout.attachments) == 1, material
        c = compare(scene, (48, 40), gbuffer)
    finally:
        scene.release()
    assert c.deferred.max() > 0.0, f"{material} {gbuffer}: the deferred frame is black"
    _check(c, f"{material} {gbuffer}")


@pytest.mark.parametrize("kd_source", ["texture", "texture_vertex"])
@pytest.mark.parametrize("gbuffer", ["precise", "compact"])
def test_a_textured_material_renders_deferred_as_forward(gl, tmp_path, gbuffer, kd_source):
    """The G-buffer program of a Kd texture read uKdMap without declaring it: no
    textured material could be drawn deferred (a GLSL compile error). With vertex
    colours too (in [0, 1], so Kd stays <= 1), the G-buffer holds their product."""
    from PIL import Image

    from shadergen.runtime.mesh import Mesh
    from shadergen.runtime.primitives import uv_sphere
    from shadergen.runtime.scene import Scene

    image = np.zeros((8, 8, 3), np.uint8)
    image[::2, :] = (200, 40, 20)
    image[1::2, :] = (20, 160, 220)
    Image.fromarray(image).save(tmp_path / "kd.png")

    def sphere() -> Mesh:
        mesh = uv_sphere(1.0, 32, 16)
        if kd_source == "texture":
            return mesh
        t = (mesh.positions[:, 1:2] + 1.0) / 2.0  # a colour varying along its height
        return Mesh(mesh.positions, mesh.indices, normals=mesh.normals,
                    texcoords=mesh.texcoords, colors=np.hstack([t, 1.0 - t, 0.5 + 0 * t]))

    def draw(**pipeline) -> np.ndarray:
        scene = Scene(gl, [s.light("directional", direction=(0.3, 0.6, 1.0))], **pipeline)
        scene.add(sphere(), s.material("lambert", kd_source=kd_source,
                                   texture=str(tmp_path / "kd.png")))
        try:
            return render_linear(scene, (48, 40), 0)
        finally:
            scene.release()

    forward, deferred = draw(), draw(pipeline="deferred", gbuffer=gbuffer)
    lit = forward.max(axis=2) > 0.05
    assert lit.sum() >= 100  # the sphere covers about 280 of the 1,920 pixels
    # the same texel lookups (nearest or linear alike) through an RGBA32F or RGBA16F
    # channel: a half float's relative step is 2^-11, and Kd <= 1 times N.L <= 1
    assert np.abs(deferred - forward)[lit].max() <= 2.0 ** -10
