"""The codebase's shape and the module contract, end to end: no import cycles, small
files, a registry whose identity reaches the key, and user modules (a light kind
that needs N, a BRDF) used from the API, the command line and scene files."""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

import numpy as np
import pytest

import shadergen as s
from shadergen.cli import main
from shadergen.errors import UserError
from shadergen.glslang import validate_sources

ROOT = Path(__file__).resolve().parents[1]
PACKAGE_DIRS = {"shadergen": ROOT / "shadergen", "shadergen.lights": ROOT / "lights",
                "shadergen.materials": ROOT / "materials"}
MAX_LINES = 400


def _package_files() -> dict[str, Path]:
    """Module name -> file, for every Python file the package installs."""
    out = {}
    for package, folder in PACKAGE_DIRS.items():
        for path in folder.rglob("*.py"):
            rel = path.relative_to(folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            out[".".join([package, *parts])] = path
    return out


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """The package modules ``name`` imports at import time (not inside functions)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in tree.body:  # top level only: a function-level import runs later
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            continue
        for sub in ast.walk(node) if not isinstance(node, (ast.FunctionDef,
                                                           ast.ClassDef)) else []:
            if isinstance(sub, ast.ImportFrom):
                base = sub.module or ""
                if sub.level:
                    parent = package.split(".")
                    parent = parent[:len(parent) - sub.level + 1]
                    base = ".".join(parent + ([base] if base else []))
                for alias in sub.names:
                    full = f"{base}.{alias.name}"
                    found.add(full if full in known else base)
            elif isinstance(sub, ast.Import):
                found |= {a.name for a in sub.names}
    return {m for m in found if m in known and m != name}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every strongly connected set of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def _graph() -> dict[str, set[str]]:
    files = _package_files()
    known = set(files)
    # a package's __init__ importing its own submodules is how packages work, and a
    # submodule importing a sibling through the package is not a cycle of concerns
    graph = {}
    for name, path in files.items():
        deps = _imports(name, path, known)
        graph[name] = {d for d in deps if not (d.startswith(name + ".")
                                               or name.startswith(d + ".") and
                                               files[d].name == "__init__.py")}
    return graph


def test_no_import_cycle_between_the_package_modules():
    assert _cycles(_graph()) == []


def test_the_cycle_check_finds_a_cycle():
    graph = _graph()
    graph["shadergen.modules"] = graph["shadergen.modules"] | {"shadergen.compose.spec"}
    assert _cycles(graph), "a cycle through modules -> compose -> registry -> modules"


def test_no_package_file_over_the_limit():
    long = {str(p.relative_to(ROOT)): n for p in _package_files().values()
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert long == {}


def test_nothing_points_outside_the_repository():
    for path in [*ROOT.glob("*.md"), *ROOT.glob("docs/*.md"), *_package_files().values(),
                 *ROOT.glob("templates/**/*"), *ROOT.glob("lights/*.glsl"),
                 *ROOT.glob("materials/*.glsl"), *ROOT.glob("bench/**/*.py")]:
        if path.is_file():
            text = path.read_text(encoding="utf-8")
            assert "DESIGN.md" not in text and "../shared" not in text, path


# -- the registry's identity ---------------------------------------------------------

WRAP = """
    // Wrap lighting: light reaches past the terminator by `wrap`.
    float wrapDiffuse(vec3 N, vec3 L, float wrap) { return saturate((dot(N, L) + wrap) / (1.0 + wrap)); }
"""


def _wrap(folder: Path, glsl: str = WRAP, name: str = "Wrap") -> type[s.BrdfModule]:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "wrap.glsl").write_text(textwrap.dedent(glsl))
    return type(name, (s.BrdfModule,), {
        "snippet_dir": folder, "name": "wrap", "title": "Wrap", "role": "diffuse",
        "function": "wrapDiffuse", "needs": frozenset({s.Need.N, s.Need.L}),
        "params": (s.Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)})


def test_reregistering_with_new_glsl_gives_a_new_key_and_source(tmp_path):
    registry = s.DEFAULT_REGISTRY.copy()
    registry.register(_wrap(tmp_path / "a"))
    first = s.compose(s.material("wrap", registry=registry), {"directional": 1})
    registry.register(_wrap(tmp_path / "b", WRAP.replace("1.0 + wrap", "2.0 + wrap")))
    second = s.compose(s.material("wrap", registry=registry), {"directional": 1})
    assert first.key != second.key
    assert "(2.0 + wrap)" in second.fragment and "(2.0 + wrap)" not in first.fragment


def test_a_snippet_edited_on_disk_gives_a_new_key_and_source(tmp_path):
    registry = s.DEFAULT_REGISTRY.copy()
    module = _wrap(tmp_path)
    registry.register(module)
    first = s.compose(s.material("wrap", registry=registry), {"directional": 1})
    path = tmp_path / "wrap.glsl"
    path.write_text(path.read_text().replace("1.0 + wrap", "1.5 + wrap"))
    second = s.compose(s.material("wrap", registry=registry), {"directional": 1})
    assert first.key != second.key and "(1.5 + wrap)" in second.fragment


def test_replacing_a_built_in_gives_a_new_key_and_source(tmp_path):
    folder = tmp_path / "lambert"
    folder.mkdir()
    (folder / "lambert.glsl").write_text(
        "// Half-Lambert (Valve): the cosine remapped to [0, 1].\n"
        "float lambert(vec3 N, vec3 L) { float h = 0.5 * dot(N, L) + 0.5; return h * h; }\n")
    builtin = s.DEFAULT_REGISTRY.diffuse["lambert"]
    half = type("HalfLambert", (builtin,), {"snippet_dir": folder, "title": "Half-Lambert"})
    registry = s.DEFAULT_REGISTRY.copy()
    registry.register(half)
    old = s.compose(s.material("lambert"), {"directional": 1})
    new = s.compose(s.material("lambert", registry=registry), {"directional": 1})
    assert old.key != new.key and "0.5 * dot(N, L) + 0.5" in new.fragment
    # the default registry still serves the built-in, from its own cache
    assert s.compose(s.material("lambert"), {"directional": 1}) is old


def test_built_in_keys_are_structural():
    """An unmodified built-in contributes no digest: the key is the structure's alone."""
    pair = s.compose(s.material("lambert", "blinn_phong"), {"spot": 2})
    assert pair.spec.modules == ""
    assert s.compose(s.material("lambert", "blinn_phong", kd=(1, 0, 0)), {"spot": 2}).key \
        == pair.key


# -- a user light kind that needs N: a hemisphere light ------------------------------

HEMISPHERE_PY = '''
from shadergen import Call, LightModule, Param, register


@register
class Hemisphere(LightModule):
    """Sky above, ground below, blended by the normal's height (an ambient term)."""

    name = "hemisphere"
    title = "Hemisphere"
    summary = "mix(ground, sky, 0.5 + 0.5 * N.y), added once, times Ka"
    ambient = True
    radiance = Call("hemisphereLight", "N", "sky", "ground")
    params = (
        Param("sky", "vec3", (0.3, 0.4, 0.6), 0.0, float("inf"), "sky colour (linear RGB)",
              kind="colour"),
        Param("ground", "vec3", (0.1, 0.08, 0.05), 0.0, float("inf"),
              "ground colour (linear RGB)", kind="colour"),
    )

    @classmethod
    def reference(cls, N, values, view=None):
        import numpy as np
        t = 0.5 + 0.5 * N[:, 1:2]
        return np.asarray(values["ground"]) * (1 - t) + np.asarray(values["sky"]) * t
'''

HEMISPHERE_GLSL = """\
// Hemisphere light: sky colour above, ground colour below, blended by the normal's
// height in camera space.
vec3 hemisphereLight(vec3 N, vec3 sky, vec3 ground) { return mix(ground, sky, 0.5 + 0.5 * N.y); }
"""


@pytest.fixture()
def hemisphere(tmp_path):
    (tmp_path / "hemisphere.py").write_text(HEMISPHERE_PY)
    (tmp_path / "hemisphere.glsl").write_text(HEMISPHERE_GLSL)
    return tmp_path / "hemisphere.py"


def test_hemisphere_light_composes_validates_and_renders(hemisphere, gl):
    from shadergen.runtime.binding import MaterialBinding
    from shadergen.runtime.primitives import uv_sphere
    from shadergen.runtime.resources import Resources

    registry = s.DEFAULT_REGISTRY.copy()
    s.load_modules(hemisphere, registry)
    sky, ground = (0.2, 0.4, 0.8), (0.6, 0.3, 0.1)
    lights = s.LightSet((s.light("hemisphere", registry=registry, sky=sky, ground=ground),),
                        registry)
    mat = s.material("lambert", registry=registry, ka=(1.0, 1.0, 1.0))
    pair = s.compose(mat, lights)
    assert [a.name for a in pair.attributes] == ["aPosition", "aNormal"]
    assert "safeNormalize" in pair.fragment and "uKd" not in pair.fragment
    for result in validate_sources([("h.vert", pair.vertex), ("h.frag", pair.fragment)]):
        assert result.ok, result.messages
    # drawn: a sphere's top is sky, its bottom ground (normals straight up and down)
    fbo = gl.simple_framebuffer((32, 32), components=4, dtype="f4")
    fbo.use()
    fbo.clear()
    binding = MaterialBinding(Resources(gl), mat, lights)
    binding.draw(uv_sphere(segments=96, rings=48), np.diag([0.9, 0.9, -0.9, 1.0]),
                 np.eye(4))
    image = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(32, 32, 4)
    fbo.release()
    # an orthographic view of a sphere of radius 0.9: at pixel row r (column 16, the
    # middle) the normal's height is N.y = y / 0.9, y the row centre in clip space
    for row in (8, 16, 24):
        ny = ((row + 0.5) / 16.0 - 1.0) / 0.9
        t = 0.5 + 0.5 * ny
        want = np.asarray(ground) * (1.0 - t) + np.asarray(sky) * t
        # 48 rings of facets (3.75 degrees each): the interpolated normal is within
        # half a facet of the sphere's (N.y within 0.033), so the colour within
        # 0.5 * 0.033 * max |sky - ground| = 0.012
        assert np.allclose(image[row, 16, :3], want, atol=0.012), row
    # sabotaged: the normal's height read upside down misses by far more
    flipped = np.asarray(ground) * 0.5 * (1 + ny) + np.asarray(sky) * 0.5 * (1 - ny)
    assert not np.allclose(image[24, 16, :3], flipped, atol=0.012)


def test_hemisphere_light_from_the_command_line(hemisphere, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["generate", "--module", str(hemisphere), "--light", "hemisphere",
                 "--light", "directional", "-o", str(out)]) == 0
    frags = list(out.glob("*.frag"))
    assert len(frags) == 1 and "hemisphereLight(N, uHemisphereSky, uHemisphereGround)" \
        in frags[0].read_text()
    assert main(["validate", *map(str, out.glob("*.vert")), *map(str, frags)]) == 0
    capsys.readouterr()
    assert main(["list", "--module", str(hemisphere)]) == 0
    assert "hemisphere" in capsys.readouterr().out


def test_user_modules_from_a_scene_file(hemisphere, tmp_path):
    _wrap(tmp_path)  # wrap.glsl beside the scene
    (tmp_path / "wrap.py").write_text(textwrap.dedent('''
        from shadergen import BrdfModule, Need, Param, register

        @register
        class Wrap(BrdfModule):
            name = "wrap"; title = "Wrap"; role = "diffuse"; function = "wrapDiffuse"
            needs = frozenset({Need.N, Need.L})
            params = (Param("wrap", "float", 0.5, 0.0, 1.0, "how far light wraps"),)
    '''))
    scene = tmp_path / "scene.toml"
    scene.write_text(textwrap.dedent('''
        modules = ["hemisphere.py", "wrap.py"]
        [[lights]]
        kind = "hemisphere"
        [[lights]]
        kind = "directional"
        [[objects]]
        mesh = "sphere"
        material = { diffuse = "wrap", wrap = 0.3 }
    '''))
    out = tmp_path / "img.png"
    assert main(["render", str(scene), "-o", str(out), "--size", "48x32"]) == 0
    from PIL import Image

    image = np.asarray(Image.open(out).convert("RGB"), dtype=np.float64)
    assert image.max() > 20  # lit, not black


def test_a_module_file_that_registers_nothing_is_a_clear_error(tmp_path, capsys):
    (tmp_path / "empty.py").write_text("x = 1\n")
    assert main(["list", "--module", str(tmp_path / "empty.py")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "registers no module" in err[0]


def test_a_title_with_a_newline_cannot_reach_the_glsl(tmp_path):
    bad = _wrap(tmp_path)
    bad.title = "Wrap\nuniform float injected;"
    with pytest.raises(UserError, match="control character"):
        s.Registry().register(bad)


def test_a_parameter_declared_twice_is_refused(tmp_path):
    """A hostile-input find: two Params of one name registered, and the pair declared the
    uniform twice (a redefinition: no driver compiles it)."""
    bad = _wrap(tmp_path)
    bad.params = bad.params * 2
    with pytest.raises(UserError, match="the parameter name 'wrap' is declared twice"):
        s.Registry().register(bad)
