"""Macros of the GLSL preprocessor: the table's entries, and their expansion, bounded.

`Expander.expand` replaces every macro in a run of code lines, reporting each piece of output
with the source offset it came from (an expansion maps to its macro's name), which is how the
preprocessor keeps positions; nested expansions (bodies, arguments) go through `expand_text`.
Object-like and function-like macros are supported, without the `#` and `##` operators.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from bandlimit.diagnostics import BandlimitError

_TOKEN = re.compile(r"(?P<id>[A-Za-z_]\w*)|(?P<num>\.?\d(?:[eEpP][+-]|[\w.])*)"
                    r"|(?P<ws>\s+)|(?P<op>.)", re.S)
_CALL_OPEN = re.compile(r"\s*\(")
Emit = Callable[[str, int, bool], None]

# Bounds on macro expansion (issue 17: `#define A1 (A0+A0)` ... 39 levels doubles 39 times):
# the characters expansions produce, summed over every level of nesting (so the work done is
# bounded too, not only the output), and how deeply expansions may nest.
MAX_EXPANSION = 1 << 20
MAX_MACRO_DEPTH = 200
_LIMIT_HINT = ("a macro that uses another one twice doubles with every level; write the "
               "repeated part as a function or a local variable")


class ExpansionLimit(Exception):
    """An expansion past `MAX_EXPANSION` or `MAX_MACRO_DEPTH` (the caller adds the position)."""


@dataclass(frozen=True, slots=True)
class Macro:
    name: str
    body: str
    params: tuple[str, ...] | None  # None: object-like


class Expander:
    """Macro table and expansion; positions are reported through `emit`."""

    def __init__(self, macros: dict[str, Macro]) -> None:
        self.macros = macros
        self.produced = 0  # characters all expansions so far produced (`MAX_EXPANSION`)
        self.depth = 0

    def expand_text(self, text: str, hide: frozenset[str]) -> str:
        if self.depth >= MAX_MACRO_DEPTH:
            raise ExpansionLimit(f"macro expansions nest more than {MAX_MACRO_DEPTH} deep")
        parts: list[str] = []
        self.depth += 1
        try:
            self.expand(text, 0, hide, lambda s, _o, _l: parts.append(s), None)
        finally:
            self.depth -= 1
        out = "".join(parts)
        self.produced += len(out)
        if self.produced > MAX_EXPANSION:
            raise ExpansionLimit(f"macro expansion is too large (over {MAX_EXPANSION} characters)")
        return out

    def guarded_text(self, text: str, error: Callable[[str, str], BandlimitError]) -> str:
        """`expand_text` at the top level, a limit turned into `error(message, hint)`."""
        try:
            return self.expand_text(text, frozenset())
        except ExpansionLimit as exc:
            raise error(str(exc), _LIMIT_HINT) from None

    def expand(self, text: str, base: int, hide: frozenset[str], emit: Emit,
               error: Callable[..., BandlimitError] | None) -> None:
        """Expand `text` (starting at source offset `base`), emitting literal text and
        expansions; `error(message, offset)` builds a diagnostic (None: nested, where a limit
        passes up to the outermost expansion, whose macro name the diagnostic points at)."""
        pos, n = 0, len(text)
        lit_start = 0
        while pos < n:
            m = _TOKEN.match(text, pos)
            assert m is not None
            name = m.group("id")
            macro = self.macros.get(name) if name else None
            if macro is None or name in hide:
                pos = m.end()
                continue
            try:
                body, end = self._occurrence(text, m, macro, hide, base, error)
            except ExpansionLimit as exc:
                if error is None:
                    raise
                raise error(str(exc), base + m.start(), _LIMIT_HINT, len(name)) from None
            if body is None:
                pos = end
                continue
            if lit_start < m.start():
                emit(text[lit_start:m.start()], base + lit_start, True)
            emit(f" {body.replace(chr(10), ' ')} ", base + m.start(), False)
            newlines = text.count("\n", m.start(), end)
            for _ in range(newlines):  # keep the line count when a call spans lines
                emit("\n", base + m.start(), False)
            pos = lit_start = end
        if lit_start < n:
            emit(text[lit_start:], base + lit_start, True)

    def _occurrence(self, text: str, m: re.Match[str], macro: Macro, hide: frozenset[str],
                    base: int, error: Callable[..., BandlimitError] | None,
                    ) -> tuple[str | None, int]:
        """The expansion of the macro named at `m` and where its call ends; no expansion (None)
        for a function-like macro's name without a well-formed call."""
        name, end = macro.name, m.end()
        if macro.params is None:
            return self.expand_text(macro.body, hide | {name}), end
        call = self._call_args(text, end)
        if call is None:
            if self._unterminated(text, end) and error is not None:
                raise error(f"unterminated call of macro {name}", base + m.start())
            return None, end
        args, end = call
        if len(args) != len(macro.params) and not (args == [""] and not macro.params):
            if error is not None:
                raise error(f"macro {name} takes {len(macro.params)} argument(s), "
                            f"got {len(args)}", base + m.start())
            return None, end
        expanded = {p: self.expand_text(a, hide) for p, a in zip(macro.params, args)}
        subst = "".join(
            expanded.get(t.group(0), t.group(0)) if t.group("id") else t.group(0)
            for t in _TOKEN.finditer(macro.body))
        return self.expand_text(subst, hide | {name}), end

    @staticmethod
    def _call_args(text: str, pos: int) -> tuple[list[str], int] | None:
        m = _CALL_OPEN.match(text, pos)
        if m is None:
            return None
        depth, i, start = 1, m.end(), m.end()
        args: list[str] = []
        while i < len(text):
            ch = text[i]
            if ch == "(":
                depth += 1
            elif ch == ")":
                depth -= 1
                if depth == 0:
                    args.append(text[start:i].strip())
                    return args, i + 1
            elif ch == "," and depth == 1:
                args.append(text[start:i].strip())
                start = i + 1
            i += 1
        return None

    @staticmethod
    def _unterminated(text: str, pos: int) -> bool:
        return _CALL_OPEN.match(text, pos) is not None


def predefined(version: str | None, es: bool) -> dict[str, Macro]:
    """The macros GLSL defines before the first line (`__VERSION__`, and `GL_ES` for ES)."""
    number = (version or ("100" if es else "330")).split()[0]
    macros = {"__VERSION__": Macro("__VERSION__", number, None)}
    if es:
        macros["GL_ES"] = Macro("GL_ES", "1", None)
        macros["GL_FRAGMENT_PRECISION_HIGH"] = Macro("GL_FRAGMENT_PRECISION_HIGH", "1", None)
    return macros
