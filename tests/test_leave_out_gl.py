"""Leave-out, checked by the driver: link every pair of the variant matrix in a real GL
context (Mesa llvmpipe through EGL) and require every uniform and attribute that the
source declares to be active in the linked program. GL drops unused declarations from
its lists, so a declared-but-inactive name is something the scene did not need."""

from __future__ import annotations

import pytest

from shadergen.compose import compose
from shadergen.errors import UserError
from shadergen.matrix import specs
from shadergen.targets import TARGETS


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_every_declaration_is_active(gl, target):
    checked = 0
    problems = []
    for spec in specs(targets=[target]):
        try:
            pair = compose(spec.material, dict(spec.lights), target)
        except UserError:
            continue  # unlit structures are refused, counted by validate --all
        program = gl.program(vertex_shader=pair.vertex, fragment_shader=pair.fragment)
        try:
            active = set(program)
        finally:
            program.release()
        declared = {v.name for v in pair.uniforms} | {v.name for v in pair.attributes}
        if declared - active:
            problems.append(f"{pair.name}: inactive {sorted(declared - active)}")
        if active - declared:
            problems.append(f"{pair.name}: undeclared in the manifest {sorted(active - declared)}")
        checked += 1
    assert not problems, "\n".join(problems[:20])
    assert checked == 2672  # 90 material structures x 30 light sets, less 28 unlit
