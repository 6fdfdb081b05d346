"""Distance sites of vector arguments: `length(q)`, `distance(a, b)`, `dot(q, q)` (issue 14,
item 3), built from the moments of the squared distance `D = dot(q, q)`.

The rule-table helpers (`bl_length`, `bl_distance`, `bl_dot_self`) are componentwise, for float
arguments; a vector call reduces its components, so it rides on its site as a composite form
(`patterns.PatternMatch`, no inner sites: the form is the site's own) built here:

| call          | form                                                              |
|---------------|-------------------------------------------------------------------|
| `dot(q, q)`   | `E[D] = dot(q̂, q̂) + dot(w, w)`, w = the width of q (componentwise) |
| `length(q)`   | `bl_sqrt_mean(E[D], w_D²)`, w_D = the width of D                     |
| `distance(a, b)` | `length(a − b)`                                                  |

The widths are the variance model's where it has them (`distance_moments.py`: exact moments of
fract polynomials, so `length(fract(p) − 0.5)` far from the dots averages to 0.388 against the
true 0.383 instead of collapsing to 0), else the footprint's: for affine `q` the squared
distance's footprint is `2|q̂·∇q|σ`, and E[L] → |q̂| wherever the pixel is small against it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext
from bandlimit.rewrite.distance_moments import SQRT_MEAN_HELPER, SQRT_VAR_HELPER, squared_distance
from bandlimit.rewrite.patterns import Pattern, PatternMatch
from bandlimit.rewrite.polynomials import MAX_DEGREE
from bandlimit.rewrite.rule import Matched
from bandlimit.rewrite.spelling import affine

if TYPE_CHECKING:
    from bandlimit.rewrite.moments import Moments

Varies = Callable[[Node], bool]
SiteAt = Callable[[Node, str], "Site | None"]


def _vector_of(n: Node) -> Node | None:
    """The original vector whose length (or squared length) call `n` takes, or None."""
    if n.op != Op.CALL or n.type != ir.FLOAT:
        return None
    q: Node | None = None
    if n.attr in ("length", "dot") and (n.attr == "length" or n.args[0] == n.args[1]):
        q = n.args[0]
    elif n.attr == "distance" and n.args[0].type == n.args[1].type:
        q = ir.sub(n.args[0], n.args[1])
    return q if q is not None and q.type.is_vector else None


def match_distance(rule: str, n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    """The vector form of a `length`, `distance` or `dot_self` site, or None (a float argument:
    the rule's own componentwise helper)."""
    pattern = _BY_RULE.get(rule)
    q = _vector_of(n) if pattern is not None else None
    if pattern is None or q is None:
        return None
    return PatternMatch(pattern, (), q, (q,))


def _width(ctx: RewriteContext, site: Site, x: Node) -> Node:
    w = ctx.width(x, site)
    return w if w.type == x.type else ir.construct(x.type, [w])


def squared_length(ctx: RewriteContext, site: Site, q: Node) -> Node:
    """E[dot(q, q)] = dot(q̂, q̂) + dot(w, w)."""
    qn, w = ctx.rebuilt(q), _width(ctx, site, q)
    return ir.add(ir.call("dot", [qn, qn]), ir.call("dot", [w, w]))


def _build_dot(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    return squared_length(ctx, site, m.parts[0])


def _build_length(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    (q,) = m.parts
    wd = ctx.width(ir.call("dot", [q, q]), site)
    value = ir.helper(SQRT_MEAN_HELPER, ir.FLOAT, [squared_length(ctx, site, q), ir.mul(wd, wd)])
    # its slope for covariance terms: that of the plain length of the mean vector
    ctx.chain_rule(value, ir.fconst(1.0), ir.call("length", [ctx.rebuilt(q)]))
    return value


LENGTH = Pattern("length_moments", "length", lambda n, v, s: None, _build_length)
DISTANCE = Pattern("distance_moments", "distance", lambda n, v, s: None, _build_length)
DOT_SELF = Pattern("dot_self", "dot", lambda n, v, s: None, _build_dot)
_BY_RULE = {"length": LENGTH, "distance": DISTANCE, "dot_self": DOT_SELF}


# smoothstep(e0, e1, D) of a squared distance is taken as smoothstep(√e0, √e1, L) of the distance
# only where that changes the ramp's shape little, ρ = √(e0/e1) near 1: by at most 0.020 at
# ρ = 0.9 (about 0.2·(1 − ρ) there; 0.124 at ρ = 0.5), measured on a grid of the ramp; a step
# has no ramp and is exact in L
NARROW_RAMP = 0.9
# the distance's Gaussian is the better one for discs of D-edge at most SMALL_DISC times D's
# far-field mean (mean error of P(D < e) against sampling 0.004–0.022 against the Gaussian of D's
# 0.026–0.047 for ratios 0.01–0.1); from 0.15 on the Gaussian of D is (0.020 against 0.027),
# its mass below 0 then a small part of the disc's: docs/builtins.md
SMALL_DISC = 0.1


def distance_threshold(ctx: RewriteContext, model: Moments, site: Site, matched: Matched,
                       n: Node) -> Node | None:
    """`step` or `smoothstep` with constant edges of a scaled squared distance
    `k·dot(q, q) + m` (k > 0), as the same threshold of the distance `L = √D` at the edges'
    preimages `√((e − m)/k)`, with L's gamma-matched mean and spread (`bl_sqrt_mean`,
    `bl_sqrt_var`), or None. A Gaussian of D's own mean and variance puts mass below 0 that
    D ≥ 0 never has: for dots of radius r over many cells (D's mean ≈ 1/6) it gives P(D < r²)
    ≈ Φ(−1.6) = 0.055 for the dot's true area fraction πr² = 0.005. Only for small discs
    (`SMALL_DISC`) of fract polynomials and narrow ramps (`NARROW_RAMP`): elsewhere the
    Gaussian of D is as good or better (docs/builtins.md, "Thresholds of a squared distance")."""
    if matched.name not in ("step", "smoothstep") or n.type != ir.FLOAT:
        return None
    varying = [i for i, a in enumerate(n.args) if ir.splat_value(a) is None]
    if len(varying) != 1:
        return None
    at = varying[0]
    base, k, m = affine(n.args[at])
    if k <= 0.0 or base.op != Op.CALL or base.attr != "dot" or base.args[0] != base.args[1] \
            or not base.args[0].type.is_vector:
        return None
    edges = [((ir.splat_value(a) or 0.0) - m) / k for i, a in enumerate(n.args) if i != at]
    if min(edges) < 0.0:
        return None
    if matched.name == "smoothstep" and math.sqrt(min(edges) / max(edges)) < NARROW_RAMP:
        return None
    q = base.args[0]
    far = far_field_mean(model, q)
    if far is None or max(edges) > SMALL_DISC * far:
        return None
    found = squared_distance(model, q)
    if found is None:
        return None
    distance = ir.helper(SQRT_MEAN_HELPER, ir.FLOAT, list(found))
    ctx.chain_rule(distance, ir.fconst(1.0), ir.call("length", [ctx.rebuilt(q)]))
    spread = ir.call("sqrt", [ir.helper(SQRT_VAR_HELPER, ir.FLOAT, list(found))])
    coef = ctx.switches.coefficient(site)
    if not (coef.op == Op.CONST and coef.attr == (1.0,)):
        spread = ir.mul(spread, coef)
    preimages = iter(math.sqrt(e) for e in edges)
    args = tuple(distance if i == at else ir.fconst(next(preimages)) for i in range(len(n.args)))
    return ctx.helper(matched.name, n.type, matched.helper_args(args), spread,
                      matched.smoothed_of(args), site)


def far_field_mean(model: Moments, q: Node) -> float | None:
    """E[dot(q, q)] where the footprint spans many cells (each fract uniform: E[f^k] = 1/(k + 1)),
    when every component of `q` is a polynomial of one fract; else None."""
    total = 0.0
    for c in range(q.type.n):
        poly = model.poly(ir.component(q, c))
        if poly is None or 2 * poly.degree > MAX_DEGREE:
            return None
        total += sum(a / (k + 1) for k, a in enumerate(poly.times(poly).coeffs))
    return total
