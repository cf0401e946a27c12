"""The scene graph: each node's world matrix (``matrix``, or translation @ rotation @
scale, composed down the hierarchy), and the cameras and KHR_lights_punctual lights the
nodes place. A hierarchy that is not a set of trees (a cycle, a node with two parents)
is refused: it has no world matrices."""

from __future__ import annotations

import math

import numpy as np

from ..errors import show
from .checks import GltfError, index, indices, item, number, numbers, table, text
from .model import GltfCamera, GltfLight
from .read import Document, scene_nodes

LIGHTS = "KHR_lights_punctual"


def world_matrices(doc: Document) -> list[tuple[int, np.ndarray]]:
    """(node, world matrix) for every node of the drawn scene, depth first, parents first."""
    nodes = doc.gltf.nodes or []
    check_trees(doc)
    out: list[tuple[int, np.ndarray]] = []
    drawn: set[int] = set()
    stack = [(n, np.eye(4)) for n in reversed(scene_nodes(doc))]
    while stack:  # iterative: a chain of 100,000 nodes is not a RecursionError
        n, parent = stack.pop()
        if n in drawn:
            raise GltfError(f"node {n} is listed twice in the scene's nodes (or is a root "
                            "and a child)")
        drawn.add(n)
        with np.errstate(over="ignore", invalid="ignore"):  # checked on the next line
            world = parent @ local_matrix(doc, n)
        if not np.isfinite(world).all():
            raise GltfError(f"node {n}'s world matrix overflows (scales too large)")
        out.append((n, world))
        children = indices(nodes[n].children, f"node {n}.children")
        for c in reversed(children):
            stack.append((index(c, len(nodes), f"node {n}.children", "nodes"), world))
    return out


def check_trees(doc: Document) -> None:
    """Every node has one parent at most and none is its own ancestor, drawn or not."""
    nodes = doc.gltf.nodes or []
    parent: dict[int, int] = {}
    for n, node in enumerate(nodes):
        for c in indices(node.children, f"node {n}.children"):
            c = index(c, len(nodes), f"node {n}.children", "nodes")
            if c in parent:
                raise GltfError(f"node {c} is a child of node {parent[c]} and of node {n} "
                                "(or listed twice): the nodes must form trees")
            parent[c] = n
    reached = {n for n in range(len(nodes)) if n not in parent}
    stack = list(reached)
    while stack:
        for c in indices(nodes[stack.pop()].children, "children"):
            reached.add(c)
            stack.append(c)
    for n in range(len(nodes)):
        if n not in reached:  # one parent each, yet not under a root: below a cycle
            walked, seen, at = [], set(), n
            while at not in seen:
                walked.append(at)
                seen.add(at)
                at = parent[at]
            ring = walked[walked.index(at):]  # at, its parent, its grandparent, ...
            path = " -> ".join(str(k) for k in [at, *reversed(ring[1:]), at])
            raise GltfError(f"node {at} is its own ancestor (children {path}): a cycle")


def local_matrix(doc: Document, n: int) -> np.ndarray:
    node = doc.gltf.nodes[n]
    where = f"node {n}"
    if node.matrix is not None:
        if any(v is not None for v in (node.translation, node.rotation, node.scale)):
            doc.notes.append(f"{where} has both matrix and translation/rotation/scale: "
                             "the matrix is used")
        # glTF stores the matrix column by column
        return np.array(numbers(node.matrix, 16, f"{where}.matrix")).reshape(4, 4).T
    t = numbers(node.translation, 3, f"{where}.translation", (0, 0, 0))
    x, y, z, w = numbers(node.rotation, 4, f"{where}.rotation", (0, 0, 0, 1))
    s = numbers(node.scale, 3, f"{where}.scale", (1, 1, 1))
    length = math.sqrt(x * x + y * y + z * z + w * w)
    if length < 1e-6:  # far from the unit quaternion the spec requires: no rotation
        raise GltfError(f"{where}.rotation = {[x, y, z, w]} is not a unit quaternion")
    x, y, z, w = x / length, y / length, z / length, w / length
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    out = np.eye(4)
    out[:3, :3] = rotation * np.array(s)  # R @ diag(s): column j scaled by s[j]
    out[:3, 3] = t
    return out


def camera(doc: Document, placed: list[tuple[int, np.ndarray]]) -> GltfCamera | None:
    """The first perspective camera in the drawn scene (notes for the others)."""
    found: GltfCamera | None = None
    for n, world in placed:
        c = doc.gltf.nodes[n].camera
        if c is None:
            continue
        c, cam = item(doc.gltf.cameras, c, f"node {n}.camera", "cameras")
        where = f"camera {c}"
        kind = text(cam.type, f"{where}.type", "")
        if kind == "orthographic":
            doc.notes.append(f"{where} (node {n}) is orthographic: only perspective "
                             "cameras are read, it is left out")
            continue
        if kind != "perspective" or cam.perspective is None:
            raise GltfError(f"{where}.type = {show(kind)} must be 'perspective' or "
                            "'orthographic' (with its object)")
        if found is not None:
            doc.notes.append(f"{where} (node {n}) is left out: the first perspective "
                             f"camera ({found.name}) is used")
            continue
        p = cam.perspective
        yfov = number(p.yfov, f"{where}.perspective.yfov", low=1e-6, high=math.pi - 1e-6)
        znear = number(p.znear, f"{where}.perspective.znear", low=1e-12)
        zfar = None if p.zfar is None else number(p.zfar, f"{where}.perspective.zfar")
        if zfar is not None and zfar <= znear:
            raise GltfError(f"{where}.perspective.zfar ({zfar:g}) must be > znear "
                            f"({znear:g})")
        aspect = (None if p.aspectRatio is None else
                  number(p.aspectRatio, f"{where}.perspective.aspectRatio", low=1e-6))
        name = text(cam.name, f"{where}.name", "") or where
        found = GltfCamera(name, yfov, znear, zfar, aspect, _frozen(world))
    return found


def lights(doc: Document, placed: list[tuple[int, np.ndarray]]) -> list[GltfLight]:
    """Every KHR_lights_punctual light a drawn node places."""
    declared = table(doc.gltf.extensions, "extensions").get(LIGHTS)
    table_ = table(declared, f"extensions.{LIGHTS}")
    listed = table_.get("lights") or []
    if not isinstance(listed, list):
        raise GltfError(f"extensions.{LIGHTS}.lights must be a list")
    out = []
    for n, world in placed:
        ext = table(doc.gltf.nodes[n].extensions, f"node {n}.extensions").get(LIGHTS)
        if ext is None:
            continue
        ref = table(ext, f"node {n}.extensions.{LIGHTS}").get("light")
        i, light = item(listed, ref, f"node {n}.extensions.{LIGHTS}.light",
                        f"{LIGHTS} lights")
        made = _light(table(light, f"{LIGHTS} light {i}"), f"{LIGHTS} light {i}", world)
        if made is None:
            doc.notes.append(f"{LIGHTS} light {i} (node {n}) is left out: its node's "
                             "scale 0 gives it no direction")
        else:
            out.append(made)
    return out


def _light(light: dict, where: str, world: np.ndarray) -> GltfLight | None:
    kind = text(light.get("type"), f"{where}.type", "")
    if kind not in ("directional", "point", "spot"):
        raise GltfError(f"{where}.type = {show(kind)} must be directional, point or spot")
    color = numbers(light.get("color"), 3, f"{where}.color", (1, 1, 1))
    intensity = number(light.get("intensity"), f"{where}.intensity", default=1.0, low=0)
    range_ = light.get("range")
    if range_ is not None:
        range_ = number(range_, f"{where}.range", low=1e-12)
    inner, outer = 0.0, math.pi / 4
    if kind == "spot":
        spot = table(light.get("spot"), f"{where}.spot")
        inner = number(spot.get("innerConeAngle"), f"{where}.spot.innerConeAngle",
                       default=0.0, low=0, high=math.pi / 2)
        outer = number(spot.get("outerConeAngle"), f"{where}.spot.outerConeAngle",
                       default=math.pi / 4, low=0, high=math.pi / 2)
        if inner >= outer:
            raise GltfError(f"{where}.spot.innerConeAngle ({inner:g}) must be < "
                            f"outerConeAngle ({outer:g})")
    direction = world[:3, :3] @ np.array([0.0, 0.0, -1.0])  # a light points along -Z
    length = float(np.linalg.norm(direction))
    if length < 1e-12:
        return None
    name = text(light.get("name"), f"{where}.name", "") or where
    d = direction / length
    return GltfLight(name, kind, color, intensity, range_, inner, outer,
                     (float(world[0, 3]), float(world[1, 3]), float(world[2, 3])),
                     (float(d[0]), float(d[1]), float(d[2])))


def _frozen(matrix: np.ndarray) -> np.ndarray:
    matrix = matrix.copy()
    matrix.setflags(write=False)
    return matrix
