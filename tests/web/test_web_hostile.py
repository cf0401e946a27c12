"""shadergen.js given what a student's own page might pass it: wrong types, NaN, arrays of
the wrong length, degenerate cameras, malformed pairs. Each must be refused with an Error
that names the argument and what was given, not a TypeError from inside the runtime, a GL
error or a silently black (or NaN) image."""

from __future__ import annotations

from typing import Any

import pytest

from .helpers import open_page

#: names every snippet may use: the runtime, the page, its context and scene, a small
#: triangle mesh (overrides replace its streams) and a function that draws one object of
#: the scene with a mesh and matrices of the caller's
PRELUDE = """
const r = shadergenRuntime, P = shadergenPage, gl = P.gl, sc = P.scene;
const obj = sc.objects[0], mat = obj.material, vals = mat.values, lights = sc.lights;
const tri = (extra = {}) => new r.Mesh({ name: "tri", positions: new Float32Array([-1, -1, 0, 1, -1, 0, 0, 1, 0]),
  normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), texcoords: new Float32Array(6),
  indices: new Uint32Array([0, 1, 2]), ...extra });
const frame = (ls = lights) => new r.LightFrame(ls, sc.viewMatrix());
const drawWith = (mesh = obj.mesh, matP = sc.projectionMatrix(1), matVM = r.multiply4(sc.viewMatrix(), obj.matM),
                  material = mat) => { material.setLights(frame()); mesh.draw(material, matP, matVM); };
"""


def outcome(page: Any, code: str) -> str | None:
    """What one snippet did: None if it returned, else the class and message of what it
    threw; a GL error it left is an outcome too. The scene's camera is put back after."""
    return page.evaluate("() => {" + PRELUDE + """
        const camera = { ...sc.camera };
        try { (() => {""" + code + """})(); }
        catch (e) { return `${e && e.constructor && e.constructor.name}: ${e && e.message}`; }
        finally { Object.assign(sc.camera, camera); mat.deselect(); }
        const error = gl.getError();
        return error ? `GL error ${error}` : null; }""")


def assert_refused(page: Any, cases: list[tuple[str, list[str]]]) -> None:
    """Each snippet throws an Error (not a TypeError or RangeError) whose message holds
    every one of its words."""
    wrong = []
    for code, words in cases:
        got = outcome(page, code)
        if got is None or not got.startswith("Error: ") or not all(w in got for w in words):
            wrong.append(f"{code}\n    -> {got}\n    wanted an Error with {words}")
    assert not wrong, "\n".join(wrong)


@pytest.fixture()
def textured(page, pages):
    open_page(page, pages("textured"), size="32x24", antialias=0)
    return page


def test_perspective_refuses_a_projection_that_draws_nothing(textured):
    """fov 0 or 180, near 0, near >= far drew a black frame; strings were concatenated
    ('10' + '0.1' = '100.1') into a wrong matrix; a missing argument made it NaN."""
    assert_refused(textured, [
        ("r.perspective(0, 1, 0.1, 10)", ["fovY is 0", "(0, 180)"]),
        ("r.perspective(180, 1, 0.1, 10)", ["fovY is 180"]),
        ("r.perspective(NaN, 1, 0.1, 10)", ["fovY is NaN"]),
        ("r.perspective('45', 1, 0.1, 10)", ['fovY is "45"']),
        ("r.perspective(45, 0, 0.1, 10)", ["aspect is 0"]),
        ("r.perspective(45, undefined, 0.1, 10)", ["aspect is undefined"]),
        ("r.perspective(45, 1, 0, 10)", ["near = 0, far = 10", "0 < near < far"]),
        ("r.perspective(45, 1, 10, 1)", ["near = 10, far = 1"]),
        ("r.perspective(45, 1, 1, 1)", ["near = 1, far = 1"]),
        ("r.perspective(45, 1, '0.1', '10')", ['near = "0.1", far = "10"']),
        ("r.perspective(45, 1, 0.1, Infinity)", ["far = Infinity"]),
        ("r.perspective(45, 1)", ["near = undefined"]),
        ("sc.camera.fov = 0; P.draw()", ["fovY is 0"]),
        ("sc.camera.near = 200; P.draw()", ["near = 200, far = 100"]),
    ])
    assert outcome(textured, "r.perspective(179, 0.5, 1e-3, 1e3)") is None


def test_look_at_names_the_vector_it_cannot_use(textured):
    """A missing or null vector was a TypeError from inside; a short one or NaN said the
    camera was at its look_at point; Infinity said up was parallel."""
    assert_refused(textured, [
        ("r.lookAt([0, 0, 5], [0, 0, 0])", ["lookAt: up is undefined", "3 finite numbers"]),
        ("r.lookAt(null, [0, 0, 0], [0, 1, 0])", ["lookAt: eye is null"]),
        ("r.lookAt([0, 5], [0, 0, 0], [0, 1, 0])", ["lookAt: eye is [0, 5]"]),
        ("r.lookAt([NaN, 0, 5], [0, 0, 0], [0, 1, 0])", ["lookAt: eye is [NaN, 0, 5]"]),
        ("r.lookAt([0, 0, 5], [Infinity, 0, 0], [0, 1, 0])", ["lookAt: target is [Infinity, 0, 0]"]),
        ("r.lookAt('005', [0, 0, 0], [0, 1, 0])", ['lookAt: eye is "005"']),
        ("r.lookAt([1, 2, 3], [1, 2, 3], [0, 1, 0])", ["looks nowhere", "[1, 2, 3]"]),
        ("r.lookAt([0, 0, 5], [0, 0, 0], [0, 0, 2])", ["up [0, 0, 2] is parallel", "[0, 0, -5]"]),
        ("sc.camera.up = [0, 1]; P.draw()", ["lookAt: up is [0, 1]"]),
    ])
    assert outcome(textured, "r.lookAt(new Float32Array([0, 0, 5]), [0, 0, 0], [0, 1, 0])") is None


def test_material_values_are_checked_when_set(textured):
    """NaN, Infinity or 1e39 (Infinity in float32) in a colour or parameter drew NaN
    pixels; numbers as strings were coerced; null values or a term without params threw
    a TypeError; a Float32Array colour (gl-matrix's vec3) was refused as '1 numbers'."""
    assert_refused(textured, [
        ("mat.values = { ...vals, ka: [NaN, 0, 0] }", ["uKa: material.ka is [NaN, 0, 0]", "3 finite numbers (vec3)"]),
        ("mat.values = { ...vals, ka: [Infinity, 1, 1] }", ["material.ka is [Infinity, 1, 1]"]),
        ("mat.values = { ...vals, ka: [1e39, 1, 1] }", ["material.ka is [1e+39, 1, 1]"]),
        ("mat.values = { ...vals, ka: [1, 0] }", ["material.ka is [1, 0]"]),
        ("mat.values = { ...vals, ka: 'red' }", ['material.ka is "red"']),
        ("mat.values = { ...vals, ka: ['1', '0', '0'] }", ['material.ka is ["1", "0", "0"]']),
        ("mat.values = { ...vals, ka: { r: 1, g: 0, b: 0 } }", ["material.ka is an object {r, g, b}"]),
        ("mat.values = { ...vals, ka: new Float32Array(2) }", ["material.ka is Float32Array(2) [0, 0]"]),
        ("mat.values = null", ["material values are null, not an object"]),
        ("mat.values = undefined", ["material values are undefined"]),
        ("mat.values = { ...vals, specular: { ...vals.specular, params: { ns: NaN } } }",
         ["uPhongNs: phong.ns is NaN, not a finite number (float)"]),
        ("mat.values = { ...vals, specular: { model: 'phong' } }", ["uPhongNs: the material's specular.params is missing"]),
    ])
    assert outcome(textured, "mat.values = { ...vals, ka: new Float32Array([1, 0.5, 0]) }; P.draw()") is None
    assert outcome(textured, "mat.values = { ...vals, ka: new Float64Array([1, 0.5, 0]) }; P.draw()") is None


def test_a_texture_value_must_be_a_live_texture(textured):
    """A URL or an image in place of a Texture (now refused when set), or a released
    Texture, bound no texture: a black texture, no error."""
    assert_refused(textured, [
        ("mat.values = { ...vals, texture: 'textures/waves.png' }",
         ['uKdMap: material.texture is "textures/waves.png", not a Texture']),
        ("mat.values = { ...vals, texture: new Image() }", ["material.texture is an HTMLImageElement"]),
        ("sc.textures[0].release(); P.draw()", ["uKdMap: material.texture is a Texture already released"]),
    ])


def test_a_light_frame_checks_its_lights(textured):
    """Lights not an array, or an entry without params, threw a TypeError; a NaN, short or
    string position and a zero direction drew NaN; a Float32Array colour was refused as '4
    numbers for vec3[2]'; a light of a kind the pair lacks was left out unseen; an array
    given to setLights failed with 'this._lights.value is not a function'."""
    positional = "{ kind: 'positional', params: { position: %s, color: [1, 1, 1] } }"
    assert_refused(textured, [
        ("new r.LightFrame(null, sc.viewMatrix())", ["LightFrame: lights is null, not an array"]),
        ("new r.LightFrame({}, sc.viewMatrix())", ["LightFrame: lights is an object {}"]),
        ("new r.LightFrame([...lights, null], sc.viewMatrix())", ["LightFrame: lights[4] is null"]),
        ("new r.LightFrame([{ kind: 'ambient' }], sc.viewMatrix())", ["lights[0] is an object {kind}, not {kind, params}"]),
        ("new r.LightFrame(lights, [1, 0, 0])", ["LightFrame: matV (a column-major 4x4) is [1, 0, 0]"]),
        ("mat.setLights(lights)", ["setLights: frame is [", "not a LightFrame"]),
    ] + [
        (f"mat.setLights(frame([...lights.slice(0, 3), {positional % given}])); obj.mesh.draw(mat, r.identity4(), r.identity4())",
         [f"uPositionalPosition: positional.position (positional light 1) is {shown}", "3 finite numbers"])
        for given, shown in (("[NaN, 0, 0]", "[NaN, 0, 0]"), ("[1, 0]", "[1, 0]"), ("'abc'", '"abc"'))
    ] + [
        ("mat.setLights(frame(lights.map((l) => l.kind === 'directional' ? { kind: 'directional', "
         "params: { ...l.params, direction: [0, 0, 0] } } : l))); obj.mesh.draw(mat, r.identity4(), r.identity4())",
         ["uDirectionalDirection: directional.direction is [0, 0, 0]", "points nowhere"]),
        ("mat.setLights(frame([...lights, { kind: 'positional', params: lights[3].params }])); "
         "obj.mesh.draw(mat, r.identity4(), r.identity4())", ["the pair has 2 positional light(s), the scene 3"]),
        ("mat.setLights(frame([...lights, { kind: 'spot', params: {} }])); obj.mesh.draw(mat, r.identity4(), r.identity4())",
         ["has no spot light; the frame has 1", "1 ambient, 1 directional, 2 positional"]),
    ])
    assert outcome(textured, "mat.setLights(frame(lights.map((l) => ({ kind: l.kind, params: Object.fromEntries("
                   "Object.entries(l.params).map(([k, v]) => [k, Float32Array.from(v)])) })))); "
                   "obj.mesh.draw(mat, r.identity4(), r.identity4())") is None


def test_draw_checks_its_matrices_and_material(textured):
    """matP null or short, or a matrix as an array of columns, left a GL error and drew
    nothing; matVM undefined threw a TypeError; NaN or a singular matVM drew NaN; a
    material that is not one threw 'material.select is not a function'."""
    assert_refused(textured, [
        ("drawWith(obj.mesh, null)", ["matP (a column-major 4x4) is null, not 16 finite numbers"]),
        ("drawWith(obj.mesh, [1, 2, 3])", ["matP (a column-major 4x4) is [1, 2, 3]"]),
        ("drawWith(obj.mesh, undefined, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -5, 1]])",
         ["matVM (a column-major 4x4) is [..., ..., ..., ...]"]),
        ("drawWith(obj.mesh, r.identity4(), [NaN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])",
         ["matVM (a column-major 4x4) is [NaN, 0"]),
        ("drawWith(obj.mesh, r.identity4(), [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1])",
         ["uMatN: matVM [1, 0, 0, 0, 0, 0", "singular 3x3", "matN is not finite"]),
        ("obj.mesh.draw(null, r.identity4(), r.identity4())", ["mesh sphere: draw: material is null, not a Material"]),
        ("obj.mesh.draw('phong', r.identity4(), r.identity4())", ['draw: material is "phong"']),
        ("mat.setLights(frame()); mat.select(null, r.identity4(), r.identity4())", ["select: mesh is null, not a Mesh"]),
    ])


def test_a_mesh_checks_its_arrays(textured):
    """Indices past the vertex count (or negative, or fractions) drew stray triangles;
    streams shorter than the vertex count were read past their end; a NaN position lost
    its triangle unseen; a missing positions or indices, or no argument, threw a TypeError;
    a binary block shorter than its layout threw a RangeError."""
    assert_refused(textured, [
        ("new r.Mesh()", ["Mesh: undefined is not {name, positions, indices"]),
        ("new r.Mesh({ name: 'm', indices: [0, 1, 2] })", ["mesh m: positions is undefined, not x, y, z for each vertex"]),
        ("tri({ positions: new Float32Array(8) })", ["mesh tri: positions is Float32Array(8)"]),
        ("tri({ positions: new Float32Array([NaN, 0, 0, 1, 0, 0, 0, 1, 0]) })",
         ["mesh tri: positions is Float32Array(9) [NaN, 0", "not an array of finite numbers"]),
        ("tri({ normals: 'up' })", ['mesh tri: normals is "up"']),
        ("tri({ indices: undefined })", ["mesh tri: indices is undefined, not 3 vertex indices for each triangle"]),
        ("tri({ indices: [0, 1] })", ["mesh tri: indices is [0, 1]"]),
        ("tri({ indices: [0, 1, 5] })", ["mesh tri: indices[2] is 5, not one of its 3 vertices (0 to 2)"]),
        ("tri({ indices: new Uint32Array([0, 1, 70000]) })", ["indices[2] is 70000"]),
        ("tri({ indices: [0, -1, 2] })", ["indices[1] is -1"]),
        ("tri({ indices: [0, 1.5, 2] })", ["indices[1] is 1.5"]),
        ("drawWith(tri({ normals: new Float32Array(6) }))",
         ["mesh tri: normals has 6 numbers for 3 vertices; the material reads 3 a vertex (9)"]),
        ("drawWith(tri({ texcoords: new Float32Array(2) }))", ["mesh tri: texcoords has 2 numbers for 3 vertices"]),
        ("r.Mesh.fromBinary('m', { vertices: 3, triangles: 1, streams: { positions: { offset: 0, components: 3 } }, "
         "indices: { offset: 36 } }, new ArrayBuffer(10))", ["mesh m: positions at byte 0, 36 bytes, is not within its 10 bytes"]),
    ])


def test_a_mesh_of_plain_or_float64_arrays_draws_as_float32_does(textured):
    """A plain array made an empty buffer (bufferData's size overload) and drew nothing;
    a Float64Array was read as float32 (wrong vertices). Both now become Float32Arrays."""
    lit = textured.evaluate("() => {" + PRELUDE + """
        const draw = (m) => { gl.viewport(0, 0, 32, 24); gl.clearColor(0, 0, 0, 1);
          gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT); gl.disable(gl.DEPTH_TEST);
          mat.setLights(frame());
          m.draw(mat, r.perspective(60, 4 / 3, 0.1, 10), r.lookAt([0, 0, 3], [0, 0, 0], [0, 1, 0]));
          const p = new Uint8Array(32 * 24 * 4); gl.readPixels(0, 0, 32, 24, gl.RGBA, gl.UNSIGNED_BYTE, p);
          let lit = 0; for (let i = 0; i < p.length; i += 4) lit += p[i] + p[i + 1] + p[i + 2] > 0;
          return [lit, Array.from(p).join()]; };
        const xyz = [-1, -1, 0, 1, -1, 0, 0, 1, 0];
        return [draw(tri()), draw(tri({ positions: xyz, normals: [0, 0, 1, 0, 0, 1, 0, 0, 1], indices: [0, 1, 2] })),
                draw(tri({ positions: Float64Array.from(xyz) })), gl.getError()]; }""")
    assert lit[0][0] > 50  # the triangle drew
    assert lit[1] == lit[0] and lit[2] == lit[0] and lit[3] == 0


def test_a_pair_and_its_manifest_are_checked(textured):
    """A pair's parts are put together by the student's page: a manifest given as the pair,
    as JSON text or with fields missing, no GLSL text or no context threw TypeErrors; a
    version "2" (text) said "manifest version 2, this runtime reads 2"."""
    make = "new r.Material(gl, { ...mat.pair, %s }, vals)"
    no = lambda field: "manifest: (({ %s, ...m }) => ({ ...m, key: 'k-%s' }))(mat.manifest)" % (field, field)  # noqa: E731
    assert_refused(textured, [
        ("new r.Material(gl, mat.manifest, vals)", ["pair is an object {manifest_version,", "this is a manifest",
                                                    "a pair is {vertex, fragment, manifest}"]),
        (make % "manifest: JSON.stringify(mat.manifest)", ["its manifest is JSON text: give JSON.parse of it"]),
        (make % "manifest: null", ["its manifest is null"]),
        ("r.program(gl)", ["pair is undefined"]),
        (make % "manifest: { ...mat.manifest, manifest_version: '2' }", ['manifest version "2", this runtime reads 2']),
        (make % no("manifest_version"), ["manifest version missing"]),
        (make % no("uniforms"), ["its manifest has no uniforms (an array)"]),
        (make % "manifest: (({ key, ...m }) => m)(mat.manifest)", ["its manifest has no key (text)"]),
        (make % "manifest: { ...mat.manifest, key: 'k-feed', uniforms: mat.manifest.uniforms.map((u) => ({ ...u, feed: undefined })) }",
         ["uniform uMatP has no feed"]),
        (make % no("textures"), ["uniform uKdMap reads textures[0], which the manifest does not have"]),
        (make % "manifest: { ...mat.manifest, key: 'k-vert' }, vertex: undefined", ["vertex is undefined, not the GLSL text of its .vert file"]),
        ("new r.Material(null, mat.pair, vals)", ["gl is null, not a WebGL context"]),
        ("new r.Material(document.createElement('canvas').getContext('2d'), mat.pair, vals)", ["gl is a CanvasRenderingContext2D"]),
    ])


def test_a_texture_checks_its_image_and_spec(textured):
    """An image not loaded yet (or whose URL is a 404) left a GL error and a black texture;
    no image, a URL or no spec threw TypeErrors ("Overload resolution failed"); an unknown
    filter left a GL error."""
    spec = "mat.manifest.textures[0]"
    assert_refused(textured, [
        (f"const img = new Image(); img.src = 'missing.png'; new r.Texture(gl, img, {spec})",
         ["Texture: image ", "/missing.png has not loaded (or failed to): wait for loadImage(url)"]),
        (f"new r.Texture(gl, undefined, {spec})", ["Texture: image is undefined, not an image with pixels"]),
        (f"new r.Texture(gl, 'textures/waves.png', {spec})", ['Texture: image is "textures/waves.png"']),
        ("const c = document.createElement('canvas'); new r.Texture(gl, c)", ["Texture: spec is undefined"]),
        (f"const c = document.createElement('canvas'); new r.Texture(gl, c, {{ ...{spec}, min_filter: 'trilinear' }})",
         ['Texture: spec.min_filter is "trilinear", not one of nearest, linear,']),
    ])
    failed = textured.evaluate("""() => new Promise((resolve) => { const img = new Image();
        img.onerror = img.onload = () => { try { new shadergenRuntime.Texture(shadergenPage.gl, img,
          shadergenPage.scene.objects[0].material.manifest.textures[0]); resolve(null); }
          catch (e) { resolve(e.message); } };
        img.src = 'missing.png'; })""")
    assert failed and "has not loaded (or failed to)" in failed
    assert outcome(textured, f"const c = document.createElement('canvas'); c.width = c.height = 4; new r.Texture(gl, c, {spec})") is None
