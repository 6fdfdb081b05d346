"""One IR node as GLSL expression text: literals and operator precedence.

Literals must survive a round trip through the front end bit for bit: a float constant is
printed with the shortest digits that read back (through float64, as parsers do) as the same
float32, and always looks like a float (`1.0`, `1e-08`). Parentheses follow GLSL's precedence
table, plus a few that only make mixed bit/logic operators and negative operands readable.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from bandlimit.ir.node import Node
from bandlimit.ir.ops import OPERATOR, Op
from bandlimit.ir.types import Type

# GLSL precedence levels, higher binds tighter (GLSL 3.30 spec §5.1).
TERNARY = 3
PRECEDENCE: dict[str, int] = {
    "or": 4, "xor": 5, "and": 6, "bitor": 7, "bitxor": 8, "bitand": 9,
    "eq": 10, "ne": 10, "lt": 11, "le": 11, "gt": 11, "ge": 11,
    "shl": 12, "shr": 12, "add": 13, "sub": 13, "mul": 14, "div": 14, "rem": 14,
}
UNARY = 15
POSTFIX = 16
PRIMARY = 17

_BIT_OPS = frozenset({"bitand", "bitor", "bitxor", "shl", "shr"})
_LOGIC_OPS = frozenset({"and", "or", "xor"})
_COMPARE_OPS = frozenset({"lt", "le", "gt", "ge", "eq", "ne"})
_INT32_MIN = -(2**31)


@dataclass(frozen=True, slots=True)
class Expr:
    """Expression text, the precedence of its outermost operator, and that operator's op."""

    text: str
    prec: int = PRIMARY
    op: str | None = None
    swizzled: tuple[str, tuple[int, ...]] | None = None  # text is `name.fields`: (name, fields)

    @property
    def is_atom(self) -> bool:
        """A name, `name.xy` or a scalar literal: repeating it costs nothing."""
        return (self.text.isidentifier() or self.swizzled is not None
                or _NUMBER.fullmatch(self.text) is not None)


_NUMBER = re.compile(r"-?[0-9][0-9.e+-]*u?")
_SWIZZLE_TEXT = re.compile(r"([A-Za-z_]\w*)\.([xyzw]{1,4})")


def name_expr(text: str) -> Expr:
    """A variable name or a bound parameter expression such as `gl_FragCoord.xy` (which a
    later swizzle composes with: `.x` of it is `gl_FragCoord.x`)."""
    if text.isidentifier():
        return Expr(text)
    m = _SWIZZLE_TEXT.fullmatch(text)
    fields = (m.group(1), tuple("xyzw".index(c) for c in m.group(2))) if m else None
    return Expr(text, POSTFIX, None, fields)


# ---- literals ---------------------------------------------------------------------------------


def float_text(x: float) -> str:
    """A finite float32 as a GLSL float literal that reads back exactly, without sign."""
    f = np.float32(abs(x))
    text = str(f)
    if np.float32(float(text)) != f:  # shortest digits can double-round through float64
        text = np.format_float_scientific(f, precision=8, unique=False)
    if not any(c in text for c in ".e"):
        text += ".0"
    return text


def _scalar(value: object, scalar: str) -> Expr:
    if scalar == "bool":
        return Expr("true" if value else "false")
    if scalar == "uint":
        return Expr(f"{int(value)}u")  # type: ignore[call-overload]
    if scalar == "int":
        v = int(value)  # type: ignore[call-overload]
        if v == _INT32_MIN:  # 2147483648 is not an int literal
            return Expr(f"({_INT32_MIN + 1} - 1)")
        return Expr(str(v), UNARY if v < 0 else PRIMARY)
    x = float(value)  # type: ignore[arg-type]
    if not math.isfinite(x):
        # No literal spells inf or NaN; the bit pattern keeps the exact value at run time.
        bits = struct.unpack("<I", struct.pack("<f", x))[0]
        return Expr(f"uintBitsToFloat(0x{bits:08x}u)")
    if math.copysign(1.0, x) < 0:
        return Expr("-" + float_text(x), UNARY)
    return Expr(float_text(x))


def _same_bits(values: Sequence[object]) -> bool:
    keys = {struct.pack("<d", v) if isinstance(v, float) else repr(v) for v in values}
    return len(keys) == 1


def literal(values: Sequence[object], ty: Type) -> Expr:
    """A constant of a scalar, vector or matrix type (`2.0`, `vec3(0.5)`, `mat2(...)`)."""
    if ty.is_array:
        size = ty.element.components
        elems = [literal(values[i * size : (i + 1) * size], ty.element).text
                 for i in range(ty.length)]
        return Expr(f"{ty.glsl}({', '.join(elems)})")
    if ty.components == 1:
        return _scalar(values[0], ty.scalar)
    if ty.is_vector and _same_bits(values):
        return Expr(f"{ty.glsl}({_scalar(values[0], ty.scalar).text})")
    parts = ", ".join(_scalar(v, ty.scalar).text for v in values)
    return Expr(f"{ty.glsl}({parts})")


# ---- operators --------------------------------------------------------------------------------


def _wrap(e: Expr, need: int) -> str:
    """`e` as an operand that must bind at least as tightly as `need`."""
    return e.text if e.prec >= need else f"({e.text})"


def _operand(e: Expr, need: int, parent: str, right: bool) -> str:
    if e.prec < need:
        return f"({e.text})"
    if right and e.text.startswith("-"):  # `x - (-1.0)`, never `x - -1.0`
        return f"({e.text})"
    if e.op is not None and e.op != parent and e.op in PRECEDENCE and (
        parent in _BIT_OPS
        or (parent in _LOGIC_OPS and e.op in _LOGIC_OPS)
        or (parent in ("eq", "ne") and e.op in _COMPARE_OPS)
    ):
        return f"({e.text})"  # not needed by GLSL, but nobody remembers these precedences
    return e.text


def _args(args: Sequence[Expr]) -> str:
    return ", ".join(a.text for a in args)


def expression(node: Node, args: Sequence[Expr]) -> Expr:
    """The text of a non-leaf `node` whose arguments read as `args`."""
    op = node.op
    if op in PRECEDENCE:
        prec = PRECEDENCE[op]
        left = _operand(args[0], prec, op, right=False)
        right = _operand(args[1], prec + 1, op, right=True)
        return Expr(f"{left} {OPERATOR[op]} {right}", prec, op)
    if op in (Op.NEG, Op.NOT, Op.BITNOT):
        a = args[0]
        inner = f"({a.text})" if a.prec < UNARY or a.text.startswith(("-", "!", "~")) else a.text
        return Expr(OPERATOR[op] + inner, UNARY, op)
    if op == Op.SWIZZLE:
        if node.args[0].type.is_scalar:  # `x.xxx` needs GLSL 4.20; a constructor says the same
            return Expr(f"{node.type.glsl}({args[0].text})")
        base, picked = args[0].text, tuple(node.attr)
        if args[0].swizzled is not None:
            base, inner_picked = args[0].swizzled
            picked = tuple(inner_picked[i] for i in picked)
        elif args[0].prec < POSTFIX:
            base = f"({base})"
        fields = "".join("xyzw"[i] for i in picked)
        simple = base.isidentifier()
        return Expr(f"{base}.{fields}", POSTFIX, None, (base, picked) if simple else None)
    if op == Op.INDEX:
        return Expr(f"{_wrap(args[0], POSTFIX)}[{args[1].text}]", POSTFIX)
    if op == Op.SELECT:
        cond = _wrap(args[0], TERNARY + 1)
        if args[0].op in _LOGIC_OPS:  # `(a || b) ? x : y` reads as intended
            cond = f"({cond})"
        yes, no = (_wrap(x, TERNARY + 1) for x in args[1:])
        return Expr(f"{cond} ? {yes} : {no}", TERNARY, op)
    if op == Op.CONSTRUCT:
        return Expr(f"{node.type.glsl}({_args(args)})")
    if op in (Op.CALL, Op.HELPER):
        return Expr(f"{node.attr}({_args(args)})")
    raise ValueError(f"cannot emit op {op!r}")
