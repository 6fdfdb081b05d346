"""Polar coordinates and weighted mixes (issue 14, item 3): the angle `θ = atan(y, x)`, what
shaders compute of it, and `mix(a, b, t)` with a varying weight.

The angle needs no site of its own: for an affine `(x, y)` its footprint is `σ|∇θ| = σ/r`
(the forward-mode slope, `analysis/derivatives.py`), and the rules of its functions take it.
Three things the plain composition gets wrong, and what is done here
(docs/builtins.md, "Polar coordinates and mixes", derives them):

- **Bounded spread of a function of the angle.** `cos(kθ)`'s footprint `|k sin kθ|·σ/r` grows
  without bound near the centre and in the far field of a polar tiling (`θ` of
  `fract(p) − ½`), while the value stays in [−1, 1]. A threshold on it
  (`smoothstep(f, f + 0.02, r)`, `f = cos(3θ)`) then averages to ½ instead of the shape's area.
  The variance model gets the exact Gaussian variance of `cos U`, `sin U`:
  `Var cos U = ½(1 − e^{−w²})(1 − e^{−w²} cos 2u)` (`angle_variance`), for arguments that
  are functions of an angle (elsewhere the model is left as it was measured), and other calls
  of an angle with a finite range their footprint's variance capped at `(hi − lo)²/4`.
- **The seam.** GLSL's `atan(y, x)` jumps by 2π across the ray `y = 0, x < 0`. A function of the
  angle with an integer number of periods over 2π (`cos(3θ)`, `fract(8θ/2π)`) is continuous
  there and needs nothing. Any other (`fract(θ/2π · 2.5)`, `floor`, `θ` itself) has a jump
  `J = f(−π) − f(π)` that the pixel's samples straddle; its band-limited value gains
  `J·(step(0, y) − Φ(y/w_y))·Φ(−x/w_x)` (the seam as a step across the ray: `match_seam`),
  with `J` taken from the band-limited `f` on both sides, so that it fades with `f` itself —
  where the output depends on `f` linearly (a nonlinear function after it may undo the jump:
  `|cos(2.5θ)|` is continuous).
- **Mixes.** `mix(a, b, t) = a + t(b − a)` with `t` and `a` or `b` varying is a product:
  `E = â + t̂(b̂ − â) + Cov(t, b − a)`, the covariance to first order from the slopes of the
  band-limited values (as the product sites'; the variance model has no covariances). With
  uniform `a`, `b` the mix is linear and exact already (the table's `mix` row).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.ranges import FULL, value_ranges
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext
from bandlimit.rewrite.patterns import Pattern, PatternMatch
from bandlimit.rewrite.rule import Matched
from bandlimit.rewrite.spelling import affine, is_uniform

if TYPE_CHECKING:
    from bandlimit.rewrite.moments import Moments

Varies = Callable[[Node], bool]
SiteAt = Callable[[Node, str], "Site | None"]

# the calls whose variance this module models (moments.py asks about their arguments first)
ANGLE_CALLS = frozenset({"cos", "sin"})
# below this w², 1 − e^{−w²} by its series (float32 would cancel it to a few ulps)
_SERIES_BELOW = 1e-2


def is_angle(n: Node) -> bool:
    """`atan(y, x)` of a varying point: the two-argument form (GLSL's atan2)."""
    return n.op == Op.CALL and n.attr == "atan" and len(n.args) == 2 and not is_uniform(n)


@lru_cache(maxsize=4096)
def of_angle(n: Node) -> bool:
    """Whether `n` is computed from an angle (`is_angle` somewhere below it)."""
    return any(is_angle(m) for m in topological(n))


# -- the variance model: cos and sin of a function of the angle ---------------------------------
def angle_variance(model: Moments, n: Node) -> Node | None:
    """Var cos U = ½(1 − A)(1 − A cos 2u), Var sin U = ½(1 − A)(1 + A cos 2u), A = e^{−w²},
    for `U ~ N(u, w²)`, u the argument's mean and w its width (the model's, else the
    footprint); None for calls that are no `cos`/`sin` of a function of an angle."""
    # not the angle itself: its periodic functions want the unbounded (wrapped) width, and its
    # 2π jump is no spread of the value
    if n.op == Op.CALL and n.attr not in ANGLE_CALLS and n.type.scalar == "float" \
            and not is_angle(n) and of_angle(n) and model.lim.varies(n):
        return _bounded_variance(model, n)
    if n.op != Op.CALL or n.attr not in ANGLE_CALLS or len(n.args) != 1:
        return None
    (u,) = n.args
    if not model.lim.varies(u) or not of_angle(u):
        return None
    v = model.variance(u)
    if v is None:
        w = model.lim.footprint.width(u)
        v = ir.mul(w, w)
        v = v if v.type == u.type else ir.construct(u.type, [v])
    one, bound = ir.const(1.0, u.type), ir.const(_SERIES_BELOW, u.type)
    a = ir.call("exp", [ir.neg(v)])
    low = ir.call("min", [v, bound])  # the series taken at v <= the bound only: finite for v = inf
    series = ir.mul(low, ir.sub(one, ir.mul(ir.const(0.5, u.type), low)))
    small = ir.call("step", [v, bound])  # 1 where v <= the bound
    gap = ir.call("mix", [ir.sub(one, a), series, small])  # 1 − e^{−w²}
    c2 = ir.call("cos", [ir.mul(ir.const(2.0, u.type), model.lim.rebuilt(u))])
    ac2 = ir.mul(a, c2)
    spread = ir.sub(one, ac2) if n.attr == "cos" else ir.add(one, ac2)
    return ir.mul(ir.mul(ir.const(0.5, u.type), gap), spread)


def _bounded_variance(model: Moments, n: Node) -> Node | None:
    """Any other call of a function of an angle with a finite range [lo, hi]
    (`smoothstep(−0.5, 1.0, cos 10θ)`, `pow(|cos 2.5θ|, 6)`): its footprint's variance, capped
    by Popoviciu's bound (hi − lo)²/4, which every distribution on [lo, hi] meets; None where the
    range is unbounded."""
    lo, hi = value_ranges(n).get(n, FULL)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None
    w = model.lim.footprint.width(n)
    v = ir.mul(w, w)
    v = v if v.type == n.type else ir.construct(n.type, [v])
    return ir.call("min", [v, ir.const(0.25 * (hi - lo) ** 2, n.type)])


# -- the seam ------------------------------------------------------------------------------------
def _seam_argument(smoothed: Node) -> tuple[Node, float, float] | None:
    """(the angle, k, m) when the smoothed argument is `k·atan(y, x) + m`, k, m constants."""
    base, k, m = affine(smoothed)
    if base.type != ir.FLOAT or not is_angle(base):
        return None
    return base, k, m


# offsets (in units of the argument) at which the two sides of the seam are compared: not the
# seam points themselves, which may sit on a jump of f of its own (fract(8θ/2π) at θ = ±π)
_PROBES = (0.137, 0.291, 0.613, 0.853)


def _jumps(matched: Matched, k: float, m: float, args: tuple[Node, ...]) -> bool | None:
    """Whether the original differs across the seam, f(−kπ + m + δ) ≠ f(kπ + m + δ) at the
    probes δ, where the other arguments are constants (None: they are not)."""
    rule = matched.rule
    others = []
    for i, a in enumerate(args):
        if i == matched.smooth:
            continue
        value = ir.splat_value(a)
        if value is None:
            return None
        others.append(value)
    pos = rule.smooth_arg
    delta = np.array(_PROBES)
    try:
        f_lo = rule.original(*others[:pos], -k * math.pi + m + delta, *others[pos:])
        f_hi = rule.original(*others[:pos], k * math.pi + m + delta, *others[pos:])
    except (TypeError, ValueError):
        return None
    # 1e-4: the constants' float rounding (2π written 6.2831853, 8 periods as 1.2732395)
    return bool(np.abs(np.asarray(f_lo) - np.asarray(f_hi)).max() > 1e-4)


def _linear_use(user: Node, arg: int) -> bool:
    """Whether `user` is linear in its argument at position `arg` (sums, scales by uniform
    factors, vectors built of it and their components, mixes with a uniform weight)."""
    if user.op in (Op.ADD, Op.SUB, Op.NEG, Op.CONSTRUCT, Op.SWIZZLE):
        return True
    if user.op in (Op.MUL, Op.DIV):
        other = user.args[1 - arg] if len(user.args) == 2 else None
        return other is not None and is_uniform(other) and (user.op == Op.MUL or arg == 0)
    if user.op == Op.CALL and user.attr == "mix" and len(user.args) == 3:
        return arg < 2 and is_uniform(user.args[2])
    return False


def linear_to_output(root: Node) -> frozenset[Node]:
    """The nodes the output depends on only linearly: every use of each is linear and in the
    set, up to the root. The seam's step is added only there: a nonlinear function downstream
    may undo the jump (|cos(2.5θ)| is continuous where cos(2.5θ) is not; so is floor(8θ/2π)
    taken mod 2), and smoothing it would then blur what is continuous."""
    order = topological(root)
    users: dict[Node, list[tuple[Node, int]]] = {}
    for m in order:
        for i, a in enumerate(m.args):
            users.setdefault(a, []).append((m, i))
    linear = {root}
    for m in reversed(order):
        uses = users.get(m, [])
        if uses and all(u in linear and _linear_use(u, i) for u, i in uses):
            linear.add(m)
    return frozenset(linear)


def match_seam(matched: Matched, n: Node, linear: frozenset[Node]) -> PatternMatch | None:
    """A call site of a function of `k·θ + m` whose value jumps across θ's seam and reaches the
    output linearly (`linear_to_output`); None for one that is continuous there (an integer
    number of periods over 2π), used nonlinearly, or not of that shape."""
    if n not in linear:
        return None
    call = matched.rule.call
    if matched.rule.helper is None or call is None or call.edge is not None \
            or matched.order != tuple(range(len(n.args))) or n.type != ir.FLOAT:
        return None
    found = _seam_argument(matched.smoothed)
    if found is None:
        return None
    angle, k, m = found
    if _jumps(matched, k, m, n.args) is False:
        return None
    return PatternMatch(SEAM, (), matched.smoothed, (angle, ir.fconst(k), ir.fconst(m)))


def _build_seam(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    """f̂(u) + J·(step(0, y) − Φ(y/w_y))·Φ(−x/w_x), J = f̂(−kπ + m) − f̂(kπ + m) at the site's
    width (the band-limited jump: it fades where f̂ does)."""
    assert isinstance(site.matched, Matched)
    matched = site.matched
    angle, k_node, m_node = m.parts
    k, off = float(k_node.attr[0]), float(m_node.attr[0])
    value = ctx.composed(site, n)
    args = [ctx.rewritten(a) for a in n.args]
    w = ctx.width(matched.smoothed, site)
    sides = []
    for theta in (-math.pi, math.pi):
        at = list(args)
        at[matched.smooth] = ir.fconst(k * theta + off)
        sides.append(ctx.helper(matched.name, n.type, at, w, at[matched.smooth]))
    jump = ir.sub(sides[0], sides[1])
    y, x = angle.args  # the original coordinates: where the seam is, not their band-limited mean
    zero = ir.fconst(0.0)
    wy, wx = ctx.footprint.width(y), ctx.footprint.width(x)
    across = ir.sub(ir.call("step", [zero, y]), ir.helper("bl_step", ir.FLOAT, [zero, y, wy]))
    behind = ir.helper("bl_step", ir.FLOAT, [x, zero, wx])  # P(x < 0)
    return ir.add(value, ir.mul(jump, ir.mul(across, behind)))


SEAM = Pattern("seam", "seam", lambda n, v, s: None, _build_seam)


# -- mix with a varying weight -------------------------------------------------------------------
def _build_mix(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    """mix(â, b̂, t̂) + σ²·Cov(t̂, b̂ − â) (first order, the slopes of the band-limited values)."""
    a, b, t = (ctx.rewritten(x) for x in n.args)
    plain = ir.call("mix", [a, b, t])
    options = ctx.options
    if not (options.covariance and options.footprint == "jacobian"):
        return plain
    cov = ctx.covariance(t, ir.sub(b, a))
    if cov is None:
        return plain
    sigma2 = options.sigma ** 2
    cov = cov if sigma2 == 1.0 else ir.mul(cov, ir.fconst(sigma2))
    if cov.type != n.type:
        cov = ir.construct(n.type, [cov])
    return ir.add(plain, cov)


MIX = Pattern("mix_weight", "mix_weight", lambda n, v, s: None, _build_mix)


def match_polar(rule: str, n: Node, matched: Matched,
                linear: frozenset[Node]) -> PatternMatch | None:
    """The form of this module at a call site without a composite pattern: a varying-weight
    mix, or a function of the angle across its seam (`linear`: `linear_to_output`'s nodes);
    None otherwise."""
    if rule == "mix_weight":
        return PatternMatch(MIX, (), matched.smoothed, ())
    return match_seam(matched, n, linear)
