"""User-facing errors: source files, spans and rendered diagnostics.

Every bad input ends as a `Diagnostic` (file:line:col, message, the source line with a caret,
a hint of what is supported), raised inside a `BandlimitError`; the CLI prints them and exits
with code 2. Broken internal invariants are ordinary exceptions, never diagnostics.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True, slots=True)
class SourceFile:
    path: str
    text: str

    def line(self, lineno: int) -> str:
        lines = self.text.split("\n")
        return lines[lineno - 1].rstrip("\r") if 1 <= lineno <= len(lines) else ""


@dataclass(frozen=True, slots=True)
class Span:
    """A region of a source file; lines and columns count from 1, `end_col` is exclusive."""

    file: SourceFile
    line: int
    col: int
    end_line: int = 0
    end_col: int = 0

    @staticmethod
    def from_points(file: SourceFile, start: tuple[int, int], end: tuple[int, int]) -> Span:
        """From tree-sitter style zero-based (row, byte column) points."""
        text_line = file.line(start[0] + 1)
        col = len(text_line.encode()[: start[1]].decode(errors="replace")) + 1
        end_text = file.line(end[0] + 1)
        end_col = len(end_text.encode()[: end[1]].decode(errors="replace")) + 1
        return Span(file, start[0] + 1, col, end[0] + 1, end_col)


@dataclass(frozen=True, slots=True)
class Diagnostic:
    message: str
    span: Span | None = None
    hint: str | None = None
    path: str | None = None  # for errors about a whole file (no span)
    severity: str = "error"

    def render(self) -> str:
        """`file:line:col: error: message`, the source line, a caret, and the hint."""
        if self.span is None:
            head = f"{self.path or '<input>'}: {self.severity}: {self.message}"
            return head + (f"\n  = hint: {self.hint}" if self.hint else "")
        s = self.span
        out = [f"{s.file.path}:{s.line}:{s.col}: {self.severity}: {self.message}"]
        text = s.file.line(s.line)
        if text.strip():
            shown = text.expandtabs(4) if "\t" not in text else text.replace("\t", " ")
            gutter = f"{s.line:>4} | "
            width = 1
            if s.end_line == s.line and s.end_col > s.col:
                width = s.end_col - s.col
            width = max(1, min(width, max(1, len(shown) - s.col + 1)))
            out.append(gutter + shown)
            out.append(" " * (len(gutter) + s.col - 1) + "^" + "~" * (width - 1))
        if self.hint:
            out.append(f"  = hint: {self.hint}")
        return "\n".join(out)


@dataclass
class BandlimitError(Exception):
    """One or more diagnostics; the CLI renders them and exits with code 2."""

    diagnostics: list[Diagnostic] = field(default_factory=list)

    def __str__(self) -> str:
        return "\n".join(d.render() for d in self.diagnostics)
