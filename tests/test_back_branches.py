"""Real branches in the back end (`back/glsl/branches.py`): a select marked `branch` becomes an
`if` that holds its arm's own work, and the dynamic-path cost (`render/spirv_eval.py`) counts
what a pixel that skips it runs."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.back.glsl import emit_function
from bandlimit.back.glsl.branches import Group, place
from bandlimit.ir.build import branch
from bandlimit.render.cost import SINK, cost_program, spirv_text
from bandlimit.render.spirv import weigh
from bandlimit.render.spirv_eval import taken_paths

pytestmark = pytest.mark.skipif(
    not all(shutil.which(t) for t in ("glslangValidator", "spirv-opt", "spirv-dis")),
    reason="validation and the cost model need glslang-tools and spirv-tools")
P = ir.input_("p", ir.VEC2)
X, Y = ir.component(P, 0), ir.component(P, 1)


def _octave(u: ir.Node) -> ir.Node:
    return ir.add(ir.mul(ir.call("sin", [u]), ir.call("cos", [u])), ir.mul(u, u))


def _compiles(text: str) -> None:
    """glslangValidator -V accepts it (`spirv_text` raises on any error)."""
    assert "OpFunction" in spirv_text(cost_program(text))


def _text(result: ir.Node) -> str:
    return emit_function("float shade(vec2 p)", {P: "p"}, result)


def test_the_arm_work_sits_inside_the_if() -> None:
    live = ir.binary("gt", Y, ir.fconst(0.0))
    text = _text(ir.add(branch(live, _octave(ir.mul(X, ir.fconst(3.0))), ir.fconst(0.5)), X))
    head, rest = text.split("if (", 1)
    inside, after = rest.split("} else {", 1)
    assert "sin(" not in head and "sin(" in inside and "sin(" not in after
    assert "= 0.5;" in after
    _compiles(text)


def test_selects_on_one_condition_share_one_if() -> None:
    live = ir.binary("gt", Y, ir.fconst(0.0))
    u = ir.mul(X, ir.fconst(3.0))
    value = branch(live, _octave(u), ir.fconst(0.0))
    slope = branch(live, ir.call("cos", [u]), ir.fconst(0.0))
    text = _text(ir.add(value, slope))
    assert text.count("if (") == 1 and text.count("} else {") == 1
    _compiles(text)


def test_work_two_branches_need_is_computed_once_outside_both() -> None:
    shared = ir.call("sin", [ir.mul(X, ir.fconst(7.0))])
    a = branch(ir.binary("gt", Y, ir.fconst(0.0)), ir.mul(shared, ir.call("cos", [X])),
               ir.fconst(0.0))
    b = branch(ir.binary("gt", X, ir.fconst(1.0)), ir.mul(shared, ir.call("exp", [Y])),
               ir.fconst(0.0))
    order = place([ir.add(a, b)]).order
    groups = [u for u in order if isinstance(u, Group)]
    assert len(groups) == 2
    inner = {n for g in groups for n in g.inner}
    assert shared not in inner and shared in order
    _compiles(_text(ir.add(a, b)))


def test_an_arm_that_needs_its_own_value_falls_back_to_a_select() -> None:
    live = ir.binary("gt", Y, ir.fconst(0.0))
    first = branch(live, ir.call("sin", [X]), ir.fconst(0.0))
    second = branch(live, ir.mul(first, ir.call("cos", [X])), ir.fconst(1.0))
    text = _text(ir.add(first, second))
    _compiles(text)
    assert "if (" not in text and text.count(" ? ") == 2


def test_no_branch_keeps_the_topological_order() -> None:
    value = _octave(ir.mul(X, ir.fconst(3.0)))
    order = place([value]).order
    assert list(order) == ir.topological(value)


def test_a_pixel_that_skips_the_branch_pays_only_the_test() -> None:
    live = ir.binary("gt", ir.component(ir.input_("dpdx", ir.VEC2), 0), ir.fconst(0.5))
    value = branch(live, _octave(ir.mul(X, ir.fconst(3.0))), ir.fconst(0.25))
    dpdx = ir.input_("dpdx", ir.VEC2)
    body = emit_function("float shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)",
                         {P: "p", dpdx: "dpdx", ir.input_("dpdy", ir.VEC2): "dpdy"}, value)
    text = spirv_text(cost_program(body))
    n = 8
    inputs = {"blc_p": np.zeros((n, 2)), "blc_dpdy": np.zeros((n, 2)),
              "blc_dpdx": np.stack([np.linspace(0.0, 1.0, n), np.zeros(n)], axis=1)}
    paths = taken_paths(text, inputs)
    assert sorted(count for _, count in paths) == [4, 4]  # dpdx.x > 0.5 at 4 of the 8 points
    weights = sorted(weigh(text, SINK, taken).ops for taken, _ in paths)
    heaviest = weigh(text, SINK).ops
    # skipped: extract dpdx.x, compare, branch; taken: those and the octave
    assert weights[0] == 3 and weights[1] == heaviest > 3


def test_faded_perlin_octaves_cost_nothing_at_the_far_views() -> None:
    from bandlimit.compiler import CompileOptions, compile_program
    from bandlimit.front.glsl import load_shader
    from bandlimit.render.cost import dynamic_cost, shader_cost
    from bandlimit.shaders import builtin_path

    glsl = compile_program(load_shader(builtin_path("perlin")), CompileOptions(as_shade=True)).glsl
    assert glsl.count("if (_t") >= 4  # one `if` per octave (value and slopes together)
    far = dynamic_cost(glsl)
    assert far.paths > 1
    # measured 355 of 1208: only the first octave shows in most of the far half
    assert far.ops < 0.6 * shader_cost(glsl).ops


def test_a_condition_may_read_a_uniform_the_renderer_sets() -> None:
    body = """uniform vec2 u_resolution;
float shade_bl(vec2 p, vec2 dpdx, vec2 dpdy) {
    float r = 0.25;
    if (dpdx.x * u_resolution.x > 256.0) { r = sin(p.x) * cos(p.y) + exp(p.x); }
    return r;
}"""
    text = spirv_text(cost_program(body))
    inputs = {"blc_p": np.zeros((4, 2)), "blc_dpdy": np.zeros((4, 2)),
              "blc_dpdx": np.array([[0.25, 0.0], [0.75, 0.0], [1.0, 0.0], [0.0, 0.0]])}
    assert taken_paths(text, inputs) == [({}, 4)]  # u_resolution unknown: unresolved
    paths = taken_paths(text, inputs, {"u_resolution": (512.0, 512.0)})
    assert sorted(n for _, n in paths) == [2, 2]  # 0.75 and 1.0 (× 512 > 256) take it
