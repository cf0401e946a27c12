"""The codebase's shape and the module contract, end to end: no import cycles with
every import counted, layers that import only those below them (docs/design.md,
"Layers"), small files, a registry whose identity reaches the key, and user modules (a
light kind that needs N, a BRDF) used from the API, the command line and scene files."""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys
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


def _package_files(dirs: dict[str, Path] | None = None) -> dict[str, Path]:
    """Module name -> file, for every Python file the package installs (or ``dirs``:
    package name -> folder)."""
    out = {}
    for package, folder in (PACKAGE_DIRS if dirs is None else dirs).items():
        for path in folder.rglob("*.py"):
            rel = path.relative_to(folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            out[".".join([package, *parts])] = path
    return out


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """Every package module ``name`` imports, wherever the import is written: at top
    level, inside a function or a class, under ``if TYPE_CHECKING``. A function-level
    import runs later than a top-level one, but an import that exists to dodge a cycle
    is the cycle (its module still needs the one that needs it)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for sub in ast.walk(tree):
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


def _graph(dirs: dict[str, Path] | None = None) -> dict[str, set[str]]:
    """Module -> the package modules it imports, every import counted (:func:`_imports`),
    and the packages whose ``__init__`` those imports run: importing ``a.b.c`` runs
    ``a.b``'s ``__init__``, which is an edge unless ``a.b`` is a package the importer
    itself is inside (that ``__init__`` is running already). An explicit
    ``from shadergen import X`` inside the package is an edge to the package's
    ``__init__`` like any other: a partially initialised module when it is a cycle."""
    files = _package_files(dirs)
    known = set(files)
    graph = {}
    for name, path in files.items():
        deps = _imports(name, path, known)
        parents = set()
        for dep in deps:
            parts = dep.split(".")
            for i in range(1, len(parts)):
                package = ".".join(parts[:i])
                if package in known and package != name and not name.startswith(package + "."):
                    parents.add(package)
        graph[name] = deps | parents
    return graph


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


def test_no_import_cycle_between_the_package_modules():
    assert _cycles(_graph()) == []


def test_the_cycle_check_finds_a_cycle():
    graph = _graph()
    graph["shadergen.modules"] = graph["shadergen.modules"] | {"shadergen.compose.spec"}
    assert _cycles(graph), "a cycle through modules -> compose -> registry -> modules"
    graph = _graph()
    # the registry composing a pair again (what Registry.register did through pair_check)
    graph["shadergen.registry"] = graph["shadergen.registry"] | {"shadergen.compose"}
    cycles = _cycles(graph)
    assert cycles and {"shadergen.registry", "shadergen.compose"} <= set(cycles[0])


def _scratch(tmp_path: Path, files: dict[str, str]) -> dict[str, set[str]]:
    """The graph of a scratch package ``scratch`` made of ``files`` (path -> text)."""
    folder = tmp_path / "scratch"
    for rel, text in files.items():
        (folder / rel).parent.mkdir(parents=True, exist_ok=True)
        (folder / rel).write_text(textwrap.dedent(text), encoding="utf-8")
    return _graph({"scratch": folder})


def test_a_function_level_import_cycle_is_found(tmp_path):
    graph = _scratch(tmp_path, {
        "__init__.py": "",
        "low.py": """
            def checks(x):
                from .high import High  # lazy: only to dodge the cycle
                return isinstance(x, High)
            """,
        "high.py": """
            from .low import checks

            class High:
                pass
            """,
    })
    assert _cycles(graph) == [["scratch.high", "scratch.low"]]


def test_a_type_checking_import_cycle_is_found(tmp_path):
    graph = _scratch(tmp_path, {
        "__init__.py": "",
        "low.py": """
            from typing import TYPE_CHECKING
            if TYPE_CHECKING:
                from .high import High
            """,
        "high.py": "from . import low\n",
    })
    assert _cycles(graph) == [["scratch.high", "scratch.low"]]


def test_an_import_through_a_package_init_is_counted(tmp_path):
    # low imports sub.leaf, which runs sub/__init__, which imports top, which imports low
    graph = _scratch(tmp_path, {
        "__init__.py": "",
        "low.py": "from .sub.leaf import X\n",
        "sub/__init__.py": "from ..top import Y\n",
        "sub/leaf.py": "X = 1\n",
        "top.py": "from .low import X as Y\n",
    })
    assert _cycles(graph) == [["scratch.low", "scratch.sub", "scratch.top"]]


def test_a_module_importing_its_package_init_is_counted(tmp_path):
    # what `from shadergen import BrdfModule` inside materials/ was
    graph = _scratch(tmp_path, {
        "__init__.py": "from .inner.mod import M\n",
        "inner/__init__.py": "",
        "inner/mod.py": "from scratch import M\n",
    })
    assert _cycles(graph) == [["scratch", "scratch.inner.mod"]]


def test_an_acyclic_scratch_package_has_no_cycle(tmp_path):
    graph = _scratch(tmp_path, {
        "__init__.py": "from .high import High\n",
        "low.py": "def checks(x):\n    return x\n",
        "high.py": "from .low import checks\n\nclass High:\n    pass\n",
    })
    assert _cycles(graph) == []


DESIGN = ROOT / "docs" / "design.md"


def _design_section(heading: str) -> str:
    text = DESIGN.read_text(encoding="utf-8")
    start = text.index(f"\n{heading}\n")
    stop = text.find("\n## ", start + len(heading) + 2)
    return text[start:stop if stop >= 0 else len(text)]


def _layers() -> list[tuple[str, set[str]]]:
    """docs/design.md's layer table, lowest first: (name, the top-level names of the
    package it holds: ``compose`` for ``compose/``, ``""`` for the package's ``__init__``)."""
    (block,) = re.findall(r"^```\n(.*?)^```", _design_section("## Layers"), re.M | re.S)
    out = []
    for line in reversed(block.strip().splitlines()):
        number, rest = line.split(" ", 1)
        name, items = re.split(r"\s{2,}", rest.strip(), maxsplit=1)
        items = re.sub(r"\([^)]*\)", "", items)
        names = {i.strip().rstrip("/") for i in items.split(",")}
        out.append((name, {"" if n == "__init__" else n for n in names}))
        assert int(number) == len(out), line
    return out


def _layer_of(module: str, layers: list[tuple[str, set[str]]]) -> int:
    first = module.removeprefix("shadergen").lstrip(".").split(".")[0]
    found = [i for i, (_, names) in enumerate(layers) if first in names]
    assert len(found) == 1, f"{module} is in {len(found)} lines of docs/design.md's layers"
    return found[0]


def _upward(graph: dict[str, set[str]]) -> list[str]:
    layers = _layers()
    return sorted(f"{a} ({layers[_layer_of(a, layers)][0]}) imports {b} "
                  f"({layers[_layer_of(b, layers)][0]})"
                  for a, deps in graph.items() for b in deps
                  if _layer_of(b, layers) > _layer_of(a, layers))


def test_each_layer_imports_only_the_layers_below():
    """docs/design.md draws the layers one line each; every module is on one line and
    imports nothing from a line above its own, every import counted."""
    assert len(_layers()) == 9
    assert _upward(_graph()) == []


def test_an_upward_import_fails_the_layer_check():
    graph = _graph()
    # what modules.py did: the declaration base class knowing the accuracy harness
    graph["shadergen.modules"] = graph["shadergen.modules"] | {"shadergen.accuracy.cases"}
    assert _upward(graph) == ["shadergen.modules (declarations) imports "
                              "shadergen.accuracy.cases (accuracy)"]


def _scratch_copy(tmp_path: Path) -> Path:
    """The package's source laid out as it installs (lights/, materials/, templates/
    inside shadergen/), without caches."""
    copy = tmp_path / "copy"
    ignore = shutil.ignore_patterns("__pycache__")
    shutil.copytree(ROOT / "shadergen", copy / "shadergen", ignore=ignore)
    for folder in ("lights", "materials", "templates"):
        shutil.copytree(ROOT / folder, copy / "shadergen" / folder, ignore=ignore,
                        dirs_exist_ok=True)
    return copy


_RECIPE_CHECK = """
import sys
from pathlib import Path
import shadergen as s
from shadergen.glslang import validate_sources
from shadergen.snippet_check import check_module
assert Path(s.__file__).resolve().parent == Path(sys.argv[1]).resolve(), s.__file__
wrap = s.DEFAULT_REGISTRY.diffuse["wrap"]
check_module(wrap)
pair = s.compose(s.material("wrap", "blinn_phong"), [s.light("directional")])
assert "wrapDiffuse(" in pair.fragment
results = validate_sources([(pair.name + ".vert", pair.vertex),
                            (pair.name + ".frag", pair.fragment)])
assert all(r.ok for r in results), [r.messages for r in results]
print("built-in", wrap.__module__, pair.name)
"""


def _add_builtin(copy: Path, source: str, glsl: str) -> subprocess.CompletedProcess[str]:
    """materials/wrap.py and wrap.glsl, the class in materials/__init__.py's tuple (as
    docs/design.md says), then the package imported from ``copy`` in a new process."""
    materials = copy / "shadergen" / "materials"
    (materials / "wrap.py").write_text(source, encoding="utf-8")
    (materials / "wrap.glsl").write_text(glsl, encoding="utf-8")
    init = materials / "__init__.py"
    text = init.read_text(encoding="utf-8")
    head = "from .toon import Toon\n"
    tuple_line = "BUILTIN_DIFFUSE = (Lambert, Minnaert, OrenNayar"
    assert head in text and tuple_line in text  # the recipe's two edits have their anchors
    text = text.replace(head, head + "from .wrap import Wrap\n")
    text = text.replace(tuple_line, tuple_line + ", Wrap")
    init.write_text(text, encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(copy)}
    return subprocess.run([sys.executable, "-c", _RECIPE_CHECK, str(copy / "shadergen")],
                          cwd=copy, env=env, capture_output=True, text=True, timeout=120)


def _recipe() -> tuple[str, str, str]:
    """The BRDF recipe's user-module block, its built-in block and its snippet."""
    section = _design_section("## Adding a BRDF: two files")
    blocks = re.findall(r"^```python\n(.*?)^```", section, re.M | re.S)
    (glsl,) = re.findall(r"^```glsl\n(.*?)^```", section, re.M | re.S)
    user = next(b for b in blocks if "@register" in b)
    builtin = next(b for b in blocks if "@register" not in b)
    return user, builtin, glsl


def test_the_built_in_brdf_recipe_works_as_written(tmp_path):
    _, builtin, glsl = _recipe()
    copy = _scratch_copy(tmp_path)
    done = _add_builtin(copy, builtin, glsl)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("built-in shadergen.materials.wrap "), done.stdout
    assert _cycles(_graph({"shadergen": copy / "shadergen"})) == []


def test_the_user_module_recipe_as_a_built_in_is_an_import_cycle(tmp_path):
    """Why the built-in recipe differs: the user-module block (``from shadergen import
    BrdfModule``) inside materials/ imports a partially initialised package."""
    user, _, glsl = _recipe()
    copy = _scratch_copy(tmp_path)
    done = _add_builtin(copy, user, glsl)
    assert done.returncode != 0 and "ImportError" in done.stderr
    assert "partially initialized" in done.stderr
    cycles = _cycles(_graph({"shadergen": copy / "shadergen"}))
    assert any("shadergen.materials.wrap" in c and "shadergen" in c for c in cycles)


#: the files the 400-line rule reads: the package's Python, its JavaScript, its templates
LINE_RULED = ("*.py", "*.js", "*.j2")
#: files over the limit, each with the reason it is allowed to be (none since 00feed2 split
#: shadergen.js, 957 lines, into ES modules at its sections)
OVER_THE_LIMIT: dict[str, str] = {}


def _line_ruled_files() -> list[Path]:
    folders = [*PACKAGE_DIRS.values(), ROOT / "templates"]
    return sorted({p for folder in folders for pattern in LINE_RULED
                   for p in folder.rglob(pattern)})


def test_no_package_file_over_the_limit():
    files = _line_ruled_files()
    assert {p.suffix for p in files} >= {".py", ".js", ".j2"}  # the rule reads all three
    long = {str(p.relative_to(ROOT)): n for p in files
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    # an exception covers its file only while it is over the limit
    assert {k: v for k, v in long.items() if k not in OVER_THE_LIMIT} == {}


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
