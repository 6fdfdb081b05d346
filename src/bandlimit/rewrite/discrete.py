"""Discontinuous built-ins of piecewise-constant or clamped arguments (issue 14, item 1).

A discontinuous built-in (`fract floor ceil round trunc mod step sign`) smoothed by its
envelope's slope assumes its argument sweeps across its jumps. An integer-valued argument never
does, and a clamped one rests on its plateaus with positive probability. So, with the value
structure of `analysis/value_structure.py`, each such call site gets an exact form from the
argument's own distribution where one is known, and is left alone (with everything under it)
where none is — do no harm:

| site                                    | form                                            |
|-----------------------------------------|-------------------------------------------------|
| `floor ceil round trunc` of an integer n | n̂ (the identity: `floor(step(…))` = `step(…)`)  |
| `fract(n)`, `mod(n, 1/k)`               | 0                                               |
| `step(e, floor X)`                      | `step(ceil(e), X)`: P(X ≥ ⌈e⌉), exact           |
| `step(e, ceil X)`, `step(e, round X)`   | `step(ceil(e) − 1, X)`, `step(ceil(e) − ½, X)`   |
| `step(floor X, e)`                      | `1 − step(floor(e) + 1, X)`                     |
| `fract/floor/mod(clamp(X, lo, hi), c)`  | `clamp̂(X, lo, hi)` and one `step̂(t, X)` per jump |
| `step(e, clamp(X, lo, hi))`             | `step̂(e, X)` for lo < e ≤ hi, else constant      |

(c = 1 for fract and floor; the jumps t are the multiples of c in (lo, hi]; fract(y) = y −
floor(y) and mod(y, c) = y − c·floor(y/c) on the clamped y.) The forms ride on the site like a
composite pattern (`patterns.PatternMatch`, inner site: the site itself) and are recorded under
the exact rule they reduce to.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.ranges import Interval
from bandlimit.analysis.value_structure import DISCONTINUOUS, ROUNDINGS, Structure, ValueStructure
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext
from bandlimit.rewrite.patterns import Pattern, PatternMatch, match_pattern
from bandlimit.rewrite.rule import Matched

MAX_JUMPS = 8  # steps in a clamped form; more and the site is left alone
# rules whose original is piecewise affine: continuous (kinks) and with jumps
_KINKED = frozenset({"abs", "min", "max", "clamp", "saturate"})
_JUMPING = frozenset({"step", "sign", "floor", "ceil", "round", "trunc", "fract", "mod"})


def _build_identity(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    return ctx.rewritten(m.parts[0])


def _build_zero(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    return ir.const(0.0, n.type)


def _step(ctx: RewriteContext, site: Site, edge: Node, x: Node) -> Node:
    """bl_step(edge, x̂, w_x) over an original affine-ish `x` and a rewritten uniform `edge`."""
    x_new = ctx.rewritten(x)
    if edge.type != x.type:
        edge = ir.construct(x.type, [edge])
    return ctx.helper("step", x.type, [edge, x_new], ctx.width(x, site), ir.sub(x_new, edge),
                      site)


def _build_step_rounded(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    """parts: (the edge, X, the rounding of X, 1.0 if the rounding is the step's edge)."""
    edge, x, rounding, flipped = m.parts
    e = ctx.rewritten(edge)
    if flipped.attr[0]:  # step(floor(X), e) = [floor(X) ≤ e] = 1 − [X ≥ ⌊e⌋ + 1]
        value = _step(ctx, site, ir.add(ir.call("floor", [e]), _like(1.0, e)), x)
        return ir.sub(ir.const(1.0, n.type), value)
    shift = {"floor": 0.0, "ceil": 1.0, "round": 0.5}[rounding.attr]
    edge_new = ir.call("ceil", [e])
    edge_new = ir.sub(edge_new, _like(shift, e)) if shift else edge_new
    return _step(ctx, site, edge_new, x)


def _like(value: float, n: Node) -> Node:
    return ir.const(value, n.type)


def _jumps(lo: float, hi: float, period: float) -> list[float] | None:
    """The multiples of `period` in (lo, hi], or None when there are more than MAX_JUMPS."""
    first, last = math.floor(lo / period) + 1, math.floor(hi / period)
    if last - first + 1 > MAX_JUMPS:
        return None
    return [k * period for k in range(first, last + 1)]


def _build_clamped(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    """parts: (X, lo, hi, period, 1.0 for floor's count of jumps / 0.0 for fract and mod)."""
    x, lo, hi, period, counting = m.parts
    c, low = float(period.attr[0]), float(lo.attr[0])
    jumps = _jumps(low, float(hi.attr[0]), c)
    assert jumps is not None
    count: Node = ir.const(float(math.floor(low / c)), n.type)
    for t in jumps:
        count = ir.add(count, _step(ctx, site, ir.const(t, n.type), x))
    if counting.attr[0]:
        return count
    x_new = ctx.rewritten(x)
    clamped = ctx.helper("clamp", n.type, [x_new, _like(low, x), ir.const(float(hi.attr[0]),
                         x.type)], ctx.width(x, site), x_new)
    return ir.sub(clamped, count if c == 1.0 else ir.mul(count, ir.fconst(c)))


def _build_step_clamped(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    edge, x, inside = m.parts
    if inside.attr[0] < 0.5:  # the edge lies outside (lo, hi]: the step is constant
        return ir.const(float(inside.attr[0] < -0.5), n.type)
    return _step(ctx, site, ctx.rewritten(edge), x)


IDENTITY = Pattern("x", "floor", lambda *_: None, _build_identity)
ZERO = Pattern("x", "fract", lambda *_: None, _build_zero)
STEP_ROUNDED = Pattern("step", "step", lambda *_: None, _build_step_rounded)
CLAMPED = Pattern("clamp", "fract", lambda *_: None, _build_clamped)
STEP_CLAMPED = Pattern("step", "step", lambda *_: None, _build_step_clamped)


def _match(pattern: Pattern, smoothed: Node, *parts: Node) -> Callable[[Site], PatternMatch]:
    return lambda site: PatternMatch(pattern, (site,), smoothed, tuple(parts))


Former = Callable[[Site], PatternMatch]


def _integer_form(n: Node, arg: Node) -> Former | None:
    if n.attr in ROUNDINGS:
        return _match(IDENTITY, arg, arg)
    if n.attr == "fract":
        return _match(ZERO, arg)
    period = ir.splat_value(n.args[1]) if n.attr == "mod" else None
    if period is not None and period > 0.0 and (1.0 / period) == round(1.0 / period):
        return _match(ZERO, arg)
    return None


def _clamp_bounds(c: Node, s: ValueStructure) -> tuple[Node, float, float] | None:
    """(X, lo, hi) of `clamp(X, lo, hi)` with constant lo < hi and a smooth X."""
    if c.op != Op.CALL or c.attr != "clamp" or s.of(c.args[0]) != Structure.GENERAL:
        return None
    lo, hi = ir.splat_value(c.args[1]), ir.splat_value(c.args[2])
    if lo is None or hi is None or not lo < hi:
        return None
    return c.args[0], lo, hi


def _clamped_form(n: Node, s: ValueStructure) -> Former | None:
    if n.attr not in ("fract", "floor", "mod"):
        return None
    found = _clamp_bounds(n.args[0], s)
    period = 1.0 if n.attr != "mod" else ir.splat_value(n.args[1])
    if found is None or period is None or period <= 0:
        return None
    x, lo, hi = found
    if _jumps(lo, hi, period) is None:
        return None
    return _match(CLAMPED, x, x, ir.fconst(lo), ir.fconst(hi), ir.fconst(period),
                  ir.fconst(1.0 if n.attr == "floor" else 0.0))


def _step_form(n: Node, s: ValueStructure) -> Former | None:
    edge, x = n.args
    for rounded, e, flipped in ((x, edge, 0.0), (edge, x, 1.0)):
        if (rounded.op == Op.CALL and rounded.attr in ("floor", "ceil", "round")
                and s.of(e) == Structure.UNIFORM and s.of(rounded.args[0]) == Structure.GENERAL
                and (not flipped or rounded.attr == "floor")):
            inner = rounded.args[0]
            return _match(STEP_ROUNDED, inner, e, inner, rounded, ir.fconst(flipped))
    found = _clamp_bounds(x, s)
    at = ir.splat_value(edge)
    if found is None or at is None:
        return None
    inner, lo, hi = found
    inside = 1.0 if lo < at <= hi else (0.0 if at > hi else -1.0)  # -1: always 1, 0: always 0
    return _match(STEP_CLAMPED, inner, edge, inner, ir.fconst(inside))


def _form(n: Node, s: ValueStructure) -> Former | None:
    arg = n.args[1] if n.attr == "step" else n.args[0]
    if n.attr == "step":
        return _step_form(n, s)
    if s.integer(arg):
        return _integer_form(n, arg)
    return _clamped_form(n, s) if s.of(arg) == Structure.PLATEAU else None


def _plateau_values(n: Node) -> list[float] | None:
    """The constant values a clamp, min, max or smoothstep rests on; None when not known."""
    if n.op == Op.CALL and n.attr == "smoothstep":
        return [0.0, 1.0]
    if n.op != Op.CALL or n.attr not in ("clamp", "min", "max"):
        return None
    bounds = n.args[1:] if n.attr == "clamp" else n.args
    values = [ir.splat_value(b) for b in bounds if b.op == Op.CONST]
    if len(values) != len(bounds) - (n.attr != "clamp") or None in values:
        return None
    return [v for v in values if v is not None]


def _on_jump(n: Node, v: float) -> bool:
    """Whether `v` is (or may be) where discontinuous call `n` jumps."""
    if n.attr == "step":
        e = ir.splat_value(n.args[0])
        return e is None or e == v
    period = ir.splat_value(n.args[1]) if n.attr == "mod" else 1.0
    if period is None or period == 0.0:
        return True
    if n.attr == "sign":
        return v == 0.0
    t = v / period - (0.5 if n.attr in ("round", "roundEven") else 0.0)
    return t == math.floor(t)


def _discrete(n: Node, s: ValueStructure) -> bool:
    """Whether a discontinuous call's argument is discrete, or rests on a plateau at a value
    not known to be clear of the call's jumps: there its envelope's slope is wrong."""
    if n.op != Op.CALL or n.attr not in DISCONTINUOUS or n.type.scalar != "float":
        return False
    args = [n.args[1], n.args[0]] if n.attr == "step" else [n.args[0]]
    kinds = [s.of(a) for a in args]
    if all(k <= Structure.PIECEWISE for k in kinds):
        return any(k != Structure.UNIFORM for k in kinds)
    if Structure.PLATEAU not in kinds:
        return False
    values = _plateau_values(args[0])
    return values is None or any(_on_jump(n, v) for v in values)


def site_form(n: Node, s: ValueStructure) -> Former | None:
    """The exact form of a discontinuous call on a discrete or plateaued argument, if any (a
    clamped argument's form is used even where its plateaus are clear of the jumps: it is
    exact, the composition over the smoothed clamp is not)."""
    if n.op != Op.CALL or n.attr not in DISCONTINUOUS or n.type.scalar != "float":
        return None
    arg = n.args[1] if n.attr == "step" else n.args[0]
    return _form(n, s) if _discrete(n, s) or s.of(arg) == Structure.PLATEAU else None


def constant_per_cell(root: Node, s: ValueStructure, varies: Callable[[Node], bool],
                      patterns: bool) -> frozenset[Node]:
    """The discontinuous calls of piecewise-constant arguments that are left alone (no exact
    form, no composite pattern): constant over each cell, so slope 0 in the footprint — not
    the envelope's, which for `mod(cell, 2.0)` grows with the cell count while the value stays
    in [0, 2). Every float node under `root` is a candidate, site or not."""
    def any_site(node: Node, rule: str) -> Site:
        return Site(0, node, "call", rule)

    out = set()
    for n in topological(root):
        if not frozen(n, s) or not all(s.piecewise(a) for a in n.args):
            continue
        if patterns and match_pattern(n.attr, n, varies, any_site) is not None:
            continue
        out.add(n)
    return frozenset(out)


def frozen(n: Node, s: ValueStructure) -> bool:
    """A discontinuous call on a discrete or plateaued argument with no exact form: it is left
    alone, and nothing under it is smoothed."""
    return _discrete(n, s) and _form(n, s) is None


def affine_over_range(matched: Matched, n: Node, ranges: Callable[[Node], Interval]) -> bool:
    """Whether a piecewise-affine call is affine over its argument's whole range (no kink inside
    it, no jump in it or at its ends): then f(E[x]) = E[f(x)], and the plain call of the
    rewritten argument is already exact (`abs(step(…))`, `clamp(fract(x), 0, 1)`)."""
    rule = matched.rule
    if rule.name not in _KINKED | _JUMPING:
        return False
    args = matched.helper_args(n.args)
    others = [ir.splat_value(a) for i, a in enumerate(args) if i != rule.smooth_arg]
    lo, hi = ranges(args[rule.smooth_arg])
    if None in others or not (math.isfinite(lo) and math.isfinite(hi)):
        return False
    slack = 0.0 if rule.name in _KINKED else 1e-6 * max(1.0, abs(lo), abs(hi))
    return not rule.breaks(*others).any_within(lo - slack, hi + slack)
