"""Spellings that are identities of values, for the normalisation (`normalize.py`'s table).

Each rule returns an equal expression the pattern matchers and rules can read, or None: `fract`
of a tile, `abs` spelled with `sign` or of a never-negative sawtooth, a rise times a later fall
of one value (a plateau), the parity of a sum of steps; `vector_box` is the box of a vector
`fract` with per-component edges.
They need none of the normalisation's canonical forms, so they live apart from it.
"""

from __future__ import annotations

from collections.abc import Callable

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite.spelling import (
    Pulse,
    is_call,
    linear_saw,
    scalar_const,
    smoothstep_edges,
    step_of,
)


def _fract_of_fract(n: Node) -> Node | None:
    """`fract(fract(u) + m)`, m an integer (the Book of Shaders' `tile` of a tile): `fract(u)`,
    which is in [0, 1) already; smoothed twice, the inner jump would be blurred by both."""
    if not is_call(n, "fract"):
        return None
    saw = linear_saw(n.args[0])
    if saw is None or saw.scale != 1.0 or saw.offset != round(saw.offset):
        return None
    return saw.fract if saw.fract.type == n.type else None


def _abs_product(n: Node) -> Node | None:
    """`x·sign(x)` (either order) is `abs(x)`. Kept as a product, its footprint is wrong: the
    envelope slope of `sign` is its argument's, so the product rule gives `(sign(x) + x)·dx`,
    `|x| + 1` times too wide (Suite B bricks' mortar, `xm * sign(xm)` with xm up to 20, blurred
    into every brick)."""
    if n.op != Op.MUL or n.args[0].type != n.args[1].type:
        return None
    for x, s in (n.args, reversed(n.args)):
        if is_call(s, "sign") and s.args[0] is x:
            return ir.call("abs", [x])
    return None


def _abs_of_sawtooth(n: Node) -> Node | None:
    """`abs` of a value that is never negative, a fract or a `mod` by a positive constant, is
    that value: the sawtooth stays visible to the pulse trains of its comparisons."""
    if not is_call(n, "abs"):
        return None
    (x,) = n.args
    if is_call(x, "fract"):
        return x
    c = scalar_const(x.args[1]) if is_call(x, "mod") else None
    return x if c is not None and c > 0.0 else None


def _plateau(n: Node) -> Node | None:
    """A rise times a later fall of one value, `S(a, b, f)·(1 − S(c, d, f))` with b ≤ c (either
    order), is their difference: below c the fall is 1, above b the rise is. As a difference
    each smoothstep keeps its own exact form (a product of their means is not the mean of the
    product: `solid_wood`'s ring profile)."""
    if n.op != Op.MUL or n.type.scalar != "float":
        return None
    for rise, fall in (n.args, reversed(n.args)):
        if fall.op != Op.SUB or scalar_const(fall.args[0]) != 1.0:
            continue
        up, down = smoothstep_edges(rise), smoothstep_edges(fall.args[1])
        if up is not None and down is not None and up[2] is down[2] and up[1] <= down[0]:
            if rise.type == fall.args[1].type == n.type:
                return ir.sub(rise, fall.args[1])
    return None


def vector_box(f: Node, lo: Node, hi: Node) -> Node | None:
    """`[a ≤ f]·[f ≤ b]` of a vector `f = fract(u)` with constant edges of different
    components (the boxes of `smoothstep(size, size + ε, st)·smoothstep(…, 1 − st)`): the box
    `fract(u − a) ≤ b − a` per component, for 0 < aᵢ < bᵢ < 1; else None."""
    if lo.op != Op.CONST or hi.op != Op.CONST or lo.type != f.type or hi.type != f.type:
        return None
    a, b = [float(v) for v in lo.attr], [float(v) for v in hi.attr]
    if not all(0.0 < x < y < 1.0 for x, y in zip(a, b)):
        return None
    shifted_fract = ir.call("fract", [ir.sub(f.args[0], lo)])
    width = ir.const(tuple(y - x for x, y in zip(a, b)), f.type)
    return step_of(Pulse(shifted_fract, width, False))


def parity_terms(x: Node) -> list[Node]:
    """The terms of a tree of additions and subtractions (the sign does not change a sum's
    parity)."""
    if x.op in (Op.ADD, Op.SUB):
        return [t for a in x.args for t in parity_terms(a)]
    return [x]


def xor(p: Node, q: Node) -> Node:
    """The exclusive or of two 0/1 values, `p + q − 2pq`: band-limited term by term, the
    product's mean is the means' product where the two are independent, and then
    `1 − 2·E[p ⊕ q] = (1 − 2·E[p])·(1 − 2·E[q])`, the parity of independent indicators."""
    return ir.sub(ir.add(p, q), ir.mul(ir.fconst(2.0), ir.mul(p, q)))


def _parity(n: Node) -> Node | None:
    """`mod(b₁ ± b₂ ± … + c, 2.0)` of 0/1 steps `bᵢ` and an integer `c` (overlapping shapes
    drawn as an exclusive or, `v += step(d, r)` in a loop): the exclusive or of the steps,
    complemented for an odd `c`. Left a `mod` of an integer-valued sum it has no form for, and
    everything under it stays sharp (`discrete.frozen`); as an exclusive or each step is a site.
    Exact where at most one step is uncertain in the footprint (the others 0 or 1), the usual
    case away from where shapes cross."""
    if not is_call(n, "mod") or n.type != ir.FLOAT or scalar_const(n.args[1]) != 2.0:
        return None
    steps, odd = [], False
    for t in parity_terms(n.args[0]):
        c = scalar_const(t)
        if c is not None and c == round(c):
            odd ^= int(c) % 2 == 1
        elif is_call(t, "step") and t.type == ir.FLOAT:
            steps.append(t)
        else:
            return None
    if not steps:
        return None
    out = steps[0]
    for b in steps[1:]:
        out = xor(out, b)
    return ir.sub(ir.fconst(1.0), out) if odd else out


IDENTITIES: tuple[Callable[[Node], Node | None], ...] = (
    _fract_of_fract, _abs_product, _abs_of_sawtooth, _plateau, _parity)
