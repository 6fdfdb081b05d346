"""The op table: every IR op, its arity and its typing rule.

`infer_type(op, args, attr)` returns the result type of a well-typed node, or raises
`IRTypeError` with a message fit for a user diagnostic. The front end, the rewrite passes and
`verify()` all type nodes through this one function.
"""

from __future__ import annotations

from bandlimit.ir.builtins import resolve_builtin
from bandlimit.ir.types import BOOL, Type

LEAF_OPS = frozenset({"const", "input", "uniform"})
UNARY_OPS = frozenset({"neg", "not", "bitnot"})
ARITH_OPS = frozenset({"add", "sub", "mul", "div", "rem"})
COMPARE_OPS = frozenset({"lt", "le", "gt", "ge"})
EQUALITY_OPS = frozenset({"eq", "ne"})
LOGIC_OPS = frozenset({"and", "or", "xor"})
BIT_OPS = frozenset({"bitand", "bitor", "bitxor", "shl", "shr"})
OTHER_OPS = frozenset({"construct", "swizzle", "index", "select", "call", "helper"})
ALL_OPS = (
    LEAF_OPS | UNARY_OPS | ARITH_OPS | COMPARE_OPS | EQUALITY_OPS | LOGIC_OPS | BIT_OPS | OTHER_OPS
)

# The GLSL operator that spells each unary and binary op (the back end and dumps use it).
OPERATOR: dict[str, str] = {
    "neg": "-", "not": "!", "bitnot": "~",
    "add": "+", "sub": "-", "mul": "*", "div": "/", "rem": "%",
    "lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!=",
    "and": "&&", "or": "||", "xor": "^^",
    "bitand": "&", "bitor": "|", "bitxor": "^", "shl": "<<", "shr": ">>",
}


class IRTypeError(Exception):
    """An ill-typed node; the message says what was expected."""


def _arith_type(op: str, a: Type, b: Type) -> Type:
    if not (a.is_numeric and b.is_numeric):
        raise IRTypeError(f"operator '{OPERATOR[op]}' needs numbers, got {a} and {b}")
    if a.scalar != b.scalar:
        raise IRTypeError(
            f"operator '{OPERATOR[op]}' mixes {a} and {b}; convert one, e.g. float(i)"
        )
    if op == "rem" and a.scalar == "float":
        raise IRTypeError("operator '%' needs integers; use mod(x, y) for floats")
    if op == "mul" and (a.is_matrix or b.is_matrix) and not (a.is_scalar or b.is_scalar):
        if a.is_matrix and b.is_matrix:
            if a.cols != b.n:
                raise IRTypeError(f"cannot multiply {a} by {b}")
            return Type("float", a.n, b.cols)
        if a.is_matrix:
            if a.cols != b.n or not b.is_vector:
                raise IRTypeError(f"cannot multiply {a} by {b}")
            return Type("float", a.n)
        if a.n != b.n or not a.is_vector:
            raise IRTypeError(f"cannot multiply {a} by {b}")
        return Type("float", b.cols)
    if a == b:
        return a
    if a.is_scalar:
        return b
    if b.is_scalar:
        return a
    raise IRTypeError(f"operator '{OPERATOR[op]}' needs matching sizes, got {a} and {b}")


def infer_type(op: str, args: tuple[Type, ...], attr: object = None) -> Type:
    """The result type of `op` over arguments of types `args` (leaf and `construct`, `call`
    and `helper` nodes carry their type explicitly and are checked elsewhere)."""
    if op in UNARY_OPS:
        (a,) = args
        if op == "neg" and not a.is_numeric:
            raise IRTypeError(f"unary '-' needs a number, got {a}")
        if op == "not" and a != BOOL:
            raise IRTypeError(f"'!' needs a bool, got {a}; use not() for bool vectors")
        if op == "bitnot" and a.scalar not in ("int", "uint"):
            raise IRTypeError(f"'~' needs an integer, got {a}")
        return a
    if op in ARITH_OPS:
        return _arith_type(op, *args)
    if op in COMPARE_OPS:
        a, b = args
        if not (a.is_scalar and a == b and a.scalar != "bool"):
            raise IRTypeError(
                f"'{OPERATOR[op]}' compares two scalars of one type, got {a} and {b}; "
                "use lessThan() etc. for vectors"
            )
        return BOOL
    if op in EQUALITY_OPS:
        a, b = args
        if a != b:
            raise IRTypeError(f"'{OPERATOR[op]}' compares values of one type, got {a} and {b}")
        return BOOL
    if op in LOGIC_OPS:
        a, b = args
        if a != BOOL or b != BOOL:
            raise IRTypeError(f"'{OPERATOR[op]}' needs two bools, got {a} and {b}")
        return BOOL
    if op in BIT_OPS:
        a, b = args
        if a.scalar not in ("int", "uint") or b.scalar not in ("int", "uint"):
            raise IRTypeError(f"'{OPERATOR[op]}' needs integers, got {a} and {b}")
        if op in ("shl", "shr"):
            return a
        if a.scalar != b.scalar:
            raise IRTypeError(f"'{OPERATOR[op]}' mixes {a} and {b}")
        return a if a == b or b.is_scalar else b if a.is_scalar else _arith_type("add", a, b)
    if op == "select":
        c, a, b = args
        if c != BOOL:
            raise IRTypeError(f"a condition must be a bool, got {c}")
        if a != b:
            raise IRTypeError(f"both branches must have one type, got {a} and {b}")
        return a
    if op == "swizzle":
        (a,) = args
        assert isinstance(attr, tuple)
        if not (a.is_vector or a.is_scalar) or any(i >= a.n for i in attr) or not 1 <= len(attr) <= 4:
            raise IRTypeError(f"no such components of {a}")
        return Type(a.scalar, len(attr))
    if op == "index":
        a, i = args
        if i.scalar not in ("int", "uint") or not i.is_scalar:
            raise IRTypeError(f"an index must be an integer, got {i}")
        if not (a.is_array or a.is_matrix or a.is_vector):
            raise IRTypeError(f"cannot index a {a}")
        return a.element
    if op == "call":
        assert isinstance(attr, str)
        result = resolve_builtin(attr, args)
        if result is None:
            sig = ", ".join(str(t) for t in args)
            raise IRTypeError(f"no overload of built-in {attr}({sig})")
        return result
    raise IRTypeError(f"op {op!r} has no inferred type")
