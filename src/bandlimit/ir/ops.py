"""The op table: every IR op, its arity and its typing rule.

`infer_type(op, args, attr)` returns the result type of a well-typed node, or raises
`IRTypeError` with a message fit for a user diagnostic. The front end, the rewrite passes and
`verify()` all type nodes through this one function.
"""

from __future__ import annotations

from enum import StrEnum

from bandlimit.ir.builtins import resolve_builtin
from bandlimit.ir.types import BOOL, Type


class Op(StrEnum):
    """Every IR op. Members equal (and hash like) their names, so a node built with the string
    `"mul"` is the node built with `Op.MUL`; compare with members so a typo fails mypy and raises
    at first execution instead of silently never matching."""

    CONST = "const"
    INPUT = "input"
    UNIFORM = "uniform"
    NEG = "neg"
    NOT = "not"
    BITNOT = "bitnot"
    ADD = "add"
    SUB = "sub"
    MUL = "mul"
    DIV = "div"
    REM = "rem"
    LT = "lt"
    LE = "le"
    GT = "gt"
    GE = "ge"
    EQ = "eq"
    NE = "ne"
    AND = "and"
    OR = "or"
    XOR = "xor"
    BITAND = "bitand"
    BITOR = "bitor"
    BITXOR = "bitxor"
    SHL = "shl"
    SHR = "shr"
    CONSTRUCT = "construct"
    SWIZZLE = "swizzle"
    INDEX = "index"
    SELECT = "select"
    CALL = "call"
    HELPER = "helper"


LEAF_OPS = frozenset({Op.CONST, Op.INPUT, Op.UNIFORM})
UNARY_OPS = frozenset({Op.NEG, Op.NOT, Op.BITNOT})
ARITH_OPS = frozenset({Op.ADD, Op.SUB, Op.MUL, Op.DIV, Op.REM})
COMPARE_OPS = frozenset({Op.LT, Op.LE, Op.GT, Op.GE})
EQUALITY_OPS = frozenset({Op.EQ, Op.NE})
LOGIC_OPS = frozenset({Op.AND, Op.OR, Op.XOR})
BIT_OPS = frozenset({Op.BITAND, Op.BITOR, Op.BITXOR, Op.SHL, Op.SHR})
OTHER_OPS = frozenset({Op.CONSTRUCT, Op.SWIZZLE, Op.INDEX, Op.SELECT, Op.CALL, Op.HELPER})
ALL_OPS = (
    LEAF_OPS | UNARY_OPS | ARITH_OPS | COMPARE_OPS | EQUALITY_OPS | LOGIC_OPS | BIT_OPS | OTHER_OPS
)
assert ALL_OPS == frozenset(Op), "every Op member belongs to exactly one of the sets above"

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
    if op == Op.REM and a.scalar == "float":
        raise IRTypeError("operator '%' needs integers; use mod(x, y) for floats")
    if op == Op.MUL and (a.is_matrix or b.is_matrix) and not (a.is_scalar or b.is_scalar):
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
        return _unary_type(op, args)
    if op in ARITH_OPS:
        return _arith_type(op, *args)
    if op in COMPARE_OPS or op in EQUALITY_OPS or op in LOGIC_OPS:
        return _relation_type(op, args)
    if op in BIT_OPS:
        return _bit_type(op, args)
    return _structural_type(op, args, attr)


def _unary_type(op: str, args: tuple[Type, ...]) -> Type:
    (a,) = args
    if op == Op.NEG and not a.is_numeric:
        raise IRTypeError(f"unary '-' needs a number, got {a}")
    if op == Op.NOT and a != BOOL:
        raise IRTypeError(f"'!' needs a bool, got {a}; use not() for bool vectors")
    if op == Op.BITNOT and a.scalar not in ("int", "uint"):
        raise IRTypeError(f"'~' needs an integer, got {a}")
    return a


def _relation_type(op: str, args: tuple[Type, ...]) -> Type:
    """Comparisons, equality and the logic ops: all give a bool."""
    a, b = args
    if op in COMPARE_OPS and not (a.is_scalar and a == b and a.scalar != "bool"):
        raise IRTypeError(
            f"'{OPERATOR[op]}' compares two scalars of one type, got {a} and {b}; "
            "use lessThan() etc. for vectors"
        )
    if op in EQUALITY_OPS and a != b:
        raise IRTypeError(f"'{OPERATOR[op]}' compares values of one type, got {a} and {b}")
    if op in LOGIC_OPS and (a != BOOL or b != BOOL):
        raise IRTypeError(f"'{OPERATOR[op]}' needs two bools, got {a} and {b}")
    return BOOL


def _bit_type(op: str, args: tuple[Type, ...]) -> Type:
    a, b = args
    if a.scalar not in ("int", "uint") or b.scalar not in ("int", "uint"):
        raise IRTypeError(f"'{OPERATOR[op]}' needs integers, got {a} and {b}")
    if op in (Op.SHL, Op.SHR):
        return a
    if a.scalar != b.scalar:
        raise IRTypeError(f"'{OPERATOR[op]}' mixes {a} and {b}")
    return a if a == b or b.is_scalar else b if a.is_scalar else _arith_type("add", a, b)


def _structural_type(op: str, args: tuple[Type, ...], attr: object) -> Type:
    """`select`, `swizzle`, `index` and `call`."""
    if op == Op.SELECT:
        c, a, b = args
        if c != BOOL:
            raise IRTypeError(f"a condition must be a bool, got {c}")
        if a != b:
            raise IRTypeError(f"both branches must have one type, got {a} and {b}")
        return a
    if op == Op.SWIZZLE:
        (a,) = args
        assert isinstance(attr, tuple)
        if (not (a.is_vector or a.is_scalar) or any(i >= a.n for i in attr)
                or not 1 <= len(attr) <= 4):
            raise IRTypeError(f"no such components of {a}")
        return Type(a.scalar, len(attr))
    if op == Op.INDEX:
        a, i = args
        if i.scalar not in ("int", "uint") or not i.is_scalar:
            raise IRTypeError(f"an index must be an integer, got {i}")
        if not (a.is_array or a.is_matrix or a.is_vector):
            raise IRTypeError(f"cannot index a {a}")
        return a.element
    if op == Op.CALL:
        assert isinstance(attr, str)
        result = resolve_builtin(attr, args)
        if result is None:
            sig = ", ".join(str(t) for t in args)
            raise IRTypeError(f"no overload of built-in {attr}({sig})")
        return result
    raise IRTypeError(f"op {op!r} has no inferred type")
