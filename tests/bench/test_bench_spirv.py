from __future__ import annotations

import pytest

from bench import spirv, uber
from bench.scenes import SCENES

TRIVIAL = """#version 450 core
layout(location = 0) out vec4 fragColor;
void main()
{
    fragColor = vec4(1.0);
}
"""


def test_counts_function_instructions_only():
    # OpFunction, OpLabel, OpStore, OpReturn, OpFunctionEnd: types and names not counted
    assert spirv.optimized_count(TRIVIAL, "frag") == 5


def test_optimizer_strips_dead_code():
    dead = TRIVIAL.replace("fragColor = vec4(1.0);",
                           "float unused = sin(gl_FragCoord.x);\n    fragColor = vec4(1.0);")
    assert spirv.optimized_count(dead, "frag") == 5


def test_rejects_what_is_not_spirv():
    with pytest.raises(ValueError, match="magic"):
        spirv.function_instructions(b"\0" * 20)


def test_uber_shader_is_the_largest():
    u = spirv.pair_counts(*uber.sources())
    hand = spirv.pair_counts(*SCENES[2].handwritten())
    assert u["fragment"] > 2 * hand["fragment"]


def test_unroll_hints_give_straight_line_code():
    hand = SCENES[3].handwritten()[1]  # 8 positional lights in a loop
    looped = spirv.optimized_count(hand, "frag")
    unrolled = spirv.optimized_count(spirv.with_unroll_hints(hand), "frag")
    assert unrolled > 3 * looped
