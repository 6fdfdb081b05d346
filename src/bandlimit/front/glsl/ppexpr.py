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
            out.append(_literal(lit))
        else:
            out.append(m.group(2))
        pos = m.end()
    return out


def _literal(lit: str) -> int:
    base = 16 if lit[:2].lower() == "0x" else 8 if lit.startswith("0") and len(lit) > 1 else 10
    digits = lit[2:] if base == 16 else lit
    if len(digits) > 40:  # past 64 bits in any base (and Python's limit on int() digits)
        raise PPExprError(f"integer literal {lit[:12]}... is too long")
    try:
        return _wrapped(int(digits, base))
    except ValueError:
        raise PPExprError(f"bad integer literal {lit!r}") from None


def _wrapped(v: int) -> int:
    """`v` as a 64-bit two's-complement value (C's intmax_t): `1 << 60 << 60` stays small."""
    return (v + (1 << 63)) % (1 << 64) - (1 << 63)


def _quotient(a: int, b: int) -> int:
    """C division: truncated toward zero, exact for 64-bit values."""
    if b == 0:
        raise PPExprError("division by zero")
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def _apply(op: str, a: int, b: int) -> int:
    if op in ("<<", ">>") and not 0 <= b < 64:
        raise PPExprError(f"shift by {b} (outside 0..63)")
    return _wrapped({
        "||": lambda: int(bool(a) or bool(b)), "&&": lambda: int(bool(a) and bool(b)),
        "|": lambda: a | b, "^": lambda: a ^ b, "&": lambda: a & b,
        "==": lambda: int(a == b), "!=": lambda: int(a != b), "<": lambda: int(a < b),
        ">": lambda: int(a > b), "<=": lambda: int(a <= b), ">=": lambda: int(a >= b),
        "<<": lambda: a << b, ">>": lambda: a >> b, "+": lambda: a + b, "-": lambda: a - b,
        "*": lambda: a * b, "/": lambda: _quotient(a, b),
        "%": lambda: a - b * _quotient(a, b),
    }[op]())


_UNARY = {"!": lambda v: int(not v), "~": lambda v: ~v, "-": lambda v: _wrapped(-v),
          "+": lambda v: v}
_PREC = {op: level for level, ops in enumerate(_LEVELS) for op in ops}
_TERNARY = -1  # `?` and `?:` bind loosest, right to left
_PREFIX = len(_LEVELS)  # unary operators bind tightest


def _precedence(op: str) -> int | None:
    """The binding strength of an operator-stack entry; None for a '(' (a barrier)."""
    if op == "(":
        return None
    if op in ("?", "?:"):
        return _TERNARY
    return _PREFIX if op.startswith("u") else _PREC[op]


class _Evaluator:
    """Operator precedence with explicit value and operator stacks: no recursion, so neither
    1000 nested parentheses nor 50 000 `!` in a row can exhaust Python's stack. Both branches
    of `?:` and both sides of `&&`/`||` are evaluated, as the recursive parser did."""

    def __init__(self) -> None:
        self.values: list[int] = []
        self.ops: list[str] = []  # "(", "?", "?:", "u!"-style prefixes, binary operators

    def apply_top(self) -> None:
        op = self.ops.pop()
        if op == "?:":
            b, a, cond = self.values.pop(), self.values.pop(), self.values.pop()
            self.values.append(a if cond else b)
        elif op.startswith("u"):
            self.values.append(_UNARY[op[1:]](self.values.pop()))
        else:
            b, a = self.values.pop(), self.values.pop()
            self.values.append(_apply(op, a, b))

    def reduce(self, weaker_than: int) -> None:
        """Apply the pending operators that bind at least as tightly as `weaker_than` + 1."""
        while self.ops and (p := _precedence(self.ops[-1])) is not None and p > weaker_than:
            self.apply_top()

    def operand(self, tok: int | str) -> bool:
        """Take a token where an operand is due; True when the operand is complete."""
        if isinstance(tok, int):
            self.values.append(tok)
            return True
        if tok == "(" or tok in _UNARY:
            self.ops.append(tok if tok == "(" else "u" + tok)
            return False
        raise PPExprError(f"unexpected {tok!r}")

    def operator(self, tok: int | str) -> bool:
        """Take a token where an operator is due; True when another operand is due."""
        if tok == ")":
            while self.ops and self.ops[-1] not in ("?", "("):
                self.apply_top()
            if self.ops and self.ops[-1] == "?":
                raise PPExprError("expected ':'")
            if not self.ops:
                raise PPExprError("unexpected ')'")
            self.ops.pop()
            return False
        if tok == "?":
            self.reduce(_TERNARY)
            self.ops.append("?")
            return True
        if tok == ":":
            while self.ops and self.ops[-1] not in ("?", "("):
                self.apply_top()
            if not self.ops or self.ops[-1] != "?":
                raise PPExprError("unexpected ':'")
            self.ops[-1] = "?:"
            return True
        if isinstance(tok, str) and tok in _PREC:
            self.reduce(_PREC[tok] - 1)  # left to right: equal strength applies first
            self.ops.append(tok)
            return True
        raise PPExprError(f"unexpected {tok!r}")

    def finish(self) -> int:
        while self.ops:
            if self.ops[-1] == "(":
                raise PPExprError("expected ')'")
            if self.ops[-1] == "?":
                raise PPExprError("expected ':'")
            self.apply_top()
        return self.values[-1]


def evaluate(text: str) -> int:
    """The value of a `#if` expression made of integer literals and C operators."""
    toks = _tokens(text)
    if not toks:
        raise PPExprError("empty expression")
    ev = _Evaluator()
    want_operand = True
    for tok in toks:
        want_operand = not ev.operand(tok) if want_operand else ev.operator(tok)
    if want_operand:
        raise PPExprError("unexpected end of expression")
    return ev.finish()
