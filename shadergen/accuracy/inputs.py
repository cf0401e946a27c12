"""What a probe draws: samples that share one set of uniform values."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from shadergen.lightset import Light, LightSet
from shadergen.material import Material


def f32(x: object) -> np.ndarray:
    """float64 array of the float32 values a GPU receives for ``x``."""
    return np.asarray(np.asarray(x, dtype=np.float32), dtype=np.float64)


def normal_matrix(model_view: np.ndarray) -> np.ndarray:
    """matN: the inverse transpose of matVM's upper-left 3x3 (course 4.2)."""
    return np.linalg.inv(np.asarray(model_view, dtype=np.float64)[:3, :3]).T


@dataclass(frozen=True)
class Group:
    """Samples (object-space positions and normals, one per probe pixel) shaded by
    one material under one set of lights, through one model-view matrix. Lights
    are given in camera space (the probe's view matrix is the identity). Tangents
    (object space, what ``aTangent`` holds) are perpendicular to the normals: by
    default :func:`tangents_for` them, a function of each normal alone, so a copy of
    some of the samples (tiled, cut, re-lit) gets the same tangents."""

    positions: np.ndarray
    normals: np.ndarray
    material: Material
    lights: tuple[Light, ...]
    model_view: np.ndarray = field(default_factory=lambda: np.eye(4))
    tangents: np.ndarray | None = None

    def __post_init__(self) -> None:
        pos = f32(self.positions).reshape(-1, 3)
        nrm = f32(self.normals).reshape(-1, 3)
        if len(pos) != len(nrm):
            raise ValueError(f"{len(pos)} positions but {len(nrm)} normals")
        tan = f32(tangents_for(nrm) if self.tangents is None else self.tangents).reshape(-1, 3)
        if len(tan) != len(nrm):
            raise ValueError(f"{len(nrm)} normals but {len(tan)} tangents")
        object.__setattr__(self, "positions", pos)
        object.__setattr__(self, "normals", nrm)
        object.__setattr__(self, "tangents", tan)
        object.__setattr__(self, "model_view", f32(self.model_view).reshape(4, 4))
        object.__setattr__(self, "lights", tuple(self.lights))

    def __len__(self) -> int:
        return len(self.positions)

    @property
    def light_set(self) -> LightSet:
        """The lights, ordered by the material's registry (the one the pair is made in)."""
        return LightSet(self.lights, self.material.registry)

    def camera_positions(self) -> np.ndarray:
        """vPosition in float64: matVM (p, 1)."""
        mv = self.model_view
        return self.positions @ mv[:3, :3].T + mv[:3, 3]

    def camera_normals(self) -> np.ndarray:
        """vNormal in float64: matN n (not unit length)."""
        return self.normals @ normal_matrix(self.model_view).T

    def camera_tangents(self) -> np.ndarray:
        """vTangent in float64: matVM (t, 0) (not unit length; perpendicular to matN n,
        since (M t).(M^-T n) = t.n = 0)."""
        assert self.tangents is not None  # set in __post_init__
        return self.tangents @ self.model_view[:3, :3].T


def tangents_for(normals: np.ndarray) -> np.ndarray:
    """A unit tangent perpendicular to each normal, turned about it by an angle that
    is a hash of the normal: an anisotropic BRDF sees every orientation of its
    tangent frame, and the same normal always gets the same tangent. A zero normal
    gets +x."""
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    unit_n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    # the axis least aligned with N: the cross product is far from zero
    axis = np.eye(3)[np.argmin(np.abs(unit_n), axis=1)]
    b1 = np.cross(unit_n, axis)
    b1 /= np.maximum(np.linalg.norm(b1, axis=1, keepdims=True), 1e-300)
    b2 = np.cross(unit_n, b1)
    turn = 2.0 * np.pi * np.modf(np.abs(unit_n @ [12.9898, 78.233, 37.719]) * 43.7585)[0]
    t = np.cos(turn)[:, None] * b1 + np.sin(turn)[:, None] * b2
    return np.where(length > 0, t, [1.0, 0.0, 0.0])


def split(values: np.ndarray, groups: Sequence[Group]) -> list[np.ndarray]:
    """Rows of ``values`` cut into one array per group."""
    out, start = [], 0
    for g in groups:
        out.append(values[start:start + len(g)])
        start += len(g)
    return out
