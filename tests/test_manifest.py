"""The manifest (docs/manifest.md): its JSON Schema, shipped in the package, holds for
every pair of the variant matrix; and it carries what a foreign binder needs."""

from __future__ import annotations

import json
from importlib import resources

import fastjsonschema
import numpy as np
import pytest

import shadergen as s
from shadergen.expressions import evaluate
from shadergen.targets import TARGETS


@pytest.fixture(scope="module")
def validate():
    schema = json.loads(resources.files("shadergen").joinpath("manifest.schema.json")
                        .read_text(encoding="utf-8"))
    return fastjsonschema.compile(schema)


# the whole matrix: full tier (the fast tier checks every module's set: test_every_module)
@pytest.mark.full
@pytest.mark.parametrize("target", sorted(TARGETS))
def test_every_manifest_of_the_matrix_follows_the_schema(composed_matrix, validate, target):
    kinds = ["highp", "loops"] + (["mediump"] if TARGETS[target].es else [])
    checked = 0
    for kind in kinds:
        for pair in composed_matrix.pairs(target, kind):
            validate(json.loads(pair.manifest_json()))
            checked += 1
    assert checked > 0


def test_every_manifest_of_the_material_structures_follows_the_schema(validate):
    """Kd's sources, the maps, their texcoord streams and the alpha modes on every target
    (matrix_materials.kd_source_specs): the composed matrix above holds none of them, and
    the schema's streams once lacked the tangent frame's bitangents."""
    from shadergen.matrix_materials import kd_source_specs

    streams = set()
    for spec in kd_source_specs():
        pair = s.compose(spec.material, dict(spec.lights), spec.target)
        manifest = json.loads(pair.manifest_json())
        validate(manifest)
        streams |= {a["mesh"] for a in manifest["attributes"]}
    assert {"texcoords1", "bitangents", "colors"} <= streams  # what it covers


def test_the_schema_check_bites(validate):
    manifest = s.compose(s.material("lambert"), {"spot": 2}).manifest
    broken = json.loads(json.dumps(manifest))
    del broken["uniforms"][3]["feed"]
    with pytest.raises(fastjsonschema.JsonSchemaException):
        validate(broken)
    wrong = json.loads(json.dumps(manifest))
    wrong["uniforms"][-1]["feed"]["how"] = "guess"
    with pytest.raises(fastjsonschema.JsonSchemaException):
        validate(wrong)


def test_values_defaults_and_variants_are_data(validate):
    mat = s.material("oren_nayar", "blinn_phong", kd=(0.8, 0.2, 0.2),
                     specular_params={"ns": 64})
    lights = s.LightSet((s.light("spot", angle_min=10), s.light("spot"), s.light("ambient")))
    manifest = s.compose(mat, lights, target="es300").manifest_for(mat, lights)
    validate(manifest)
    by = {u["name"]: u for u in manifest["uniforms"]}
    assert by["uKd"]["value"] == [0.8, 0.2, 0.2] and by["uKd"]["default"] == [0.8, 0.8, 0.8]
    assert by["uBlinnPhongNs"]["value"] == 64.0 and by["uBlinnPhongNs"]["default"] == 32.0
    assert by["uSpotPosition"]["feed"] == {"source": "light", "kind": "spot",
                                           "field": "position", "how": "point"}
    assert by["uSpotDirection"]["feed"]["how"] == "direction"
    assert manifest["material"]["diffuse"]["default_options"] == {"form": "trigfree"}
    # the derived cone: its expressions, evaluated on the inputs given, are the values
    for name in ("uSpotConeScale", "uSpotConeOffset"):
        cone = by[name]
        for i in range(2):
            inputs = {k: v[i] for k, v in cone["input_values"].items()}
            (got,) = [evaluate(c, inputs) for c in cone["feed"]["components"]]
            assert got == pytest.approx(cone["value"][i], rel=1e-12)
        assert cone["input_values"]["angle_min"] == [10.0, 20.0]


def test_every_derived_uniform_is_its_formula():
    """A derived uniform is its formula alone (params.Derived): its value is the formula
    evaluated, finite at random inputs in range, and the spot's cone is the float64
    reference's smoothstep scale and offset (lights/spot.py), so the formula cannot drift."""
    import numpy as np

    from shadergen.lights.spot import cone_scale_offset

    rng = np.random.default_rng(7)
    checked = 0
    for module in s.DEFAULT_REGISTRY.modules():
        params = module.params_by_name()
        for d in module.derived:
            for _ in range(50):
                values = {}
                for name in d.inputs:
                    p = params[name]
                    values[name] = float(rng.uniform(max(p.low, 1e-3), min(p.high, 1e3)))
                if "angle_min" in values and values["angle_min"] > values["angle_max"]:
                    values["angle_min"], values["angle_max"] = values["angle_max"], values["angle_min"]
                got = d.value(module.name, *(values[n] for n in d.inputs))
                got = list(got) if isinstance(got, tuple) else [got]
                assert got == [evaluate(c, values) for c in d.components]
                assert all(np.isfinite(got)), (module.name, d.name, values)
                if d.name in ("cone_scale", "cone_offset"):
                    want = cone_scale_offset(values["angle_min"], values["angle_max"])
                    assert got == pytest.approx([want[d.name == "cone_offset"]], rel=1e-12,
                                                abs=1e-15), (module.name, values)
                checked += 1
    assert checked >= 200  # spot and spot_windowed, two values each


def test_textures_say_unit_colour_space_origin_and_filtering(validate):
    mat = s.material("lambert", texture="bricks.png")
    manifest = s.compose(mat, {"directional": 1}, target="es100").manifest_for(mat)
    validate(manifest)
    (tex,) = manifest["textures"]
    assert tex == {"uniform": "uKdMap", "unit": 0, "colour_space": "srgb",
                   "origin": "bottom-left", "min_filter": "linear_mipmap_linear",
                   "mag_filter": "linear", "mipmaps": True, "wrap": "repeat",
                   "image": "bricks.png"}
    attrs = {a["name"]: a["mesh"] for a in manifest["attributes"]}
    assert attrs == {"aPosition": "positions", "aNormal": "normals", "aTexcoord": "texcoords"}


def test_departures_from_the_textbook_are_listed_and_hold():
    """Where a model departs from its textbook formula, the manifest says so, and the
    float64 reference (which the GPU output is held to) behaves as it says."""
    import numpy as np

    reg = s.DEFAULT_REGISTRY
    listed = {m.name: m.departures for m in [*reg.diffuse.values(), *reg.specular.values()]
              if m.departures}
    assert set(listed) == {"phong", "blinn_phong", "cook_torrance", "oren_nayar", "minnaert",
                           "metallic_roughness"}
    N = np.array([[0.0, 0.0, 1.0]])
    # a light just behind the surface, the viewer mirrored about N: the textbook
    # (R.L)^ns and (N.H)^ns are > 0, the references give no highlight
    L = np.array([[0.0, 0.995, -0.0998]]) / np.linalg.norm([0.0, 0.995, -0.0998])
    V = np.array([[0.0, -0.6, 0.8]])
    for name in ("phong", "blinn_phong"):
        assert reg.specular[name].reference(N, L, V, ns=2.0)[0] == 0.0
    # a view below the horizon (N.V < 0) shades as the grazing view (N.V = 0)
    Lf = np.array([[0.6, 0.0, 0.8]])
    below, grazing = np.array([[0.0, 0.8, -0.6]]), np.array([[0.0, 1.0, 0.0]])
    ct, on = reg.specular["cook_torrance"], reg.diffuse["oren_nayar"]
    # Cook-Torrance: N.V clamped to 0 in the visibility (H is still made from V): finite
    # and non-negative where an unclamped N.V = -0.6 would make lambdaL negative
    value = ct.reference(N, Lf, below)[0]
    assert np.isfinite(value) and value >= 0.0
    assert on.reference(N, Lf, below)[0] == pytest.approx(on.reference(N, Lf, grazing)[0])
    # glTF's BRDF at V = -L (a view below the horizon, the light above): no half vector, so
    # V.H = 0, the dielectric's Fresnel is 1 and its diffuse 0, though N.L > 0
    mr = reg.specular["metallic_roughness"]
    assert (mr.reference(N, Lf, -Lf, metallic=0.0) == 0.0).all()
    assert (mr.reference(N, Lf, Lf, metallic=0.0) > 0.0).all()
    # Minnaert at m = 0: x^1e-4 (the exponent floor, a listed guard) where x = N.L N.V > 0,
    # 0 at a grazing light
    mi = reg.diffuse["minnaert"]
    assert mi.reference(N, Lf, Lf, m=0.0)[0] == pytest.approx(0.64 ** 1e-4, rel=1e-15)
    assert mi.reference(N, np.array([[1.0, 0.0, 0.0]]), Lf, m=0.0)[0] == 0.0
    manifest = s.compose(s.material("minnaert", "phong"), {"spot": 1}).manifest
    assert manifest["material"]["specular"]["departures"] == list(listed["phong"])


def test_a_shared_pair_lists_each_objects_values(tmp_path, validate):
    """Objects that share a pair each have their values in `objects` (docs/manifest.md):
    examples/area.toml's two emitters share one pair, and its `uKa` was the first one's
    (the blue emitter's was in no file). No material uniform of a scene's manifest has a
    `value`, which would be one object's only."""
    from pathlib import Path

    from shadergen import scene_file
    from shadergen.cli import main

    scene_path = Path(__file__).resolve().parent.parent / "examples" / "area.toml"
    assert main(["generate", str(scene_path), "-o", str(tmp_path)]) == 0
    scene = scene_file.load(str(scene_path))
    manifests = [json.loads(p.read_text()) for p in sorted(tmp_path.glob("*.json"))]
    listed: dict[int, dict] = {}
    for manifest in manifests:
        validate(manifest)
        material_uniforms = {u["name"] for u in manifest["uniforms"]
                             if u["feed"]["source"] == "material"}
        for u in manifest["uniforms"]:
            assert not (u["name"] in material_uniforms and "value" in u), u["name"]
        for entry in manifest["objects"]:
            assert set(entry["values"]) <= material_uniforms
            listed[entry["index"]] = entry
    # every object is listed once, with its own colour
    assert sorted(listed) == list(range(len(scene.objects)))
    for i, obj in enumerate(scene.objects):
        assert listed[i]["name"] == obj.name
        own = obj.material.uniform_values()
        for name, value in listed[i]["values"].items():
            assert np.asarray(value, dtype=float) == pytest.approx(
                np.asarray(own[name], dtype=float)), (obj.name, name)
    shared = [m for m in manifests if len(m["objects"]) > 1]
    assert shared, "area.toml's emitters share a pair"
    colours = {tuple(o["values"]["uKa"]) for o in shared[0]["objects"]}
    assert len(colours) == len(shared[0]["objects"])
