"""Value ranges: an interval [lo, hi] that bounds every component of each float node.

The Gaussian average of a function lies within the function's own bounds, so a band-limited
site can be clamped to the range of the node it replaces. That matters where a site's argument
is itself bounded but the Gaussian model of it is not: `min(x, 1)` of a triangle wave `x` in
[0, 10] must stay in [0, 1] however wide the footprint, while the closed form for a Gaussian `x`
tends to −∞. Unknown ranges are (−inf, inf).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

Interval = tuple[float, float]
FULL: Interval = (-math.inf, math.inf)


def _mul(a: Interval, b: Interval) -> Interval:
    products = [x * y for x in a for y in b
                if not (math.isinf(x) and y == 0 or math.isinf(y) and x == 0)]
    if not products or any(math.isnan(p) for p in products):
        return FULL
    return (min(products), max(products))


def _square(a: Interval) -> Interval:
    """x·x of the same x is never negative: [-0.5, 0.5]² is [0, 0.25], not [-0.25, 0.25]."""
    lo, hi = _mul(a, a)
    return (0.0 if a[0] <= 0.0 <= a[1] else min(a[0] * a[0], a[1] * a[1]), hi)


def _hull(*xs: Interval) -> Interval:
    return (min(x[0] for x in xs), max(x[1] for x in xs))


def _const(n: Node) -> Interval:
    vals = [float(v) for v in n.attr]
    return (min(vals), max(vals)) if vals and not any(math.isnan(v) for v in vals) else FULL


def _call(name: str, r: list[Interval], n: Node) -> Interval:
    fixed = _FIXED.get(name)
    if fixed is not None:
        return fixed
    fn = _MONOTONE.get(name)
    if fn is not None:
        try:
            return (fn(r[0][0]), fn(r[0][1]))
        except (OverflowError, ValueError):
            return FULL
    if name == "abs":
        lo, hi = r[0]
        return (0.0 if lo <= 0.0 <= hi else min(abs(lo), abs(hi)), max(abs(lo), abs(hi)))
    if name == "min":
        return (min(r[0][0], r[1][0]), min(r[0][1], r[1][1]))
    if name == "max":
        return (max(r[0][0], r[1][0]), max(r[0][1], r[1][1]))
    if name == "clamp":
        lo = max(r[0][0], r[1][0])
        hi = min(r[0][1], r[2][1])
        return (min(lo, r[2][1]), max(hi, r[1][0]))
    if name == "mix" and n.args[2].type.scalar == "float" and 0.0 <= r[2][0] and r[2][1] <= 1.0:
        return _hull(r[0], r[1])
    if name == "mod" and r[1][0] > 0.0:
        return (0.0, r[1][1])
    if name == "pow" and r[0][0] >= 0.0 and r[1][0] == r[1][1] and r[1][0] > 0.0:
        try:  # increasing in a non-negative base for a constant positive exponent
            return (r[0][0] ** r[1][0], r[0][1] ** r[1][0])
        except OverflowError:
            return (r[0][0] ** r[1][0] if r[0][0] <= 1.0 else 0.0, math.inf)
    return FULL


_FIXED: dict[str, Interval] = {
    "fract": (0.0, 1.0), "step": (0.0, 1.0), "smoothstep": (0.0, 1.0), "sin": (-1.0, 1.0),
    "cos": (-1.0, 1.0), "sign": (-1.0, 1.0), "tanh": (-1.0, 1.0), "atan": (-math.pi, math.pi),
    "acos": (0.0, math.pi), "asin": (-math.pi / 2, math.pi / 2), "length": (0.0, math.inf),
    "distance": (0.0, math.inf), "sqrt": (0.0, math.inf), "exp": (0.0, math.inf),
    "exp2": (0.0, math.inf),
}
_MONOTONE: dict[str, Callable[[float], float]] = {"floor": math.floor, "ceil": math.ceil,
                                                   "trunc": math.trunc, "round": round}


def _range(n: Node, r: list[Interval]) -> Interval:
    op = n.op
    if op == Op.CONST:
        return _const(n)
    if op in (Op.SWIZZLE, Op.INDEX):
        return r[0]
    if op == Op.CONSTRUCT:
        # int/bool parts convert to floats of unknown range; one full part makes the hull full
        return _hull(*r) if all(a.type.scalar == "float" for a in n.args) else FULL
    if op == Op.NEG:
        return (-r[0][1], -r[0][0])
    if op == Op.ADD:
        return (r[0][0] + r[1][0], r[0][1] + r[1][1])
    if op == Op.SUB:
        return (r[0][0] - r[1][1], r[0][1] - r[1][0])
    if (op == Op.MUL and n.args[0] == n.args[1] and n.type.scalar == "float"
            and not n.type.is_matrix):
        return _square(r[0])
    if op == Op.MUL and not any(a.type.is_matrix for a in n.args):
        return _mul(r[0], r[1])
    if op == Op.DIV and (r[1][0] > 0.0 or r[1][1] < 0.0):
        return _mul(r[0], (1.0 / r[1][1], 1.0 / r[1][0]))
    if op == Op.SELECT:
        return _hull(r[1], r[2])
    if op == Op.CALL:
        return _call(n.attr, r, n)
    return FULL


def value_ranges(root: Node) -> dict[Node, Interval]:
    """The interval of every float node under `root` (others get FULL)."""
    table: dict[Node, Interval] = {}
    for n in topological(root):
        if n.type.scalar != "float" or n.op in (Op.INPUT, Op.UNIFORM):
            table[n] = FULL
            continue
        lo, hi = _range(n, [table[a] for a in n.args])
        table[n] = (lo, hi) if not (math.isnan(lo) or math.isnan(hi)) else FULL
    return table
