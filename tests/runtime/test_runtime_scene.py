"""Scenes over many frames: programs come from the cache, values are uniform writes."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import shadergen as s
from shadergen.runtime import primitives
from shadergen.runtime.controls import PRESETS, Controls, tunables
from shadergen.runtime.mesh import Mesh
from shadergen.runtime.render import render_linear
from shadergen.runtime.scene import Scene
from shadergen.runtime.transforms import model_matrix
from shadergen.scene_file import Camera


@pytest.fixture
def counted(ctx, monkeypatch):
    """Every program the GL context links, whoever asks for it."""
    calls: list[int] = []
    real = ctx.program

    def program(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(ctx, "program", program)
    return calls


def _lights(t: float) -> s.LightSet:
    return s.LightSet((
        s.light("ambient", color=(0.05, 0.05, 0.05)),
        s.light("positional", position=(3.0 * math.cos(t), 2.0, 3.0 * math.sin(t)),
                color=(6.0, 6.0, 6.0)),
        s.light("spot", position=(0.0, 4.0, 0.0), direction=(math.sin(t), -1.0, 0.0),
                angle_min=15.0 + 5.0 * math.sin(t), angle_max=35.0),
    ))


def test_an_animation_compiles_one_program_per_material_and_light_set(ctx, counted):
    sphere = primitives.uv_sphere(segments=24, rings=12)
    matte = s.material("oren_nayar", kd=(0.7, 0.4, 0.3))
    shiny = s.material("lambert", "blinn_phong", kd=(0.2, 0.3, 0.8))
    scene = Scene(ctx, _lights(0.0), Camera(position=(0.0, 1.0, 6.0)))
    objects = [scene.add(sphere, matte, model_matrix((-1.5, 0, 0))),
               scene.add(sphere, shiny, model_matrix((1.5, 0, 0))),
               scene.add(primitives.cube(), shiny.with_params(kd=(0.9, 0.9, 0.1)))]
    frames = []
    for i in range(40):
        t = i / 40.0 * 2.0 * math.pi
        scene.lights = _lights(t)  # lights move, spot angles change: new values only
        objects[0].material = matte.with_params(sigma2=0.5 + 0.5 * math.sin(t))
        objects[1].material = shiny.with_params(ns=8.0 + 100.0 * i)
        objects[2].matM = model_matrix((0, -1.5, 0), (0.0, 9.0 * i, 0.0), (0.5, 0.5, 0.5))
        scene.camera = replace(scene.camera, position=(6 * math.sin(t / 4), 1.0,
                                                       6 * math.cos(t / 4)))
        frames.append(render_linear(scene, (48, 32), samples=0))
    # two material structures (Oren-Nayar; Lambert + Blinn-Phong) x one light set
    assert len(counted) == 2 == scene.compilations
    assert not np.allclose(frames[0], frames[20])  # the frames did change
    # one more light changes the light set's structure: each material compiles once more
    scene.lights = s.LightSet(_lights(0.0).lights + (s.light("directional"),))
    for _ in range(3):
        render_linear(scene, (48, 32), samples=0)
    assert len(counted) == 4


def test_viewer_controls_change_values_live_and_cycle_brdfs(ctx, counted):
    scene = Scene(ctx, s.LightSet((s.light("directional", direction=(0.3, 0.5, 1.0)),)),
                  Camera(position=(0.0, 0.0, 3.0)))
    scene.add(primitives.uv_sphere(segments=24, rings=12),
              s.material("lambert", "phong", kd=(0.5, 0.5, 0.5)))
    controls = Controls(scene)
    before = render_linear(scene, (32, 32), samples=0)
    assert controls.status() == "object0: Lambert + Phong, ns = 32"
    controls.adjust(-4)  # ns x 1.25^-4: a uniform, no new program
    assert tunables(controls.object.material)[0].value == pytest.approx(32 / 1.25 ** 4)
    after = render_linear(scene, (32, 32), samples=0)
    assert len(counted) == 1
    assert not np.allclose(before, after)
    # a full lap of presets compiles each structure once; the second lap compiles none
    for _ in range(2 * len(PRESETS)):
        controls.cycle_brdf()
        render_linear(scene, (32, 32), samples=0)
    assert len(counted) == len(PRESETS)
    assert controls.object.material.colours["kd"] == (0.5, 0.5, 0.5)  # colours kept


def test_tunable_steps_stay_in_range():
    mat = s.material("oren_nayar", "cook_torrance")
    sigma2, roughness, f0 = tunables(mat)
    assert sigma2.stepped(100) == 1.0 and sigma2.stepped(-100) == 0.0
    assert roughness.stepped(1) == pytest.approx(0.45)  # (1 - 0) / 20 per step
    assert f0.param.name == "f0"


def test_cycling_a_glTF_material_keeps_its_maps_and_comes_back_whole(ctx, tmp_path):
    """A glTF object's material (metallic-roughness with maps, alpha, two sides) cycled
    through the presets: each course preset keeps the maps it can read (not the
    metallic-roughness map, whose term it lacks), the alpha mode and the sides; the
    metallic-roughness preset brings back the material the scene gave, factors and all."""
    from PIL import Image

    images = {}
    for name in ("normal", "metallic_roughness", "occlusion"):
        images[name] = str(tmp_path / f"{name}.png")
        Image.new("RGB", (4, 4), (128, 128, 255)).save(images[name])
    given = s.material(None, "metallic_roughness", kd=(0.7, 0.5, 0.3), metallic=0.2,
                       roughness=0.6, maps=images, map_texcoords={"normal": 1},
                       alpha_mode="blend", alpha=0.5, double_sided=True,
                       occlusion_strength=0.4)
    scene = Scene(ctx, s.LightSet((s.light("ambient"), s.light("directional"))),
                  Camera(position=(0.0, 0.0, 3.0)))
    p = primitives.plane(size=2.0)
    scene.add(Mesh(p.positions, p.indices, normals=p.normals, texcoords=p.texcoords,
                   texcoords1=p.texcoords), given)
    controls = Controls(scene)
    for _ in range(len(PRESETS) - 1):  # every course preset
        controls.cycle_brdf()
        mat = controls.object.material
        assert mat.specular is None or mat.specular.module.name != "metallic_roughness"
        assert set(mat.maps) == {"normal", "occlusion"}, mat.maps
        assert mat.second_texcoords == ("normal",) and mat.occlusion_strength == 0.4
        assert (mat.alpha_mode, mat.alpha, mat.double_sided) == ("blend", 0.5, True)
        assert np.isfinite(render_linear(scene, (16, 16), samples=0)).all()
    controls.cycle_brdf()  # the lap's end: glTF's own model, its own material
    assert controls.object.material is given
