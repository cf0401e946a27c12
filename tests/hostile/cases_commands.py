"""Hostile cases of the long commands (issue 23): a flag the run would not read is
refused before the work, and validate --all's filters name the value written."""

from __future__ import annotations

from .cases import Case, scene


def _accuracy_flags() -> list[Case]:
    """Each flag a --cases set does not read: ``--cases area --case nope`` ran the whole
    area measurement (8.5 min) and ``--cases deferred --describe`` exited 0."""
    out = []
    for cases, flag, value, expect in (
            ("area", "--case", "nope", "--case goes with --cases stiff or all"),
            ("area", "--describe", None, "--describe goes with --cases stiff or all"),
            ("deferred", "--describe", None, "--describe goes with --cases stiff or all "
             "(the stiff catalogue), not --cases deferred"),
            ("deferred", "--case", "normal-zero", "--case goes with --cases stiff or all"),
            ("random", "--describe", None, "--describe goes with --cases stiff or all"),
            ("deferred", "--seed", "3", "--seed does not go with --cases deferred"),
            ("stiff", "--samples", "64", "--samples does not go with --cases stiff"),
            ("stiff", "--frames", "2", "--frames does not go with --cases stiff"),
            ("stiff", "--size", "64", "--size does not go with --cases stiff"),
            ("stiff", "--seed", "0", "--seed does not go with --cases stiff"),
            ("deferred", "--light", "sphere", "--light goes with --cases area"),
            ("deferred", "--samples", "8", "--samples does not go with --cases deferred"),
            ("area", "--scene", "x.toml", "--scene goes with --cases deferred")):
        args = ("accuracy", "--cases", cases, flag) + ((value,) if value is not None else ())
        out.append(Case(f"accuracy --cases {cases} {flag}", args, expect))
    return out


def _validate_filters() -> list[Case]:
    """validate --all's filters: an unknown name, a filter without --all, nothing left."""
    return [
        Case("validate --all --diffuse of no model", ("validate", "--all", "--diffuse", "lamber"),
             "--diffuse: unknown diffuse 'lamber' (did you mean 'lambert'?)"),
        Case("validate --all --specular of no model",
             ("validate", "--all", "--specular", "ggxx"), "--specular: unknown specular 'ggxx'"),
        Case("validate --all --light of no kind", ("validate", "--all", "--light", "spott"),
             "--light: unknown light 'spott' (did you mean 'spot'?)"),
        Case("validate --all --uses of no module", ("validate", "--all", "--uses", "wrapp"),
             "--uses: unknown module 'wrapp'"),
        Case("validate a file with --diffuse", ("validate", "x.frag", "--diffuse", "lambert"),
             "--diffuse goes with --all"),
        Case("validate --all, filters that leave no pair",
             ("validate", "--all", "--diffuse", "none", "--uses", "lambert", "--target", "es100"),
             "no pair of the matrix has --diffuse none --uses lambert"),
    ]


def _scene_models() -> list[Case]:
    """A scene's unknown BRDF names its file and key, as every other scene error does
    (``specular = "ggxx"`` said only "unknown specular 'ggxx'")."""
    out = []
    for role, name, close in (("specular", "ggxx", "ggx"), ("diffuse", "lamber", "lambert")):
        objects = f'[[objects]]\nmaterial = {{ {role} = "{name}" }}\n'
        out.append(Case(f"{role} = {name!r} in a scene", ("generate", "bad.toml"),
                        f"bad.toml: objects[0].material.{role}: unknown {role} '{name}' "
                        f"(did you mean '{close}'?)", scene(objects=objects)))
    out.append(Case("specular of no model in a second object", ("render", "bad.toml"),
                    "bad.toml: objects[1].material.specular: unknown specular 'phong2'",
                    scene(objects='[[objects]]\n[[objects]]\nmaterial = { specular = '
                          '"phong2" }\n')))
    return out


def _role_tables() -> list[Case]:
    """A term's own table of values (``specular_params = { ns = 64 }``, ``--param
    specular_params.ns=64``), the way to a name two chosen terms declare."""
    return [
        Case("specular_params not a table", ("generate", "bad.toml"),
             "bad.toml: objects[0].material.specular_params = 'x' must be a table of the "
             "specular term's (phong) values",
             scene(objects='[[objects]]\nmaterial = { specular = "phong", '
                           'specular_params = "x" }\n')),
        Case("diffuse_params naming no parameter", ("generate", "bad.toml"),
             "bad.toml: objects[0].material.diffuse_params.sigma: oren_nayar has no parameter "
             "'sigma'; it takes sigma2",
             scene(objects='[[objects]]\nmaterial = { diffuse = "oren_nayar", '
                           'diffuse_params = { sigma = 0.3 } }\n')),
        Case("--param specular_params.* without a specular",
             ("generate", "--light", "directional", "--param", "specular_params.ns=8"),
             "--param.specular_params: no specular term is chosen"),
        Case("--param specular_params.ns out of range",
             ("generate", "--specular", "phong", "--light", "directional", "--param",
              "specular_params.ns=-1"), "phong.ns = -1 is outside"),
    ]


def _dither() -> list[Case]:
    """The output stage's dither (issue 24): a name it does not know, from the flag and
    from a scene's [output], and the deferred programs, which carry no stage."""
    return [
        Case("render --dither of no dither", ("render", "--dither", "blue"),
             "argument --dither: invalid choice: 'blue' (choose from 'bayer', 'none')"),
        Case("[output] dither of no dither", ("render", "bad.toml"),
             "bad.toml: [output]: unknown dither 'ordered'; choose from: bayer, none", scene(
                 top='[output]\ndither = "ordered"\n')),
        Case("[output] dither not a name", ("render", "bad.toml"),
             "bad.toml: [output]: dither = 1 must be a name", scene(
                 top="[output]\ndither = 1\n")),
        Case("generate --pipeline deferred --dither", ("generate", "--pipeline", "deferred",
                                                       "--light", "directional", "--dither",
                                                       "bayer"),
             "--exposure, --tone-map, --encoding, --dither, --gamma: the deferred programs "
             "write floats"),
    ]


def _gltf_objects() -> list[Case]:
    """A glTF file placed as an object of a TOML scene (``gltf = "FILE.glb"``)."""
    def placing(keys: str) -> tuple[tuple[str, str], ...]:
        return scene(objects=f"[[objects]]\n{keys}\n")

    return [
        Case("gltf = a number", ("render", "bad.toml"),
             "bad.toml: objects[0].gltf = 3 must be a file name", placing("gltf = 3")),
        Case("gltf = a file of no glTF suffix", ("render", "bad.toml"),
             "bad.toml: objects[0].gltf = 'lamp.obj' must be a .gltf or .glb file",
             placing('gltf = "lamp.obj"')),
        Case("gltf = a missing file", ("render", "bad.toml"), "lamp.glb",
             placing('gltf = "lamp.glb"')),
        Case("gltf with a material", ("render", "bad.toml"),
             "bad.toml: objects[0]: unknown key 'material'",
             placing('gltf = "lamp.glb"\nmaterial = { kd = [1, 0, 0] }')),
        Case("gltf_brdf of no form", ("render", "bad.toml"), "unknown gltf_brdf 'ggx'",
             placing('gltf = "lamp.glb"\ngltf_brdf = "ggx"')),
    ]


CASES: list[Case] = _accuracy_flags() + _validate_filters() + _scene_models() + \
    _role_tables() + _dither() + _gltf_objects()
