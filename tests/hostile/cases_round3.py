"""Issue 23's hostile inputs (round 3), by class: output folders the page cannot
replace whole, user modules that register but break a target or a pair, the deferred
pipeline past its target's limits, and the Python API's arguments.

Each class is a family, not one example: every ES 1.00 gap the issue names, every kind
of clash (another role's module, another light, the library), both commands the
deferred limits reach. cases.py adds these to its tables.
"""

from __future__ import annotations

from .cases import ApiCase, Case, toml

# -- output folders ----------------------------------------------------------------------


def _folders() -> list[Case]:
    return [
        # the page replaces its folder whole: renaming the working folder away left the
        # shell in a deleted folder (and an empty one counted as a page's)
        Case("web -o . in an empty working folder", ("web", "-o", "."),
             "-o . is the working folder or holds it"),
        Case("web -o .. (a folder holding the working one)", ("web", "-o", ".."),
             "-o .. holds other files"),
    ]


# -- user modules that register, then break a target or a pair ----------------------------

WRAP_PY = '''\
from shadergen import BrdfModule, Need, Param, register


@register
class Wrap(BrdfModule):
    name = "wrap"; title = "Wrap"; role = "diffuse"; function = "wrapDiffuse"
    summary = "D = saturate((N.L + w) / (1 + w))"
    needs = frozenset({Need.N, Need.L})
    params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)
'''

GLOW_PY = '''\
from shadergen import Call, LightModule, Param, register


@register
class Glow(LightModule):
    name = "glow"; title = "Glow"; ambient = True
    summary = "a constant glow, times Ka"
    radiance = Call("glowLight", "P", "color")
    params = (Param("color", "vec3", (0.1, 0.1, 0.1), 0.0, float("inf"), "glow colour",
                    kind="colour"),)
'''

WRAP_SCENE = ('modules = ["wrap.py"]\n[[lights]]\nkind = "spot"\n'
              '[[objects]]\nmaterial = { diffuse = "wrap" }\n')


def _wrap(body: str, helper: str = "") -> tuple[tuple[str, str], ...]:
    """wrap.py and a wrap.glsl whose wrapDiffuse runs ``body`` first."""
    glsl = (f"{helper}\n" if helper else "") + (
        "float wrapDiffuse(vec3 N, vec3 L, float wrap)\n{\n"
        f"    {body}\n    return saturate((dot(N, L) + wrap) / (1.0 + wrap));\n}}\n")
    return (("wrap.py", WRAP_PY), ("wrap.glsl", glsl))


#: valid in GLSL 3.30 and ES 3.00, not in ES 1.00 (the es100 target, WebGL1)
ES300_ONLY = (
    ("uint", "uint k = 3u;", "'uint' : undeclared identifier"),
    ("%", "int k = 5 % 2;", "'%' :"),
    (">>", "int k = 8 >> 1;", "'bit shift right'"),
    ("an array constructor", "float k[2] = float[2](1.0, 2.0);", "'arrayed constructor'"),
    ("round()", "float k = round(1.5);", "'round' : no matching overloaded function"),
    ("1.0f", "float k = 1.0f;", "'floating-point suffix'"),
)


def _modules() -> list[Case]:
    out = []
    for what, body, expect in ES300_ONLY:
        out.append(Case(f"a module snippet using {what} (not GLSL ES 1.00)",
                        ("generate", "bad.toml", "--target", "es100"),
                        expect, toml(WRAP_SCENE) + _wrap(body)))
    out.append(Case("a module snippet using uint, for glsl330 (every target is checked)",
                    ("generate", "bad.toml"), "(in GLSL ES 1.00, which target es100",
                    toml(WRAP_SCENE) + _wrap("uint k = 3u;")))
    # a helper another module defines with the same parameters: 'already has a body'
    fresnel = "float fresnel(float VoH, float f0) { return f0; }"
    ct_scene = WRAP_SCENE.replace('diffuse = "wrap"', 'diffuse = "wrap", specular = '
                                  '"cook_torrance"')
    out += [
        Case("a BRDF helper named as Cook-Torrance's fresnel", ("generate", "bad.toml"),
             "defines fresnel(float, float), which module cook_torrance defines too",
             toml(ct_scene) + _wrap("", fresnel)),
        Case("render with a module clashing with Cook-Torrance",
             ("render", "bad.toml", "--size", "16x16", "--samples", "4", "-o", "x.png"),
             "which module cook_torrance defines too", toml(ct_scene) + _wrap("", fresnel)),
        Case("a BRDF helper named as the G-buffer's octSign",
             ("generate", "bad.toml", "--pipeline", "deferred"),
             "defines octSign(vec2), which the library (library/) defines too",
             toml(WRAP_SCENE) + _wrap("", "vec2 octSign(vec2 p) { return p; }")),
        Case("a light helper named as the sphere light's sphereSine",
             ("generate", "bad.toml"),
             "defines sphereSine(vec3, vec3, float), which module sphere defines too",
             toml('modules = ["glow.py"]\n[[lights]]\nkind = "glow"\n[[lights]]\n'
                  'kind = "sphere"\n[[objects]]\n')
             + (("glow.py", GLOW_PY),
                ("glow.glsl", "float sphereSine(vec3 P, vec3 position, float radius)\n"
                              "{\n    return radius;\n}\n"
                              "vec3 glowLight(vec3 P, vec3 color) { return color; }\n"))),
    ]
    return out


# -- the deferred pipeline's limits --------------------------------------------------------

SPOTS_200 = "".join('[[lights]]\nkind = "spot"\n' for _ in range(200)) + "[[objects]]\n"


def _deferred() -> list[Case]:
    return [
        Case("deferred generate past es300's uniforms",
             ("generate", "--pipeline", "deferred", "--target", "es300", "--light", "spot=200"),
             "es300 guarantees 224 fragment uniform vectors; lights 200 spot need at least 600"),
        Case("deferred generate past glsl330's uniforms (a scene)",
             ("generate", "bad.toml", "--pipeline", "deferred"),
             "glsl330 guarantees 256 fragment uniform vectors", toml(SPOTS_200)),
        Case("deferred render of 200 unbounded spots",
             ("render", "bad.toml", "--pipeline", "deferred", "--size", "16x16", "-o", "x.png"),
             "glsl330 guarantees 256 fragment uniform vectors", toml(SPOTS_200)),
    ]


CLI_CASES: list[Case] = _folders() + _modules() + _deferred()


# -- the Python API ------------------------------------------------------------------------

def _api() -> list[ApiCase]:
    import shadergen as s
    from shadergen.deferred import compose_deferred
    from shadergen.expressions import evaluate
    from shadergen.maps import Sampling
    from shadergen.runtime.mesh import Mesh
    from shadergen.params import Derived

    mat = s.material()
    many = "+".join(["angle"] * 6000)

    def long_formula() -> None:
        from shadergen import Call, LightModule, Param

        class Long(LightModule):
            name = "long"; title = "Long"; summary = "a derived uniform of 6000 terms"
            ambient = True
            radiance = Call("longLight", "P", "color")
            params = (Param("angle", "float", 1.0, 0.0, 90.0, "an angle", uniform=False),
                      Param("color", "vec3", (1.0, 1.0, 1.0), 0.0, float("inf"), "colour",
                            kind="colour"))
            derived = (Derived("k", "float", "its sum", ("angle",), (many,)),)

        s.Registry().register(Long, check_glsl=False)

    return [
        ApiCase("compose(allow_over_limits='no')",
                lambda: s.compose(mat, {"spot": 100}, "es300", allow_over_limits="no"),
                "allow_over_limits = 'no' must be True or False, not a str"),
        ApiCase("compose(allow_over_limits=1)",
                lambda: s.compose(mat, {"spot": 1}, allow_over_limits=1),
                "allow_over_limits = 1 must be True or False"),
        ApiCase("compose_deferred(allow_over_limits='yes')",
                lambda: compose_deferred([mat.structure], s.LightSet([s.light("spot")]),
                                         allow_over_limits="yes"),
                "allow_over_limits = 'yes' must be True or False"),
        ApiCase("compose_deferred of 200 spots on es300",
                lambda: compose_deferred([mat.structure],
                                         s.LightSet([s.light("spot")] * 200), "es300"),
                "es300 guarantees 224 fragment uniform vectors"),
        ApiCase("evaluate(a formula of 6000 terms)", lambda: evaluate(many, {"angle": 1.0}),
                "a formula has at most 1000"),
        ApiCase("a Derived formula of 6000 terms", long_formula, "a formula has at most 1000"),
        # a material's maps (shadergen/maps.py)
        ApiCase("material(maps='n.png')", lambda: s.material(maps="n.png"),
                "material(maps) = 'n.png' must be a mapping of map name to image path"),
        ApiCase("material(maps={'bump': ...})", lambda: s.material(maps={"bump": "b.png"}),
                "unknown map 'bump'"),
        ApiCase("material(maps={3: ...})", lambda: s.material(maps={3: "b.png"}),
                "unknown map '3'"),
        ApiCase("material(maps={'normal': 3})", lambda: s.material(maps={"normal": 3}),
                "material(maps)['normal'] = 3 must be an image path"),
        ApiCase("material(maps={'normal': ''})", lambda: s.material(maps={"normal": ""}),
                "material(maps)['normal'] = '' must be an image path"),
        ApiCase("material(maps={'normal': NUL})", lambda: s.material(maps={"normal": "a\0b"}),
                "must be an image path"),
        ApiCase("material(normal_scale=nan)",
                lambda: s.material(maps={"normal": "n.png"}, normal_scale=float("nan")),
                "material.normal_scale = nan"),
        ApiCase("material(normal_scale='1')",
                lambda: s.material(maps={"normal": "n.png"}, normal_scale="1"),
                "material.normal_scale = '1'"),
        ApiCase("material(normal_scale=1e9)",
                lambda: s.material(maps={"normal": "n.png"}, normal_scale=1e9),
                "material.normal_scale = 1e+09 is outside"),
        ApiCase("a metallic-roughness map on Cook-Torrance",
                lambda: s.material("lambert", "cook_torrance",
                                   maps={"metallic_roughness": "mr.png"}),
                "the metallic_roughness term's metallic and roughness, and this material's "
                "specular term is 'cook_torrance'"),
        ApiCase("material(alpha_mode='transparent')",
                lambda: s.material(alpha_mode="transparent"), "unknown alpha mode 'transparent'"),
        ApiCase("material(alpha_mode=None)", lambda: s.material(alpha_mode=None),
                "material(alpha_mode)"),
        ApiCase("material(alpha=2)", lambda: s.material(alpha_mode="blend", alpha=2),
                "material.alpha = 2 is outside"),
        ApiCase("material(alpha_cutoff=-1)",
                lambda: s.material(alpha_mode="mask", alpha_cutoff=-1),
                "material.alpha_cutoff = -1 is outside"),
        ApiCase("material(alpha=inf)", lambda: s.material(alpha=float("inf")),
                "material.alpha = inf"),
        ApiCase("material(sampling={'bump': ...})",
                lambda: s.material(sampling={"bump": Sampling()}),
                "material(sampling) = {'bump': "),
        ApiCase("material(sampling={'texture': 'nearest'})",
                lambda: s.material(sampling={"texture": "nearest"}),
                "must map texture, normal_map, metallic_roughness_map, emissive_map, "
                "occlusion_map to Sampling(...) values"),
        ApiCase("material(occlusion_strength=nan)",
                lambda: s.material(maps={"occlusion": "ao.png"},
                                   occlusion_strength=float("nan")),
                "material.occlusion_strength = nan"),
        ApiCase("material(occlusion_strength=2)",
                lambda: s.material(maps={"occlusion": "ao.png"}, occlusion_strength=2),
                "material.occlusion_strength = 2 is outside"),
        ApiCase("Sampling('trilinear')", lambda: Sampling("trilinear"),
                "unknown texture min_filter 'trilinear'"),
        ApiCase("Sampling(wrap_s='mirror')", lambda: Sampling(wrap_s="mirror"),
                "unknown texture wrap_s 'mirror'"),
        ApiCase("material(tangent_frame='yes')",
                lambda: s.material(maps={"normal": "n.png"}, tangent_frame="yes"),
                "material(tangent_frame) = 'yes' must be True or False"),
        ApiCase("material(map_texcoords={'normal': 2})",
                lambda: s.material(maps={"normal": "n.png"}, map_texcoords={"normal": 2}),
                "material(map_texcoords)['normal'] = 2 must be a texcoord stream: 0"),
        ApiCase("material(map_texcoords={'normal': True})",
                lambda: s.material(maps={"normal": "n.png"}, map_texcoords={"normal": True}),
                "material(map_texcoords)['normal'] = True must be a texcoord stream"),
        ApiCase("material(map_texcoords={'normal': nan})",
                lambda: s.material(maps={"normal": "n.png"},
                                   map_texcoords={"normal": float("nan")}),
                "material(map_texcoords)['normal'] = nan must be a texcoord stream"),
        ApiCase("material(map_texcoords=) naming a map the material lacks",
                lambda: s.material(maps={"normal": "n.png"}, map_texcoords={"emissive": 1}),
                "material(map_texcoords): 'emissive' is not one of the material's maps "
                "(normal)"),
        ApiCase("material(map_texcoords=) without maps",
                lambda: s.material(map_texcoords={"normal": 1}),
                "material(map_texcoords): 'normal' is not one of the material's maps (it has "
                "none)"),
        ApiCase("material(map_texcoords='normal')",
                lambda: s.material(maps={"normal": "n.png"}, map_texcoords="normal"),
                "material(map_texcoords) = 'normal' must be a mapping of map name to texcoord"),
        ApiCase("Mesh(texcoords1 with an Inf)",
                lambda: Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [0, 1, 2],
                             texcoords1=[[0, 0], [float("inf"), 0], [0, 1]]),
                "texcoords1"),
        ApiCase("Mesh(bitangents of 2 components)",
                lambda: Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [0, 1, 2],
                             bitangents=[[1, 0], [1, 0], [1, 0]]),
                "bitangents"),
        ApiCase("Mesh(bitangents with a NaN)",
                lambda: Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [0, 1, 2],
                             bitangents=[[1, 0, 0], [float("nan"), 0, 0], [1, 0, 0]]),
                "bitangents"),
        ApiCase("compose_deferred of a blended structure",
                lambda: compose_deferred([s.material(alpha_mode="blend").structure],
                                         s.LightSet([s.light("spot")])),
                "deferred shading draws opaque materials only, not alpha mode 'blend'"),
        ApiCase("compose_deferred of a structure with maps",
                lambda: compose_deferred([s.material(maps={"normal": "n.png"}).structure],
                                         s.LightSet([s.light("spot")])),
                "deferred shading does not carry a material's maps (normal)"),
    ]


API_CASES: list[ApiCase] = _api()
