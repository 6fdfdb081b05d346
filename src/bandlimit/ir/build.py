"""Typed, folding constructors: the one way passes make nodes.

Each builder infers the result type (`ops.infer_type`, raising `IRTypeError`), folds constant
arguments (`fold.fold`) and applies a few canonical simplifications so that equal programs
build equal DAGs: a swizzle of a swizzle is one swizzle, an identity swizzle is its argument,
`select(c, a, a)` is `a`, and a select on a constant condition is the chosen branch.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from bandlimit.ir.fold import fold, normalize
from bandlimit.ir.node import Node
from bandlimit.ir.ops import (
    ARITH_OPS,
    BIT_OPS,
    COMPARE_OPS,
    EQUALITY_OPS,
    LOGIC_OPS,
    Op,
    infer_type,
)
from bandlimit.ir.types import BOOL, FLOAT, INT, Type

BINARY_OPS = ARITH_OPS | BIT_OPS | COMPARE_OPS | EQUALITY_OPS | LOGIC_OPS


def const(value: Any, ty: Type) -> Node:
    """A constant of type `ty`; a scalar `value` fills every component."""
    vals = normalize(value, ty)
    if len(vals) == 1 and ty.components > 1:
        vals = vals * ty.components
    if len(vals) != ty.components:
        raise ValueError(f"{len(vals)} values for a {ty}")
    return Node("const", ty, (), vals)


def splat_value(n: Node) -> float | None:
    """The value of a float constant whose components are all equal (`vec3(0.5)`, `2.0`);
    else None."""
    if n.op != Op.CONST or n.type.scalar != "float" or n.type.is_array or not n.attr:
        return None
    first = float(n.attr[0])
    return first if all(float(v) == first for v in n.attr) else None


def fconst(x: float) -> Node:
    return const(x, FLOAT)


def iconst(x: int) -> Node:
    return const(x, INT)


def bconst(x: bool) -> Node:
    return const(x, BOOL)


def input_(name: str, ty: Type) -> Node:
    return Node("input", ty, (), name)


def uniform(name: str, ty: Type) -> Node:
    return Node("uniform", ty, (), name)


def _folded(op: str, ty: Type, args: tuple[Node, ...], attr: Any = None) -> Node:
    if args and all(a.op == Op.CONST for a in args):
        value = fold(op, ty, [(a.attr, a.type) for a in args], attr)
        if value is not None:
            return Node("const", ty, (), value)
    return Node(op, ty, args, attr)


def unary(op: str, a: Node) -> Node:
    return _folded(op, infer_type(op, (a.type,)), (a,))


def binary(op: str, a: Node, b: Node) -> Node:
    assert op in BINARY_OPS, op
    return _folded(op, infer_type(op, (a.type, b.type)), (a, b))


def add(a: Node, b: Node) -> Node:
    return binary("add", a, b)


def sub(a: Node, b: Node) -> Node:
    return binary("sub", a, b)


def mul(a: Node, b: Node) -> Node:
    return binary("mul", a, b)


def div(a: Node, b: Node) -> Node:
    return binary("div", a, b)


def neg(a: Node) -> Node:
    return unary("neg", a)


def select(cond: Node, a: Node, b: Node) -> Node:
    ty = infer_type("select", (cond.type, a.type, b.type))
    if a is b:
        return a
    if cond.op == Op.CONST:
        return a if cond.attr[0] else b
    return Node("select", ty, (cond, a, b))


BRANCH = "branch"  # the attr of a `select` the back end writes as a real `if`


def branch(cond: Node, a: Node, b: Node) -> Node:
    """`select(cond, a, b)` that skips `a`'s work where `cond` is false: the back end writes an
    `if` holding the nodes only `a` needs (`back/glsl/branches.py`). Same value as `select`."""
    ty = infer_type("select", (cond.type, a.type, b.type))
    if a is b or cond.op == Op.CONST:
        return select(cond, a, b)
    return Node("select", ty, (cond, a, b), BRANCH)


def swizzle(a: Node, indices: Sequence[int]) -> Node:
    idx = tuple(indices)
    ty = infer_type("swizzle", (a.type,), idx)
    if a.op == Op.SWIZZLE:
        return swizzle(a.args[0], tuple(a.attr[i] for i in idx))
    if idx == tuple(range(a.type.n)):
        return a
    # one scalar per component (a broadcast `vec3(x)` has a single argument)
    if (a.op == Op.CONSTRUCT and a.type.is_vector and len(a.args) == a.type.n
            and all(arg.type.is_scalar for arg in a.args)):
        picked = [a.args[i] for i in idx]
        return picked[0] if len(picked) == 1 else construct(ty, picked)
    return _folded("swizzle", ty, (a,), idx)


def component(a: Node, i: int) -> Node:
    """Component `i` of a vector (a scalar is its own component 0)."""
    return a if a.type.is_scalar else swizzle(a, (i,))


def index(a: Node, i: Node) -> Node:
    ty = infer_type("index", (a.type, i.type))
    if i.op == Op.CONST and a.type.is_vector:
        return swizzle(a, (int(i.attr[0]),))
    if i.op == Op.CONST and a.op == Op.CONSTRUCT and len(a.args) == (a.type.length or a.type.cols):
        k = int(i.attr[0])
        if 0 <= k < len(a.args) and a.args[k].type == ty:
            return a.args[k]
    return _folded("index", ty, (a, i))


def construct(ty: Type, args: Sequence[Node]) -> Node:
    """A GLSL constructor `ty(args...)` (conversion, broadcast, concatenation, matrix forms)."""
    args = tuple(args)
    if len(args) == 1 and args[0].type == ty:
        return args[0]
    return _folded("construct", ty, args)


def call(name: str, args: Sequence[Node]) -> Node:
    args = tuple(args)
    ty = infer_type("call", tuple(a.type for a in args), name)
    return _folded("call", ty, args, name)


def helper(name: str, ty: Type, args: Sequence[Node]) -> Node:
    """A call of a band-limited helper (`bl_*`) of the rewrite's rule table."""
    return Node("helper", ty, tuple(args), name)
