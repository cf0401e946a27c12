"""Scene files (TOML, read with tomllib): camera, lights, objects with materials.

Every key is checked: a typo is an error naming the key and the closest valid
one, never silently ignored. The schema is documented in docs/scenes.md.

    name = "demo"                       # optional, names the output files
    target = "glsl330"                  # optional
    background = [0.02, 0.02, 0.03]     # optional, linear RGB behind the objects
    modules = ["wrap.py"]               # optional: user light/BRDF modules, beside the file
    light_form = "auto"                 # optional: auto, unrolled, loops or loopsK

    [camera]                            # optional
    position = [0, 1, 5]
    look_at = [0, 0, 0]
    up = [0, 1, 0]
    fov = 45                            # vertical, degrees
    near = 0.1
    far = 100

    [[lights]]
    kind = "spot"                       # ambient, directional, positional, spot
    position = [0, 3, 0]                # the kind's own parameters
    angle_min = 15

    [[objects]]
    name = "ball"                       # optional
    mesh = "sphere"                     # sphere, cube, plane, torus, or a file path
    translate = [0, 0, 0]               # optional transform: translate, rotate
    rotate = [0, 30, 0]                 # (degrees about x, y, z), scale (number
    scale = 1.0                         # or 3 numbers)

    [objects.material]
    diffuse = "oren_nayar"              # or "none"
    specular = "blinn_phong"            # or "none"
    toon = false
    kd = [0.8, 0.3, 0.2]
    texture = "bricks.png"              # optional: Kd from an image
    sigma2 = 0.3                        # any parameter of the chosen models
    ns = 64
    variants = { form = "trigfree" }    # formula variants, by axis
"""

from __future__ import annotations

import contextlib
import difflib
import math
import re
import tomllib
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from .api_checks import MAX_LIGHTS, check_texture_argument
from .compose.forms import parse_form
from .errors import UserError, show, show_path, unknown_name
from .files import check_file_name, check_path_text
from .lightset import Light, LightSet, light
from .material import COLOUR_PARAMS, KD_SOURCES, KD_TEXTURED, Material, material, route_flat
from .modules import Module
from .output import output_from_table
from .params import Param
from .registry import DEFAULT_REGISTRY, Registry
from .description import CAMERA_PARAMS, Camera, MeshArrays, SceneDescription, SceneObject
from .scene_gltf import Placed, place_table
from .scene_checks import check_camera_space
from .targets import DEFAULT_TARGET, get_target

PRIMITIVES = ("sphere", "cube", "plane", "torus")

MATERIAL_KEYS = ("diffuse", "specular", "toon", "ka", "kd", "ks", "texture", "kd_source",
                 "variants", "diffuse_params", "specular_params", "toon_params")
#: a role's own table of values (Python's ``diffuse_params=``...): the way to give a name
#: that two chosen terms declare to one of them
PARAM_TABLES = {"diffuse": "diffuse_params", "specular": "specular_params", "toon": "toon_params"}


BACKGROUND = Param("background", "vec3", (0.0, 0.0, 0.0), 0.0, math.inf,
                   "colour behind the objects (linear RGB)")

TRANSFORM_PARAMS = {
    "translate": Param("translate", "vec3", (0.0, 0.0, 0.0), -math.inf, math.inf, "offset"),
    "rotate": Param("rotate", "vec3", (0.0, 0.0, 0.0), -math.inf, math.inf,
                    "rotation about x, y, z", "°"),
}


#: the largest scene file read, in bytes (a scene is a few kB; a mesh goes in its own file)
MAX_SCENE_BYTES = 16 << 20
#: dotted parts in one key or table header: a scene's keys have at most three, and tomllib
#: takes time quadratic in them (100,000 parts, a 200 KB file: over a minute)
MAX_KEY_PARTS = 64
_PART = r"""(?:[A-Za-z0-9_-]++|"[^"\n]*+"|'[^'\n]*+')"""
#: a dotted key (TOML keeps one on one line; possessive, so linear in the line's length)
_DOTTED = re.compile(rf"""(?<![A-Za-z0-9_\-"']){_PART}(?:[ \t]*+\.[ \t]*+{_PART})++""")


def check_key_parts(text: str, shown: str) -> None:
    """Refuse a key or table header of more than MAX_KEY_PARTS dotted parts before
    tomllib reads it (dots inside quoted parts count too: a bound, not a count)."""
    for number, line in enumerate(text.splitlines(), 1):
        if line.count(".") < MAX_KEY_PARTS:
            continue  # the cheap test: most lines have no dot at all
        for m in _DOTTED.finditer(line):
            if m.group().count(".") >= MAX_KEY_PARTS:
                raise UserError(f"{shown}: line {number}: a key of more than "
                                f"{MAX_KEY_PARTS} dotted parts: not a scene")


def load(path: str | Path, registry: Registry = DEFAULT_REGISTRY) -> SceneDescription:
    p = check_path_text(path, "scene file")
    shown = show_path(path)
    try:
        if p.is_dir():
            raise UserError(f"scene file {shown} is a folder, not a TOML file")
        if p.exists() and not p.is_file():
            # a pipe blocked forever, /dev/zero was read until memory ran out
            raise UserError(f"scene file {shown} is not a regular file (a device, pipe or "
                            "socket)")
        if p.is_file() and p.stat().st_size > MAX_SCENE_BYTES:
            raise UserError(f"scene file {shown} is larger than "
                            f"{MAX_SCENE_BYTES >> 20} MB: not a scene")
        with p.open("rb") as fh:  # at most the limit, even if the file grows meanwhile
            data = fh.read(MAX_SCENE_BYTES + 1)
        if len(data) > MAX_SCENE_BYTES:
            raise UserError(f"scene file {shown} is larger than "
                            f"{MAX_SCENE_BYTES >> 20} MB: not a scene")
        text = data.decode("utf-8")
    except FileNotFoundError:
        raise UserError(f"scene file not found: {shown}") from None
    except UnicodeDecodeError as exc:
        raise UserError(f"cannot read scene file {shown}: not UTF-8 text ({exc.reason} at "
                        f"byte {exc.start})") from None
    except OSError as exc:
        raise UserError(f"cannot read scene file {shown}: {exc.strerror}") from None
    text = text.removeprefix("\ufeff")  # Notepad's byte-order mark: tomllib refused line 1
    check_key_parts(text, shown)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"{shown}: malformed TOML: {exc}") from None
    except RecursionError:  # [[[[... nested past what the TOML reader recurses
        raise UserError(f"{shown}: malformed TOML: arrays or tables nested too deeply"
                        ) from None
    return parse(data, name=p.stem, folder=p.parent.resolve(), where=shown,
                 registry=registry)


def parse(data: Mapping[str, Any], name: str = "scene", folder: Path | None = None,
          where: str = "scene", registry: Registry = DEFAULT_REGISTRY) -> SceneDescription:
    _only(data, ("name", "target", "background", "modules", "light_form", "camera", "lights",
                 "objects", "output"), where)
    _load_modules(data.get("modules", []), folder, where, registry)
    if "name" in data:
        scene_name = check_file_name(_string(data["name"], f"{where}: name"), f"{where}: name")
    else:
        scene_name = check_file_name(name, f"{where}: the scene's name (from the file name)")
    target = _string(data.get("target", DEFAULT_TARGET), f"{where}: target")
    get_target(target)
    light_form = parse_form(data.get("light_form", "auto"), f"{where}: light_form")
    # [output]: exposure (or ev100), tone_map, encoding (docs/output.md)
    output = output_from_table(data["output"], f"{where}: [output]") if "output" in data \
        else None
    with _prefixed(where):
        background = BACKGROUND.check("scene", data.get("background", BACKGROUND.default))
    camera = _camera(data.get("camera", {}), where)
    lights_data = _list_of_tables(data.get("lights", []), f"{where}: lights")
    if not lights_data:
        raise UserError(f"{where}: no [[lights]]: add at least one light")
    if len(lights_data) > MAX_LIGHTS:  # before any light is built
        raise UserError(f"{where}: {len(lights_data)} [[lights]] is more than a GL target "
                        f"can hold (at most {MAX_LIGHTS})")
    lights = LightSet(tuple(_light(t, f"{where}: lights[{i}]", registry)
                            for i, t in enumerate(lights_data)), registry)
    objects_data = _list_of_tables(data.get("objects", []), f"{where}: objects")
    objects: list[SceneObject] = []
    meshes: dict[str, MeshArrays] = {}
    images: dict[str, Any] = {}
    notes: list[str] = []
    for i, t in enumerate(objects_data):
        if "gltf" in t:  # a glTF file's primitives, placed as one object (scene_gltf.py)
            placed = _gltf_object(t, i, f"{where}: objects[{i}]", folder)
            objects += placed.objects
            meshes.update(placed.meshes)
            images.update(placed.images)
            notes += placed.notes
        else:
            objects.append(_object(t, i, f"{where}: objects[{i}]", registry))
    check_camera_space(camera, lights, objects, where)
    return SceneDescription(scene_name, target, camera, lights, tuple(objects),
                            folder or Path.cwd(), background, light_form,  # type: ignore[arg-type]
                            output, meshes, images, tuple(dict.fromkeys(notes)))


def _load_modules(files: object, folder: Path | None, where: str, registry: Registry) -> None:
    """``modules = ["wrap.py"]``: user module files, relative to the scene file."""
    from .user_modules import load_file

    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        raise UserError(f"{where}: modules must be a list of file names")
    for name in files:
        path = Path(name)
        if not path.is_absolute() and folder is not None:
            path = folder / path
        try:
            load_file(path, registry)
        except UserError as exc:
            raise UserError(f"{where}: {exc}") from None


def _only(table: Mapping[str, Any], allowed: tuple[str, ...] | list[str], where: str) -> None:
    if not isinstance(table, Mapping):
        raise UserError(f"{where} must be a table")
    for key in table:
        if key not in allowed:
            raise unknown_name("key", key, allowed, where)


def _string(value: object, where: str) -> str:
    if not isinstance(value, str):
        raise UserError(f"{where} = {show(value)} must be a string")
    return value


def _list_of_tables(value: object, where: str) -> list[Mapping[str, Any]]:
    if not isinstance(value, list) or not all(isinstance(v, Mapping) for v in value):
        raise UserError(f"{where} must be an array of tables ([[...]])")
    return value


@contextlib.contextmanager
def _prefixed(where: str) -> Iterator[None]:
    """A UserError raised in the body says where: ``bad.toml: camera.fov = ...`` (as it
    is, where ``where`` is "")."""
    try:
        yield
    except UserError as exc:
        if not where:
            raise
        raise UserError(f"{where}: {exc}") from None


def _camera(table: Mapping[str, Any], where: str) -> Camera:
    _only(table, [p.name for p in CAMERA_PARAMS], f"{where}: camera")
    with _prefixed(where):  # Camera checks its values
        return Camera(**{p.name: table.get(p.name, p.default) for p in CAMERA_PARAMS})


def _light(table: Mapping[str, Any], where: str, registry: Registry) -> Light:
    if "kind" not in table:
        raise UserError(f"{where} has no kind; choose from: {', '.join(registry.lights)}")
    kind = _string(table["kind"], f"{where}.kind")
    params = {k: v for k, v in table.items() if k != "kind"}
    try:
        return light(kind, registry=registry, **params)
    except UserError as exc:
        raise UserError(f"{where}: {exc}") from None


def _placement(table: Mapping[str, Any], name: str, where: str) -> tuple[Any, Any, Any]:
    """An object's translate, rotate and scale (a number scales alike on every axis)."""
    with _prefixed(where):
        translate = TRANSFORM_PARAMS["translate"].check(name, table.get("translate", (0, 0, 0)))
        rotate = TRANSFORM_PARAMS["rotate"].check(name, table.get("rotate", (0, 0, 0)))
    scale_value = table.get("scale", 1.0)
    if isinstance(scale_value, (int, float)) and not isinstance(scale_value, bool):
        scale_value = (scale_value,) * 3
    with _prefixed(where):
        scale = Param("scale", "vec3", (1.0, 1.0, 1.0), 0.0, math.inf, "scale",
                      open_low=True).check(name, scale_value)
    return translate, rotate, scale


def _gltf_object(table: Mapping[str, Any], index: int, where: str,
                 folder: Path | None) -> Placed:
    """``gltf = "FILE.glb"``: the file's primitives with their own materials, placed by
    the object's translate, rotate and scale; ``gltf_brdf`` its metallic-roughness form."""
    _only(table, ("name", "gltf", "gltf_brdf", "translate", "rotate", "scale"), where)
    name = _string(table.get("name", f"object{index}"), f"{where}.name")
    return place_table(table, name, where, folder or Path.cwd(),
                       *_placement(table, name, where))


def _object(table: Mapping[str, Any], index: int, where: str, registry: Registry) -> SceneObject:
    _only(table, ("name", "mesh", "translate", "rotate", "scale", "material"), where)
    name = _string(table.get("name", f"object{index}"), f"{where}.name")
    mesh = _string(table.get("mesh", "sphere"), f"{where}.mesh")
    if not mesh.strip() or "\0" in mesh:
        raise UserError(f"{where}.mesh = {show(mesh)} must name a primitive or a mesh file")
    translate, rotate, scale = _placement(table, name, where)
    mat = material_from_table(table.get("material", {}), f"{where}.material", registry)
    if mat.kd_source in KD_TEXTURED and mat.texture is None:  # render would have no image
        raise UserError(f"{where}.material: kd_source = '{mat.kd_source}' needs texture = "
                        "\"FILE.png\" (the image Kd is read from)")
    return SceneObject(name, mesh, translate, rotate, scale, mat)  # type: ignore[arg-type]


def material_from_table(table: Mapping[str, Any], where: str = "material",
                        registry: Registry = DEFAULT_REGISTRY,
                        variants_where: str | None = None) -> Material:
    """A material from a scene table (or CLI flags): parameters are routed by name
    to the diffuse, specular or toon model that declares them. ``variants_where``: what
    the variants' messages name (the CLI's --variant), if not ``where``."""
    if not isinstance(table, Mapping):
        raise UserError(f"{where} must be a table")
    diffuse = _model(table.get("diffuse", "lambert"), f"{where}.diffuse")
    specular = _model(table.get("specular", None), f"{where}.specular")
    toon = table.get("toon", False)
    if not isinstance(toon, bool):
        raise UserError(f"{where}.toon = {show(toon)} must be true or false")
    modules = []
    for role, name in (("diffuse", diffuse), ("specular", specular)):
        if name:  # a scene names the key (the CLI's flags, --diffuse, name themselves)
            with _prefixed(f"{where}.{role}" if variants_where is None else ""):
                modules.append((role, registry.brdf(role, name)))
    if toon:
        modules.append(("toon", registry.quantizer("toon")))
    accepted = list(MATERIAL_KEYS)
    for role, mod in modules:
        accepted += [p.name for p in mod.params]

    def unknown(key: str) -> UserError:
        chosen = " or ".join(mod.name for _, mod in modules) or "any model"
        close = difflib.get_close_matches(key, accepted, n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        return UserError(f"{where}: {key!r} is neither a material key nor a parameter of "
                         f"{chosen}{hint}; choose from: {', '.join(sorted(accepted))}")
    def ambiguous(key: str, owners: list[type[Module]]) -> UserError:
        roles = [role for role, mod in modules if mod in owners]
        tables = [PARAM_TABLES[role] for role in roles]
        return UserError(f"{where}: {key!r} is a parameter of both "
                         f"{' and '.join(mod.name for mod in owners)}, so a flat {key} is "
                         f"ambiguous; give it to one in {' or '.join(tables)} (a scene's "
                         f"{tables[-1]} = {{ {key} = ... }}, --param {tables[-1]}.{key}=...)")
    routed = route_flat(modules, {k: v for k, v in table.items() if k not in MATERIAL_KEYS},
                        unknown, ambiguous)
    for role, key in PARAM_TABLES.items():
        given = table.get(key)
        if given is None:
            continue
        owner = next((mod for r, mod in modules if r == role), None)
        if owner is None:
            raise UserError(f"{where}.{key}: no {role} term is chosen")
        if not isinstance(given, Mapping):
            raise UserError(f"{where}.{key} = {show(given)} must be a table of the {role} "
                            f"term's ({owner.name}) values, e.g. {{ name = value }}")
        for name, value in given.items():
            if name not in owner.params_by_name():
                raise UserError(f"{where}.{key}.{name}: {owner.name} has no parameter "
                                f"{name!r}; it takes "
                                f"{', '.join(p.name for p in owner.params) or 'none'}")
            if name in routed[role]:
                raise UserError(f"{where}: {name!r} is given twice, flat and in {key}; "
                                "give it once")
            routed[role][name] = value
    options: dict[str, dict[str, str]] = {"diffuse": {}, "specular": {}}
    variants = table.get("variants", {})
    if not isinstance(variants, Mapping):
        raise UserError(f"{where}.variants must be a table, e.g. {{ form = \"course\" }}")
    for axis, option in variants.items():
        owner = next((role for role, mod in modules if axis in mod.options), None)
        if owner is None:
            axes = [a for _, mod in modules for a in mod.options]
            raise unknown_name("variant axis", axis, axes or ["(none)"],
                               variants_where or where)
        options[owner][axis] = _string(option, f"{variants_where}: {axis}" if variants_where
                                       else f"{where}.variants.{axis}")
    kd_source = _string(table.get("kd_source", "uniform"), f"{where}.kd_source")
    if kd_source not in KD_SOURCES:
        raise unknown_name("kd_source", kd_source, KD_SOURCES, where)
    texture = table.get("texture")
    if texture is not None:
        texture = check_texture_argument(_string(texture, f"{where}.texture"),
                                         f"{where}.texture")
    return material(
        diffuse, specular, toon=toon,
        ka=table.get("ka"), kd=table.get("kd"), ks=table.get("ks"),
        kd_source=kd_source, texture=texture,
        diffuse_params=routed["diffuse"], specular_params=routed["specular"],
        toon_params=routed["toon"],
        diffuse_options=options["diffuse"] or None, specular_options=options["specular"] or None,
        registry=registry,
    )


def _model(value: object, where: str) -> str | None:
    if value is None or value == "none" or value is False:
        return None
    return _string(value, where)


__all__ = ["Camera", "SceneDescription", "SceneObject", "load", "parse", "material_from_table",
           "COLOUR_PARAMS", "PRIMITIVES"]
