"""The other side of round 3's hostile cases (cases_round3.py): what must be accepted,
and written whole, exit status 0."""

from __future__ import annotations

import io
import os
import sys
from pathlib import Path

import pytest

from shadergen.cli import main
from shadergen.files import MAX_NAME_BYTES, TEMP_PREFIX

from . import cases  # noqa: F401 - first: cases_round3 is loaded by the table it joins
from .cases_round3 import WRAP_PY, WRAP_SCENE

SCENE = '[[lights]]\nkind = "spot"\n[[objects]]\n'


def run(capfd, *args: str) -> tuple[int, str, str]:
    status = main(list(args))
    out, err = capfd.readouterr()
    return status, out, err


def staging(folder: Path) -> list[str]:
    """Temporary folders or files a run left (an earlier page renamed away, a new one)."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob(f"{TEMP_PREFIX}*"))


# -- web -o: the same folder another way, a link to it -----------------------------------

@pytest.mark.parametrize("again", ["e/../e", "./e", "e/", "sub/../e"])
def test_web_replaces_its_page_reached_another_way(tmp_path, capfd, monkeypatch, again):
    """The earlier page was renamed to .shadergen-old-*, the new one left in .shadergen-*
    (the second rename named e through e itself), exit 2: the page is replaced whole."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "s.toml").write_text(SCENE)
    (tmp_path / "sub").mkdir()
    assert run(capfd, "web", "s.toml", "-o", "e")[0] == 0
    (tmp_path / "e" / "index.html").write_text((tmp_path / "e" / "index.html").read_text()
                                               + "<!-- the earlier page -->")
    status, out, err = run(capfd, "web", "s.toml", "-o", again)
    assert status == 0, err
    assert staging(tmp_path) == []
    assert "the earlier page" not in (tmp_path / "e" / "index.html").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["e", "s.toml", "sub"]


def test_web_through_a_link_keeps_the_link(tmp_path, capfd, monkeypatch):
    """-o LINK (a symbolic link to an earlier page): the user's link was replaced by a
    folder; now the page it points to is replaced and the link stays."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "s.toml").write_text(SCENE)
    assert run(capfd, "web", "s.toml", "-o", "page")[0] == 0
    (tmp_path / "link").symlink_to("page")
    status, out, err = run(capfd, "web", "s.toml", "-o", "link")
    assert status == 0, err
    assert (tmp_path / "link").is_symlink() and os.readlink(tmp_path / "link") == "page"
    assert (tmp_path / "page" / "index.html").is_file()
    assert staging(tmp_path) == []
    assert out.strip() == str(Path("link") / "index.html")


def test_web_from_a_sibling_folder(tmp_path, capfd, monkeypatch):
    (tmp_path / "s.toml").write_text(SCENE)
    (tmp_path / "here").mkdir()
    monkeypatch.chdir(tmp_path / "here")
    for _ in range(2):
        status, _, err = run(capfd, "web", "../s.toml", "-o", "../e")
        assert status == 0, err
    assert staging(tmp_path) == []


# -- success is exit 0 whatever standard output's encoding ------------------------------

@pytest.mark.parametrize("command", [("generate", "--light", "spot"), ("web",)])
def test_a_non_ascii_folder_under_an_ascii_stdout(tmp_path, capfd, monkeypatch, command):
    """PYTHONIOENCODING=ascii and a folder named é: every file was written, then printing
    its path failed, exit 2. The path is printed escaped."""
    monkeypatch.chdir(tmp_path)
    if command == ("web",):
        (tmp_path / "s.toml").write_text(SCENE)
        command = ("web", "s.toml")
    stdout = io.TextIOWrapper(io.BytesIO(), encoding="ascii", errors="strict")
    monkeypatch.setattr(sys, "stdout", stdout)
    status = main([*command, "-o", "é"])
    _, err = capfd.readouterr()
    assert status == 0, err
    stdout.flush()
    printed = stdout.buffer.getvalue().decode("ascii")  # type: ignore[attr-defined]
    assert "\\xe9" in printed
    assert any((tmp_path / "é").iterdir())


# -- long structural names ---------------------------------------------------------------

KINDS = ["ambient", "directional", "positional", "spot", "positional_windowed",
         "spot_windowed"] + [f"{a}{v}" for a in ("sphere", "rect", "tube")
                             for v in ("", "_karis", "_quad4", "_quad16")]
MANY = ('name = "many"\n' + "".join(f'[[lights]]\nkind = "{k}"\n' for k in KINDS)
        + '[[objects]]\n[objects.material]\ndiffuse = "oren_nayar"\nspecular = '
          '"cook_torrance"\ntoon = true\nvariants = { form = "course", fresnel = "exact", '
          'distribution = "plain" }\n'
        + '[[objects]]\nmesh = "sphere"\nmaterial = { diffuse = "minnaert", specular = '
          '"blinn_phong", variants = { normalization = "exact" } }\n')


@pytest.mark.parametrize("args", [(), ("--pipeline", "deferred"),
                                  ("--pipeline", "deferred", "--name", "n" * 150)])
def test_a_scene_of_every_light_form_generates(tmp_path, capfd, args):
    """A 242-271 character name nobody wrote (the structures'), with --name only a prefix
    in the deferred pipeline and no way out with two materials: its head and a hash."""
    (tmp_path / "many.toml").write_text(MANY)
    status, out, err = run(capfd, "generate", str(tmp_path / "many.toml"), "-o",
                           str(tmp_path / "out"), *args)
    assert status == 0, err
    names = [p.name for p in (tmp_path / "out").iterdir()]
    assert len(names) >= 6 and len(set(names)) == len(names)
    assert max(len(n.encode()) for n in names) <= MAX_NAME_BYTES


def test_a_page_of_every_light_form(tmp_path, capfd):
    """web of a scene with many kinds failed with 'File name too long'."""
    (tmp_path / "many.toml").write_text(MANY)
    status, _, err = run(capfd, "web", str(tmp_path / "many.toml"), "-o", str(tmp_path / "w"))
    assert status == 0, err
    pairs = [p.name for p in (tmp_path / "w" / "pairs").iterdir()]
    assert len(pairs) == 6 and max(len(n.encode()) for n in pairs) <= MAX_NAME_BYTES


# -- the page's placeholders -------------------------------------------------------------

def test_a_scene_named_as_the_page_placeholders(tmp_path, capfd):
    """name = "@APP@ ..." put the raw app.js into <title>: one pass, HTML-escaped."""
    (tmp_path / "s.toml").write_text('name = "@APP@ @RUNTIME@ <b>&\\"x\\"<b> @TITLE@"\n'
                                     + SCENE)
    status, _, err = run(capfd, "web", str(tmp_path / "s.toml"), "-o", str(tmp_path / "w"))
    assert status == 0, err
    page = (tmp_path / "w" / "index.html").read_text(encoding="utf-8")
    assert "<title>@APP@ @RUNTIME@ &lt;b&gt;&amp;&quot;x&quot;&lt;b&gt; @TITLE@ - " \
           "shadergen</title>" in page
    assert page.count("@APP@") == 1 and page.count("</script>") == 2


# -- flags and modules that must still pass ----------------------------------------------

def test_toon_with_the_deferred_pipeline(tmp_path, capfd):
    status, _, err = run(capfd, "generate", "--toon", "--pipeline", "deferred", "--light",
                         "spot", "-o", str(tmp_path))
    assert status == 0, err
    frags = list(tmp_path.glob("*.frag"))
    assert frags and all("+toon" in p.name for p in frags)


def test_deferred_within_the_limits_and_past_them_when_allowed(tmp_path, capfd):
    status, _, err = run(capfd, "generate", "--pipeline", "deferred", "--target", "es300",
                         "--light", "spot=70", "-o", str(tmp_path / "a"))
    assert status == 0, err
    status, _, err = run(capfd, "generate", "--pipeline", "deferred", "--target", "es300",
                         "--light", "spot=200", "--allow-over-limits", "-o",
                         str(tmp_path / "b"))
    assert status == 0, err
    # bounded lights are one per volume pass: 500 fit any target
    status, _, err = run(capfd, "generate", "--pipeline", "deferred", "--target", "es300",
                         "--light", "spot_windowed=500", "-o", str(tmp_path / "c"))
    assert status == 0, err


@pytest.mark.parametrize("helper", [
    "float sphereSine(float r, float d) { return r / d; }",  # an overload: other types
    "float lambert(vec3 N, vec3 L) { return 1.0; }",  # a diffuse never meets lambert
    "float wrapHelper(float x) { return x; }",
])
def test_module_helpers_that_clash_with_nothing(tmp_path, capfd, monkeypatch, helper):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "s.toml").write_text(WRAP_SCENE)
    (tmp_path / "wrap.py").write_text(WRAP_PY)
    (tmp_path / "wrap.glsl").write_text(f"{helper}\nfloat wrapDiffuse(vec3 N, vec3 L, float w)"
                                        " { return saturate(dot(N, L) + w); }\n")
    status, _, err = run(capfd, "generate", "s.toml", "--target", "es100", "-o", "out")
    assert status == 0, err
