"""The IR's contract: interning, typing, folding, verification and the stable dump."""

from __future__ import annotations

import pytest

import bandlimit.ir as ir
from bandlimit.ir.types import Type


def test_equal_expressions_are_one_node() -> None:
    p = ir.input_("p", ir.VEC2)
    a = ir.call("floor", [ir.add(ir.swizzle(p, (0,)), ir.fconst(0.5))])
    b = ir.call("floor", [ir.add(ir.swizzle(p, (0,)), ir.fconst(0.5))])
    assert a is b
    assert ir.fconst(0.0) is not ir.fconst(-0.0)
    assert ir.iconst(1) is not ir.fconst(1.0)


def test_folding_uses_float32_and_int32() -> None:
    assert ir.div(ir.fconst(1.0), ir.fconst(3.0)).attr == (float(__import__("numpy").float32(1 / 3)),)
    assert ir.add(ir.iconst(2**31 - 1), ir.iconst(1)).attr == (-(2**31),)
    assert ir.div(ir.iconst(-7), ir.iconst(2)).attr == (-3,)
    m = ir.const([1, 2, 3, 4], Type("float", 2, 2))  # columns (1,2), (3,4)
    assert ir.mul(m, ir.const([1, 0], ir.VEC2)).attr == (1.0, 2.0)


def test_canonical_swizzles_and_selects() -> None:
    p = ir.input_("p", ir.VEC2)
    assert ir.swizzle(ir.swizzle(p, (1, 0)), (1,)) is ir.swizzle(p, (0,))
    assert ir.swizzle(p, (0, 1)) is p
    x = ir.swizzle(p, (0,))
    assert ir.select(ir.bconst(True), x, ir.fconst(0.0)) is x
    assert ir.select(ir.binary("lt", x, ir.fconst(0.0)), x, x) is x


def test_type_errors_say_what_is_expected() -> None:
    with pytest.raises(ir.IRTypeError, match="mixes"):
        ir.add(ir.fconst(1.0), ir.iconst(1))
    with pytest.raises(ir.IRTypeError, match="no overload"):
        ir.call("dot", [ir.const(0, ir.VEC2), ir.const(0, ir.VEC3)])


def test_verify_and_dump_are_stable() -> None:
    p = ir.input_("p", ir.VEC2)
    x = ir.swizzle(p, (0,))
    out = ir.construct(ir.VEC3, [ir.call("fract", [x])])
    ir.verify(out)
    text = ir.dump_node(out)
    assert text == ir.dump_node(out)
    assert text.splitlines()[-2] == "%3 = construct %2 : vec3"
    bad = ir.Node("add", ir.FLOAT, (x, ir.iconst(1)))
    with pytest.raises(ir.IRVerifyError):
        ir.verify(bad)
