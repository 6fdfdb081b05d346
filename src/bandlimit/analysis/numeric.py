"""A vectorized numpy evaluator of IR sub-DAGs: the compiler samples functions it calibrates.

`evaluate(root, bindings)` computes `root` at many points at once: `bindings` maps leaf nodes
(the inputs of the sub-DAG, e.g. a noise's lattice coordinate) to arrays of shape
(points, components). Every value is (points, components) — matrices column-major, arrays
(points, length, components) — in float32 / int32 / uint32 / bool, with GLSL's scalar
broadcasting. An op or built-in outside the supported set, or an unbound input or uniform,
raises `Unsupported`; callers fall back to static estimates. Integer arithmetic wraps, as on
GPUs; results of hashes differ bitwise from a GPU's (float32 `sin` is implementation-defined)
but not in their statistics, which is all a calibration needs.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.ir.types import Type

_DTYPE = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}


class Unsupported(Exception):
    pass


def _smoothstep(a: np.ndarray, b: np.ndarray, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - a) / (b - a), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _mix(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.where(t, b, a) if t.dtype == np.bool_ else a + (b - a) * t


def _sum(a: np.ndarray) -> np.ndarray:
    return np.sum(a, axis=-1, keepdims=True)


_CALLS: dict[str, Callable[..., np.ndarray]] = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "exp": np.exp, "exp2": np.exp2, "log": np.log,
    "log2": np.log2, "sqrt": np.sqrt, "inversesqrt": lambda x: 1.0 / np.sqrt(x), "abs": np.abs,
    "sign": np.sign, "floor": np.floor, "ceil": np.ceil, "trunc": np.trunc, "round": np.round,
    "fract": lambda x: x - np.floor(x), "mod": lambda x, y: x - y * np.floor(x / y),
    "min": np.minimum, "max": np.maximum, "clamp": lambda x, a, b: np.minimum(np.maximum(x, a), b),
    "mix": _mix,
    "step": lambda e, x: (x >= e).astype(np.float32), "smoothstep": _smoothstep, "pow": np.power,
    "dot": lambda a, b: _sum(a * b), "length": lambda a: np.sqrt(_sum(a * a)),
    "distance": lambda a, b: np.sqrt(_sum((a - b) ** 2)),
    "normalize": lambda a: a / np.sqrt(_sum(a * a)), "atan": lambda y, x=None: (
        np.arctan(y) if x is None else np.arctan2(y, x)),
}
_BINARY: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "add": np.add, "sub": np.subtract, "lt": np.less, "le": np.less_equal, "gt": np.greater,
    "ge": np.greater_equal, "and": np.logical_and, "or": np.logical_or, "xor": np.logical_xor,
    "bitand": np.bitwise_and, "bitor": np.bitwise_or, "bitxor": np.bitwise_xor,
    "shl": np.left_shift, "shr": np.right_shift,
}


def _matmul(a: np.ndarray, ta: Type, b: np.ndarray, tb: Type) -> np.ndarray:
    """GLSL `*` with a matrix operand (column-major flat components)."""
    count = max(a.shape[0], b.shape[0])
    if ta.is_matrix:
        ma = a.reshape(a.shape[0], ta.cols, ta.n)  # [point, column, row]
    if tb.is_matrix:
        mb = b.reshape(b.shape[0], tb.cols, tb.n)
    if ta.is_matrix and tb.is_matrix:
        out = np.einsum("pkr,pck->pcr", ma, mb)
        return out.reshape(count, -1)
    if ta.is_matrix:
        return np.einsum("pcr,pc->pr", ma, b)
    return np.einsum("pr,pcr->pc", a, mb)


def _construct(ty: Type, parts: list[np.ndarray], types: list[Type], count: int) -> np.ndarray:
    dtype = _DTYPE[ty.scalar]
    if ty.is_array:
        stacked = np.stack([np.broadcast_to(p, (count, p.shape[-1])) for p in parts], axis=1)
        return stacked.astype(dtype)
    if len(parts) == 1 and types[0].components == 1:  # broadcast a scalar
        return np.repeat(parts[0].astype(dtype), ty.components, axis=1)
    if len(parts) == 1 and types[0].is_matrix and ty.is_matrix:
        raise Unsupported("matrix resize")
    flat = np.concatenate([np.broadcast_to(p, (count, p.shape[-1])) for p in parts], axis=1)
    if ty.scalar == "bool":
        flat = flat != 0
    return flat[:, : ty.components].astype(dtype)


def evaluate(root: Node, bindings: Mapping[Node, np.ndarray]) -> np.ndarray:
    """`root` at every point of the bound leaves: (points, components)."""
    count = max(np.asarray(v).shape[0] for v in bindings.values())
    values: dict[Node, np.ndarray] = {}
    with np.errstate(all="ignore"):
        for n in _above(root, bindings):
            values[n] = _eval(n, values, bindings, count)
    return np.broadcast_to(values[root], (count, *values[root].shape[1:]))


def _above(root: Node, bound: Mapping[Node, np.ndarray]) -> list[Node]:
    """The nodes under `root` down to the bound ones, arguments first (like `topological`)."""
    order: list[Node] = []
    seen: set[Node] = set()
    stack: list[tuple[Node, bool]] = [(root, False)]
    while stack:
        node, expanded = stack.pop()
        if expanded:
            order.append(node)
            continue
        if node in seen:
            continue
        seen.add(node)
        stack.append((node, True))
        if node not in bound:
            stack.extend((a, False) for a in reversed(node.args) if a not in seen)
    return order


def _index(base: np.ndarray, i: np.ndarray, t: Type) -> np.ndarray:
    """`base[i]` per point, the index clamped (out of range is undefined in GLSL)."""
    idx = i[:, 0].astype(np.int64)
    rows = np.arange(idx.shape[0]) if base.shape[0] > 1 else np.zeros_like(idx)
    if t.is_array:
        return base[rows, np.clip(idx, 0, t.length - 1)]
    if t.is_matrix:
        cols = base.reshape(base.shape[0], t.cols, t.n)
        return cols[rows, np.clip(idx, 0, t.cols - 1)]
    return base[rows, np.clip(idx, 0, t.n - 1)][:, None]


def _eval(n: Node, values: dict[Node, np.ndarray], bindings: Mapping[Node, np.ndarray],
          count: int) -> np.ndarray:
    if n in bindings:
        bound: np.ndarray = np.asarray(bindings[n], dtype=_DTYPE.get(n.type.scalar, np.float32))
        return bound.reshape(count, -1)
    args = [values[a] for a in n.args]
    types = [a.type for a in n.args]
    op = n.op
    if op == Op.CONST:
        dtype = _DTYPE[n.type.scalar]
        arr: np.ndarray = np.array(n.attr, dtype=dtype)
        if n.type.is_array:
            return arr.reshape(1, n.type.length, -1)
        return arr.reshape(1, -1)
    if op in (Op.INPUT, Op.UNIFORM):
        raise Unsupported(f"unbound {op} {n.attr}")
    if op == Op.SWIZZLE:
        return args[0][:, list(n.attr)]
    if op == Op.INDEX:
        return _index(args[0], args[1], types[0])
    if op == Op.CONSTRUCT:
        return _construct(n.type, args, types, count)
    if op == Op.NEG:
        return -args[0]
    if op == Op.NOT:
        return np.logical_not(args[0])
    if op == Op.BITNOT:
        return np.invert(args[0])
    if op == Op.SELECT:
        return np.where(args[0], args[1], args[2])
    if op == Op.MUL:
        if types[0].is_matrix or types[1].is_matrix:
            if types[0].is_scalar or types[1].is_scalar:
                return args[0] * args[1]
            return _matmul(args[0], types[0], args[1], types[1])
        return args[0] * args[1]
    if op == Op.DIV:
        if n.type.scalar == "float":
            return args[0] / args[1]
        q = np.trunc(args[0].astype(np.float64) / np.where(args[1] == 0, 1, args[1]))
        return q.astype(np.int64).astype(_DTYPE[n.type.scalar])
    if op == Op.REM:
        return np.fmod(args[0], np.where(args[1] == 0, 1, args[1])).astype(_DTYPE[n.type.scalar])
    if op in (Op.EQ, Op.NE):
        same = np.all(args[0] == args[1], axis=-1, keepdims=True)
        return same if op == Op.EQ else ~same
    if op in _BINARY:
        out = _BINARY[op](args[0], args[1])
        return out.astype(_DTYPE[n.type.scalar]) if op in (Op.SHL, Op.SHR) else out
    if op == Op.CALL and n.attr in _CALLS:
        out = _CALLS[n.attr](*args)
        return np.asarray(out, dtype=_DTYPE[n.type.scalar])
    raise Unsupported(f"{op} {n.attr!r}")
