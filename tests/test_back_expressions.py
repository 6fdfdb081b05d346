"""The back end's expression layer: literals, precedence, names and statement selection."""

from __future__ import annotations

import struct

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.back.glsl import Namer, emit_body, emit_function, float_text, literal
from bandlimit.back.glsl.keywords import is_reserved
from bandlimit.ir.types import Type

P = ir.input_("p", ir.VEC2)
X = ir.component(P, 0)
Y = ir.component(P, 1)
A = ir.uniform("a", ir.FLOAT)
B = ir.uniform("b", ir.FLOAT)
C = ir.uniform("c", ir.FLOAT)


def text_of(node: ir.Node, names: dict[ir.Node, str] | None = None) -> str:
    """The expression text of `node` with every sub-expression inlined where the rules allow."""
    body = emit_body([node], {P: "p"}, names)
    return body.values[0].text


# ---- literals ---------------------------------------------------------------------------------


def _f32(bits: int) -> float:
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def test_float_literals_round_trip_every_float32_class() -> None:
    rng = np.random.default_rng(7)
    bits = list(rng.integers(0, 2**32, size=20000, dtype=np.uint64))
    bits += [0x00000001, 0x007FFFFF, 0x00800000, 0x7F7FFFFF, 0x3F800000, 0x3DCCCCCD, 0x4B800001]
    checked = 0
    for b in bits:
        x = _f32(int(b))
        if not np.isfinite(x):
            continue
        text = literal((x,), ir.FLOAT).text
        back = np.float32(float(text))
        assert struct.pack("<f", back) == struct.pack("<f", np.float32(x)), (hex(int(b)), text)
        assert "." in text or "e" in text, text  # always reads as a float, never as an int
        checked += 1
    assert checked > 19000


def test_float_literals_look_like_the_brief() -> None:
    assert [literal((v,), ir.FLOAT).text for v in (1.0, 0.1, 1e-8, 3.4028235e38, 0.0, 16.0)] == [
        "1.0", "0.1", "1e-08", "3.4028235e+38", "0.0", "16.0"]
    assert literal((-1.0,), ir.FLOAT).text == "-1.0"
    assert literal((-0.0,), ir.FLOAT).text == "-0.0"
    assert float_text(float(np.float32(0.7))) == "0.7"


def test_integer_bool_and_composite_literals() -> None:
    assert literal((7,), ir.INT).text == "7"
    assert literal((-7,), ir.INT).text == "-7"
    assert literal((-(2**31),), ir.INT).text == "(-2147483647 - 1)"
    assert literal((4294967295,), ir.UINT).text == "4294967295u"
    assert literal((True,), ir.BOOL).text == "true"
    assert literal((0.5, 0.5, 0.5), ir.VEC3).text == "vec3(0.5)"
    assert literal((0.0, -0.0), ir.VEC2).text == "vec2(0.0, -0.0)"  # -0.0 is not 0.0
    # Column-major: mat2(c0.x, c0.y, c1.x, c1.y).
    assert literal((1.0, 2.0, 3.0, 4.0), Type("float", 2, 2)).text == "mat2(1.0, 2.0, 3.0, 4.0)"
    arr = Type("float", 2, 1, 2)
    assert literal((1.0, 2.0, 3.0, 3.0), arr).text == "vec2[2](vec2(1.0, 2.0), vec2(3.0))"


def test_non_finite_floats_use_bit_patterns() -> None:
    assert literal((float("inf"),), ir.FLOAT).text == "uintBitsToFloat(0x7f800000u)"
    assert literal((float("-inf"),), ir.FLOAT).text == "uintBitsToFloat(0xff800000u)"
    assert literal((float("nan"),), ir.FLOAT).text.startswith("uintBitsToFloat(0x7fc")


# ---- precedence -------------------------------------------------------------------------------


def test_parentheses_follow_precedence_and_associativity() -> None:
    assert text_of(ir.mul(ir.add(A, B), C)) == "(a + b) * c"
    assert text_of(ir.add(ir.mul(A, B), C)) == "a * b + c"
    assert text_of(ir.sub(A, ir.sub(B, C))) == "a - (b - c)"
    assert text_of(ir.sub(ir.sub(A, B), C)) == "a - b - c"
    assert text_of(ir.div(A, ir.mul(B, C))) == "a / (b * c)"
    assert text_of(ir.add(A, ir.add(B, C))) == "a + (b + c)"  # float + is not associative


def test_negative_operands_are_parenthesized() -> None:
    assert text_of(ir.sub(A, ir.fconst(-1.0))) == "a - (-1.0)"
    assert text_of(ir.mul(ir.fconst(-2.0), A)) == "-2.0 * a"
    assert text_of(ir.neg(ir.neg(A))) == "-(-a)"
    assert text_of(ir.neg(ir.add(A, B))) == "-(a + b)"
    assert text_of(ir.add(A, ir.neg(B))) == "a + (-b)"


def test_postfix_ternary_and_mixed_operator_parentheses() -> None:
    s = ir.add(P, ir.const(1.0, ir.VEC2))
    assert text_of(ir.swizzle(s, (1, 0))) == "(p + vec2(1.0)).yx"
    cond = ir.binary("lt", A, B)
    inner = ir.select(ir.binary("gt", A, C), A, C)
    assert text_of(ir.select(cond, inner, B)) == "a < b ? (a > c ? a : c) : b"
    assert text_of(ir.add(ir.select(cond, A, B), C)) == "(a < b ? a : b) + c"
    eq = ir.binary("eq", cond, ir.binary("lt", B, C))
    assert text_of(eq) == "(a < b) == (b < c)"
    i = ir.uniform("i", ir.UINT)
    mixed = ir.binary("bitor", ir.binary("bitand", i, ir.const(255, ir.UINT)),
                      ir.binary("shl", i, ir.const(8, ir.UINT)))
    assert text_of(mixed) == "(i & 255u) | (i << 8u)"
    c2, c3 = ir.binary("lt", B, C), ir.binary("ge", A, C)
    logic = ir.binary("or", ir.binary("and", cond, c2), ir.unary("not", c3))
    assert text_of(logic) == "(a < b && b < c) || !(a >= c)"


def test_scalar_swizzle_becomes_a_constructor() -> None:
    node = ir.Node("swizzle", ir.VEC3, (A,), (0, 0, 0))
    assert text_of(node) == "vec3(a)"


# ---- names ------------------------------------------------------------------------------------


def test_namer_keeps_deduplicates_and_avoids_reserved_names() -> None:
    namer = Namer(["u_scale"])
    assert [namer.fresh("ss"), namer.fresh("ss"), namer.fresh("ss")] == ["ss", "ss_1", "ss_2"]
    assert namer.fresh("u_scale") == "u_scale_1"
    assert namer.fresh("floor") == "floor_1"  # a local `floor` would hide the built-in
    assert namer.fresh("input") == "input_1"  # reserved word
    assert namer.fresh("bl_x") == "v_bl_x"
    assert namer.fresh("gl_Foo") == "v_gl_Foo"
    assert namer.fresh("_t0") == "t0"
    assert namer.fresh("c.pos") == "c_pos"
    assert namer.fresh("a__b") == "a_b"
    assert namer.fresh("2d") == "v_2d"
    assert [namer.fresh(None), namer.fresh(), namer.fresh("")] == ["_t0", "_t1", "_t2"]
    for name in ("ss_1", "floor_1", "v_bl_x", "_t1"):
        assert namer.is_taken(name)
    assert is_reserved("texture") and is_reserved("mix") and is_reserved("gl_FragColor")
    assert not is_reserved("ss")


def test_namer_scopes_see_outer_names() -> None:
    outer = Namer(["iTime"])
    outer.fresh("d")
    inner = outer.scope()
    assert inner.fresh("d") == "d_1"
    assert inner.fresh("iTime") == "iTime_1"
    assert not outer.is_taken("d_1")


# ---- statements -------------------------------------------------------------------------------


def test_shared_and_named_nodes_become_locals_leaves_never() -> None:
    f = ir.call("fract", [ir.mul(X, ir.fconst(10.0))])
    d = ir.sub(f, ir.fconst(0.5))
    sq = ir.mul(d, d)  # d used twice → one local
    g = ir.add(sq, X)  # p.x used twice: a leaf swizzle stays inline
    body = emit_body([g], {P: "p"}, {f: "ss"})
    assert body.statements == ("float ss = fract(p.x * 10.0);", "float _t0 = ss - 0.5;")
    assert body.values[0].text == "_t0 * _t0 + p.x"


def test_long_expressions_are_split_and_notes_become_comments() -> None:
    node = X
    for k in range(12):
        node = ir.call("sin", [ir.add(node, ir.fconst(float(k) + 0.25))])
    fl = ir.call("floor", [node])
    text = emit_function("float f(vec2 p)", {P: "p"}, fl, None, {fl: "band-limited: floor (line 3)"})
    lines = text.splitlines()
    assert lines[0] == "float f(vec2 p) {" and lines[-1] == "}"
    assert max(len(line) for line in lines) <= 100  # 12 nested calls would be ~150 characters
    assert sum("sin(" in line for line in lines) >= 2
    k = lines.index("    // band-limited: floor (line 3)")
    assert lines[k + 1].startswith("    float ") and "floor(" in lines[k + 1]
    assert lines[-2].startswith("    return ")


def test_const_arrays_become_const_locals() -> None:
    table = ir.const([0.25, 0.5, 0.75], Type("float", 1, 1, 3))
    i = ir.construct(ir.INT, [ir.call("floor", [X])])
    body = emit_body([ir.index(table, i)], {P: "p"}, {table: "LEVELS"})
    assert body.statements == ("const float LEVELS[3] = float[3](0.25, 0.5, 0.75);",)
    assert body.values[0].text == "LEVELS[int(floor(p.x))]"


def test_unbound_input_is_an_error() -> None:
    q = ir.input_("q", ir.VEC2)
    with pytest.raises(ValueError, match="no parameter"):
        emit_body([ir.component(q, 0)], {P: "p"})
