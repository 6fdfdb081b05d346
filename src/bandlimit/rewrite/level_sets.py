"""Thresholds of monotone maps and of sinusoids, as thresholds of their arguments and as pulse
trains (a spelling of `normalize.py`; docs/builtins.md, "Level sets", derives them).

A step of a monotone function is a step of its argument at the edge's preimage, and a step of
a sinusoid is a pulse train of its phase. Both are exact rewrites (equal everywhere but on the
edges, a set of measure zero), so the composite patterns see what a threshold really selects:

| threshold (constant v)                  | as                                               |
|-----------------------------------------|--------------------------------------------------|
| `k·x + m ≥ v`                           | `x ≥ (v − m)/k` (`≤` for k < 0)                  |
| `smoothstep(a, b, y) ≥ v`, a < b         | `y ≥ a + (b − a)·S⁻¹(v)`; 1 for v ≤ 0, 0 for v > 1 |
| `clamp(y, lo, hi) ≥ v`                  | `y ≥ v`; 1 for v ≤ lo, 0 for v > hi              |
| `sin(u) ≥ v`, `cos(u) = sin(u + π/2)`   | `fract(u/2π − α) ≤ ½ − 2α`, α = asin(v)/2π       |
| `abs(sin(u)) ≥ v`, `abs(cos(u))`        | `fract(u/π − β) ≤ 1 − 2β`, β = asin(v)/π         |

(and `≤` as the complement). `S⁻¹(v) = ½ − sin(asin(1 − 2v)/3)` inverts `S(t) = 3t² − 2t³`
on [0, 1]. The Book of Shaders' stripes, `step(.5, 1.0 − smoothstep(.3, 1., abs(sin(x·π))))`,
become one pulse train of `x` (`1 − [fract(x − β) ≤ 1 − 2β]`, β = asin(0.65)/π), whose
band-limited form is exact for an affine `x`; left as they were, the step of a plateaued value
was frozen with everything under it (no site at all).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite.spelling import (
    affine,
    is_call,
    is_uniform,
    scalar_const,
    shifted,
    smoothstep_edges,
)

# the threshold left on the innermost argument, canonicalised by the caller: (y, v, above)
Inner = Callable[[Node, Node, bool], Node]
MAX_DEPTH = 8  # nested monotone maps peeled at most


def smoothstep_inverse(v: float) -> float:
    """The t in [0, 1] with 3t² − 2t³ = v, for v in [0, 1] (the trigonometric root of the
    cubic: the only one in [0, 1])."""
    return 0.5 - math.sin(math.asin(1.0 - 2.0 * v) / 3.0)


def _constant(value: bool) -> Node:
    return ir.fconst(1.0 if value else 0.0)


def _complement(s: Node) -> Node:
    return ir.sub(ir.fconst(1.0), s)


def _saturates(v: float, above: bool, lo: float, hi: float) -> Node | None:
    """The constant indicator of `f ≥ v` (`above`) or `f ≤ v` for an `f` in [lo, hi] whose
    ends are reached on sets of positive measure (plateaus), where v leaves no choice."""
    if above:
        return _constant(True) if v <= lo else _constant(False) if v > hi else None
    return _constant(True) if v >= hi else _constant(False) if v < lo else None


def _sine(base: Node) -> tuple[Node, float, bool] | None:
    """`(u, φ, folded)` of `sin(u + φ)` (`cos(u)`: φ = π/2), folded for their `abs`."""
    folded = is_call(base, "abs")
    inner = base.args[0] if folded else base
    if not (is_call(inner, "sin") or is_call(inner, "cos")) or is_uniform(inner.args[0]):
        return None
    return inner.args[0], (0.5 * math.pi if inner.attr == "cos" else 0.0), folded


def _sine_pulse(u: Node, phase: float, folded: bool, v: float, above: bool) -> Node:
    """The indicator of `sin(u + φ) ≥ v` (`|sin(u + φ)| ≥ v` if folded; ≤ for not `above`)
    as a lower pulse train of the phase: 1 where `fract(s − α) ≤ width`."""
    lowest = 0.0 if folded else -1.0
    if v <= lowest or v >= 1.0:  # always, or on a set of measure zero (the crests)
        return _constant((v <= lowest) == above)
    period = math.pi if folded else 2.0 * math.pi
    alpha = math.asin(v) / period  # where the rising edge is, in periods
    width = (1.0 if folded else 0.5) - 2.0 * alpha
    s = shifted(ir.div(u, ir.fconst(period)), phase / period - alpha)
    train = ir.call("step", [ir.call("fract", [s]), ir.fconst(width)])
    return train if above else _complement(train)


def level_set(x: Node, e: Node, above: bool, inner: Inner) -> Node | None:
    """The indicator of `x ≥ e` (`above`) or `x ≤ e` for a float `x` that is monotone maps
    (affine, `smoothstep`, `clamp` with constant edges) of a sinusoid or of any value `y`, and a
    constant `e`; None when no monotone map is peeled (nothing to rewrite)."""
    v = scalar_const(e)
    if v is None or x.type != ir.FLOAT:
        return None
    for depth in range(MAX_DEPTH + 1):
        base, k, m = affine(x)
        v, above = (v - m) / k, above == (k > 0.0)
        sine = _sine(base) if base.type == ir.FLOAT else None
        if sine is not None:
            return _sine_pulse(*sine, v, above)
        edges = _monotone(base)
        if edges is None:
            if depth == 0:
                return None
            return inner(base, ir.fconst(v), above)
        y, lo, hi, preimage = edges
        fixed = _saturates(v, above, lo, hi)
        if fixed is not None:
            return fixed
        x, v = y, preimage(v)
    return None


def _monotone(n: Node) -> tuple[Node, float, float, Callable[[float], float]] | None:
    """`(y, lo, hi, preimage)` of an increasing, plateaued `n = f(y)` with range [lo, hi]:
    `smoothstep(a, b, y)` (a < b constants) or `clamp(y, lo, hi)`."""
    if n.type != ir.FLOAT or n.op != Op.CALL or len(n.args) != 3:
        return None
    if n.attr == "smoothstep":
        edges = smoothstep_edges(n)
        if edges is None:
            return None
        a, b, y = edges
        return y, 0.0, 1.0, lambda v: a + (b - a) * smoothstep_inverse(v)
    if n.attr == "clamp":
        lo, hi = scalar_const(n.args[1]), scalar_const(n.args[2])
        if lo is None or hi is None or not lo < hi:
            return None
        return n.args[0], lo, hi, lambda v: v
    return None
