"""Built-in meshes: UV sphere, cube, plane, torus, with exact normals and texcoords."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..errors import UserError, show, unknown_name
from .mesh import Mesh


def _grid_indices(rows: int, cols: int) -> np.ndarray:
    """Two counter-clockwise triangles per cell of a (rows+1) x (cols+1) vertex grid
    whose row index grows with v and column index with u."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (r * (cols + 1) + c).ravel()
    b, d = a + 1, a + cols + 1
    return np.stack([np.stack([a, b, d + 1], 1), np.stack([a, d + 1, d], 1)], 1).reshape(-1, 3)


#: the most segments, rings or subdivisions a primitive takes: 2,048 x 2,048 is 4 million
#: vertices (20,000 x 20,000 asked for 12 GB and the process was killed)
MAX_DIVISIONS = 2048


def _count(argument: str, value: object, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
            or not low <= value <= MAX_DIVISIONS:
        raise UserError(f"{argument} = {show(value)} must be a whole number from {low} to "
                        f"{MAX_DIVISIONS}")
    return int(value)


def _size(argument: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not 0.0 < float(value) <= 1e30:
        raise UserError(f"{argument} = {show(value)} must be a number > 0 (at most 1e30)")
    return float(value)


def uv_sphere(radius: float = 1.0, segments: int = 64, rings: int = 32,
              name: str = "sphere") -> Mesh:
    """A sphere about the origin, poles on y. With ``segments`` a multiple of 4 and
    ``rings`` even, one vertex lies exactly at (0, 0, radius), facing a camera on +z."""
    radius = _size("uv_sphere(radius)", radius)
    segments = _count("uv_sphere(segments)", segments, 3)
    rings = _count("uv_sphere(rings)", rings, 2)
    u = np.linspace(0.0, 1.0, segments + 1)
    v = np.linspace(0.0, 1.0, rings + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")
    theta = (1.0 - vv) * np.pi  # polar angle from +y: v = 0 is the south pole
    phi = uu * 2.0 * np.pi
    n = np.stack([-np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)],
                 axis=-1).reshape(-1, 3)
    tex = np.stack([uu, vv], axis=-1).reshape(-1, 2)
    return Mesh(n * radius, _grid_indices(rings, segments), normals=n, texcoords=tex, name=name)


def plane(size: float = 2.0, subdivisions: int = 1, name: str = "plane") -> Mesh:
    """A square in the xz plane, facing +y, ``size`` wide, centred on the origin."""
    size = _size("plane(size)", size)
    subdivisions = _count("plane(subdivisions)", subdivisions, 1)
    t = np.linspace(-0.5, 0.5, subdivisions + 1)
    zz, xx = np.meshgrid(-t, t, indexing="ij")  # rows go towards -z, so v grows away
    pos = np.stack([xx * size, np.zeros_like(xx), zz * size], axis=-1).reshape(-1, 3)
    tex = np.stack([xx + 0.5, 0.5 - zz], axis=-1).reshape(-1, 2)
    normals = np.tile([0.0, 1.0, 0.0], (len(pos), 1))
    return Mesh(pos, _grid_indices(subdivisions, subdivisions), normals=normals, texcoords=tex,
                name=name)


def cube(size: float = 2.0, name: str = "cube") -> Mesh:
    """An axis-aligned cube, ``size`` wide: 24 vertices so each face has flat normals."""
    faces = []  # (normal, u axis, v axis): u x v = normal keeps the winding outward
    for axis in range(3):
        for sign in (1.0, -1.0):
            nrm = np.zeros(3)
            nrm[axis] = sign
            u_ax = np.zeros(3)
            u_ax[(axis + 1) % 3] = 1.0
            v_ax = np.cross(nrm, u_ax)
            faces.append((nrm, u_ax, v_ax))
    pos, nor, tex, idx = [], [], [], []
    for i, (nrm, u_ax, v_ax) in enumerate(faces):
        for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
            pos.append((nrm + (2 * du - 1) * u_ax + (2 * dv - 1) * v_ax) * size / 2.0)
            nor.append(nrm)
            tex.append((du, dv))
        b = 4 * i
        idx += [(b, b + 1, b + 2), (b, b + 2, b + 3)]
    return Mesh(np.array(pos), np.array(idx), normals=np.array(nor), texcoords=np.array(tex),
                name=name)


def torus(major: float = 1.0, minor: float = 0.35, segments: int = 64, sides: int = 24,
          name: str = "torus") -> Mesh:
    """A ring about the y axis: ``major`` radius to the tube's centre, ``minor`` of the tube."""
    u = np.linspace(0.0, 1.0, segments + 1)
    v = np.linspace(0.0, 1.0, sides + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")
    phi = uu * 2.0 * np.pi  # around the ring
    psi = vv * 2.0 * np.pi  # around the tube
    ring = np.stack([-np.sin(phi), np.zeros_like(phi), -np.cos(phi)], axis=-1)
    up = np.array([0.0, 1.0, 0.0])
    n = -np.cos(psi)[..., None] * ring + np.sin(psi)[..., None] * up
    n = n.reshape(-1, 3)
    pos = (major * ring).reshape(-1, 3) + minor * n
    tex = np.stack([uu, vv], axis=-1).reshape(-1, 2)
    # [:, ::-1]: u runs clockwise seen from +y here, so the grid's winding is reversed
    return Mesh(pos, _grid_indices(sides, segments)[:, ::-1], normals=n, texcoords=tex,
                name=name)


PRIMITIVES: dict[str, Callable[[], Mesh]] = {
    "sphere": uv_sphere, "cube": cube, "plane": plane, "torus": torus,
}


def primitive(name: str) -> Mesh:
    """A built-in mesh by the name a scene file uses."""
    try:
        return PRIMITIVES[name]()
    except KeyError:
        raise unknown_name("primitive mesh", name, PRIMITIVES) from None
