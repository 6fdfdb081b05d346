"""The variance model: pixel-kernel means and variances of expressions built on `fract`.

A site's width `w` is the standard deviation of its argument under the pixel kernel. For an
affine argument the footprint (`σ·|∇a|`) is exactly that; for an argument built on a periodic
function it is not: `fract(u)` stays in [0, 1) however wide the footprint, its variance tends
to 1/12, while its envelope slope (1) makes `σ·|∇fract(u)|` grow without bound. Composing on the
envelope therefore over-blurs everything downstream in the far field — the paper's circles
(`step(ss² + tt², r²)` with `ss = fract(u) − ½`) drift from the true 0.63 grey to 0.5.

This model tracks the actual distribution where it can, exactly or by a stated approximation:

- **Polynomials of one fract** (`Poly`): a node that is a polynomial of degree ≤ 4 in
  `f = fract(u)` (sums, products, constant scales, swizzles of it) has the exact kernel mean
  `Σ c_k E[f^k]` (E[fract(X)^k] for X ~ N(u, w²), w the footprint of `u`: the rules `fract`,
  `fract_sq`, `fract_cube`, `fract_pow4`, computed together by `bl_fract_moments`); of degree
  ≤ 2 it also has its exact variance `E[P²] − E[P]²`.
- **Sums** of modelled nodes and anything else: variances add (the terms are treated as
  independent: in the far field, where the model matters, `fract(10x)` and `fract(10y)` are;
  the first-order covariance term changed nothing measurable on the circles).
- **Squares** of a modelled node that is no polynomial: Gaussian moments, `E[a²] = m² + v`,
  `Var(a²) = 4m²v + 2v²`.
- **Constant scales** and negation: `c²·v`.
- **Square roots** of a modelled node (distances): `v/4m` to first order about its mean `m`,
  capped at `m` (Var √a ≤ E[a]).
- **Distances and SDF combinators** of modelled nodes — `length`, `distance`, `dot(q, q)`,
  `abs`, two-argument `min`/`max`: `distance_moments.py`.
- **Lattice-noise sites**: the variance their fade removes, `σ²(1 − a²)` about the faded
  value (`noise.residual_variance`), so that `abs` and squares of a faded octave (ridged and
  turbulence fBm) keep its spread: `E|n| ≈ σ√(2/π)`, not `|m|`.
- **`cos`, `sin` of a function of an angle** (`atan(y, x)`): the exact Gaussian variance,
  bounded by ½ however wide the footprint (`polar.py`).

Nodes with no `fract` polynomial or noise site under them have no model here (`variance`
returns None) and keep the footprint: nothing changes for affine arguments. The model
describes the original function's distribution, so it does not depend on which sites are
switched on; a site's own coefficient scales the width it takes from it
(`RewriteContext.width`).
"""

from __future__ import annotations

from collections.abc import Sequence

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.node import demanded
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext
from bandlimit.rewrite.distance_moments import DISTANCE_CALLS, distance_variance
from bandlimit.rewrite.polar import ANGLE_CALLS, angle_variance
from bandlimit.rewrite.polynomials import MAX_DEGREE, FractPolynomials, Poly

__all__ = ["CHEAP_MOMENTS_HELPER", "MAX_DEGREE", "MOMENTS_HELPER", "MOMENT_RULES", "Moments",
           "Poly"]

# The rules of E[fract(X)^k] by power k (what the exactness table records), and the helper that
# computes all four at once.
MOMENT_RULES: tuple[str, ...] = ("fract", "fract_sq", "fract_cube", "fract_pow4")
MOMENTS_HELPER = "bl_fract_moments"
# the same four under the capped box of the cheap forms (the error–cost search's cheap model)
CHEAP_MOMENTS_HELPER = "bl_fract_moments_cheap"
assert len(MOMENT_RULES) == MAX_DEGREE


class Moments:
    """Kernel means and variances of original nodes, built as IR over the rewrite; `polys` is
    the polynomial side table of the analyses (`polynomials.py`). `cheap`: the moments of
    fract under the cheap forms' capped box (`bl_fract_moments_cheap`, no exp, no branch)
    instead of the Gaussian's, for the error–cost search's `cheap_model` sites."""

    def __init__(self, ctx: RewriteContext, polys: FractPolynomials, cheap: bool = False):
        self.lim = ctx
        self.polys = polys
        self.cheap = cheap
        self._variance: dict[Node, Node | None] = {}
        self._powers: dict[tuple[Node, Node], Node] = {}

    def poly(self, n: Node) -> Poly | None:
        return self.polys.poly(n)

    # -- kernel moments -----------------------------------------------------------------------
    def power_mean(self, source: Node, k: int, w: Node) -> Node:
        """E[fract(X)^k], X ~ N(u, w²), for the original argument `source` (componentwise)."""
        return ir.swizzle(self.powers(source, w), (k - 1,)) if source.type == ir.FLOAT else \
            ir.construct(source.type,
                         [ir.swizzle(self.powers(ir.component(source, c), ir.component(w, c)),
                                     (k - 1,))
                                       for c in range(source.type.n)])

    def powers(self, source: Node, w: Node) -> Node:
        """`bl_fract_moments(u, w)`: the vec4 of E[fract(X)^k], k = 1..4, of a float source, with
        its slope d/du E[f^k] = k·E[f^(k−1)] − comb(u, w) (each unit jump drops f^k by 1) for
        the derivatives that covariance terms take of it. Cheap: the box's moments, whose comb
        (jumps inside the box over its width) is 1 − bl_fract_cheap_dx."""
        key = (source, w)
        if key not in self._powers:
            u = self.lim.rebuilt(source)
            if self.cheap:
                moments = ir.helper(CHEAP_MOMENTS_HELPER, ir.VEC4, [u, w])
                comb = ir.sub(ir.fconst(1.0), ir.helper("bl_fract_cheap_dx", ir.FLOAT, [u, w]))
            else:
                moments = ir.helper(MOMENTS_HELPER, ir.VEC4, [u, w])
                comb = ir.helper("bl_comb", ir.FLOAT, [u, w])
            lower = ir.construct(ir.VEC4, [ir.fconst(1.0), ir.swizzle(moments, (0, 1, 2))])
            slope = ir.sub(ir.mul(ir.const((1.0, 2.0, 3.0, 4.0), ir.VEC4), lower),
                           ir.construct(ir.VEC4, [comb]))
            self.lim.chain_rule(moments, slope, u)
            self._powers[key] = moments
        return self._powers[key]

    def mean(self, poly: Poly) -> Node:
        """Σ c_k E[f^k] over the footprint of the fract's argument."""
        w = self._source_width(poly.source)
        terms = [(c, self.power_mean(poly.source, k, w))
                 for k, c in enumerate(poly.coeffs) if k and c]
        if poly.coeffs[0] or not terms:
            terms.append((poly.coeffs[0], ir.const(1.0, poly.source.type)))
        return _linear(terms)

    def _source_width(self, source: Node) -> Node:
        """The footprint of a fract's argument; of a component `u.x`, the component of u's
        (the same value), so that the moments of one fract share one `bl_fract_moments` call
        whether they were asked for through the vector or through one component."""
        if source.op == Op.SWIZZLE:
            whole = self.lim.footprint.width(source.args[0])
            if whole.type == source.args[0].type:
                return ir.swizzle(whole, source.attr)
        return self.lim.footprint.width(source)

    def variance(self, n: Node) -> Node | None:
        """The modelled kernel variance of original node `n`, or None where there is no model."""
        if n not in self._variance:
            # the nodes `_variance_of` asks about first, so that it finds them memoized: no
            # recursion down a long sum
            for m in demanded(n, self._variance, self._asks):
                self._variance[m] = self._variance_of(m)
        return self._variance[n]

    def _asks(self, n: Node) -> tuple[Node, ...]:
        """The nodes whose variance `_variance_of(n)` takes (a superset is harmless: the memo
        is a function of the original node alone)."""
        if self.poly(n) is not None or n.type.scalar != "float" or n.type.is_array \
                or n.type.is_matrix or len(n.args) not in (1, 2):
            return ()
        if n.op == Op.NEG or (n.op == Op.CALL and n.attr == "sqrt"):
            return n.args[:1]
        if n.op == Op.CALL and n.attr in DISTANCE_CALLS | ANGLE_CALLS:
            return n.args
        if n.op in (Op.ADD, Op.SUB):
            return n.args if len(n.args) == 2 else ()
        if n.op in (Op.MUL, Op.DIV) and len(n.args) == 2:
            a, b = n.args
            if n.op == Op.MUL and a == b:
                return (a,)
            pairs = ((a, b), (b, a)) if n.op == Op.MUL else ((a, b),)
            return tuple(x for x, c in pairs
                         if x.type == n.type and ir.splat_value(c) is not None)
        return ()

    def _variance_of(self, n: Node) -> Node | None:
        poly = self.poly(n)
        if poly is not None:
            if poly.degree == 0:
                return ir.const(0.0, n.type)
            if 2 * poly.degree > MAX_DEGREE:
                return None
            m = self.mean(poly)
            return ir.call("max", [ir.sub(self.mean(poly.times(poly)), ir.mul(m, m)),
                                   ir.const(0.0, n.type)])
        if n.type.scalar != "float" or n.type.is_array or n.type.is_matrix:
            return None
        noise = self.lim.noise_variance(n)
        if noise is not None:
            return noise
        if n.op == Op.NEG:
            return self.variance(n.args[0])
        if n.op in (Op.ADD, Op.SUB) and len(n.args) == 2:
            parts = [self.variance(a) for a in n.args]
            if all(p is None for p in parts):
                return None
            terms = [p if p is not None else self._first_order(a, n.type)
                     for p, a in zip(parts, n.args, strict=True)
                     if p is not None or self.lim.varies(a)]
            return _linear([(1.0, t) for t in terms])
        if n.op in (Op.MUL, Op.DIV) and len(n.args) == 2:
            return self._scaled_or_square(n)
        if n.op == Op.CALL and n.attr == "sqrt":
            return self._sqrt(n.args[0])
        found = distance_variance(self, n)  # length, dot, abs, min, max (distance_moments.py)
        return found if found is not None else angle_variance(self, n)  # cos, sin (polar.py)

    def _sqrt(self, a: Node) -> Node | None:
        """Var √a ≈ v / 4m (first order about the mean m of a ≥ 0), and never above m itself,
        since Var √a = E[a] − (E√a)² ≤ E[a]: bounded where the mean nears 0."""
        v = self.variance(a)
        if v is None:
            return None
        m = ir.call("max", [self.lim.rewritten(a), ir.const(0.0, a.type)])
        linear = ir.div(v, ir.mul(ir.fconst(4.0), ir.call("max", [m, ir.const(1e-30, a.type)])))
        return ir.call("min", [linear, m])

    def _scaled_or_square(self, n: Node) -> Node | None:
        a, b = n.args
        if n.op == Op.MUL and a == b:
            v = self.variance(a)
            if v is None:
                return None
            m = self.lim.rewritten(a)
            four = ir.mul(ir.fconst(4.0), ir.mul(ir.mul(m, m), v))
            return ir.add(four, ir.mul(ir.fconst(2.0), ir.mul(v, v)))
        for x, c in ((a, b), (b, a)) if n.op == Op.MUL else ((a, b),):
            value = ir.splat_value(c)
            v = self.variance(x) if value is not None and x.type == n.type else None
            if v is not None and value is not None:
                scale = value if n.op == Op.MUL else 1.0 / value if value != 0.0 else None
                return None if scale is None else ir.mul(v, ir.fconst(scale * scale))
        return None

    def _first_order(self, n: Node, ty: ir.Type) -> Node:
        w = self.lim.footprint.width(n)
        w2 = ir.mul(w, w)
        return w2 if w2.type == ty else ir.construct(ty, [w2])

    # -- what the sites use ------------------------------------------------------------------
    def square_mean(self, a: Node, b: Node) -> Node | None:
        """E[a·b] for a product site, when the model has it: exact for polynomials of one
        fract, `m² + v` for the square of another modelled node; None otherwise. There is no
        width to tune: the exact mean shares its `bl_fract_moments` call with the variances that
        later sites take their widths from, which a scaled width would duplicate."""
        pa, pb = self.poly(a), self.poly(b)
        if pa is not None and pb is not None and pa.source == pb.source \
                and pa.degree + pb.degree <= MAX_DEGREE and pa.degree > 0 and pb.degree > 0:
            return self.mean(pa.times(pb))
        if a == b and pa is None:
            v = self.variance(a)
            if v is not None:
                m = self.lim.rewritten(a)
                return ir.add(ir.mul(m, m), v)
        return None

    def spread(self, n: Node) -> Node | None:
        """The modelled standard deviation of original node `n` (None: use the footprint)."""
        v = self.variance(n)
        return None if v is None else ir.call("sqrt", [v])


def _linear(terms: Sequence[tuple[float, Node]]) -> Node:
    """Σ c·x, written without multiplications by ±1 (the emitted GLSL stays readable)."""
    total: Node | None = None
    for c, x in terms:
        scaled = x if abs(c) == 1.0 else ir.mul(ir.fconst(abs(c)), x)  # folds c·constant
        if total is None:
            total = scaled if c > 0 else ir.neg(scaled)
        else:
            total = ir.add(total, scaled) if c > 0 else ir.sub(total, scaled)
    assert total is not None
    return total
