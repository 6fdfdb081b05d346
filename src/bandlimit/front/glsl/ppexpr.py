"""Integer expressions of `#if` (C semantics), after `defined` and macros are replaced."""

from __future__ import annotations

import re

_TOK = re.compile(r"\s*(?:(0[xX][0-9a-fA-F]+|\d+)[uUlL]*"
                  r"|(\|\||&&|==|!=|<=|>=|<<|>>|[-+*/%()!~<>&|^?:]))")

# binary operators by precedence level, loosest first
_LEVELS: tuple[tuple[str, ...], ...] = (
    ("||",), ("&&",), ("|",), ("^",), ("&",), ("==", "!="), ("<", ">", "<=", ">="), ("<<", ">>"),
    ("+", "-"), ("*", "/", "%"),
)


class PPExprError(ValueError):
    """A malformed `#if` expression."""


def _tokens(text: str) -> list[int | str]:
    out: list[int | str] = []
    pos = 0
    text = text.rstrip()
    while pos < len(text):
        m = _TOK.match(text, pos)
        if m is None:
            raise PPExprError(f"unexpected {text[pos:].strip()[:10]!r}")
        if m.group(1):
            lit = m.group(1)
            out.append(int(lit, 16) if lit[:2].lower() == "0x" else int(lit, 8)
                       if lit.startswith("0") and len(lit) > 1 else int(lit))
        else:
            out.append(m.group(2))
        pos = m.end()
    return out


def _apply(op: str, a: int, b: int) -> int:
    if op in ("/", "%") and b == 0:
        raise PPExprError("division by zero")
    return {
        "||": lambda: int(bool(a) or bool(b)), "&&": lambda: int(bool(a) and bool(b)),
        "|": lambda: a | b, "^": lambda: a ^ b, "&": lambda: a & b,
        "==": lambda: int(a == b), "!=": lambda: int(a != b), "<": lambda: int(a < b),
        ">": lambda: int(a > b), "<=": lambda: int(a <= b), ">=": lambda: int(a >= b),
        "<<": lambda: a << b, ">>": lambda: a >> b, "+": lambda: a + b, "-": lambda: a - b,
        "*": lambda: a * b, "/": lambda: int(a / b), "%": lambda: a - b * int(a / b),
    }[op]()


class _Parser:
    def __init__(self, toks: list[int | str]) -> None:
        self.toks = toks
        self.i = 0

    def peek(self) -> int | str | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self) -> int | str:
        tok = self.peek()
        if tok is None:
            raise PPExprError("unexpected end of expression")
        self.i += 1
        return tok

    def ternary(self) -> int:
        cond = self.binary(0)
        if self.peek() == "?":
            self.take()
            a = self.ternary()
            if self.take() != ":":
                raise PPExprError("expected ':'")
            b = self.ternary()
            return a if cond else b
        return cond

    def binary(self, level: int) -> int:
        if level == len(_LEVELS):
            return self.unary()
        value = self.binary(level + 1)
        while self.peek() in _LEVELS[level]:
            op = str(self.take())
            value = _apply(op, value, self.binary(level + 1))
        return value

    def unary(self) -> int:
        tok = self.take()
        if isinstance(tok, int):
            return tok
        if tok == "(":
            value = self.ternary()
            if self.take() != ")":
                raise PPExprError("expected ')'")
            return value
        if tok in ("!", "~", "-", "+"):
            v = self.unary()
            return {"!": int(not v), "~": ~v, "-": -v, "+": v}[tok]
        raise PPExprError(f"unexpected {tok!r}")


def evaluate(text: str) -> int:
    """The value of a `#if` expression made of integer literals and C operators."""
    parser = _Parser(_tokens(text))
    if not parser.toks:
        raise PPExprError("empty expression")
    value = parser.ternary()
    if parser.peek() is not None:
        raise PPExprError(f"unexpected {parser.peek()!r}")
    return value
