"""A select's comparisons that are pulse trains, in the pulses' exact forms.

A select site is blended by the band-limited probability of its condition (`bandlimit.py`,
`_probability`). Where a comparison is a pulse train — a sawtooth `k·fract(u) + m` (`mod(x, c)`
too) against a uniform edge, or a 0/1 pulse value against a constant (`normalize.indicator`) —
that probability is the train's exact form over u's footprint, not the step of the sawtooth's
band-limited mean: the mean is the period's middle wherever the footprint reaches the jump, so
through it a pulse vanishes exactly where it is a pixel wide (Suite B bricks' mortar,
`0.5 >= mod(X.y, 5.0) ? mortar : col`, on the curved objects and the plane's far views;
docs/builtins.md, "A select of a sawtooth comparison").
"""

from __future__ import annotations

from collections.abc import Callable

import bandlimit.ir as ir
from bandlimit.analysis.candidates import COMPARISONS, Site, condition_leaves
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext
from bandlimit.rewrite.normalize import indicator
from bandlimit.rewrite.spelling import is_uniform, pulse

Probability = Callable[[Site, Node], Node]  # the select's own: a condition's band-limited P


def _float_comparisons(cond: Node) -> bool:
    """A condition `probability` can take: float comparisons joined by && || ! — an equality
    only where it is a pulse's indicator (`row == 1.0` of a 0/1 row) — not a bool variable,
    constant or select (a loop's `break` flag is one)."""
    return all(c.op in COMPARISONS and c.args[0].type.scalar == "float"
               or c.op in (Op.EQ, Op.NE) and indicator(c) is not None
               for c in condition_leaves(cond))


def pulse_probability(ctx: RewriteContext, site: Site, cond: Node,
                      probability: Probability) -> Node | None:
    """The probability of a comparison that is a pulse train; of a uniform edge against a
    select of such values, the select's blend of theirs by its own condition's probability."""
    if (not ctx.options.patterns or cond.op not in COMPARISONS | {Op.EQ, Op.NE}
            or cond.args[0].type != ir.FLOAT):
        return None  # (an arm's comparison of constants folds to a bool constant)
    found = indicator(cond)
    if found is not None:
        return indicator_mean(ctx, site, found)
    for i, side in enumerate(cond.args):
        other = cond.args[1 - i]
        if (side.op != Op.SELECT or not is_uniform(other)
                or not _float_comparisons(side.args[0])):
            continue
        arms = [ir.binary(cond.op, *((a, other) if i == 0 else (other, a)))
                for a in side.args[1:]]
        arm_p = [pulse_probability(ctx, site, a, probability) for a in arms]
        if arm_p[0] is None or arm_p[1] is None:
            return None
        weight = probability(site, side.args[0])
        return ir.add(arm_p[1], ir.mul(ir.sub(arm_p[0], arm_p[1]), weight))
    return None


def indicator_mean(ctx: RewriteContext, site: Site, s: Node) -> Node | None:
    """The band-limited mean of an indicator `normalize.indicator` built: pulse trains, their
    complements, sums and products (factors' means multiplied), constants."""
    found = pulse(s)
    if found is not None and found.fract.op == Op.CALL and s.type == ir.FLOAT:
        (u,) = found.fract.args
        w = ctx.width(u, site)
        if w.op == Op.CONST and not any(w.attr):  # a hash's fract: the plain step's path
            return None
        u_new, c_new = ctx.rebuilt(u), ctx.rebuilt(found.edge)
        lower = ctx.helper("pulsetrain", ir.FLOAT, [u_new, c_new], w, u_new, site)
        return ir.sub(ir.fconst(1.0), lower) if found.upper else lower
    if s.op == Op.CONST:
        return s
    if s.op in (Op.ADD, Op.SUB, Op.MUL) and s.type == ir.FLOAT:
        parts = [indicator_mean(ctx, site, a) for a in s.args]
        if parts[0] is None or parts[1] is None:
            return None
        return ir.binary(s.op, parts[0], parts[1])
    return None
