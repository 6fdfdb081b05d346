"""Footprint-driven calls: `texture()` through `textureGrad`, and the `adhoc` step.

**Textures** (a `texture` site). A mipmapped lookup at one sample per pixel already filters the
texture over the pixel's footprint, as hardware picks the level from the coordinate's screen
derivatives. The band-limited value — the Gaussian (σ pixels) average of those lookups — is a
lookup over a wider footprint: `textureGrad(s, uv, k·σ·∂uv/∂x, k·σ·∂uv/∂y)` with the
coordinate's propagated derivatives (the smooth envelope's: a texture indexed by a cell,
`floor(q)/N`, blends neighbouring cells' texels). Trilinear filtering at footprint `D`
texels blurs with a standard deviation of about `D/2` (the box prefilter of the level, `D²/12`,
plus the bilinear tent, `D²/6`); matching the variance of the ground truth — the Gaussian,
`σ²D₀²`, on top of the lookup's own `D₀²/4` — gives `k = √(4 + 1) = √5` for σ = 1
(`TEXTURE_SCALE`; the site's coefficient tunes it). The paper's footprint gives the
axis-aligned widths as the two gradients (a box, as the paper's summed-area tables).

**adhoc** (the reference configuration of the hand-written idiom the paper cites):
`step(e, x)` → `smoothstep(−f, f, x − e)` with `f = fwidth(x − e)`, nothing else replaced.
"""

from __future__ import annotations

import math

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.ir import Node
from bandlimit.rewrite.context import RewriteContext

TEXTURE_SCALE = math.sqrt(5.0)
ADHOC_MIN_WIDTH = 1e-7  # smoothstep needs edge0 < edge1


def texture_lookup(lim: RewriteContext, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
    sampler, uv = args
    coord = n.args[1]
    scale = ir.fconst(TEXTURE_SCALE)
    if lim.options.footprint == "paper":
        w = ir.mul(lim.width(coord, site), scale)
        gx = ir.construct(ir.VEC2, [ir.swizzle(w, (0,)), ir.fconst(0.0)])
        gy = ir.construct(ir.VEC2, [ir.fconst(0.0), ir.swizzle(w, (1,))])
    else:
        factor = ir.mul(ir.mul(lim.switches.coefficient(site), ir.fconst(lim.options.sigma)), scale)
        zero = ir.const(0.0, ir.VEC2)
        dx, dy = lim.footprint.gradient(coord)  # type: ignore[union-attr]
        gx = ir.mul(dx, factor) if dx is not None else zero
        gy = ir.mul(dy, factor) if dy is not None else zero
    return ir.call("textureGrad", [sampler, uv, gx, gy])


def adhoc_step(args: tuple[Node, ...]) -> Node:
    edge, x = args
    diff = ir.sub(x, edge)
    f = ir.call("max", [ir.call("fwidth", [diff]), ir.const(ADHOC_MIN_WIDTH, diff.type)])
    return ir.call("smoothstep", [ir.neg(f), f, diff])
