"""The variance model of distances and SDF combinators (issue 14, item 3): kernel variances of
`length`, `distance`, `dot(q, q)`, `abs` and two-argument `min`/`max` of modelled nodes.

`moments.py` models polynomials of one fract, sums, squares and square roots; a dot or circle
written `length(fract(p) − 0.5)` or `dot(q, q)` had no model, so the step or smoothstep taking
it kept the envelope's footprint, which grows without bound in the far field while the distance
stays within [0, √2/2]. Here, for a vector `q` whose variance the model has (componentwise):

- **Squared distance** `D = dot(q, q) = Σ q_i²`: `E[D] = Σ (m_i² + v_i)` (exact for any
  distribution) and `Var D = Σ Var(q_i²)`: exact for polynomials of one fract (`q_i²` is one
  of degree ≤ 4), Gaussian `4m²v + 2v²` otherwise; the components are independent, as in the
  rest of the model.
- **Distance** `L = length(q) = √D` (`distance(a, b)` is `length(a − b)`): D is matched to a
  gamma distribution of the same mean and variance (Patnaik), so `E[L] = √E[D]·r(k)`,
  `k = E[D]²/Var D`, `r(k) = Γ(k + ½)/(Γ(k)√k)` (`bl_sqrt_mean`), and `Var L = E[D] − E[L]²`
  (`bl_sqrt_var`, as `E[D](1 − r²)` of the fit: no cancellation for a narrow D):
  exact for a centred isotropic 2D Gaussian (Rayleigh) and for large k; far from the dots, for
  `q = fract(p) − ½`, E[L] = 0.388 against the true 0.383.
- **Folded normal** `abs(x)` (rings, outlines): `E|X| = bl_abs(m, s)`, `Var|X| = m² + v − E|X|²`.
- **Clark 1961** `max(a, b)`, `min(a, b)` (intersections, unions): with `θ² = v_a + v_b`,
  `α = (m_a − m_b)/θ`, `E[max²] = (m_a² + v_a)Φ(α) + (m_b² + v_b)Φ(−α) + (m_a + m_b)θφ(α)` and
  `E[max] = max(m_a, m_b) + kink(m_a − m_b, θ)`; min(a, b) = −max(−a, −b). The moments are taken
  about `max(m_a, m_b)` (the variance does not change), so float32 does not cancel them.

A node none of whose arguments the model has keeps the footprint (None): affine distances and
SDFs change nothing here, where the footprint is already exact to first order.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.ops import Op

if TYPE_CHECKING:
    from bandlimit.rewrite.moments import Moments

# the calls whose variance this module models (moments.py asks about their arguments first)
DISTANCE_CALLS = frozenset({"length", "distance", "dot", "abs", "min", "max"})
SQRT_MEAN_HELPER = "bl_sqrt_mean"
SQRT_VAR_HELPER = "bl_sqrt_var"


def distance_variance(model: Moments, n: Node) -> Node | None:
    """The modelled kernel variance of call `n`, or None where there is no model."""
    if n.op != Op.CALL or n.attr not in DISTANCE_CALLS:
        return None
    if n.attr == "length":
        return _length_variance(model, n.args[0])
    if n.attr == "distance" and n.args[0].type == n.args[1].type:
        return _length_variance(model, ir.sub(n.args[0], n.args[1]))
    if n.attr == "dot" and n.args[0] == n.args[1]:
        found = squared_distance(model, n.args[0])
        return None if found is None else found[1]
    if n.attr == "abs":
        return _folded(model, n.args[0])
    if n.attr in ("min", "max") and len(n.args) == 2 and n.args[0].type == n.args[1].type == n.type:
        return _clark(model, n.args[0], n.args[1], n.attr == "max")
    return None


def mean_of(model: Moments, x: Node) -> Node:
    """The kernel mean of original (or over-original) node `x`: the exact polynomial mean where
    it is one, else its rewrite (the band-limited value where its sites are on)."""
    poly = model.poly(x)
    return model.mean(poly) if poly is not None else model.lim.rebuilt(x)


def _total(x: Node) -> Node:
    """Σ of a vector's components (a float stays)."""
    return x if x.type == ir.FLOAT else ir.call("dot", [x, ir.const(1.0, x.type)])


def squared_distance(model: Moments, q: Node) -> tuple[Node, Node] | None:
    """(E[D], Var D) of `D = dot(q, q)`, or None where the model has no variance of `q`."""
    v = model.variance(q)
    if v is None:
        return None
    m = mean_of(model, q)
    ed = ir.add(_total(ir.mul(m, m)), _total(v))
    if q.type.is_vector and model.poly(q) is None:
        # componentwise: `fract(p) + vec2(0.0, 0.05)` is a polynomial in each component
        square = ir.construct(q.type, [_square_variance(model, ir.component(q, c),
                                                        ir.component(m, c), ir.component(v, c))
                                       for c in range(q.type.n)])
    else:
        square = _square_variance(model, q, m, v)
    return ed, _total(square)


def _square_variance(model: Moments, q: Node, m: Node, v: Node) -> Node:
    """Var(q²): exact for a fract polynomial; the model's square of any other node takes it
    from the rewrite, which a built `a − b` (distance) is not part of: Gaussian, 4m²v + 2v²."""
    square = model.variance(ir.mul(q, q)) if model.poly(q) is not None else None
    if square is None:
        square = ir.add(ir.mul(ir.fconst(4.0), ir.mul(ir.mul(m, m), v)),
                        ir.mul(ir.fconst(2.0), ir.mul(v, v)))
    return square


def _length_variance(model: Moments, q: Node) -> Node | None:
    """Var L = E[D] − E[L]², as `bl_sqrt_var` writes it without the cancellation."""
    found = squared_distance(model, q)
    return None if found is None else ir.helper(SQRT_VAR_HELPER, ir.FLOAT, list(found))


def _folded(model: Moments, x: Node) -> Node | None:
    """Var|X| = m² + v − E|X|², X ~ N(m, v) (the folded normal)."""
    v = model.variance(x)
    if v is None:
        return None
    m = mean_of(model, x)
    mean_abs = ir.helper("bl_abs", x.type, [m, ir.call("sqrt", [v])])
    excess = ir.sub(ir.add(ir.mul(m, m), v), ir.mul(mean_abs, mean_abs))
    return ir.call("max", [excess, ir.const(0.0, x.type)])


def _clark(model: Moments, a: Node, b: Node, is_max: bool) -> Node | None:
    """Var max(A, B) (Clark 1961, independent A and B), or of min as −max(−A, −B)."""
    va, vb = model.variance(a), model.variance(b)
    if va is None and vb is None:
        return None
    va = va if va is not None else _footprint_variance(model, a)
    vb = vb if vb is not None else _footprint_variance(model, b)
    ma, mb = mean_of(model, a), mean_of(model, b)
    if not is_max:
        ma, mb = ir.neg(ma), ir.neg(mb)
    top = ir.call("max", [ma, mb])  # moments about it: no float32 cancellation
    ma, mb = ir.sub(ma, top), ir.sub(mb, top)
    theta = ir.call("sqrt", [ir.add(va, vb)])
    z = ir.helper("bl_zscore", a.type, [ir.sub(ma, mb), theta])
    pa = ir.helper("bl_normcdf", a.type, [z])
    pb = ir.helper("bl_normcdf", a.type, [ir.neg(z)])
    density = ir.mul(theta, ir.helper("bl_normpdf", a.type, [z]))
    first = ir.add(ir.add(ir.mul(ma, pa), ir.mul(mb, pb)), density)
    second = ir.add(ir.add(ir.mul(ir.add(ir.mul(ma, ma), va), pa),
                           ir.mul(ir.add(ir.mul(mb, mb), vb), pb)),
                    ir.mul(ir.add(ma, mb), density))
    return ir.call("max", [ir.sub(second, ir.mul(first, first)), ir.const(0.0, a.type)])


def _footprint_variance(model: Moments, x: Node) -> Node:
    """The footprint's variance of an unmodelled argument (0 for a uniform one)."""
    if not model.lim.varies(x):
        return ir.const(0.0, x.type)
    w = model.lim.footprint.width(x)
    w2 = ir.mul(w, w)
    return w2 if w2.type == x.type else ir.construct(x.type, [w2])
