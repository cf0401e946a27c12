"""glTF scenes to draw, for comparing renderers (tests/web/test_gltf_three.py): a
metallic x roughness grid of spheres and a single sphere, each with its camera and its
KHR_lights_punctual lights. Built on make.py's Builder; the numbers are the module's
constants, so a test can say what it expects without reading the file back.

Each builder writes one file into ``folder`` and returns its path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pygltflib as g

from .make import USHORT, Builder

#: the spheres' tessellation: segments around, rings from pole to pole
SEGMENTS, RINGS = 32, 16
#: the base colour of every sphere (linear, as glTF's baseColorFactor)
BASE_COLOR = (0.9, 0.5, 0.2)
#: the grid: metallic along x (columns), roughness along y (rows, bottom to top)
METALLIC = (0.0, 1 / 3, 2 / 3, 1.0)
ROUGHNESS = (0.05, 0.35, 0.65, 1.0)
GRID_SPACING = 1.0
GRID_RADIUS = 0.4
#: the grid's camera: at GRID_CAMERA on +z, looking down -z (the node's identity rotation)
GRID_CAMERA = {"translation": [0.0, 0.0, 6.0],
               "perspective": {"yfov": 0.72, "znear": 0.1, "zfar": 100.0,
                               "aspectRatio": 4 / 3}}
#: the grid's lights by name: (KHR light, where it stands, the point it looks at or None)
GRID_LIGHTS: dict[str, tuple[dict[str, Any], list[float], list[float] | None]] = {
    "directional": ({"type": "directional", "intensity": 2.0, "name": "sun"},
                    [3.0, 3.0, 3.0], [0.0, 0.0, 0.0]),
    "point": ({"type": "point", "color": [1.0, 0.9, 0.8], "intensity": 20.0,
               "name": "bulb"}, [1.0, 1.5, 3.0], None),
    "point_range": ({"type": "point", "intensity": 20.0, "range": 6.0,
                     "name": "bounded bulb"}, [-1.0, 1.5, 3.0], None),
    "spot": ({"type": "spot", "intensity": 30.0, "name": "spot",
              "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.45}},
             [0.0, 0.0, 4.0], [0.3, 0.2, 0.0]),
}
#: the single sphere: its radius, its camera and its one directional light
SPHERE_RADIUS = 1.0
SPHERE_CAMERA = {"translation": [0.0, 0.0, 4.0],
                 "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100.0,
                                 "aspectRatio": 4 / 3}}
SPHERE_LIGHT = ({"type": "directional", "intensity": 2.5, "name": "sun"},
                [2.0, 2.0, 3.0], [0.0, 0.0, 0.0])
#: the single sphere's materials: (metallic, roughness)
SPHERES = {"dielectric": (0.0, 0.5), "metal": (1.0, 0.4)}


def uv_sphere(radius: float, segments: int = SEGMENTS,
              rings: int = RINGS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A UV sphere about the origin, y up: positions, unit normals, uint16 triangles
    (counter-clockwise seen from outside)."""
    theta = np.linspace(0, math.pi, rings + 1)  # from +y
    phi = np.linspace(0, 2 * math.pi, segments + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    normals = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)],
                       axis=-1).reshape(-1, 3).astype(np.float32)
    row = segments + 1
    tris = []
    for i in range(rings):
        for j in range(segments):
            a, b = i * row + j, (i + 1) * row + j
            if i > 0:
                tris.append((a, b, a + 1))
            if i < rings - 1:
                tris.append((a + 1, b, b + 1))
    return normals * radius, normals, np.array(tris, np.uint16).reshape(-1)


def look_rotation(eye: Sequence[float], target: Sequence[float]) -> list[float]:
    """The quaternion (xyzw) that turns -z towards ``target`` seen from ``eye``, y up
    where it can (a glTF light or camera looks down its node's -z)."""
    forward = np.subtract(target, eye).astype(float)
    forward /= np.linalg.norm(forward)
    up = np.array([0.0, 1.0, 0.0]) if abs(forward[1]) < 0.999 else np.array([1.0, 0.0, 0.0])
    x = np.cross(forward, up)
    x /= np.linalg.norm(x)
    y = np.cross(x, forward)
    m = np.stack([x, y, -forward], axis=1)  # columns: the node's x, y, z
    w = math.sqrt(max(0.0, 1 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    if w > 1e-6:
        return [(m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w),
                (m[1, 0] - m[0, 1]) / (4 * w), w]
    i = int(np.argmax(np.diag(m)))  # a half turn: w = 0
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(max(0.0, 1 + m[i, i] - m[j, j] - m[k, k])) * 2
    q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
    q[i], q[j], q[k] = s / 4, (m[j, i] + m[i, j]) / s, (m[k, i] + m[i, k]) / s
    return q


def _sphere_primitive(b: Builder, radius: float) -> dict[str, int]:
    positions, normals, indices = uv_sphere(radius)
    return {"POSITION": b.accessor(positions), "NORMAL": b.accessor(normals),
            "indices": b.accessor(indices, USHORT)}


def _material(b: Builder, name: str, metallic: float, roughness: float) -> int:
    b.gltf.materials.append(g.Material(name=name, pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[*BASE_COLOR, 1.0], metallicFactor=metallic,
        roughnessFactor=roughness)))
    return len(b.gltf.materials) - 1


def _camera(b: Builder, camera: dict[str, Any]) -> None:
    b.gltf.cameras = [g.Camera(type="perspective", name="eye",
                               perspective=g.Perspective(**camera["perspective"]))]
    b.node(camera=0, translation=camera["translation"], name="eye")


def _lights(b: Builder, lights: Sequence[tuple[dict[str, Any], list[float],
                                               list[float] | None]]) -> None:
    b.gltf.extensions = {"KHR_lights_punctual": {"lights": [light for light, _, _ in lights]}}
    b.gltf.extensionsUsed.append("KHR_lights_punctual")
    for i, (light, where, target) in enumerate(lights):
        rotation = look_rotation(where, target) if target is not None else None
        b.node(translation=where, rotation=rotation, name=light.get("name"),
               extensions={"KHR_lights_punctual": {"light": i}})


def grid_position(column: int, row: int) -> list[float]:
    """Where the sphere of METALLIC[column] and ROUGHNESS[row] stands."""
    return [(column - 1.5) * GRID_SPACING, (row - 1.5) * GRID_SPACING, 0.0]


def sphere_grid(folder: Path, lights: Sequence[str] = tuple(GRID_LIGHTS),
                name: str | None = None) -> Path:
    """The 4 x 4 grid: METALLIC along x, ROUGHNESS along y, every sphere BASE_COLOR;
    GRID_CAMERA and the GRID_LIGHTS named in ``lights``. A sphere's mesh is named
    ``sphere m{column} r{row}``; the nodes go row by row from the bottom left."""
    b = Builder()
    attributes = _sphere_primitive(b, GRID_RADIUS)
    indices = attributes.pop("indices")
    for row, roughness in enumerate(ROUGHNESS):
        for column, metallic in enumerate(METALLIC):
            label = f"m{column} r{row}"
            prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                               material=_material(b, label, metallic, roughness))
            b.node(mesh=b.mesh([prim], f"sphere {label}"), name=label,
                   translation=grid_position(column, row))
    _camera(b, GRID_CAMERA)
    _lights(b, [GRID_LIGHTS[n] for n in lights])
    return b.save(folder / (name or f"grid-{'-'.join(lights)}.glb"))


def single_sphere(folder: Path, kind: str, name: str | None = None) -> Path:
    """One sphere of SPHERE_RADIUS at the origin, SPHERES[kind]'s metallic and roughness,
    BASE_COLOR, under SPHERE_LIGHT, seen by SPHERE_CAMERA."""
    metallic, roughness = SPHERES[kind]
    b = Builder()
    attributes = _sphere_primitive(b, SPHERE_RADIUS)
    indices = attributes.pop("indices")
    prim = g.Primitive(attributes=g.Attributes(**attributes), indices=indices,
                       material=_material(b, kind, metallic, roughness))
    b.node(mesh=b.mesh([prim], f"sphere {kind}"), name=kind)
    _camera(b, SPHERE_CAMERA)
    _lights(b, [SPHERE_LIGHT])
    return b.save(folder / (name or f"sphere-{kind}.glb"))
