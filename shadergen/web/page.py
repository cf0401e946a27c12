"""The static page of ``shadergen web``: a scene drawn in the browser by shadergen.js.

:func:`build` turns a scene description into files (relative path -> bytes):

* ``index.html``: the page; the runtime and the page's code inlined in one module
  script, since a browser loads no module from a ``file://`` page;
* ``data.js``: one classic script setting ``SHADERGEN_DATA``: the scene, each pair's
  sources and manifest, the meshes (base64 of the ``.bin`` files) and the textures
  (PNG data URLs), so the page needs no fetch and opens from ``file://``;
* ``scene.json``: the scene for people and other programs: the camera, the lights with
  their values in scene space, the objects with mesh, transform (and matM, column-major)
  and material values, each mesh's binary layout;
* ``pairs/NAME.vert|.frag|.json`` (as ``shadergen generate`` writes them),
  ``meshes/meshN.bin`` (float32 streams then uint32 indices, little-endian),
  ``textures/textureN.png``, and ``shadergen.js``, the runtime as one module.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import re
from collections.abc import Mapping
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..compose import ShaderPair, compose
from ..compose.forms import form_name
from ..compose.pair import image_of
from ..errors import ComposeError, UserError, show
from ..files import fit_name
from ..material import Material
from ..output import Output
from ..scene_file import SceneDescription
from ..targets import get_target
from . import HERE, runtime_source

#: the browser targets: WebGL2 runs es300 pairs, WebGL1 es100 pairs
WEB_TARGETS = {"es300": "WebGL2", "es100": "WebGL1"}
DEFAULT_WEB_TARGET = "es300"

#: the manifest format shadergen.js reads (docs/manifest.md)
MANIFEST_VERSION = 2

#: the marker by which an output folder is known as a page of ours (and may be replaced)
GENERATOR = '<meta name="generator" content="shadergen web">'

#: a manifest stream -> the runtime Mesh's attribute that holds it
STREAMS = {"positions": "aPosition", "normals": "aNormal", "texcoords": "aTexcoord",
           "texcoords1": "aTexcoord1", "colors": "aColor", "tangents": "aTangent",
           "bitangents": "aBitangent"}
WIDTHS = {"positions": 3, "normals": 3, "texcoords": 2, "texcoords1": 2, "colors": 3,
          "tangents": 3, "bitangents": 3}


def build(description: SceneDescription, target: str = DEFAULT_WEB_TARGET,
          precision: str = "highp", light_loops: bool = False,
          light_form: str | None = None, output: Output | None = None) -> dict[str, bytes]:
    """Every file of the page, by path relative to the output folder. ``light_form``
    (compose's; default the scene file's) or, the older way, ``light_loops``."""
    form = light_form or ("loops" if light_loops else description.light_form)
    # the output stage (docs/output.md): the command line's, else the scene's [output]
    output = output if output is not None else description.output
    check_target(target)
    if not description.objects:
        raise UserError(f"scene {show(description.name)} has no [[objects]]: nothing to draw")
    pairs: dict[str, ShaderPair] = {}
    by_key: dict[str, str] = {}
    mesh_ids: dict[str, str] = {}
    streams: dict[str, set[str]] = {}
    textures: dict[Path, int] = {}
    objects = []
    for obj in description.objects:
        pair = compose(obj.material, description.lights, target, precision,
                       light_form=form, output=output)
        name = by_key.get(pair.key)
        if name is None:
            # a file name (pairs/NAME.vert): a long structural name gets a hash (files.py)
            name = fit_name(pair.name if pair.name not in pairs else f"{pair.name}-{pair.key}")
            by_key[pair.key], pairs[name] = name, pair
        manifest = pair.manifest
        if manifest.get("manifest_version") != MANIFEST_VERSION:
            raise ComposeError(f"pair {pair.name}: manifest version "
                               f"{manifest.get('manifest_version', 1)}; shadergen.js reads "
                               f"version {MANIFEST_VERSION} (docs/manifest.md)")
        mesh_id = mesh_ids.setdefault(obj.mesh, f"mesh{len(mesh_ids)}")
        streams.setdefault(mesh_id, set()).update(a["mesh"] for a in manifest["attributes"])
        # each sampler's image, as an index into the scene's textures, by its feed's field
        images = {}
        for sampler in pair.samplers:
            image = image_of(obj.material, sampler)
            if image is not None:
                assert sampler.feed is not None
                images[sampler.feed["field"]] = textures.setdefault(
                    _texture_path(image, description.folder), len(textures))
        m = _model(obj)
        objects.append({"name": obj.name, "mesh": mesh_id, "translate": list(obj.translate),
                        "rotate": list(obj.rotate), "scale": list(obj.scale),
                        "matM": [float(x) for x in m.T.reshape(-1)], "pair": name,
                        "cull_back": not obj.double_sided,
                        **(_blended(description, obj) if pair.spec.material.alpha_mode
                           == "blend" else {}),
                        "material": material_values(obj.material, images)})
    files: dict[str, bytes] = {}
    t = get_target(target)
    for name, pair in pairs.items():
        files[f"pairs/{name}.{t.vertex_ext}"] = pair.vertex.encode()
        files[f"pairs/{name}.{t.fragment_ext}"] = pair.fragment.encode()
        files[f"pairs/{name}.json"] = (json.dumps(pair.manifest, indent=2) + "\n").encode()
    meshes, mesh_data = _meshes(description, mesh_ids, streams)
    texture_list, texture_urls = [], []
    for path, i in textures.items():
        png, (w, h) = _png(path, description.images.get(path.name))
        files[f"textures/texture{i}.png"] = png
        texture_list.append({"file": f"textures/texture{i}.png", "source": path.name,
                             "width": w, "height": h})
        texture_urls.append("data:image/png;base64," + base64.b64encode(png).decode())
    for mesh_id, data in mesh_data.items():
        files[meshes[mesh_id]["file"]] = data
    scene = {
        "shadergen": __version__, "name": description.name, "target": target,
        "precision": precision, "light_form": form,
        "light_loops": any(p.spec.light_loops for p in pairs.values()),
        "light_forms": sorted({form_name((p.spec.light_loops, p.spec.light_step))
                               for p in pairs.values()}),
        # cleared as the stage makes it (the background is no pair's output)
        "background": [float(x) for x in (output.apply(description.background) if output
                                          else description.background)],
        # what setExposure clears through the stage at another exposure (output.js)
        "background_linear": [float(x) for x in description.background],
        "output": output and {"tone_map": output.tone_map, "encoding": output.encoding,
                              "exposure": output.exposure, "dither": output.dither},
        "camera": _plain(asdict(description.camera)),
        "lights": [{"kind": lt.kind, "params": _plain(dict(lt.params))}
                   for lt in description.lights.lights],
        "objects": objects, "meshes": meshes, "textures": texture_list,
        "pairs": list(pairs),
    }
    files["scene.json"] = (json.dumps(scene, indent=1) + "\n").encode()
    data = {"scene": scene,
            "pairs": {name: {"vertex": p.vertex, "fragment": p.fragment, "manifest": p.manifest}
                      for name, p in pairs.items()},
            "meshes": {i: base64.b64encode(d).decode() for i, d in mesh_data.items()},
            "textures": texture_urls}
    files["data.js"] = ("// written by shadergen web: the scene, its pairs, meshes and "
                        "textures (see scene.json)\nglobalThis.SHADERGEN_DATA = "
                        + json.dumps(data, separators=(",", ":")) + ";\n").encode()
    files["shadergen.js"] = runtime_source().encode()
    files["index.html"] = index_html(description.name).encode()
    return files


def check_target(target: str) -> None:
    if target not in WEB_TARGETS:
        get_target(target)  # an unknown name: the usual message
        choices = ", ".join(f"{k} ({v})" for k, v in WEB_TARGETS.items())
        raise UserError(f"--target {target}: a browser runs {choices} pairs")


def index_html(title: str) -> str:
    page = (HERE / "index.html").read_text(encoding="utf-8")
    runtime, app = runtime_source(), (HERE / "app.js").read_text(encoding="utf-8")
    for name, text in (("shadergen.js", runtime), ("app.js", app)):
        if "</script" in text.lower():  # would end the inline script early
            raise AssertionError(f"{name} holds '</script': it cannot be inlined")
    return fill(page, {"TITLE": html.escape(title), "RUNTIME": runtime, "APP": app})


def fill(template: str, values: Mapping[str, str]) -> str:
    """``@NAME@`` placeholders replaced in one pass: a value is never scanned again, so a
    scene named ``@APP@`` (or a runtime that mentions one) stays as it is."""
    def value(m: re.Match[str]) -> str:
        if m[1] not in values:
            raise AssertionError(f"the page has a placeholder @{m[1]}@ with no value")
        return values[m[1]]

    return re.sub(r"@([A-Z]+)@", value, template)


def material_values(material: Material, images: Mapping[str, int]) -> dict[str, Any]:
    """What the manifest's ``material`` feeds read: the colours, each term's model and
    parameter values, the normal map's scale, and each sampler's image by its feed's field
    (``texture``, ``normal_map``, ...: an index into the scene's textures)."""
    out: dict[str, Any] = {"kd_source": material.kd_source, **_plain(dict(material.colours))}
    for role, term in (("diffuse", material.diffuse), ("specular", material.specular)):
        out[role] = None if term is None else {
            "model": term.module.name, "options": dict(term.options),
            "params": _plain(dict(term.params))}
    q = material.quantizer
    out["quantizer"] = None if q is None else {"model": q.name,
                                               "params": _plain(dict(material.quantizer_params))}
    out["texture"] = images.get("texture")
    for name in material.maps:
        out[f"{name}_map"] = images.get(f"{name}_map")
    if "normal" in material.maps:
        out["normal_scale"] = material.normal_scale
    if "occlusion" in material.maps:
        out["occlusion_strength"] = material.occlusion_strength
    if material.alpha_mode != "opaque":
        out["alpha"], out["alpha_cutoff"] = material.alpha, material.alpha_cutoff
    if material.sampling:  # a texture sampled otherwise than the manifest's default
        out["sampling"] = {name: asdict(value) for name, value in material.sampling.items()}
    return out


def _model(obj: Any) -> np.ndarray:
    from ..scene_checks import object_matrix

    return object_matrix(obj)


def _meshes(description: SceneDescription, ids: Mapping[str, str],
            streams: Mapping[str, set[str]]) -> tuple[dict[str, Any], dict[str, bytes]]:
    """Each mesh's layout (for scene.json) and its bytes: the streams its programs read,
    float32, then the indices, uint32, each block at a multiple of 4 bytes."""
    from ..runtime.assemble import description_mesh
    from ..scene_checks import check_object_meshes

    loaded = {name: description_mesh(description, name) for name in ids}
    check_object_meshes(description, loaded)
    layouts, blobs = {}, {}
    for name, mesh_id in ids.items():
        mesh = loaded[name]
        parts, layout = [], {}
        offset = 0
        for stream in sorted(streams[mesh_id], key=list(STREAMS).index):
            if stream not in STREAMS:
                raise UserError(f"mesh {show(name)}: a pair reads the stream {show(stream)}, "
                                f"which meshes do not hold ({', '.join(STREAMS)})")
            data = np.ascontiguousarray(mesh.attribute_data(STREAMS[stream]), dtype="<f4")
            parts.append(data.tobytes())
            layout[stream] = {"offset": offset, "components": WIDTHS[stream]}
            offset += data.nbytes
        indices = np.ascontiguousarray(mesh.indices, dtype="<u4")
        parts.append(indices.tobytes())
        layouts[mesh_id] = {"name": name, "file": f"meshes/{mesh_id}.bin",
                            "vertices": mesh.vertex_count, "triangles": mesh.triangle_count,
                            "streams": layout,
                            "indices": {"offset": offset, "type": "uint32"}}
        blobs[mesh_id] = b"".join(parts)
    return layouts, blobs


def _blended(description: SceneDescription, obj: Any) -> dict[str, Any]:
    """A blended object's entry: drawn after the others, back to front by the camera-space
    depth of its bounds' centre (``centre``, object space), as runtime/frame.py orders."""
    from ..runtime.assemble import description_mesh

    positions = description_mesh(description, obj.mesh).positions
    centre = 0.5 * (positions.min(axis=0) + positions.max(axis=0))
    return {"blend": True, "centre": [float(x) for x in centre]}


def _texture_path(image: str, folder: Path) -> Path:
    p = Path(image)
    return p if p.is_absolute() else Path(folder) / p


def _png(path: Path, held: np.ndarray | None = None) -> tuple[bytes, tuple[int, int]]:
    """The image as the renderer reads it (Pillow, converted to RGBA), as a PNG with no
    colour profile: the browser decodes exactly these bytes. ``held``: the image the
    description holds at ``path`` (a glTF file's), read from no file."""
    from PIL import Image

    from ..runtime.loading import texture_rgba

    # missing, a folder, unreadable, too large, 32-bit pixels: one-line errors
    rgba = Image.fromarray(held if held is not None else texture_rgba(path), "RGBA")
    out = io.BytesIO()
    rgba.save(out, format="PNG")
    return out.getvalue(), rgba.size


def _plain(value: Any) -> Any:
    """JSON-ready: tuples and numpy values as lists and floats, checked finite."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, (bool, str)) or value is None:
        return value
    if isinstance(value, (int, float, np.number)):
        x = float(value) if not isinstance(value, int) else value
        if isinstance(x, float) and not math.isfinite(x):
            raise UserError(f"a scene value {show(value)} is not finite")
        return x
    raise UserError(f"a scene value {show(value)} cannot be written as JSON")
