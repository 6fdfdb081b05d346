"""The rewrite configurations beyond the default: `adhoc` (smoothstep over fwidth) and the
hash-aware site rules; the `x − floor(x)` idiom keeps its slope."""

from __future__ import annotations

from bandlimit.analysis.footprint import JacobianFootprint, ScreenInputs
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir.node import topological
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.sites import find_sites

MIXED = """
vec3 shade(vec2 p) {
    float s = step(0.5, fract(p.x));
    float c = floor(p.y) + abs(p.x - 1.0);
    return vec3(s * c, step(p.y, p.x * p.x), 0.0);
}
"""


def test_adhoc_replaces_only_steps() -> None:
    program = parse_shader(MIXED)
    adhoc = compile_program(program, CompileOptions(rewrite=RewriteOptions(adhoc=True)))
    assert [s.rule for s in adhoc.sites] == ["step", "step"]
    body = adhoc.glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert body.count("smoothstep(") == 2 and body.count("fwidth(") == 2
    assert "bl_" not in adhoc.glsl  # no helper at all
    ours = compile_program(program)
    assert len(ours.sites) > 2 and "fwidth" not in ours.glsl


def test_hash_outputs_and_their_inputs_are_not_sites() -> None:
    program = parse_shader("""
vec3 shade(vec2 p) {
    vec2 c = floor(p * 3.0);
    float h = fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453);
    return vec3(h * step(0.3, fract(p.x * 3.0)), fract(h * 7.0), 0.0);
}""")
    rules = [s.rule for s in find_sites(program.result, program.input, RewriteOptions(), program.calls)]
    assert "floor" not in rules and rules.count("fract") == 1 and "step" in rules
    paper = find_sites(program.result, program.input,
                       RewriteOptions(footprint="paper", hashes=False), program.calls)
    assert [s.rule for s in paper].count("fract") == 3 and "floor" in [s.rule for s in paper]


def test_fract_idiom_keeps_its_slope() -> None:
    program = parse_shader("vec3 shade(vec2 p) { vec2 f = p - floor(p); return vec3(step(0.1, f.x)); }")
    screen = ScreenInputs.for_input(program.input)
    fp = JacobianFootprint(screen)
    sub = next(n for n in topological(program.result) if n.op == "sub" and n.args[0] is program.input)
    assert fp.gradient(sub) == (screen.dpdx, screen.dpdy)
    assert [s.rule for s in compile_program(program).sites] == ["floor", "step"]
