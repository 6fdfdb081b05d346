"""Constant folding with GLSL's float32/int32 semantics.

`fold(op, type, args, attr)` returns the value tuple of a node whose arguments are all
constants, or None where folding is not attempted (built-in calls other than a few exact ones,
division by an integer zero). Values are flat tuples, column-major for matrices.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bandlimit.ir.ops import Op
from bandlimit.ir.types import Type

_DTYPE = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}

Value = tuple[Any, ...]


def as_array(value: Value, ty: Type) -> np.ndarray:
    return np.array(value, dtype=_DTYPE[ty.scalar])


def normalize(value: Any, ty: Type) -> Value:
    """Round a value to its type's representation: float32 floats, wrapped 32-bit ints."""
    raw = np.asarray(value).reshape(-1)
    if ty.scalar == "float":
        arr = raw.astype(np.float64).astype(np.float32)
        return tuple(float(v) for v in arr)
    if ty.scalar == "int":
        return tuple(int(v) for v in raw.astype(np.int64).astype(np.uint32).astype(np.int32))
    if ty.scalar == "uint":
        return tuple(int(v) for v in raw.astype(np.int64).astype(np.uint32))
    if ty.scalar == "bool":
        return tuple(bool(v) for v in raw)
    raise ValueError(f"no constants of type {ty}")


def _convert(arr: np.ndarray, scalar: str) -> np.ndarray:
    if scalar == "bool":
        return arr != 0
    if scalar in ("int", "uint") and arr.dtype == np.float32:
        arr = np.trunc(arr).astype(np.int64)
    return arr.astype(_DTYPE[scalar])


def _construct(ty: Type, args: list[tuple[np.ndarray, Type]]) -> np.ndarray:
    if ty.is_matrix:
        if len(args) == 1 and args[0][1].is_scalar:
            return (np.eye(ty.cols, ty.n, dtype=np.float32) * float(args[0][0][0])).reshape(-1)
        if len(args) == 1 and args[0][1].is_matrix:
            src, sty = args[0]
            out = np.eye(ty.cols, ty.n, dtype=np.float32)
            m = src.reshape(sty.cols, sty.n)
            c, r = min(ty.cols, sty.cols), min(ty.n, sty.n)
            out[:c, :r] = m[:c, :r]
            return out.reshape(-1)
    flat = np.concatenate([_convert(a, ty.scalar) for a, _ in args])
    if len(args) == 1 and args[0][1].is_scalar and not ty.is_array:
        return np.repeat(flat, ty.components)
    return flat[: ty.components]


def _binary(op: str, a: np.ndarray, at: Type, b: np.ndarray, bt: Type,
            ty: Type) -> np.ndarray | None:
    if op == Op.MUL and (at.is_matrix or bt.is_matrix) and not (at.is_scalar or bt.is_scalar):
        # GLSL matrices are column-major: column j is m[j*rows:(j+1)*rows].
        ma = a.reshape(at.cols, at.n).T if at.is_matrix else a.reshape(1, -1)
        mb = b.reshape(bt.cols, bt.n).T if bt.is_matrix else b.reshape(-1, 1)
        return (ma @ mb).T.reshape(-1).astype(np.float32)
    with np.errstate(all="ignore"):
        if op == Op.ADD:
            return a + b
        if op == Op.SUB:
            return a - b
        if op == Op.MUL:
            return a * b
        if op == Op.DIV:
            if ty.scalar in ("int", "uint"):
                if np.any(b == 0):
                    return None
                q = np.trunc(a.astype(np.float64) / b.astype(np.float64))
                return q.astype(np.int64).astype(_DTYPE[ty.scalar])
            return a / b
        if op == Op.REM:
            if np.any(b == 0):
                return None
            return np.fmod(a, b)
        if op in (Op.BITAND, Op.BITOR, Op.BITXOR):
            fn = {"bitand": np.bitwise_and, "bitor": np.bitwise_or, "bitxor": np.bitwise_xor}[op]
            return fn(a, b)
        if op == Op.SHL:
            return np.left_shift(a, b.astype(a.dtype))
        if op == Op.SHR:
            return np.right_shift(a, b.astype(a.dtype))
    return None


_EXACT_CALLS = {"floor": np.floor, "ceil": np.ceil, "trunc": np.trunc, "abs": np.abs}


def fold(op: str, ty: Type, args: list[tuple[Value, Type]], attr: Any) -> Value | None:
    """The value of `op` over constant arguments, or None where it is not folded."""
    arrs = [(as_array(v, t), t) for v, t in args]
    out: np.ndarray | None
    if op == Op.CONSTRUCT:
        out = _construct(ty, arrs)
    elif op == Op.SWIZZLE:
        out = arrs[0][0][list(attr)]
    elif op == Op.INDEX:
        (base, bt), (idx, _) = arrs
        i = int(idx[0])
        count = bt.length or bt.cols if (bt.length or bt.cols > 1) else bt.n
        if not 0 <= i < count:
            return None
        size = ty.components
        out = base[i * size : (i + 1) * size]
    elif op == Op.NEG:
        with np.errstate(all="ignore"):
            out = -arrs[0][0]
    elif op == Op.NOT:
        out = ~arrs[0][0]
    elif op == Op.BITNOT:
        out = np.invert(arrs[0][0])
    elif op in (Op.LT, Op.LE, Op.GT, Op.GE, Op.EQ, Op.NE):
        a, b = arrs[0][0], arrs[1][0]
        if op == Op.EQ:
            out = np.array([bool(np.all(a == b))])
        elif op == Op.NE:
            out = np.array([bool(np.any(a != b))])
        else:
            fn = {"lt": np.less, "le": np.less_equal, "gt": np.greater, "ge": np.greater_equal}[op]
            out = fn(a, b)
    elif op in (Op.AND, Op.OR, Op.XOR):
        p, q = bool(arrs[0][0][0]), bool(arrs[1][0][0])
        out = np.array([{"and": p and q, "or": p or q, "xor": p != q}[op]])
    elif op == Op.SELECT:
        out = arrs[1][0] if bool(arrs[0][0][0]) else arrs[2][0]
    elif op == Op.CALL and attr in _EXACT_CALLS and ty.scalar in ("float", "int"):
        out = _EXACT_CALLS[attr](arrs[0][0])
    elif op in (Op.ADD, Op.SUB, Op.MUL, Op.DIV, Op.REM, Op.BITAND, Op.BITOR, Op.BITXOR, Op.SHL,
                Op.SHR):
        (a, at), (b, bt) = arrs
        out = _binary(op, a, at, b, bt, ty)
    else:
        return None
    if out is None:
        return None
    return normalize(np.broadcast_to(out, (ty.components,)) if out.size == 1 else out, ty)
