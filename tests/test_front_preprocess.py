"""The preprocessor keeps the user's lines, maps expanded text back to source columns, and
evaluates conditionals the way GLSL compilers do (GL_ES only for ES input)."""

from __future__ import annotations

import pytest

from bandlimit.diagnostics import BandlimitError, SourceFile
from bandlimit.front.glsl.ppexpr import PPExprError, evaluate
from bandlimit.front.glsl.preprocess import Preprocessed, detect_dialect, preprocess


def pp(text: str) -> Preprocessed:
    return preprocess(SourceFile("t.glsl", text))


def test_lines_are_kept_and_comments_blanked() -> None:
    src = "// head\n#define K 2.0\n/* a\n b */ float x = K; // tail\nfloat y;\n"
    out = pp(src)
    assert out.text.count("\n") == src.count("\n")
    lines = out.text.split("\n")
    assert lines[0].strip() == "" and lines[1] == "" and lines[2].strip() == ""
    assert lines[3].split() == ["float", "x", "=", "2.0", ";"]
    assert lines[4] == "float y;"


def test_positions_map_through_expansions() -> None:
    src = "#define SCALE 3.0\nfloat a = SCALE * b;\n"
    out = pp(src)
    i = out.text.index("3.0")
    span = out.span(i, i + 3)
    assert (span.line, span.col, span.end_col) == (2, 11, 16)  # the macro name in the source
    j = out.text.index("b;")
    assert (out.span(j, j + 1).line, out.span(j, j + 1).col) == (2, 19)


def test_function_like_macros() -> None:
    src = "#define SQ(x) ((x) * (x))\n#define MIX(a, b) (a + b)\nfloat v = SQ(1.0 + t) + MIX(SQ(2.0), c);\n"
    line = pp(src).text.split("\n")[2]
    assert "".join(line.split()) == "floatv=((1.0+t)*(1.0+t))+(((2.0)*(2.0))+c);"


def test_macro_call_across_lines_keeps_line_count() -> None:
    src = "#define ADD(a, b) (a + b)\nfloat v = ADD(1.0,\n   2.0);\nfloat w;\n"
    out = pp(src)
    lines = out.text.split("\n")
    assert "".join(lines[1].split()) == "floatv=(1.0+2.0)"
    assert lines[3] == "float w;"


def test_recursive_macro_stops() -> None:
    line = pp("#define A B\n#define B A\nfloat A;\n").text.split("\n")[2]
    assert line.split() == ["float", "A", ";"]


@pytest.mark.parametrize("header, es", [("", False), ("#version 300 es\n", True),
                                         ("#version 100\n", True), ("#version 330\n", False)])
def test_gl_es_follows_the_dialect(header: str, es: bool) -> None:
    src = header + "#ifdef GL_ES\nfloat es;\n#else\nfloat desktop;\n#endif\n"
    out = pp(src)
    assert out.es is es
    assert ("float es;" in out.text) is es and ("float desktop;" in out.text) is not es


def test_webgl_style_input_without_version_is_es100() -> None:
    src = "#ifdef GL_ES\nprecision mediump float;\n#endif\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    assert detect_dialect(src) == (None, True)
    assert "precision mediump float;" in pp(src).text
    assert detect_dialect("vec3 shade(vec2 p) { return vec3(p, 0.0); }") == (None, False)
    assert detect_dialect("// note\n#version 300 es\nvoid main() {}") == ("300 es", True)


def test_if_elif_defined_and_undef() -> None:
    src = ("#define Q 2\n#if Q == 1\nfloat one;\n#elif defined(Q) && Q * 2 == 4\nfloat two;\n"
           "#else\nfloat other;\n#endif\n#undef Q\n#ifndef Q\nfloat gone;\n#endif\n"
           "#if UNDEFINED_NAME\nfloat never;\n#endif\n")
    text = pp(src).text
    assert "float two;" in text and "float gone;" in text
    assert "float one;" not in text and "other" not in text and "never" not in text


def test_line_continuation_in_define() -> None:
    src = "#define LONG(x) \\\n    ((x) + 1.0)\nfloat v = LONG(2.0);\nfloat w;\n"
    lines = pp(src).text.split("\n")
    assert "".join(lines[2].split()) == "floatv=((2.0)+1.0);"
    assert lines[3] == "float w;"


def test_nested_inactive_conditionals() -> None:
    src = "#if 0\n#if 1\nfloat a;\n#else\nfloat b;\n#endif\n#define X\n#endif\n#ifdef X\nfloat c;\n#endif\n"
    text = pp(src).text
    assert "float" not in text


@pytest.mark.parametrize("src, message", [
    ("#if 1\nfloat a;\n", "#if without #endif"),
    ("#endif\n", "#endif without #if"),
    ("#else\n", "#else without #if"),
    ("#define F(a, b) a\nfloat v = F(1.0);\n", "macro F takes 2 argument(s), got 1"),
    ("#define F(a) a\nfloat v = F(1.0;\n", "unterminated call of macro F"),
    ("#pragma once\n#foo\n", "unsupported preprocessor directive #foo"),
])
def test_preprocessor_errors(src: str, message: str) -> None:
    with pytest.raises(BandlimitError) as info:
        pp(src)
    assert info.value.diagnostics[0].message == message
    assert info.value.diagnostics[0].span is not None


@pytest.mark.parametrize("expr, value", [
    ("1 + 2 * 3", 7), ("(1 + 2) * 3", 9), ("!0 && 2 > 1", 1), ("7 / 2 - 7 % 2", 2),
    ("-7 / 2", -3), ("1 << 4 | 1", 17), ("0x10 + 010", 24), ("1 ? 5 : 6", 5), ("~0 == -1", 1),
    ("300 >= 300 || 0", 1),
])
def test_if_expressions(expr: str, value: int) -> None:
    assert evaluate(expr) == value


@pytest.mark.parametrize("expr", ["1 +", "(1", "1 / 0", "1 2", ""])
def test_bad_if_expressions(expr: str) -> None:
    with pytest.raises(PPExprError):
        evaluate(expr)
