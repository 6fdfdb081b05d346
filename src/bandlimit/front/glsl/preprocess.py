"""The GLSL preprocessor, keeping every line where it was.

Comments become spaces, directive lines and lines in false conditionals become empty lines,
and macros are expanded in place, so the output has the source's lines; an offset map sends
every output position back to a source position (an expansion maps to its macro's name), which
is how tree-sitter positions in the expanded text become spans in the user's file.

Supported: object-like and function-like `#define` (no `#`/`##` operators), `#undef`,
`#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` with integer expressions and `defined`,
`#version`, and `#extension`/`#pragma`/`#line` (ignored). `GL_ES` is defined for ES input.
"""

from __future__ import annotations

import bisect
import re
from collections.abc import Callable
from dataclasses import dataclass

from bandlimit.diagnostics import BandlimitError, Diagnostic, SourceFile, Span
from bandlimit.front.glsl.macros import Expander, Macro, predefined
from bandlimit.front.glsl.ppexpr import PPExprError, evaluate

_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*(\w*)(.*)$", re.S)
_ES100_HINTS = re.compile(r"\b(?:gl_FragColor|gl_FragData|texture2D|varying)\b")
_WORD = re.compile(r"\w*")
ES_VERSIONS = ("100", "300 es", "310 es", "320 es")
_HINT = ("supported directives: #define (object-like and simple function-like), #undef, "
         "#if/#ifdef/#ifndef/#elif/#else/#endif, #version, #extension, #pragma")

@dataclass(frozen=True)
class Preprocessed:
    """Expanded ASCII text with the source's line structure, and its position map."""

    source: SourceFile
    text: str
    version: str | None  # the `#version` text: "330", "300 es", "100"; None when absent
    es: bool  # GLSL ES input (GL_ES defined)
    out_starts: tuple[int, ...]
    src_starts: tuple[int, ...]
    literal: tuple[bool, ...]
    line_starts: tuple[int, ...]

    def src_offset(self, out: int) -> int:
        i = max(0, bisect.bisect_right(self.out_starts, out) - 1)
        return self.src_starts[i] + (out - self.out_starts[i] if self.literal[i] else 0)

    def position(self, src: int) -> tuple[int, int]:
        """One-based (line, column) of a source character offset."""
        i = bisect.bisect_right(self.line_starts, src) - 1
        return i + 1, src - self.line_starts[i] + 1

    def span(self, out_start: int, out_end: int) -> Span:
        """The source span of output characters [out_start, out_end)."""
        sline, scol = self.position(self.src_offset(out_start))
        i = bisect.bisect_right(self.out_starts, out_start) - 1
        if i >= 0 and not self.literal[i]:
            # an expansion: point at the macro name that produced it
            j = bisect.bisect_right(self.out_starts, max(out_start, out_end - 1)) - 1
            if j == i:
                name = _WORD.match(self.source.text, self.src_starts[i])  # no copy of the rest
                width = len(name.group(0)) if name else 0
                return Span(self.source, sline, scol, sline, scol + max(1, width))
        eline, ecol = self.position(self.src_offset(max(out_start, out_end - 1)))
        return Span(self.source, sline, scol, eline, ecol + 1)


def _line_starts(text: str) -> tuple[int, ...]:
    starts = [0]
    for m in re.finditer("\n", text):
        starts.append(m.end())
    return tuple(starts)


def strip_comments(source: SourceFile, line_starts: tuple[int, ...],
                   check_ascii: bool = True) -> str:
    """Comments as spaces (newlines kept); non-ASCII outside comments is a diagnostic."""
    text = source.text
    out = []
    i, n = 0, len(text)
    while i < n:
        j = min((k for k in (text.find("//", i), text.find("/*", i)) if k >= 0), default=n)
        code = text[i:j]
        if check_ascii and not code.isascii():
            k = i + next(m for m, ch in enumerate(code) if not ch.isascii())
            line = bisect.bisect_right(line_starts, k)
            col = k - line_starts[line - 1] + 1
            raise BandlimitError([Diagnostic(
                f"non-ASCII character {text[k]!r} outside a comment",
                Span(source, line, col, line, col + 1),
                hint="GLSL source uses ASCII characters; non-ASCII text is allowed "
                     "in comments only")])
        out.append(code)
        if j >= n:
            break
        if text.startswith("//", j):
            end = text.find("\n", j)
            end = n if end < 0 else end
        else:
            end = text.find("*/", j + 2)
            if end < 0:
                line = bisect.bisect_right(line_starts, j)
                col = j - line_starts[line - 1] + 1
                raise BandlimitError([Diagnostic(
                    "unterminated /* comment", Span(source, line, col, line, col + 2),
                    hint="close the comment with */")])
            end += 2
        out.append("".join("\n" if ch == "\n" else " " for ch in text[j:end]))
        i = end
    return "".join(out)


def _version_of(lines: list[str]) -> tuple[str | None, int]:
    """The `#version` text and its zero-based line, or (None, -1)."""
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        m = _DIRECTIVE.match(line)
        if m and m.group(1) == "version":
            return " ".join(m.group(2).split()), i
        return None, -1
    return None, -1


def _dialect(stripped: str) -> tuple[str | None, int, bool]:
    lines = stripped.split("\n")
    version, version_line = _version_of(lines)
    es = version in ES_VERSIONS if version else bool(_ES100_HINTS.search(stripped))
    return version, version_line, es


def detect_dialect(text: str) -> tuple[str | None, bool]:
    """The `#version` text of a shader (None when absent) and whether it is GLSL ES. A file
    without `#version` that uses gl_FragColor or texture2D is GLSL ES 1.00 (WebGL style)."""
    src = SourceFile("<shader>", text)
    version, _, es = _dialect(strip_comments(src, _line_starts(text), check_ascii=False))
    return version, es


_DESKTOP_VERSIONS = ("110", "120", "130", "140", "150", "330", "400", "410", "420", "430", "440",
                     "450", "460")
_VERSION_HINT = ("write #version 330 (desktop), #version 300 es or #version 100 (GLSL ES), "
                 "or leave the line out")


def _checked_dialect(source: SourceFile, line_starts: tuple[int, ...],
                     stripped: str) -> tuple[str | None, int, bool]:
    """`_dialect`, with a `#version` glslang does not know as a diagnostic."""
    version, version_line, es = _dialect(stripped)
    if version is not None:
        at = _version_number_at(stripped.split("\n"), line_starts, version_line)
        _check_version(version, source, line_starts, at)
    return version, version_line, es


def _version_number_at(lines: list[str], line_starts: tuple[int, ...], version_line: int) -> int:
    """The source offset of the text after `#version` (where its diagnostics point)."""
    m = _DIRECTIVE.match(lines[version_line])
    assert m is not None
    return line_starts[version_line] + m.start(2) + len(m.group(2)) - len(m.group(2).lstrip())


def _check_version(version: str, source: SourceFile, line_starts: tuple[int, ...],
                   at: int) -> None:
    """A `#version` glslang knows (desktop with an optional profile, or ES), else a diagnostic
    on its number at offset `at` (glslang's own names a temporary file and the next line)."""

    def error(message: str, width: int) -> BandlimitError:
        return _error_at(source, line_starts, message, at, _VERSION_HINT, width)

    words = version.split()
    desktop = (len(words) in (1, 2) and words[0] in _DESKTOP_VERSIONS
               and (len(words) == 1 or words[1] in ("core", "compatibility")))
    if version in ES_VERSIONS or desktop:
        return
    shown = version if len(version) <= 20 else version[:20] + "..."
    if words and words[0] in ("300", "310", "320") and len(words) == 1:
        raise error(f"GLSL version {shown} needs the es profile: #version {shown} es",
                    len(words[0]))
    raise error(f"unsupported GLSL version '{shown}'" if words else "#version needs a number",
                max(1, len(words[0]) if words else 1))


class _Output:
    """The expanded text in chunks, each with the source offset it came from."""

    def __init__(self) -> None:
        self.outs: list[int] = []
        self.srcs: list[int] = []
        self.lits: list[bool] = []
        self.chunks: list[str] = []
        self.size = 0

    def emit(self, text: str, src: int, literal: bool) -> None:
        if text:
            self.outs.append(self.size)
            self.srcs.append(src)
            self.lits.append(literal)
            self.chunks.append(text)
            self.size += len(text)


def _error_at(source: SourceFile, line_starts: tuple[int, ...], message: str, offset: int,
              hint: str = _HINT, width: int = 1) -> BandlimitError:
    line = bisect.bisect_right(line_starts, offset)
    col = offset - line_starts[line - 1] + 1
    return BandlimitError([Diagnostic(message, Span(source, line, col, line, col + width), hint)])


def preprocess(source: SourceFile) -> Preprocessed:
    line_starts = _line_starts(source.text)
    stripped = strip_comments(source, line_starts)
    lines = stripped.split("\n")
    version, version_line, es = _checked_dialect(source, line_starts, stripped)
    macros = predefined(version, es)
    expander = Expander(macros)
    out = _Output()
    emit = out.emit

    def error(message: str, offset: int, hint: str = _HINT, width: int = 1) -> BandlimitError:
        return _error_at(source, line_starts, message, offset, hint, width)

    # conditional stack: (parent active, this branch active, a branch was taken, #else seen)
    stack: list[list[bool]] = []
    active = True
    run_start: int | None = None  # first line of the pending run of active code lines
    i = 0

    def flush(upto: int) -> None:
        nonlocal run_start
        if run_start is not None:
            text = "\n".join(lines[run_start:upto])
            expander.expand(text, line_starts[run_start], frozenset(), emit, error)
            if upto < len(lines):
                emit("\n", line_starts[upto] - 1, True)
            run_start = None

    while i < len(lines):
        line = lines[i]
        m = _DIRECTIVE.match(line)
        if m is None:
            if active:
                if run_start is None:
                    run_start = i
            else:
                flush(i)
                if i + 1 < len(lines):
                    emit("\n", line_starts[i + 1] - 1, True)
            i += 1
            continue
        flush(i)
        first = i
        body = m.group(2)
        while body.rstrip().endswith("\\") and i + 1 < len(lines):  # line continuation
            i += 1
            body = body.rstrip()[:-1] + " " + lines[i]
        name = m.group(1)
        at = line_starts[first] + line.index("#")
        _directive(name, body, at, first, version_line, active, stack, macros, expander, error)
        active = all(frame[1] for frame in stack)
        for k in range(first, min(i + 1, len(lines) - 1)):  # the directive's lines stay lines
            emit("\n", line_starts[k + 1] - 1, True)
        i += 1
    flush(len(lines))
    if stack:
        raise error("#if without #endif", line_starts[len(lines) - 1],
                    "close every #if/#ifdef with #endif")
    return Preprocessed(source, "".join(out.chunks), version, es, tuple(out.outs),
                        tuple(out.srcs), tuple(out.lits), line_starts)


def _directive(name: str, body: str, at: int, line: int, version_line: int, active: bool,
               stack: list[list[bool]], macros: dict[str, Macro], expander: Expander,
               error: Callable[..., BandlimitError]) -> None:
    """Apply one directive (`name` without '#') to the conditional stack and macro table."""
    words = body.split()
    if name in ("if", "ifdef", "ifndef"):
        if not active:
            stack.append([False, False, True, False])
            return
        if name == "if":
            taken = _condition(body, at, expander, error)
        else:
            if not words:
                raise error(f"#{name} needs a macro name", at)
            taken = (words[0] in macros) == (name == "ifdef")
        stack.append([True, taken, taken, False])
    elif name in ("elif", "else"):
        if not stack or stack[-1][3]:
            raise error(f"#{name} without #if", at, "every #elif/#else follows an #if/#ifdef")
        frame = stack[-1]
        if name == "else":
            frame[3] = True
            frame[1] = frame[0] and not frame[2]
        else:
            frame[1] = frame[0] and not frame[2] and _condition(body, at, expander, error)
        frame[2] = frame[2] or frame[1]
    elif name == "endif":
        if not stack:
            raise error("#endif without #if", at, "every #endif closes an #if/#ifdef")
        stack.pop()
    elif not active:
        return
    elif name == "define":
        _define(body, at, macros, error)
    elif name == "undef":
        if words:
            macros.pop(words[0], None)
    elif name == "version":
        if line != version_line:
            raise error("#version must be the first line of the shader", at,
                        "move #version to the top, before any other code")
    elif name == "error":
        raise error(f"#error {body.strip()}", at, "the shader's own #error directive fired")
    elif name in ("extension", "pragma", "line", ""):
        return
    else:
        raise error(f"unsupported preprocessor directive #{name}", at, width=len(name) + 1)


_DEFINE = re.compile(r"\s*([A-Za-z_]\w*)(\([^)]*\))?(.*)$", re.S)


def _define(body: str, at: int, macros: dict[str, Macro],
            error: Callable[..., BandlimitError]) -> None:
    m = _DEFINE.match(body)
    if m is None:
        raise error("#define needs a macro name", at)
    name, params, value = m.group(1), m.group(2), m.group(3).strip()
    if params is not None and body.lstrip().startswith(name + "("):
        names = tuple(p.strip() for p in params[1:-1].split(",")) if params[1:-1].strip() else ()
        if not all(re.fullmatch(r"[A-Za-z_]\w*", p) for p in names):
            raise error(f"bad parameter list in #define {name}", at)
        if "#" in value:
            raise error(f"macro {name} uses the # or ## operator, which is not supported", at)
        macros[name] = Macro(name, value, names)
    else:
        value = ((params or "") + m.group(3)).strip()
        if "#" in value:
            raise error(f"macro {name} uses the # or ## operator, which is not supported", at)
        macros[name] = Macro(name, value, None)


_DEFINED = re.compile(r"\bdefined\s*(?:\(\s*([A-Za-z_]\w*)\s*\)|([A-Za-z_]\w*))")


def _condition(body: str, at: int, expander: Expander,
               error: Callable[..., BandlimitError]) -> bool:
    text = _DEFINED.sub(lambda m: "1" if (m.group(1) or m.group(2)) in expander.macros else "0",
                        body)
    text = expander.guarded_text(text, lambda message, hint: error(message, at, hint))
    text = re.sub(r"\b[A-Za-z_]\w*\b", "0", text)  # C: undefined names are 0
    try:
        return evaluate(text) != 0
    except PPExprError as exc:
        raise error(f"bad #if expression: {exc}", at, "#if takes an integer expression of "
                    "literals, macros, defined(NAME) and C operators") from None
