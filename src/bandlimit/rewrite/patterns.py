"""Composite patterns with exact band-limited forms of their own (DESIGN §3, "Composition").

A table of records, each a matcher and a builder (as tinygrad's pattern lists). The matcher runs
once, when the site table is built (`sites.py`), on the original call of a `call` site; what it
finds rides on the site (`Matched.pattern`). The builder runs in the rewrite of a chosen site,
and the pattern's form is used only where its inner sites are chosen too (otherwise the general
rule composes over whatever the inner site became):

| pattern                       | meaning                           | form                         |
|-------------------------------|-----------------------------------|------------------------------|
| `step(fract(u), c)`           | 1 where `fract(u) <= c`: pulses   | `bl_pulsetrain(u, c, w)`     |
| `step(c, fract(u))`           | 1 where `fract(u) >= c`           | `1 − bl_pulsetrain(u, c, w)` |
| `abs(fract(u) − 0.5)`         | triangle wave                     | `bl_triangle(u, w)`          |
| `smoothstep(a, b, fract(u))`  | a rise a period, 0 ≤ a < b ≤ 1 | `bl_smoothstep_fract(u,a,b,w)` |
| `mod(Σ floor(aᵢ), 2)`, 2 or 3 terms | checker (2-D; solid, 3-D)  | `(1 − Π s(aᵢ))/2` (below)  |

(the checker's s = 2·pulsetrain(·/2, ½) − 1, plus the covariance term Cov)

The table knows one spelling per pattern: the others (vector forms and swizzles, `mod` for
`fract`, scaled and offset sawtooths, comparisons in `?:` and `float()`, differences and
products of steps, unions of pulses, `mod(c.x + c.y, 2.0)`) are rewritten to these before the
sites are found (`normalize.py`), so a matcher here sees the meaning, whatever the spelling.

`c` must be uniform over the image and `w` is the footprint of `u`. Naively composing
`bl_step(bl_fract(u))` blurs the pulse's edges by the *fract's* width, not u's, and
mis-estimates the mean; the pattern forms are exact for affine `u`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext

Varies = Callable[[Node], bool]
SiteAt = Callable[[Node, str], "Site | None"]  # the site at a node, if its rule is the one named


@dataclass(frozen=True, slots=True)
class PatternMatch:
    """What a matcher found: the inner sites the form needs, the original smoothed argument (the
    exactness table's), and the original nodes the builder takes."""

    pattern: Pattern
    inner: tuple[Site, ...]
    smoothed: Node
    parts: tuple[Node, ...]


@dataclass(frozen=True, slots=True)
class Pattern:
    name: str  # what the exactness table records (a rule of the table, or none: approximate)
    builtin: str  # the rule of the outer call site
    match: Callable[[Node, Varies, SiteAt], PatternMatch | None]
    build: Callable[[RewriteContext, Site, Node, PatternMatch], Node]


def _fract_arg(node: Node) -> Node | None:
    return node.args[0] if node.op == Op.CALL and node.attr == "fract" else None


# -- step(fract(u), c) and step(c, fract(u)) ---------------------------------------------------
def _match_pulse(n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    edge, x = n.args
    for fract_node, c, below in ((edge, x, True), (x, edge, False)):
        u = _fract_arg(fract_node)
        inner = site_at(fract_node, "fract") if u is not None else None
        if u is None or inner is None or varies(c) or c.type != u.type:
            continue
        return PatternMatch(PULSETRAIN if below else PULSETRAIN_UPPER, (inner,), u, (u, c))
    return None


def _build_pulse(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    u, c = m.parts
    u_new, c_new = ctx.rewritten(u), ctx.rewritten(c)
    return ctx.helper("pulsetrain", n.type, [u_new, c_new], ctx.width(u, site), u_new, site)


def _build_upper(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    return ir.sub(ir.const(1.0, n.type), _build_pulse(ctx, site, n, m))


# -- abs(fract(u) − 0.5) -------------------------------------------------------------------------
def _match_triangle(n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    (arg,) = n.args
    if arg.op != Op.SUB or ir.splat_value(arg.args[1]) != 0.5:
        return None
    u = _fract_arg(arg.args[0])
    inner = site_at(arg.args[0], "fract") if u is not None else None
    if u is None or inner is None or u.type != n.type:
        return None
    return PatternMatch(TRIANGLE, (inner,), u, (u,))


def _build_triangle(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    (u,) = m.parts
    u_new = ctx.rewritten(u)
    return ctx.helper("triangle", n.type, [u_new], ctx.width(u, site), u_new)


# -- smoothstep(a, b, fract(u)) ----------------------------------------------------------------
def _match_smooth_rise(n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    """Constant edges within one period only: the form's sum assumes the rise ends before the
    drop at the period's end (`solid_wood`'s rings, `smoothstep(0.0, 0.12, fract(r))`)."""
    a, b, f = n.args
    u = _fract_arg(f)
    inner = site_at(f, "fract") if u is not None else None
    ea, eb = ir.splat_value(a), ir.splat_value(b)
    if u is None or inner is None or ea is None or eb is None or u.type != n.type:
        return None
    if not 0.0 <= ea < eb <= 1.0:
        return None
    return PatternMatch(SMOOTH_RISE, (inner,), u, (u, a, b))


def _build_smooth_rise(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    u, a, b = m.parts
    u_new = ctx.rewritten(u)
    return ctx.helper("smoothstep_fract", n.type, [u_new, a, b], ctx.width(u, site), u_new, site)


# -- mod(floor(a) + floor(b) [+ floor(c) ...], 2) -------------------------------------------------
def _summands(x: Node) -> list[Node]:
    """The terms of a tree of additions, left to right."""
    return [t for a in x.args for t in _summands(a)] if x.op == Op.ADD else [x]


def _match_checker(n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    x, c = n.args
    if x.op != Op.ADD or not (c.op == Op.CONST and c.attr == (2.0,)) or n.type != ir.FLOAT:
        return None
    floors = _summands(x)  # two: the checkerboard; three: the solid (3-D) checker
    sites = [site_at(f, "floor") for f in floors]
    if len(floors) > 3 or any(s is None or f.type != ir.FLOAT for s, f in zip(sites, floors)):
        return None
    return PatternMatch(CHECKER, tuple(s for s in sites if s is not None), x,
                        tuple(f.args[0] for f in floors))


def _square_wave(ctx: RewriteContext, site: Site, a: Node) -> Node:
    """(−1)^floor(a) band-limited: 2·pulsetrain(a/2, 1/2) − 1 (floor(a) even ⟺ fract(a/2) < 1/2)."""
    half = ir.fconst(0.5)
    u = ir.mul(ctx.rewritten(a), half)
    train = ctx.helper("pulsetrain", ir.FLOAT, [u, half], ir.mul(ctx.width(a, site), half), u,
                       site)
    return ir.sub(ir.mul(ir.fconst(2.0), train), ir.fconst(1.0))


def _build_checker(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node:
    """(1 − Π s(aᵢ)) / 2 with s the ±1 square wave (the parity of a sum of floors); the
    product gets the first-order covariance of its correlated factors: E[XY] = μxμy + cov,
    and for three E[XYZ] ≈ μxμyμz + μz·cov(x, y) + μy·cov(x, z) + μx·cov(y, z). With a
    shutter, two waves are averaged at the same instant (`joint`); three are not."""
    waves = [_square_wave(ctx, site, a) for a in m.parts]
    joint = ctx.joint(waves[0], waves[1]) if len(waves) == 2 else None
    product = ir.mul(waves[0], waves[1]) if joint is None else joint
    for w in waves[2:]:
        product = ir.mul(product, w)
    options = ctx.options
    if options.covariance and options.footprint == "jacobian":
        for i in range(len(waves)):
            for j in range(i + 1, len(waves)):
                cov = ctx.covariance(waves[i], waves[j], within=joint is not None)
                if cov is None:
                    continue
                for k in range(len(waves)):  # the other factors' means
                    if k not in (i, j):
                        cov = ir.mul(cov, waves[k])
                product = ir.add(product, cov)
    half = ir.fconst(0.5)
    return ir.sub(half, ir.mul(half, product))


PULSETRAIN = Pattern("pulsetrain", "step", _match_pulse, _build_pulse)
# the upper train is built from the lower one, and recorded as it (both are exact)
PULSETRAIN_UPPER = Pattern("pulsetrain", "step", _match_pulse, _build_upper)
TRIANGLE = Pattern("triangle", "abs", _match_triangle, _build_triangle)
SMOOTH_RISE = Pattern("smoothstep_fract", "smoothstep", _match_smooth_rise, _build_smooth_rise)
CHECKER = Pattern("checker", "mod", _match_checker, _build_checker)  # correlated waves: approximate

PATTERNS: tuple[Pattern, ...] = (PULSETRAIN, TRIANGLE, SMOOTH_RISE, CHECKER)
_BY_BUILTIN: Mapping[str, Pattern] = {p.builtin: p for p in PATTERNS}


def match_pattern(rule: str, n: Node, varies: Varies, site_at: SiteAt) -> PatternMatch | None:
    """The composite pattern at a call site of rule `rule`, or None to compose generally."""
    pattern = _BY_BUILTIN.get(rule)
    return pattern.match(n, varies, site_at) if pattern is not None else None


def build_pattern(ctx: RewriteContext, site: Site, n: Node, m: PatternMatch) -> Node | None:
    """The pattern where its inner sites are on, the general composition elsewhere; None where
    the inner sites are constant off (the caller composes)."""
    ctx.record(site, m.pattern.name, m.smoothed)
    value = m.pattern.build(ctx, site, n, m)
    if not m.inner:  # the form is the site's own (a vector distance): no composition to fall to
        return value
    on = ctx.switches.on(m.inner[0])
    for other in m.inner[1:]:
        on = ir.binary("and", on, ctx.switches.on(other))
    if on.op == Op.CONST:
        return value if on.attr[0] else None
    return ir.select(on, value, ctx.composed(site, n))
