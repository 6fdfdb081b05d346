"""Forward-mode screen-space derivatives of IR nodes, as IR nodes (dual numbers).

`Derivatives(seed)` differentiates along one screen axis: `seed` maps each input node to its
derivative along that axis (`dpdx` or `dpdy`), or to None for a node held constant.
`of(node)` returns d node / d axis, or None when it is identically zero. Discontinuous built-ins
propagate the slope of their smooth envelope (DESIGN §3): `floor ceil round trunc fract mod` have
slope 1, `step` and `sign` take the average of their inputs' derivatives, so that a footprint keeps
flowing through them. Only float-typed nodes have derivatives; integers and bools are piecewise
constant, and so are hash outputs (`fract(x * 43758.5453)`, `lattice.hash_input`): their slope is
noise, not a footprint.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import bandlimit.ir as ir
from bandlimit.analysis.lattice import hash_input
from bandlimit.ir import Node
from bandlimit.ir.build import BRANCH, branch
from bandlimit.ir.node import unvisited
from bandlimit.ir.ops import Op

Rule = Callable[["Derivatives", Node, list["Node | None"]], "Node | None"]

ENVELOPE_SLOPE_ONE = frozenset({"floor", "ceil", "round", "roundEven", "trunc", "fract", "mod"})
AVERAGE_OF_INPUTS = frozenset({"step", "sign"})
PIECEWISE_CONSTANT = frozenset({"floor", "ceil", "round", "roundEven", "trunc", "step", "sign"})
NO_DERIVATIVE = frozenset({
    "dFdx", "dFdy", "fwidth", "texture", "textureLod", "textureGrad", "texelFetch", "textureSize",
    "floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat",
})


def zero_like(node: Node) -> Node:
    return ir.const(0.0, node.type)


def broadcast(d: Node, ty: ir.Type) -> Node:
    """A scalar derivative widened to a vector type (GLSL's scalar-vector broadcast)."""
    return d if d.type == ty else ir.construct(ty, [d])


def _f(x: float, like: Node) -> Node:
    return ir.const(x, like.type.with_scalar("float")) if like.type.is_scalar else ir.fconst(x)


def _sum(terms: list[Node | None], ty: ir.Type) -> Node | None:
    out: Node | None = None
    for t in terms:
        if t is None:
            continue
        t = broadcast(t, ty) if t.type != ty and ty.is_vector and t.type.is_scalar else t
        out = t if out is None else ir.add(out, t)
    return out


def average(ds: list[Node | None], ty: ir.Type) -> Node | None:
    """The mean of the present values, scalars broadcast to `ty` (None when none is present)."""
    present = [broadcast(d, ty) if d.type != ty else d for d in ds if d is not None]
    if not present:
        return None
    total = present[0]
    for d in present[1:]:
        total = ir.add(total, d)
    return total if len(present) == 1 else ir.mul(total, ir.fconst(1.0 / len(present)))


HelperChain = Callable[[Node], "tuple[Node, Node] | None"]


class Derivatives:
    """Memoized forward-mode differentiation along one screen axis.

    `envelope=False` gives the derivative almost everywhere instead of the smooth envelope's
    (floor-like built-ins and `step` have slope 0, `fract` and `mod` slope 1): the covariance
    of band-limited factors needs the slope of the value itself. `helper_chain(node)` returns,
    for a band-limited helper call, `(d helper / d u, u)` with `u` its smoothed argument.
    """

    def __init__(self, seed: Mapping[Node, Node | None], envelope: bool = True,
                 helper_chain: HelperChain | None = None) -> None:
        self.memo: dict[Node, Node | None] = dict(seed)
        self.envelope = envelope
        self.helper_chain = helper_chain

    def of(self, root: Node) -> Node | None:
        for node in unvisited(root, self.memo):
            if node not in self.memo:  # a helper's chain rule may have filled it meanwhile
                self.memo[node] = self._differentiate(node)
        return self.memo[root]

    def _differentiate(self, n: Node) -> Node | None:
        if n.type.scalar != "float" or n.op in (Op.CONST, Op.UNIFORM, Op.INPUT):
            return None
        if n.op == Op.HELPER:
            recipe = self.helper_chain(n) if self.helper_chain else None
            if recipe is None:
                return None
            factor, inner = recipe
            d_inner = self.of(inner)
            return ir.mul(factor, d_inner) if d_inner is not None else None
        if not self.envelope and n.op == Op.CALL and n.attr in PIECEWISE_CONSTANT:
            return None
        if n.op == Op.CALL and hash_input(n) is not None:
            return None
        if self.envelope and _is_fract_idiom(n):
            return self.of(n.args[0])  # x − floor(x) is fract(x): slope 1, not 1 − 1
        ds = [self.memo.get(a) if a.type.scalar == "float" else None for a in n.args]
        if all(d is None for d in ds):
            return None
        rule = _RULES.get(n.op)
        if rule is not None:
            return rule(self, n, ds)
        if n.op == Op.CALL:
            return _call(n, ds)
        return None


def _is_fract_idiom(n: Node) -> bool:
    a, b = (n.args + (None, None))[:2] if n.op == Op.SUB else (None, None)
    return (a is not None and b is not None and b.op == Op.CALL and b.attr == "floor"
            and b.args[0] is a)


def _zeros(n: Node, ds: list[Node | None]) -> list[Node]:
    return [d if d is not None else zero_like(a) for a, d in zip(n.args, ds)]


def _construct(_: Derivatives, n: Node, ds: list[Node | None]) -> Node | None:
    parts = [d if d is not None else ir.const(0.0, a.type.with_scalar("float"))
             for a, d in zip(n.args, ds)]
    if any(a.type.scalar != "float" for a in n.args):
        # int/bool parts are piecewise constant: their derivative is zero of the same shape.
        parts = [p if a.type.scalar == "float" else ir.const(0.0, a.type.with_scalar("float"))
                 for a, p in zip(n.args, parts)]
    return ir.construct(n.type, parts)


def _mul(_: Derivatives, n: Node, ds: list[Node | None]) -> Node | None:
    (a, b), (da, db) = n.args, ds
    return _sum([ir.mul(da, b) if da is not None else None,
                 ir.mul(a, db) if db is not None else None], n.type)


def _div(_: Derivatives, n: Node, ds: list[Node | None]) -> Node | None:
    b, (da, db) = n.args[1], ds
    first = ir.div(da, b) if da is not None else None
    second = ir.neg(ir.div(ir.mul(n, db), b)) if db is not None else None
    return _sum([first, second], n.type)


def _select(_: Derivatives, n: Node, ds: list[Node | None]) -> Node | None:
    da, db = ds[1], ds[2]
    a, b = n.args[1], n.args[2]
    pick = branch if n.attr == BRANCH else ir.select  # a skipped arm's slope is skipped too
    return pick(n.args[0], da if da is not None else zero_like(a),
                db if db is not None else zero_like(b))


_RULES: dict[str, Rule] = {
    "neg": lambda _, n, ds: ir.neg(ds[0]) if ds[0] is not None else None,
    "add": lambda _, n, ds: _sum(ds, n.type),
    "sub": lambda _, n, ds: _sum([ds[0], ir.neg(ds[1]) if ds[1] is not None else None], n.type),
    "mul": _mul,
    "div": _div,
    "swizzle": lambda _, n, ds: ir.swizzle(ds[0], n.attr) if ds[0] is not None else None,
    "index": lambda _, n, ds: ir.index(ds[0], n.args[1]) if ds[0] is not None else None,
    "construct": _construct,
    "select": _select,
}


def _call(n: Node, ds: list[Node | None]) -> Node | None:
    name, args = n.attr, n.args
    if name in NO_DERIVATIVE:
        return None
    if name in ENVELOPE_SLOPE_ONE:
        return ds[0]
    if name in AVERAGE_OF_INPUTS:
        return average(ds, n.type)
    d0 = ds[0]
    x = args[0]
    chain = _CHAIN.get(name)
    if chain is not None and d0 is not None and len(args) == 1:
        return ir.mul(chain(x, n), d0)
    full = _MULTI.get(name)
    if full is not None:
        return full(n, _zeros(n, ds))
    return average(ds, n.type) if all(a.type == n.type or a.type.is_scalar for a in args) else None


def _positive(x: Node) -> Node:
    """A divisor that is 0 where the slope of sqrt/length/asin/acos is infinite, kept finite:
    the footprint there becomes large, never inf (inf·0 would make the whole pixel NaN; at
    |x| = 1 of a saturated `asin(clamp(x, -1, 1))` the clamp's slope is 0, so the product is 0)."""
    return ir.call("max", [x, _f(1e-30, x)])


def _c(name: str, *args: Node) -> Node:
    return ir.call(name, list(args))


# d f(x) / dx for one-argument built-ins, given x and f(x).
_CHAIN: dict[str, Callable[[Node, Node], Node]] = {
    "sin": lambda x, fx: _c("cos", x),
    "cos": lambda x, fx: ir.neg(_c("sin", x)),
    "tan": lambda x, fx: ir.add(_f(1.0, x), ir.mul(fx, fx)),
    "exp": lambda x, fx: fx,
    "exp2": lambda x, fx: ir.mul(fx, _f(0.6931471805599453, x)),
    "log": lambda x, fx: ir.div(_f(1.0, x), x),
    "log2": lambda x, fx: ir.div(_f(1.4426950408889634, x), x),
    "sqrt": lambda x, fx: ir.div(_f(0.5, x), _positive(fx)),
    "inversesqrt": lambda x, fx: ir.mul(_f(-0.5, x), ir.div(fx, x)),
    "abs": lambda x, fx: _c("sign", x),
    "radians": lambda x, fx: _f(0.017453292519943295, x),
    "degrees": lambda x, fx: _f(57.29577951308232, x),
    "asin": lambda x, fx: _c("inversesqrt", _positive(ir.sub(_f(1.0, x), ir.mul(x, x)))),
    "acos": lambda x, fx: ir.neg(_c("inversesqrt", _positive(ir.sub(_f(1.0, x), ir.mul(x, x))))),
    "atan": lambda x, fx: ir.div(_f(1.0, x), ir.add(_f(1.0, x), ir.mul(x, x))),
    "sinh": lambda x, fx: _c("cosh", x),
    "cosh": lambda x, fx: _c("sinh", x),
    "tanh": lambda x, fx: ir.sub(_f(1.0, x), ir.mul(fx, fx)),
}


def _lt(a: Node, b: Node) -> Node:
    return ir.binary("lt", a, b)


def _pick(cond_fn: Callable[[Node, Node], Node], a: Node, b: Node, da: Node, db: Node,
          ty: ir.Type) -> Node:
    """Componentwise select of da/db by a scalar comparison per component."""
    if ty.is_scalar:
        return ir.select(cond_fn(a, b), da, db)
    comps = [ir.select(cond_fn(ir.component(a, i), ir.component(b, i)),
                       ir.component(da, i), ir.component(db, i)) for i in range(ty.n)]
    return ir.construct(ty, comps)


def _widen(x: Node, ty: ir.Type) -> Node:
    return broadcast(x, ty) if x.type != ty else x


def _min_max(n: Node, d: list[Node]) -> Node:
    a, b = (_widen(x, n.type) for x in n.args)
    da, db = (_widen(x, n.type) for x in d)
    if n.attr == "min":
        return _pick(_lt, a, b, da, db, n.type)
    return _pick(_lt, b, a, da, db, n.type)


def _clamp(n: Node, d: list[Node]) -> Node:
    x, lo, hi = (_widen(a, n.type) for a in n.args)
    dx, dlo, dhi = (_widen(a, n.type) for a in d)
    inner = _pick(_lt, hi, x, dhi, dx, n.type)  # min(x, hi)
    return _pick(_lt, x, lo, dlo, inner, n.type)  # max(., lo)


def _mix(n: Node, d: list[Node]) -> Node:
    a, b, t = n.args
    da, db, dt = d
    if t.type.scalar == "bool":
        return ir.call("mix", [da, db, t])
    one = _f(1.0, t)
    return ir.add(ir.add(ir.mul(da, ir.sub(one, t)), ir.mul(db, t)), ir.mul(ir.sub(b, a), dt))


def _smoothstep(n: Node, d: list[Node]) -> Node:
    e0, e1, x = (_widen(a, n.type) for a in n.args)
    de0, de1, dx = (_widen(a, n.type) for a in d)
    span = ir.sub(e1, e0)
    t = ir.call("clamp", [ir.div(ir.sub(x, e0), span), _f(0.0, n), _f(1.0, n)])
    dt_dx = ir.div(ir.sub(dx, de0), span)
    return ir.mul(ir.mul(ir.mul(_f(6.0, n), t), ir.sub(_f(1.0, n), t)), dt_dx)


def _pow(n: Node, d: list[Node]) -> Node:
    a, b = n.args
    da, db = d
    first = ir.mul(ir.mul(b, ir.call("pow", [a, ir.sub(b, _f(1.0, b))])), da)
    if db.op == Op.CONST and not any(db.attr):
        return first
    return ir.add(first, ir.mul(ir.mul(ir.call("log", [a]), n), db))


def _dot(n: Node, d: list[Node]) -> Node:
    a, b = n.args
    da, db = d
    return ir.add(ir.call("dot", [da, b]), ir.call("dot", [a, db]))


def _length(n: Node, d: list[Node]) -> Node:
    v, dv = n.args[0], d[0]
    return ir.div(ir.call("dot", [v, dv]) if v.type.is_vector else ir.mul(v, dv), _positive(n))


def _distance(n: Node, d: list[Node]) -> Node:
    diff = ir.sub(n.args[0], n.args[1])
    ddiff = ir.sub(d[0], d[1])
    return ir.div(ir.call("dot", [diff, ddiff]) if diff.type.is_vector else ir.mul(diff, ddiff),
                  _positive(n))


def _normalize(n: Node, d: list[Node]) -> Node:
    v, dv = n.args[0], d[0]
    length = ir.call("length", [v])
    return ir.div(ir.sub(dv, ir.mul(n, ir.call("dot", [n, dv]))), _positive(length))


def _atan2(n: Node, d: list[Node]) -> Node:
    y, x = n.args
    dy, dx = d
    # 0/0 at the origin (atan(0, 0) is 0 in GLSL): the slope there counts as 0, not NaN
    return ir.div(ir.sub(ir.mul(x, dy), ir.mul(y, dx)),
                  _positive(ir.add(ir.mul(x, x), ir.mul(y, y))))


def _cross(n: Node, d: list[Node]) -> Node:
    a, b = n.args
    da, db = d
    return ir.add(ir.call("cross", [da, b]), ir.call("cross", [a, db]))


_MULTI: dict[str, Callable[[Node, list[Node]], Node]] = {
    "min": _min_max, "max": _min_max, "clamp": _clamp, "mix": _mix, "smoothstep": _smoothstep,
    "pow": _pow, "dot": _dot, "length": _length, "distance": _distance, "normalize": _normalize,
    "cross": _cross,
}


def _atan_dispatch(n: Node, d: list[Node]) -> Node:
    return _atan2(n, d)


_MULTI["atan"] = _atan_dispatch  # the two-argument form; the one-argument form is in _CHAIN
