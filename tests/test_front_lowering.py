"""The structure of lowered programs: entry records, side tables (names, spans), uniforms,
explicit conversions, unrolled loops, merged branches, and constant folding of whole programs."""

from __future__ import annotations

from bandlimit.front.glsl import parse_shader
from bandlimit.ir import (
    FLOAT, Program, INT, SAMPLER2D, VEC2, VEC3, VEC4, Node, Type, Uniform, construct, input_, topological,
    verify,
)


def lower(src: str, **kw: str) -> Program:
    prog = parse_shader(src, "t.glsl", **kw)
    verify(prog)
    return prog


def ops(node: Node, op: str, attr: object = None) -> list[Node]:
    return [n for n in topological(node) if n.op == op and (attr is None or n.attr == attr)]


def test_shade_entry_and_program_fields() -> None:
    prog = lower("#version 330\nfloat helper(float x) { return x; }\n"
                 "float shade(vec2 uv) { return helper(uv.x); }\nfloat unused(float y) { return y; }\n")
    e = prog.entry
    assert (e.kind, e.name, e.param, e.result_type, e.out_name) == ("shade", "shade", "uv", FLOAT, None)
    assert prog.input is input_("uv", VEC2)
    assert prog.functions == ("helper", "shade", "unused")
    assert (prog.version, prog.dialect, prog.output_decl) == ("330", "glsl330", None)


def test_book_of_shaders_main() -> None:
    src = """#ifdef GL_ES
precision mediump float;
#endif
uniform vec2 u_resolution;
uniform float u_time;
uniform sampler2D u_tex;
void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    gl_FragColor = vec4(st.x, st.y, abs(sin(u_time)), 1.0) * texture2D(u_tex, st);
}
"""
    prog = lower(src)
    assert (prog.entry.kind, prog.entry.out_name, prog.output_decl) == ("main", "gl_FragColor", None)
    assert (prog.version, prog.dialect) == (None, "glsl330")
    assert prog.input is input_("gl_FragCoord", VEC4)
    assert prog.uniforms == (Uniform("u_resolution", VEC2), Uniform("u_time", FLOAT),
                             Uniform("u_tex", SAMPLER2D))
    assert len(ops(prog.result, "call", "texture")) == 1  # texture2D of GLSL 100


def test_shadertoy_implicit_uniforms_and_out_param() -> None:
    prog = lower("void mainImage(out vec4 col, in vec2 fc) {\n"
                 "  col = texture(iChannel0, fc / iResolution.xy) + iTime + float(iFrame); }")
    assert (prog.entry.kind, prog.entry.param, prog.entry.out_name) == ("mainImage", "fc", "col")
    assert [(u.name, u.type, u.declared) for u in prog.uniforms] == [
        ("iResolution", VEC3, False), ("iTime", FLOAT, False), ("iFrame", INT, False),
        ("iChannel0", SAMPLER2D, False)]


def test_declared_shadertoy_uniform_counts_as_declared() -> None:
    prog = lower("uniform float iTime;\nvec3 shade(vec2 p) { return vec3(p, iTime); }")
    assert prog.uniforms == (Uniform("iTime", FLOAT, True),)


def test_es300_main_with_declared_output() -> None:
    prog = lower("#version 300 es\nprecision highp float;\nlayout(location = 0) out vec4 fragOut;\n"
                 "void main() { fragOut = vec4(gl_FragCoord.xy, 0.0, 1.0); }")
    assert (prog.version, prog.dialect, prog.output_decl) == ("300 es", "es300", "fragOut")
    assert prog.entry.out_name == "fragOut"


def test_implicit_int_to_float_becomes_construct() -> None:
    prog = lower("float shade(vec2 p) { int i = int(p.x); return p.y * i + 1; }")
    i = construct(INT, [ops(prog.result, "swizzle", (0,))[0]])
    assert construct(FLOAT, [i]) in topological(prog.result)
    # the literal 1 folded to a float constant
    assert any(n.op == "const" and n.type == FLOAT and n.attr == (1.0,) for n in topological(prog.result))


def test_loop_is_unrolled_with_folded_counter() -> None:
    prog = lower("float shade(vec2 p) { float s = 0.0;\n"
                 "  for (int i = 0; i < 5; i++) s += sin(p.x * float(i + 1));\n  return s; }")
    sins = ops(prog.result, "call", "sin")
    assert len(sins) == 5
    factors = sorted(n.args[0].args[1].attr[0] for n in sins)
    assert factors == [1.0, 2.0, 3.0, 4.0, 5.0]  # float(i + 1) folded in every iteration
    assert not ops(prog.result, "select") and not ops(prog.result, "index")


def test_if_else_merges_each_variable_with_one_select() -> None:
    prog = lower("vec3 shade(vec2 p) { float a = 0.0; float b = 1.0;\n"
                 "  if (p.x > 0.5) { a = p.y; b = 2.0; } else { a = -p.y; }\n  return vec3(a, b, 0.0); }")
    sels = ops(prog.result, "select")
    assert len(sels) == 2
    cond = sels[0].args[0]
    assert cond.op == "gt" and all(s.args[0] is cond for s in sels)


def test_dynamic_break_masks_later_iterations() -> None:
    prog = lower("float shade(vec2 p) { float s = 0.0;\n"
                 "  for (int i = 0; i < 3; i++) { if (s > p.x) break; s += 1.0; }\n  return s; }")
    # three iterations, each write guarded by the accumulated "not broken" mask; the first
    # add (0.0 + 1.0) folds
    assert len(ops(prog.result, "add")) == 2
    assert len(ops(prog.result, "select")) == 3


def test_constant_program_folds_to_a_constant() -> None:
    src = """
const float W[4] = float[4](1.0, 2.0, 3.0, 4.0);
struct P { float a; int n; };
float sum(P q) { float s = 0.0; for (int i = 0; i < q.n; i++) s += W[i] * q.a; return s; }
float shade(vec2 p) { P q = P(0.5, 3); q.n++; int k = 0; while (k < 10) { k += 3; }
  return sum(q) + float(k) + (k > 11 ? 100.0 : 0.0); }
"""
    prog = lower(src)
    assert prog.result.op == "const" and prog.result.attr == (5.0 + 12.0 + 100.0,)


def test_names_first_assignment_wins_and_spans_point_at_source() -> None:
    src = ("float shade(vec2 p) {\n    float ss = fract(p.x);\n    float tt = ss;\n"
           "    return ss * step(0.5, tt);\n}\n")
    prog = lower(src)
    fract = ops(prog.result, "call", "fract")[0]
    assert prog.names[fract] == "ss"
    span = prog.spans[fract]
    assert (span.line, span.col, span.end_col) == (2, 16, 26)
    step = ops(prog.result, "call", "step")[0]
    assert (prog.spans[step].line, prog.spans[step].col) == (4, 17)
    assert prog.spans[prog.result].line == 4


def test_spans_through_macros_point_at_the_macro() -> None:
    prog = lower("#define PAT(x) step(0.5, fract(x))\nfloat shade(vec2 p) {\n  return PAT(p.x * 4.0);\n}\n")
    step = ops(prog.result, "call", "step")[0]
    s = prog.spans[step]
    assert (s.line, s.col, s.end_col) == (3, 10, 13)


def test_matrix_and_vector_constructor_forms() -> None:
    prog = lower("vec4 shade(vec2 p) { mat3 m = mat3(mat2(p, p.yx)); mat2x3 n = mat2x3(1.0);\n"
                 "  vec4 v = vec4(p.x); ivec2 i = ivec2(p); bvec3 b = bvec3(true, p.x > 0.0, false);\n"
                 "  return v + vec4(m[0], 1.0) + vec4(n[1], float(i.x)) + vec4(b, 1.0); }")
    types = {n.type for n in ops(prog.result, "construct")}
    assert {Type("int", 2), Type("bool", 3), VEC4} <= types


def test_matrix_resize_follows_glsl() -> None:
    grow = lower("vec3 shade(vec2 p) { mat3 m = mat3(mat2(1.0, 2.0, 3.0, 4.0)); return m[0] + m[2] * 10.0; }")
    assert grow.result.attr == (1.0, 2.0, 10.0)
    shrink = lower("vec2 f(mat2 m) { return m[1]; }\n"
                   "vec3 shade(vec2 p) { return vec3(f(mat2(mat3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0))), 0.0); }")
    assert shrink.result.attr == (4.0, 5.0, 0.0)
    diag = lower("vec4 shade(vec2 p) { mat2x4 m = mat2x4(2.0); return m[1]; }")
    assert diag.result.attr == (0.0, 2.0, 0.0, 0.0)


def test_entry_search_order_prefers_shade() -> None:
    prog = lower("void main() { gl_FragColor = vec4(1.0); }\nvec3 shade(vec2 p) { return vec3(p, 1.0); }")
    assert prog.entry.kind == "shade"
    prog = lower("void main() { gl_FragColor = vec4(1.0); }\nvec3 shade(vec2 p) { return vec3(p, 1.0); }",
                 entry="main")
    assert prog.entry.kind == "main"


def test_mutual_calls_without_recursion_inline() -> None:
    prog = lower("float g(float x);\nfloat f(float x) { return x < 0.0 ? 0.0 : g(x); }\n"
                 "float g(float x) { return x * 2.0; }\nfloat shade(vec2 p) { return f(p.x); }")
    assert prog.functions == ("f", "g", "shade")
    assert len(ops(prog.result, "select")) == 1


def test_implicit_uniform_first_used_in_an_else_branch() -> None:
    prog = lower("void mainImage(out vec4 c, in vec2 f) {\n"
                 "  if (f.x > 1.0) { c = vec4(1.0); } else { c = vec4(iTime); }\n"
                 "  c += iTime; }")
    assert [u.name for u in prog.uniforms] == ["iTime"]
    assert len(ops(prog.result, "select")) == 1
