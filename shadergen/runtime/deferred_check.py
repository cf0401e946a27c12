"""Deferred against forward and the float64 reference, pixel by pixel (tests, bench).

Both pipelines draw the scene with one sample per pixel. The precise G-buffer
gives every pixel's camera-space position and normal (forward's own vPosition,
and its normal to the octahedral round trip); each object's interior pixels (its
coverage, eroded by one pixel so that no silhouette pixel counts) become a group
of samples of the accuracy harness, whose reference and tolerance they get
(shadergen.deferred.accuracy).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..accuracy.inputs import Group
from ..deferred.accuracy import camera_lights, deferred_tolerance
from .render import render_linear
from .scene import Scene, projection_matrix, view_matrix


#: samples per call of the float64 reference (an area light's holds a quadrature per
#: sample and perturbation)
CHUNK = 128


@dataclass
class Comparison:
    """Interior pixels of every object, stacked: (n, 3) arrays."""

    forward: np.ndarray
    deferred: np.ndarray
    reference: np.ndarray
    forward_tolerance: np.ndarray
    deferred_tolerance: np.ndarray
    pixels: int

    def worst(self) -> dict[str, float]:
        """The largest errors, and the largest of each error over its bound (<= 1 passes)."""
        d_f = np.abs(self.deferred - self.forward)
        d_r = np.abs(self.deferred - self.reference)
        both = self.deferred_tolerance + self.forward_tolerance
        return {"against_forward": float(d_f.max(initial=0.0)),
                "against_reference": float(d_r.max(initial=0.0)),
                "forward_ratio": float((d_f / both).max(initial=0.0)),
                "reference_ratio": float((d_r / self.deferred_tolerance).max(initial=0.0))}


def _texture(tex: object, size: tuple[int, int]) -> np.ndarray:
    data = np.frombuffer(tex.read(), dtype=np.float32)  # type: ignore[attr-defined]
    w, h = size
    return data.reshape(h, w, -1)[::-1]  # first row at the top, as render_linear


def _oct_decode(p: np.ndarray) -> np.ndarray:
    n = np.concatenate([p, 1.0 - np.abs(p[..., :1]) - np.abs(p[..., 1:2])], axis=-1)
    t = np.maximum(-n[..., 2:3], 0.0)
    n[..., :2] -= np.where(n[..., :2] >= 0.0, 1.0, -1.0) * t
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def _erode(mask: np.ndarray) -> np.ndarray:
    out = mask.copy()
    out[1:] &= mask[:-1]
    out[:-1] &= mask[1:]
    out[:, 1:] &= mask[:, :-1]
    out[:, :-1] &= mask[:, 1:]
    return out


def _depth(scene: Scene, size: tuple[int, int]) -> np.ndarray:
    return _texture(scene.deferred.textures["depth"], size)[..., 0]


def compare(scene: Scene, size: tuple[int, int], gbuffer: str, bounds: bool = True
            ) -> Comparison:
    """Draw ``scene`` forward and deferred (``gbuffer``), compare interior pixels.
    ``bounds=False``: no reference and no tolerances (NaN), for a scene the accuracy
    harness has no rounding bound for (an extended light is an approximation). The
    lighting is compared before the output stage (the reference and its bounds are linear
    radiance; the stage is the output tests'): a scene's stage is set aside meanwhile."""
    pipeline, format_, output = scene.pipeline, scene.deferred.gbuffer, scene.output
    try:
        scene.output = None
        scene.pipeline = "forward"
        forward = render_linear(scene, size, samples=0)
        scene.pipeline = "deferred"
        scene.deferred.gbuffer = "precise"
        render_linear(scene, size, samples=0)
        layout = scene.deferred.programs.layout
        colour = scene.deferred.textures["colour"]
        depth = _depth(scene, size)
        P = N = None
        if layout.has("P"):
            s = layout.slot("P")
            P = _texture(colour[s.index], size)[..., s.offset:s.offset + 3].astype(np.float64)
        if layout.has("N"):
            s = layout.slot("N")
            N = _oct_decode(_texture(colour[s.index], size)[..., s.offset:s.offset + 2]
                            .astype(np.float64))
        scene.deferred.gbuffer = gbuffer
        deferred = render_linear(scene, size, samples=0)
        owners = _owners(scene, size, depth)
    finally:
        scene.pipeline, scene.deferred.gbuffer = pipeline, format_
        scene.output = output
    aspect = size[0] / size[1]
    mat_v = view_matrix(scene.camera)
    mat_p = projection_matrix(scene.camera, aspect)
    lights = camera_lights(scene.lights.lights, mat_v)
    parts: dict[str, list[np.ndarray]] = {k: [] for k in ("f", "d", "r", "tf", "td")}
    for obj, mask in zip(scene.objects, owners):
        inner = _erode(mask)
        if not inner.any():
            continue
        n = int(inner.sum())
        positions = P[inner] if P is not None else np.zeros((n, 3))
        normals = N[inner] if N is not None else np.tile([0.0, 0.0, 1.0], (n, 1))
        parts["f"].append(forward[inner])
        parts["d"].append(deferred[inner])
        if not bounds:
            for key in ("r", "tf", "td"):
                parts[key].append(np.full((n, 3), np.nan))
            continue
        for at in range(0, n, CHUNK):  # a reference may hold large arrays per sample
            group = Group(positions[at:at + CHUNK], normals[at:at + CHUNK], obj.material,
                          lights)
            ref, tol_f, tol_d = deferred_tolerance(group, gbuffer, mat_p, _passes(scene))
            for key, value in (("r", ref), ("tf", tol_f), ("td", tol_d)):
                parts[key].append(value)
    stack = {k: np.concatenate(v) if v else np.zeros((0, 3)) for k, v in parts.items()}
    return Comparison(stack["f"], stack["d"], stack["r"], stack["tf"], stack["td"],
                      len(stack["f"]))


def _passes(scene: Scene) -> int:
    from ..deferred import split_lights

    screen, bounded = split_lights(scene.lights)
    return (1 if screen is not None else 0) + len(bounded)


def _owners(scene: Scene, size: tuple[int, int], depth: np.ndarray) -> list[np.ndarray]:
    """Each object's pixels: where its depth, drawn alone, is the scene's."""
    objects = scene.objects
    out = []
    try:
        for obj in list(objects):
            scene.objects = [obj]
            render_linear(scene, size, samples=0)
            alone = _depth(scene, size)
            out.append((alone == depth) & (depth < 1.0))
    finally:
        scene.objects = objects
    return out
