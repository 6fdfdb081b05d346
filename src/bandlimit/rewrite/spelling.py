"""Views that see one meaning through many spellings (the normalisation of `normalize.py`).

Each view reads an expression of the IR as a known shape, or returns None:

- `affine(n)`: `n = k·base + m` for float constants `k ≠ 0`, `m` (peeling `+ − * /` by
  constants and `neg`): `fract(x) * 2.0 - 1.0` is `2·fract(x) − 1`;
- `sawtooth(n)`: `n = s·fract(u)` with `fract(u)` a call node (existing or built): `fract(u)`,
  `mod(x, c)` = `c·fract(x/c)` for a constant `c > 0`, `x − floor(x)`, one component of a
  vector `fract` or `mod` (`f.x` of `f = fract(p)`);
- `linear_saw(n)`: both at once, `n = k·fract(u) + m` (`abs(mod(x, 2.0) − 1.0)`);
- `floored(n)`: the argument `a` of `n = floor(a)` (one component of a vector floor included);
- `pulse(n)`: a canonical pulse train `step(c, fract(u))` (upper) or `step(fract(u), c)`
  (lower) with a uniform `c`, directly or as one component of a vector one.

Constants are the splat kind (`2.0`, `vec2(0.5)`); "uniform" means free of spatial inputs.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

COMPONENTWISE = frozenset({"fract", "floor", "mod", "step"})


def is_call(n: Node, name: str) -> bool:
    return n.op == Op.CALL and n.attr == name


def scalar_const(n: Node) -> float | None:
    """The value of a splat float constant, or None."""
    return ir.splat_value(n)


@lru_cache(maxsize=4096)
def is_uniform(n: Node) -> bool:
    """Whether `n` is free of spatial inputs (constants, uniforms and arithmetic on them)."""
    return all(m.op != Op.INPUT for m in topological(n))


def smoothstep_edges(n: Node) -> tuple[float, float, Node] | None:
    """(a, b, f) of `smoothstep(a, b, f)` with constant edges a < b, else None."""
    if not is_call(n, "smoothstep"):
        return None
    a, b = scalar_const(n.args[0]), scalar_const(n.args[1])
    return (a, b, n.args[2]) if a is not None and b is not None and a < b else None


_ANALYTIC_OPS = frozenset({Op.ADD, Op.SUB, Op.MUL, Op.DIV, Op.NEG, Op.SWIZZLE, Op.CONSTRUCT,
                           Op.CONST, Op.UNIFORM, Op.INPUT})
_ANALYTIC_CALLS = frozenset({"sin", "cos", "exp", "exp2", "sqrt", "length", "dot"})


def analytic(u: Node) -> bool:
    """`u` reads the input through arithmetic and analytic calls only, so it is constant on no
    region (no `min`/`clamp` plateau, no rounding): `fract(u)` is 0 on a set of measure zero."""
    nodes = topological(u)
    return (any(m.op == Op.INPUT for m in nodes)
            and all(m.op in _ANALYTIC_OPS or m.op == Op.CALL and m.attr in _ANALYTIC_CALLS
                    for m in nodes))


def fconst_like(value: float, like: Node) -> Node:
    """A float constant with the scalar or vector type of `like`."""
    return ir.const(value, like.type)


def _peel(n: Node) -> tuple[Node, float, float] | None:
    """One affine step: `n = k·inner + m`, or None."""
    if n.op == Op.NEG:
        return n.args[0], -1.0, 0.0
    if n.op not in (Op.ADD, Op.SUB, Op.MUL, Op.DIV) or n.type.scalar != "float":
        return None
    a, b = n.args
    ca, cb = scalar_const(a), scalar_const(b)
    if n.op == Op.ADD:
        return (b, 1.0, ca) if ca is not None else (a, 1.0, cb) if cb is not None else None
    if n.op == Op.SUB:
        return (b, -1.0, ca) if ca is not None else (a, 1.0, -cb) if cb is not None else None
    if n.op == Op.MUL:
        k = ca if ca is not None else cb
        inner = b if ca is not None else a
        return (inner, k, 0.0) if k is not None and k != 0.0 and inner.type == n.type else None
    if cb is not None and cb != 0.0 and a.type == n.type:  # x / c
        return a, 1.0 / cb, 0.0
    return None


def affine(n: Node) -> tuple[Node, float, float]:
    """`(base, k, m)` with `n = k·base + m`; `(n, 1, 0)` where nothing peels."""
    k, m = 1.0, 0.0
    while True:
        step = _peel(n)
        if step is None or step[0].type != n.type:
            return n, k, m
        n, kk, mm = step
        k, m = k * kk, k * mm + m  # k·(kk·inner + mm) + m


def scaled(base: Node, k: float, m: float) -> Node:
    """`base·k + m`, omitting a unit scale and a zero offset (the canonical spelling)."""
    out = base if k == 1.0 else ir.mul(base, ir.fconst(k))
    if m == 0.0:
        return out
    return ir.add(out, ir.fconst(m)) if m > 0.0 else ir.sub(out, ir.fconst(-m))


def shifted(u: Node, by: float) -> Node:
    """`u + by` with constant scales and offsets of `u` folded into one."""
    base, k, m = affine(u)
    return scaled(base, k, m + by)


@dataclass(frozen=True, slots=True)
class Saw:
    """`value = scale·fract + offset`, `fract` a `fract(u)` call node."""

    fract: Node
    scale: float
    offset: float = 0.0

    @property
    def u(self) -> Node:
        return self.fract.args[0]


def _swizzled_call(n: Node, name: str) -> Node | None:
    """`name(args)` for `n` a call of `name`, or the call of one component of a vector call."""
    if is_call(n, name):
        return n
    if n.op != Op.SWIZZLE or len(n.attr) != 1 or not is_call(n.args[0], name):
        return None
    return split(n.args[0], tuple(n.attr))


def split(n: Node, idx: tuple[int, ...]) -> Node:
    """Component `idx` of `n`, pushed through componentwise calls (`fract(v).x` is
    `fract(v.x)`); a scalar argument of such a call stays as it is."""
    if n.type.is_scalar:
        return n
    if n.op == Op.CALL and n.attr in COMPONENTWISE:
        return ir.call(n.attr, [split(a, idx) for a in n.args])
    if n.op in _ARITHMETIC and all(not a.type.is_matrix for a in n.args):
        return ir.binary(n.op, *(split(a, idx) for a in n.args))  # (p * 3.0).x is p.x * 3.0
    return ir.swizzle(n, idx)


_ARITHMETIC = frozenset({Op.ADD, Op.SUB, Op.MUL, Op.DIV})


def sawtooth(n: Node) -> Saw | None:
    """`n` as `s·fract(u)`, or None."""
    f = _swizzled_call(n, "fract")
    if f is not None:
        u = _unwrapped(f.args[0])
        return Saw(f if u is f.args[0] else ir.call("fract", [u]), 1.0)
    m = _swizzled_call(n, "mod")
    if m is not None:
        c = scalar_const(m.args[1])
        if c is None or c <= 0.0 or m.args[0].type.scalar != "float":
            return None
        x = m.args[0]
        u = _unwrapped(x if c == 1.0 else shifted_scale(x, 1.0 / c))
        return Saw(ir.call("fract", [u]), c)
    if n.op == Op.SUB and is_call(n.args[1], "floor") and n.args[1].args[0] is n.args[0]:
        return Saw(ir.call("fract", [n.args[0]]), 1.0)
    return None


def _unwrapped(u: Node) -> Node:
    """The argument of a fract with an inner sawtooth of integer scale unwrapped:
    `fract(k·fract(v) + m)` is `fract(k·v + m)` (they differ by an integer). Running bond's
    `mod(mod(x, 20.0) + 10.0, 20.0)` is then the sawtooth of `x/20 + 0.5` its pulses need."""
    inner = linear_saw(u)
    whole = round(inner.scale) if inner is not None else 0
    # the scale folds float32 constants (20 · 0.05 is 1 + 1.5e-8): integer to a relative 1e-6
    if inner is None or whole == 0 or abs(inner.scale - whole) > 1e-6 * abs(whole):
        return u
    base, k, m = affine(inner.u)
    return scaled(base, k * whole, m * whole + inner.offset)


def shifted_scale(u: Node, k: float) -> Node:
    """`u·k` with constant scales and offsets of `u` folded into one."""
    base, kk, m = affine(u)
    return scaled(base, kk * k, m * k)


def linear_saw(n: Node) -> Saw | None:
    """`n` as `k·fract(u) + m`, or None."""
    base, k, m = affine(n)
    saw = sawtooth(base)
    if saw is None:
        return None
    return Saw(saw.fract, k * saw.scale, m)


def floored(n: Node) -> Node | None:
    """The `a` of `n = floor(a)` (a scalar `a` for one component of a vector floor)."""
    call = _swizzled_call(n, "floor")
    return call.args[0] if call is not None else None


@dataclass(frozen=True, slots=True)
class Pulse:
    """A canonical pulse train: `step(edge, fract)` (upper, 1 where fract ≥ edge) or
    `step(fract, edge)` (lower, 1 where fract ≤ edge)."""

    fract: Node
    edge: Node
    upper: bool


def pulse(n: Node) -> Pulse | None:
    """`n` as a canonical pulse train, or None."""
    call = _swizzled_call(n, "step")
    if call is None:
        return None
    a, b = call.args
    if is_call(b, "fract") and is_uniform(a) and a.type == b.type:
        return Pulse(b, a, True)
    if is_call(a, "fract") and is_uniform(b) and a.type == b.type:
        return Pulse(a, b, False)
    return None


def step_of(p: Pulse) -> Node:
    return ir.call("step", [p.edge, p.fract] if p.upper else [p.fract, p.edge])
