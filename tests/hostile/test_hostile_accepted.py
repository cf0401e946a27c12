"""The other side of the hostile cases: what the checks must still accept."""

from __future__ import annotations

import numpy as np
import pytest

import shadergen as s
from shadergen.cli import main


def run(capfd, *args: str) -> tuple[int, str, str]:
    status = main(list(args))
    out, err = capfd.readouterr()
    return status, out, err


def test_a_texture_file_name_is_a_param_value(tmp_path, capfd):
    status, out, err = run(capfd, "generate", "--param", "texture=bricks.png", "--light",
                           "spot", "-o", str(tmp_path))
    assert status == 0, err
    manifest = next(tmp_path.glob("*.json"))
    assert "uKdMap" in manifest.read_text()


def test_a_texture_kd_from_flags_needs_no_image(tmp_path, capfd):
    status, _, err = run(capfd, "generate", "--kd-source", "texture", "--light", "spot",
                         "-o", str(tmp_path))
    assert status == 0, err


def test_a_unicode_name_is_a_plain_file_name(tmp_path, capfd):
    status, out, err = run(capfd, "generate", "--name", "café ☕", "--light", "spot", "-o",
                           str(tmp_path))
    assert status == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["café ☕.frag", "café ☕.json",
                                                          "café ☕.vert"]


def test_1024_lights_is_the_coarse_bound_not_past_it():
    """MAX_LIGHTS bounds a set before anything per light; the targets' own uniform budgets
    (compose) refuse fewer."""
    from shadergen.api_checks import MAX_LIGHTS, check_light_counts

    assert check_light_counts({"spot": 1000, "ambient": MAX_LIGHTS - 1000}) == \
        {"spot": 1000, "ambient": MAX_LIGHTS - 1000}
    with pytest.raises(s.UserError, match="more than a GL target can hold"):
        check_light_counts({"spot": 1000, "ambient": MAX_LIGHTS - 999})


def test_numpy_values_everywhere():
    lights = s.LightSet([s.light("spot", position=np.array([0.0, 3.0, 0.0]),
                                 angle_min=np.float32(10), angle_max=np.int64(20))])
    mat = s.material("lambert", "phong", kd=np.array([0.8, 0.2, 0.1], dtype=np.float32),
                     specular_params={"ns": np.float64(8)})
    pair = s.compose(mat, lights)
    assert s.compose(mat, {"spot": np.int32(1)}).key == pair.key


def test_a_generator_of_lights_is_read_once():
    gen = (s.light("directional") for _ in range(3))
    assert s.compose(s.material(), gen).key == s.compose(s.material(), {"directional": 3}).key


@pytest.mark.parametrize("camera", [
    "position = [0, 5, 0.001]",                    # nearly along up, still a frame
    # far, but every transform is finite (near within 2^20 of far: the depth buffer's
    # range; with near = 0.1 the object at 1e30 landed on the far plane: black)
    "position = [1e30, 0, 0]\nnear = 1e25\nfar = 1e31",
    "position = [0, 0, 5]\nup = [0, 0.001, 0]",    # a short up vector
])
def test_unusual_but_valid_cameras_load(tmp_path, camera):
    from shadergen import scene_file

    path = tmp_path / "s.toml"
    path.write_text(f"[camera]\n{camera}\n[[lights]]\nkind = 'directional'\n[[objects]]\n")
    assert scene_file.load(path).camera


def test_a_scene_file_with_a_byte_order_mark_is_read(tmp_path, capfd):
    """Notepad writes a UTF-8 BOM; tomllib refused it as 'Invalid statement' at line 1."""
    scene = tmp_path / "bom.toml"
    scene.write_bytes(b"\xef\xbb\xbf[[lights]]\nkind = 'ambient'\n[[objects]]\n")
    status, _, err = run(capfd, "generate", str(scene), "-o", str(tmp_path / "out"))
    assert status == 0, err
    assert len(list((tmp_path / "out").glob("*.frag"))) == 1


def test_a_scene_with_keys_of_a_few_dotted_parts_and_long_float_lines_is_read(tmp_path, capfd):
    """The dotted-key bound (64 parts) leaves real scenes alone: dotted keys of three
    parts, and a line holding thousands of dots in floats."""
    scene = tmp_path / "dots.toml"
    floats = ", ".join(["0.5"] * 5000)
    scene.write_text(f"background = [0.25, 0.5, 0.75]  # {floats}\n"
                     "camera.position = [0.0, 1.5, 5.0]\n"
                     "[[lights]]\nkind = 'directional'\n"
                     "[[objects]]\nmaterial.diffuse = 'lambert'\n", encoding="utf-8")
    status, _, err = run(capfd, "generate", str(scene), "-o", str(tmp_path / "out"))
    assert status == 0, err


def test_validate_escapes_control_characters_in_the_names_it_lists(tmp_path, capfd,
                                                                    monkeypatch):
    """A file named with an escape sequence or a newline is validated, and listed with
    them escaped: raw, they recoloured the terminal or forged a line of the report."""
    monkeypatch.chdir(tmp_path)
    good, bad = "e\x1b[31m.frag", "x\nok   forged.frag"
    (tmp_path / good).write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    (tmp_path / bad).write_text("#version 330 core\nvoid main() { nothing(); }\n")
    status, out, err = run(capfd, "validate", good, bad)
    assert status == 1, err
    assert "\x1b" not in out + err and "e\\x1b[31m.frag" in out
    assert "x\\nok   forged.frag" in out + err
    assert not any(line.startswith("ok   forged") for line in (out + err).splitlines())
