"""Five scenes, a sixth, heavy one, and a seventh the benchmark first missed: one
sphere, one material, one light set each.

Everything is in scene space; the camera looks at a unit sphere at the origin
from +z. ``fill`` framing covers every pixel of the frame with the sphere (so a
frame time is fragment work, not background); ``whole`` framing shows the
silhouette, where the grazing-angle guards matter, for the image tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import shadergen as sg
from shadergen.runtime.transforms import look_at, perspective

HERE = Path(__file__).resolve().parent
HANDWRITTEN = HERE / "handwritten"

EYE = (0.0, 0.0, 3.0)
#: half-angle under which the unit sphere is seen from EYE
_SPHERE_HALF_ANGLE = math.degrees(math.asin(1.0 / 3.0))
#: vertical field of view per framing; fill keeps the frame's corners on the sphere
#: (tan(fov/2) * sqrt(2) < tan(half-angle)), whole leaves a margin round it
FOV = {"fill": 2.0 * math.degrees(math.atan(math.tan(math.radians(_SPHERE_HALF_ANGLE))
                                            / math.sqrt(2.0))) - 1.0,
       "whole": 2.0 * _SPHERE_HALF_ANGLE + 4.0}


@dataclass(frozen=True)
class Scene:
    number: int
    slug: str  # the hand-written fragment shader is handwritten/<slug>.frag
    title: str
    material: sg.Material
    lights: sg.LightSet
    #: the hand-written vertex shader, shared by the scenes that need the same varyings
    vertex: str = "position_normal"

    @property
    def vertex_path(self) -> Path:
        return HANDWRITTEN / f"{self.vertex}.vert"

    @property
    def fragment_path(self) -> Path:
        return HANDWRITTEN / f"{self.slug}.frag"

    def handwritten(self) -> tuple[str, str]:
        return (self.vertex_path.read_text(encoding="utf-8"),
                self.fragment_path.read_text(encoding="utf-8"))


def _lights(*items: sg.Light) -> sg.LightSet:
    return sg.LightSet(tuple(items))


def _ring(count: int) -> tuple[sg.Light, ...]:
    """``count`` positional lights on a circle in front of the sphere, hues round the wheel."""
    out = []
    for k in range(count):
        a = 2.0 * math.pi * k / count
        hue = np.array([math.cos(a), math.cos(a - 2.1), math.cos(a + 2.1)]) * 0.5 + 0.5
        out.append(sg.light("positional", position=(2.2 * math.cos(a), 2.2 * math.sin(a), 2.0),
                            color=tuple(float(c) for c in 1.2 * hue + 0.2)))
    return tuple(out)


def _toward_origin(p: tuple[float, float, float]) -> tuple[float, float, float]:
    return (-p[0], -p[1], -p[2])


SCENES: tuple[Scene, ...] = (
    Scene(1, "lambert_directional", "Lambert, 1 directional",
          sg.material("lambert", kd=(0.8, 0.3, 0.2)),
          _lights(sg.light("directional", direction=(1.0, 1.0, 1.0))), vertex="normal_only"),
    Scene(2, "blinn_phong_positional", "Blinn-Phong, 1 positional",
          sg.material("lambert", "blinn_phong", kd=(0.2, 0.4, 0.8), ks=(0.6, 0.6, 0.6)),
          _lights(sg.light("positional", position=(1.2, 1.5, 2.5), color=(4.0, 4.0, 4.0)))),
    Scene(3, "oren_nayar_cook_torrance_all", "Oren-Nayar + Cook-Torrance, 1 of each kind",
          sg.material("oren_nayar", "cook_torrance", kd=(0.8, 0.5, 0.3), ks=(1.0, 1.0, 1.0),
                      diffuse_params={"sigma2": 0.3},
                      specular_params={"roughness": 0.4, "f0": 0.04}),
          _lights(sg.light("ambient", color=(0.05, 0.05, 0.06)),
                  sg.light("directional", direction=(-1.0, 1.0, 1.0), color=(0.6, 0.6, 0.6)),
                  sg.light("positional", position=(1.5, 0.5, 2.5), color=(3.0, 3.0, 3.0)),
                  sg.light("spot", position=(0.0, 3.0, 1.0), direction=(0.0, -3.0, -1.0),
                           angle_min=20.0, angle_max=30.0, color=(5.0, 4.5, 4.0)))),
    Scene(4, "blinn_phong_8_positional", "Blinn-Phong, 8 positional",
          sg.material("lambert", "blinn_phong", kd=(0.5, 0.5, 0.5), ks=(0.5, 0.5, 0.5),
                      specular_params={"ns": 48.0}),
          _lights(*_ring(8))),
    Scene(5, "toon_lambert_phong_2_spots", "toon over Lambert + Phong, 2 spots",
          sg.material("lambert", "phong", toon=True, kd=(0.9, 0.6, 0.2), ks=(0.6, 0.6, 0.6)),
          _lights(sg.light("spot", position=(-1.5, 1.5, 2.5),
                           direction=_toward_origin((-1.5, 1.5, 2.5)),
                           angle_min=12.0, angle_max=20.0, color=(6.0, 5.0, 4.0)),
                  sg.light("spot", position=(1.5, -1.0, 2.5),
                           direction=_toward_origin((1.5, -1.0, 2.5)),
                           angle_min=10.0, angle_max=18.0, color=(3.0, 4.0, 6.0)))),
    # the heavy case: a BRDF with a large body times many lights, where unrolling pays
    Scene(6, "oren_nayar_cook_torrance_8_positional", "Oren-Nayar + Cook-Torrance, 8 positional",
          sg.material("oren_nayar", "cook_torrance", kd=(0.8, 0.5, 0.3), ks=(1.0, 1.0, 1.0),
                      diffuse_params={"sigma2": 0.3},
                      specular_params={"roughness": 0.4, "f0": 0.04}),
          _lights(*_ring(8))),
    # a light BRDF with view terms under several lights of a kind: generated / hand-written
    # rose to 1.07 here while scenes 1 to 6 stayed within 1.03 (issue 22)
    Scene(7, "oren_nayar_4_directional", "Oren-Nayar, 4 directional",
          sg.material("oren_nayar", kd=(0.8, 0.5, 0.3), diffuse_params={"sigma2": 0.5}),
          _lights(sg.light("directional", direction=(1.0, 1.0, 1.0), color=(0.9, 0.8, 0.7)),
                  sg.light("directional", direction=(-1.0, 0.5, 1.0), color=(0.3, 0.4, 0.6)),
                  sg.light("directional", direction=(0.0, -1.0, 0.5), color=(0.5, 0.3, 0.2)),
                  sg.light("directional", direction=(0.6, -0.4, 0.7), color=(0.4, 0.5, 0.4)))),
)


def view_matrix() -> np.ndarray:
    return look_at(EYE, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))


def projection_matrix(framing: str = "fill", aspect: float = 1.0) -> np.ndarray:
    return perspective(FOV[framing], aspect, 1.0, 5.0)
