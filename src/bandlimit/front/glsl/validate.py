"""Wrapping user source into a complete fragment shader, and validating it with glslang.

`wrap_user_source` adds what the user's file leaves implicit — `#version`, ES precision,
Shadertoy's uniforms, a `main()` that evaluates the entry point at a coordinate — and puts
`#line 1` before the user's text so glslang's line numbers are the user's. The same wrapper
renders the original shader in tests (`target="glsl330"`, `coord_expr=...`).
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from bandlimit.diagnostics import BandlimitError, Diagnostic, Span
from bandlimit.front.glsl.preprocess import (
    ES_VERSIONS,
    Preprocessed,
    detect_dialect,
    strip_comments,
)
from bandlimit.front.glsl.unit import IMPLICIT_UNIFORMS
from bandlimit.glslang import GlslangMessage, GlslangMissing, validate
from bandlimit.inputs import THREE_FRAGMENT_PRELUDE
from bandlimit.ir import Entry

_TARGETS = {"glsl330": "330", "es300": "300 es"}
_QUOTED = re.compile(r"^'(.*?)' :\s*(.*)$")
_QUALIFIER_NOISE = re.compile(
    r"' ?(?:(?:temp|const|global|uniform|in|out|inout|highp|mediump|lowp|smooth|flat)\s+)+")


# a hint per kind of glslang error: what the user can write instead
_HINTS = (
    ("undeclared identifier", "declare variables before use; uniforms as `uniform float NAME;`"),
    ("no matching overloaded function", "call a function defined above, a constructor or a GLSL "
     "built-in, with argument types that match its parameters"),
    ("cannot convert", "convert explicitly, e.g. float(i), vec3(x) or v.xy"),
    ("l-value", "only variables, fields, swizzles and elements can be assigned; const values and "
     "uniforms are read-only"),
    ("Non-L-value", "pass a variable (or field or element) to an out/inout parameter"),
    ("does not return a value", "end every non-void function with return <value>;"),
    ("must return a value", "write return <value>; in a function with a result type"),
    ("index out of range", "indices run from 0 to the array size minus 1"),
    ("not enough data", "give a constructor as many components as its type has"),
    ("too many arguments", "give a constructor as many components as its type has"),
    ("wrong operand types", "both operands need matching types; convert one, e.g. float(i)"),
    ("syntax error", "check the statement just before this point"),
    ("memory exhausted", "split deeply nested expressions, `?:` or `else if` chains with local "
     "variables"),
    ("arrays of arrays", "use a one-dimensional array, indexed as a[i * N + j]"),
    ("only allowed in loops",
     "continue belongs inside a for/while/do loop; break inside a loop or switch"),
    ("only allowed in switch and loops", "break belongs inside a for/while/do loop or a switch"),
)


def _result_to_vec4(entry: Entry, value: str) -> str:
    t = entry.result_type.glsl
    if t == "float":
        return f"vec4(vec3({value}), 1.0)"
    if t == "vec3":
        return f"vec4({value}, 1.0)"
    return value


def _first_line(version: str) -> int:
    """What `#line` says so that the next line is line 1: desktop GLSL before 3.30 numbers
    the directive's own line (glslang follows each version's rule)."""
    number = int(version.split()[0])
    return 0 if version not in ES_VERSIONS and number < 330 else 1


def _without_version(text: str, version: str | None) -> list[str]:
    """The source lines with the `#version` line emptied (ours goes first; lines stay put)."""
    lines = text.split("\n")
    if version is not None:
        for i, line in enumerate(lines):
            if line.strip().startswith("#") and "version" in line:
                lines[i] = ""
                break
    return lines


def wrap_user_source(text: str, entry: Entry, coord_expr: str | None = None,
                     target: str | None = None, declared: Iterable[str] | None = None) -> str:
    """A complete fragment shader that runs `text`'s entry point at every pixel.

    `coord_expr` is the vec2 GLSL expression the entry is evaluated at (default
    `gl_FragCoord.xy`; for a plain `main()` it replaces `gl_FragCoord.xy`). `target` is
    `glsl330` or `es300` to compile for that dialect, or None to keep the source's own version
    (validation). Shadertoy uniforms the text uses but does not declare are declared;
    `declared` overrides the detection of the user's own uniform declarations.
    """
    version, es = detect_dialect(text)
    src_version = version or ("100" if es else "330")
    out_version = _TARGETS[target] if target else src_version
    out_es = out_version in ES_VERSIONS
    es100_source = src_version == "100"
    lines = _without_version(text, version)
    head = [f"#version {out_version}"]
    if out_es:
        head += ["precision highp float;", "precision highp int;"]
    if es100_source and out_version != "100":
        head += ["#define texture2D texture", "#define texture2DLod textureLod"]
        if entry.kind == "main" and entry.out_name == "gl_FragColor":
            head += ["out vec4 _bl_FragColor;", "#define gl_FragColor _bl_FragColor"]
    code = " ".join(lines)
    own = set(declared) if declared is not None else {
        n for n in IMPLICIT_UNIFORMS if re.search(rf"\buniform\b[^;{{}}]*\b{n}\b", code)}
    for name, t in IMPLICIT_UNIFORMS.items():  # Shadertoy's and three.js's
        if name not in own and re.search(rf"\b{name}\b", code):
            head.append(f"uniform {t.glsl} {name};")
    old_desktop = out_version not in ES_VERSIONS and int(out_version.split()[0]) < 130
    out_var = "gl_FragColor" if out_version == "100" or old_desktop else "_bl_out"  # no `out`
    adds_main = entry.kind != "main" or coord_expr is not None
    if adds_main and entry.kind != "main" and out_var == "_bl_out":
        head.append("out vec4 _bl_out;")
    if adds_main:
        head.append("#define main _bl_user_main")
    if entry.kind == "main" and coord_expr is not None:
        head += ["vec4 _bl_FragCoord;", "#define gl_FragCoord _bl_FragCoord"]
    first = _first_line(out_version)
    head.append(f"#line {first}")
    tail: list[str] = []
    if adds_main:
        tail += [f"#line {first} 1", "#undef main"]
        coord = coord_expr or "gl_FragCoord.xy"
        if entry.kind == "shade" and entry.varyings:  # a solid texture: the point (x, y, 0)
            coord = f"vec3({coord}, 0.0)"
        if entry.kind == "shade":
            tail.append("void main() "
                        f"{{ {out_var} = {_result_to_vec4(entry, f'{entry.name}({coord})')}; }}")
        elif entry.kind == "mainImage":
            tail.append(f"void main() {{ vec4 _bl_c = vec4(0.0); {entry.name}(_bl_c, {coord}); "
                        f"{out_var} = _bl_c; }}")
        else:
            call = "_bl_user_main" if entry.name == "main" else entry.name
            tail += ["#undef gl_FragCoord",
                     f"void main() {{ _bl_FragCoord = vec4({coord}, gl_FragCoord.zw); {call}(); }}"]
    return "\n".join(head + lines + tail) + "\n"


def _find(line_text: str, token: str) -> tuple[int, int] | None:
    """The one-based column span of `token` on a source line (its first whole-word match)."""
    if not token:
        return None
    pattern = rf"(?<!\w){re.escape(token)}(?!\w)" if re.match(r"\w", token) else re.escape(token)
    m = re.search(pattern, line_text)
    return (m.start() + 1, m.end() + 1) if m else None


def message_diagnostic(msg: GlslangMessage, pp: Preprocessed, entry_span: Span,
                       version: str) -> Diagnostic:
    """A glslang error as a diagnostic on the user's line and the token it quotes."""
    m = _QUOTED.match(msg.text)
    token, detail = (m.group(1), m.group(2)) if m else ("", msg.text)
    detail = _QUALIFIER_NOISE.sub("'", detail).strip().rstrip(".")
    hint = next((h for key, h in _HINTS if key in f"{token} {detail}"),
                "the shader must be valid GLSL") + \
        f" (checked with glslangValidator as GLSL {version})"
    lines = pp.source.text.split("\n")
    if msg.source == 0 and 1 <= msg.line <= len(lines):
        line = lines[msg.line - 1].rstrip("\r")
        syntax = _SYNTAX.search(detail) if not token else None
        placed = _unexpected_token(pp, msg.line, syntax) if syntax else None
        if placed is not None:
            (start, end), message = placed
            return Diagnostic(message, Span(pp.source, msg.line, start, msg.line, end), hint)
        found = _out_of_range(line, token, detail) or _find(line, token) or _find(
            line, detail.rsplit(": ", 1)[-1] if ": " in detail else "")
        if found is None:  # glslang names an internal operation ('assign'): point at the line
            col = len(line) - len(line.lstrip()) + 1
            found = (col, col + 1)
        message = _message(token, detail, _find(line, token) is not None, version)
        return Diagnostic(message, Span(pp.source, msg.line, found[0], msg.line, found[1]), hint)
    return Diagnostic(f"'{token}': {detail}" if token else detail, entry_span, hint)


def _out_of_range(line: str, token: str, detail: str) -> tuple[int, int] | None:
    """For `'[' : index out of range 'N'`, the subscript `[N]` itself (not the line's first
    `[`), and for arrays of arrays the second bracket: glslang gives the line only."""
    if token == "arrays of arrays":  # the second dimension's bracket
        second = re.search(r"\]\s*(\[)", line)
        return (second.start(1) + 1, second.start(1) + 2) if second else None
    m = re.search(r"out of range '([^']*)'", detail)
    if token != "[" or m is None:
        return None
    at = re.search(r"\[\s*" + re.escape(m.group(1)).replace("\\-", r"-\s*") + r"\s*\]", line)
    return (at.start() + 1, at.end() + 1) if at else None


def _message(token: str, detail: str, on_line: bool, version: str) -> str:
    """glslang's message with its subject: the token when the line shows it, the feature
    glslang names otherwise (`'arrays of arrays' : not supported for this version`)."""
    if detail == "memory exhausted":  # bison's words when glslang's parser stack overflows
        return "the shader nests too deeply for glslangValidator (its parser ran out of stack)"
    if token and "not supported for this version" in detail:
        return f"{token} are not supported in GLSL {version}" if token.endswith("s") else \
            f"{token} is not supported in GLSL {version}"
    if token and (on_line or " " in token):
        return f"'{token}': {detail}"
    return detail


def validate_user_source(pp: Preprocessed, entry: Entry, entry_span: Span) -> None:
    """Raise the glslang errors of the wrapped user source, mapped to the user's lines."""
    version = pp.version or ("100" if pp.es else "330")
    host = (pp.version is None and entry.kind == "main" and bool(entry.varyings)
            and entry.out_name == "gl_FragColor")
    if host:  # a three.js ShaderMaterial: checked as three.js compiles it (WebGL2)
        version = "300 es, as three.js compiles a ShaderMaterial"
    try:
        msgs = validate(THREE_FRAGMENT_PRELUDE + "#line 1\n" + pp.source.text if host
                        else wrap_user_source(pp.source.text, entry))
    except GlslangMissing:
        return  # the lowering still type-checks everything it accepts
    errors = [m for m in msgs if m.severity == "ERROR" and "compilation terminated" not in m.text
              and not m.text.startswith("'' : compilation terminated")]
    if any("Non-L-value" in e.text for e in errors):  # glslang's cascade before the real cause
        errors = [e for e in errors if "l-value required" not in e.text]
    if errors:
        raise BandlimitError([message_diagnostic(e, pp, entry_span, version) for e in errors[:3]])


# glslang's token names in "unexpected X, expecting Y" and the text they stand for
_TOKEN_TEXT = {
    "SEMICOLON": ";", "COMMA": ",", "LEFT_PAREN": "(", "RIGHT_PAREN": ")", "LEFT_BRACE": "{",
    "RIGHT_BRACE": "}", "LEFT_BRACKET": "[", "RIGHT_BRACKET": "]", "DOT": ".", "EQUAL": "=",
    "COLON": ":", "QUESTION": "?", "PLUS": "+", "DASH": "-", "STAR": "*", "SLASH": "/",
    "PERCENT": "%", "LEFT_ANGLE": "<", "RIGHT_ANGLE": ">", "BANG": "!", "TILDE": "~",
    "AMPERSAND": "&", "VERTICAL_BAR": "|", "CARET": "^", "INC_OP": "++", "DEC_OP": "--",
    "AND_OP": "&&", "OR_OP": "||", "EQ_OP": "==", "NE_OP": "!=", "LE_OP": "<=", "GE_OP": ">=",
}
_SYNTAX = re.compile(r"syntax error, unexpected ([^,]+?)(?:, expecting (.+))?$")


def _token_text(kind: str) -> str | None:
    if kind in _TOKEN_TEXT:
        return _TOKEN_TEXT[kind]
    if (re.fullmatch(r"[A-Z][A-Z0-9]*", kind) and not kind.endswith("CONSTANT")
            and kind != "IDENTIFIER"):
        return kind.lower()  # keywords: RETURN -> return, FLOAT -> float
    return None


# what an operand may follow: an operator, an opening bracket or a comma
_WANTS_OPERAND = re.compile(r"(\+\+|--|&&|\|\||\^\^|<<|>>|[<>=!]=|[-+*/%<>=&|^!~?:,(\[])\s*$")


def _unexpected_token(pp: Preprocessed, line_no: int,
                      syntax: re.Match[str]) -> tuple[tuple[int, int], str] | None:
    """Where on its line glslang's `syntax error, unexpected X` is (glslang gives no column),
    and what it means: of X's occurrences the first that follows an operator, which wanted an
    operand (`fract(p.x * )`), else the first. None when X is not on the line."""
    tok = _token_text(syntax.group(1).strip())
    code = strip_comments(pp.source, pp.line_starts, check_ascii=False).split("\n")
    line = code[line_no - 1] if line_no <= len(code) else ""
    cols = [k.start() for k in re.finditer(re.escape(tok), line)] if tok else []
    if tok is None or not cols:
        return None
    after = [(c, w) for c in cols if (w := _WANTS_OPERAND.search(line[:c])) is not None]
    col, before = after[0] if after else (cols[0], None)
    expected = [_token_text(e.strip()) for e in (syntax.group(2) or "").split(" or ") if e.strip()]
    if expected and all(expected):
        wanted = " or ".join(f"'{e}'" for e in expected)
        message = f"syntax error: expected {wanted} before '{tok}'"
    elif before is not None:
        message = (f"syntax error: expected an expression after '{before.group(1)}', "
                   f"found '{tok}'")
    else:
        message = f"syntax error: unexpected '{tok}'"
    return (col + 1, col + 1 + len(tok)), message


def refine_syntax_errors(pp: Preprocessed, found: list[Diagnostic]) -> list[Diagnostic]:
    """tree-sitter finds where the parse broke; glslang says what it expected. Combine them
    into `expected ';' before 'return'` at the end of the previous token, when glslang agrees."""
    version = pp.version or ("100" if pp.es else "330")
    text = "\n".join([f"#version {version}", f"#line {_first_line(version)}"]
                     + _without_version(pp.source.text, pp.version))
    try:
        msgs = validate(text)
    except GlslangMissing:
        return found
    m = next((_SYNTAX.search(x.text) for x in msgs if x.severity == "ERROR"
              and _SYNTAX.search(x.text)
              and x.source == 0), None)
    line_no = next((x.line for x in msgs if x.severity == "ERROR" and _SYNTAX.search(x.text)), 0)
    lines = pp.source.text.split("\n")
    if m is None or not 1 <= line_no <= len(lines) or m.group(1) == "end of file":
        return found
    tok = _token_text(m.group(1).strip())
    line = lines[line_no - 1].rstrip("\r")
    ts = found[0].span if found else None
    cols = [k.start() + 1 for k in re.finditer(re.escape(tok), line)] if tok else []
    if ts is not None and ts.line == line_no and (not cols or ts.col in cols):
        col = ts.col
    elif cols:
        col = min(cols,
                  key=lambda c: abs(c - ts.col) if ts is not None and ts.line == line_no else c)
    else:
        return found
    shown = tok if tok else m.group(1).strip().lower()
    expected = [_token_text(e.strip()) for e in (m.group(2) or "").split(" or ") if e.strip()]
    hint = found[0].hint if found else None
    if expected and all(expected):
        # clang style: the caret goes right after the token that should have been followed
        offset = pp.line_starts[line_no - 1] + col - 1
        code = strip_comments(pp.source, pp.line_starts, check_ascii=False)
        prev = len(code[:offset].rstrip())
        if prev > 0:
            pl, pc = pp.position(prev - 1)
            span = Span(pp.source, pl, pc + 1, pl, pc + 2)
            wanted = " or ".join(f"'{e}'" for e in expected)
            return [Diagnostic(f"syntax error: expected {wanted} before '{shown}'", span, hint)]
    span = Span(pp.source, line_no, col, line_no, col + len(tok or "x"))
    return [Diagnostic(f"syntax error: unexpected '{shown}'", span, hint)]
