"""Composite patterns with exact band-limited forms of their own (DESIGN §3, "Composition").

Matched at a chosen `call` site before general composition, and used only when the inner site
is chosen too (otherwise the general rule composes over whatever the inner site became):

| pattern                         | meaning                              | form                  |
|---------------------------------|--------------------------------------|-----------------------|
| `step(fract(u), c)`             | 1 where `fract(u) <= c`: pulse train | `bl_pulsetrain(u, c, w)` |
| `step(c, fract(u))`             | 1 where `fract(u) >= c`              | `1 − bl_pulsetrain(u, c, w)` |
| `abs(fract(u) − 0.5)`           | triangle wave                        | `bl_triangle(u, w)`   |
| `mod(floor(a) + floor(b), 2)`   | checker                              | `(1 − s(a)s(b))/2`, s = 2·pulsetrain(·/2, ½) − 1, plus Cov |

`c` must be uniform over the image and `w` is the footprint of `u`. Naively composing
`bl_step(bl_fract(u))` blurs the pulse's edges by the *fract's* width, not u's, and
mis-estimates the mean; the pattern forms are exact for affine `u`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node

if TYPE_CHECKING:
    from bandlimit.rewrite.bandlimit import BandLimiter


@dataclass(frozen=True)
class PatternContext:
    limiter: BandLimiter
    site: Site

    def inner_site(self, node: Node, rule: str = "fract") -> Site | None:
        inner = self.limiter.site_at.get(node)
        return inner if inner is not None and inner.rule == rule else None

    def gated(self, inner: Site | list[Site], pattern: Node, fallback: Callable[[], Node]) -> Node | None:
        """The pattern where the inner sites are on; the general composition elsewhere."""
        inners = inner if isinstance(inner, list) else [inner]
        on = self.limiter.switches.on(inners[0])
        for other in inners[1:]:
            on = ir.binary("and", on, self.limiter.switches.on(other))
        if on.op == "const":
            return pattern if on.attr[0] else None
        return ir.select(on, pattern, fallback())


def _fract_arg(node: Node) -> Node | None:
    return node.args[0] if node.op == "call" and node.attr == "fract" else None


def _pulse(ctx: PatternContext, n: Node) -> Node | None:
    """step(fract(u), c) and step(c, fract(u))."""
    edge, x = n.args
    lim = ctx.limiter
    for fract_node, c, below in ((edge, x, True), (x, edge, False)):
        u = _fract_arg(fract_node)
        inner = ctx.inner_site(fract_node) if u is not None else None
        if inner is None or lim.varies(c) or c.type != u.type:
            continue
        u_new, c_new = lim.rewritten(u), lim.rewritten(c)
        lim.record(ctx.site, "pulsetrain", u)
        train = lim.helper("pulsetrain", n.type, [u_new, c_new], lim.width(u, ctx.site), u_new)
        value = train if below else ir.sub(ir.const(1.0, n.type), train)
        return ctx.gated(inner, value, lambda: lim._call(ctx.site, _step_rule(), n, _args(lim, n)))
    return None


def _triangle(ctx: PatternContext, n: Node) -> Node | None:
    """abs(fract(u) − 0.5)."""
    (arg,) = n.args
    if arg.op != "sub" or ir.splat_value(arg.args[1]) != 0.5:
        return None
    u = _fract_arg(arg.args[0])
    inner = ctx.inner_site(arg.args[0]) if u is not None else None
    if inner is None or u.type != n.type:
        return None
    lim = ctx.limiter
    u_new = lim.rewritten(u)
    lim.record(ctx.site, "triangle", u)
    wave = lim.helper("triangle", n.type, [u_new], lim.width(u, ctx.site), u_new)
    return ctx.gated(inner, wave, lambda: lim._call(ctx.site, _abs_rule(), n, _args(lim, n)))


def _square_wave(lim: BandLimiter, site: Site, a: Node) -> Node:
    """(−1)^floor(a) band-limited: 2·pulsetrain(a/2, 1/2) − 1 (floor(a) even ⟺ fract(a/2) < 1/2)."""
    half = ir.fconst(0.5)
    u = ir.mul(lim.rewritten(a), half)
    train = lim.helper("pulsetrain", ir.FLOAT, [u, half], ir.mul(lim.width(a, site), half), u)
    return ir.sub(ir.mul(ir.fconst(2.0), train), ir.fconst(1.0))


def _checker(ctx: PatternContext, n: Node) -> Node | None:
    """mod(floor(a) + floor(b), 2) = (1 − s(a)·s(b)) / 2 with s the ±1 square wave; the product of
    the two band-limited waves gets the covariance term of correlated factors."""
    x, c = n.args
    if x.op != "add" or not (c.op == "const" and c.attr == (2.0,)) or n.type != ir.FLOAT:
        return None
    fa, fb = x.args
    inner = [ctx.inner_site(fa, "floor"), ctx.inner_site(fb, "floor")]
    if None in inner or fa.type != ir.FLOAT or fb.type != ir.FLOAT:
        return None
    lim = ctx.limiter
    lim.record(ctx.site, "checker", x)  # a product of correlated waves: approximate
    sa, sb = _square_wave(lim, ctx.site, fa.args[0]), _square_wave(lim, ctx.site, fb.args[0])
    product = ir.mul(sa, sb)
    cov = lim._covariance(sa, sb) if lim.options.covariance and lim.options.footprint == "jacobian" else None
    if cov is not None:
        product = ir.add(product, cov)
    half = ir.fconst(0.5)
    value = ir.sub(half, ir.mul(half, product))
    return ctx.gated([s for s in inner if s is not None], value,
                     lambda: lim._call(ctx.site, _rule("mod"), n, _args(lim, n)))


def _args(lim: BandLimiter, n: Node) -> tuple[Node, ...]:
    return tuple(lim.rewritten(a) for a in n.args)


def _rule(call: str):  # type: ignore[no-untyped-def]
    from bandlimit.rewrite.call_rules import CALL_RULES

    return next(r for r in CALL_RULES if r.rule == call)


def _step_rule():  # type: ignore[no-untyped-def]
    return _rule("step")


def _abs_rule():  # type: ignore[no-untyped-def]
    return _rule("abs")


PATTERNS: dict[str, Callable[[PatternContext, Node], Node | None]] = {
    "step": _pulse,
    "abs": _triangle,
    "mod": _checker,
}


def match_pattern(ctx: PatternContext, n: Node) -> Node | None:
    """The composite form of a chosen call site, or None to compose generally."""
    fn = PATTERNS.get(ctx.site.rule)
    return fn(ctx, n) if fn is not None else None
