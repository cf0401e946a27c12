"""GLSL dialects a pair can be written for."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import unknown_name


@dataclass(frozen=True)
class Target:
    name: str
    version_line: str
    es: bool
    #: GLSL 1.00 spelling: attribute/varying/gl_FragColor/texture2D
    legacy: bool
    #: explicit layout(location = …) on attributes and varyings
    locations: bool
    summary: str
    #: glslang stage suffixes for files of this target
    vertex_ext: str = "vert"
    fragment_ext: str = "frag"


TARGETS: dict[str, Target] = {
    t.name: t
    for t in (
        Target("glsl330", "#version 330 core", False, False, False, "OpenGL 3.3 core (default)"),
        Target("glsl410", "#version 410 core", False, False, False, "OpenGL 4.1 core (macOS)"),
        Target("glsl450", "#version 450 core", False, False, True,
               "OpenGL 4.5 core, explicit locations (SPIR-V ready)"),
        Target("es300", "#version 300 es", True, False, False, "OpenGL ES 3.0 / WebGL2"),
        Target("es100", "#version 100", True, True, False,
               "OpenGL ES 2.0 / WebGL1 (attribute, varying, gl_FragColor)"),
    )
}

DEFAULT_TARGET = "glsl330"
PRECISIONS = ("highp", "mediump")


def get_target(name: str) -> Target:
    try:
        return TARGETS[name]
    except KeyError:
        raise unknown_name("target", name, TARGETS) from None
