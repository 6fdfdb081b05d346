"""Value ranges (analysis/ranges.py): the intervals sites are clamped to."""

from __future__ import annotations

import math

import bandlimit.ir as ir
from bandlimit.analysis.ranges import value_ranges

X = ir.input_("p", ir.FLOAT)


def _range(n: ir.Node) -> tuple[float, float]:
    return value_ranges(n)[n]


def test_square_of_a_centred_fract_is_never_negative() -> None:
    ss = ir.sub(ir.call("fract", [X]), ir.fconst(0.5))
    assert _range(ir.mul(ss, ss)) == (0.0, 0.25)
    # a product of two different factors of the same range can be negative
    tt = ir.sub(ir.call("fract", [ir.mul(X, ir.fconst(2.0))]), ir.fconst(0.5))
    assert _range(ir.mul(ss, tt)) == (-0.25, 0.25)


def test_square_of_a_positive_interval_keeps_its_lower_bound() -> None:
    a = ir.add(ir.call("fract", [X]), ir.fconst(2.0))
    assert _range(ir.mul(a, a)) == (4.0, 9.0)


def test_unbounded_inputs_stay_unbounded() -> None:
    assert _range(ir.mul(X, X)) == (0.0, math.inf)
    assert _range(ir.add(X, ir.fconst(1.0))) == (-math.inf, math.inf)
