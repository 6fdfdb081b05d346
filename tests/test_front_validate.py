"""`wrap_user_source` makes complete shaders that glslang accepts in every dialect, and
glslang's messages land on the user's own lines and tokens."""

from __future__ import annotations

import pytest

from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import parse_shader, wrap_user_source
from bandlimit.glslang import errors

SHADE = "vec3 shade(vec2 p) { return vec3(fract(p * 4.0), iTime); }\n"
IMAGE = "void mainImage(out vec4 c, in vec2 xy) { c = vec4(xy / iResolution.xy, 0.0, 1.0); }\n"
BOS = ("#ifdef GL_ES\nprecision mediump float;\n#endif\nuniform vec2 u_resolution;\n"
       "void main() { gl_FragColor = vec4(gl_FragCoord.xy / u_resolution, 0.0, 1.0); }\n")
ES300 = ("#version 300 es\nprecision highp float;\nout vec4 color;\n"
         "void main() { color = vec4(gl_FragCoord.xy, 0.0, 1.0); }\n")


@pytest.mark.parametrize("src", [SHADE, IMAGE, BOS, ES300], ids=["shade", "mainImage", "bos", "es300"])
@pytest.mark.parametrize("target", [None, "glsl330", "es300"])
@pytest.mark.parametrize("coord", [None, "gl_FragCoord.xy / 32.0"])
def test_wrapped_sources_validate(src: str, target: str | None, coord: str | None) -> None:
    entry = parse_shader(src).entry
    text = wrap_user_source(src, entry, coord_expr=coord, target=target)
    assert errors(text) == [], text
    first = text.split("\n", 1)[0]
    assert first == {None: first, "glsl330": "#version 330", "es300": "#version 300 es"}[target]


def test_wrapper_declares_only_missing_shadertoy_uniforms() -> None:
    entry = parse_shader(SHADE).entry
    text = wrap_user_source(SHADE, entry)
    assert "uniform float iTime;" in text and "iResolution" not in text
    own = "uniform float iTime;\n" + SHADE
    assert wrap_user_source(own, entry).count("uniform float iTime;") == 1


def test_wrapper_keeps_user_line_numbers() -> None:
    entry = parse_shader(ES300).entry
    text = wrap_user_source(ES300, entry, coord_expr="gl_FragCoord.xy * 0.5", target="glsl330")
    lines = text.split("\n")
    start = lines.index("#line 1") + 1
    assert lines[start] == ""  # the user's #version line, emptied
    assert lines[start + 3] == ES300.split("\n")[3]


def _error(src: str) -> str:
    with pytest.raises(BandlimitError) as info:
        parse_shader(src, "u.glsl")
    return info.value.diagnostics[0].render()


def test_glslang_error_maps_to_user_line_after_preamble() -> None:
    src = BOS.replace("gl_FragColor = vec4(", "gl_FragColor = vec3(")
    text = _error(src)
    assert text.startswith("u.glsl:5:")
    assert "  5 | void main()" in text


def test_glslang_error_column_is_the_quoted_token() -> None:
    src = "#version 330\n\nvec3 shade(vec2 p) {\n    float k = 1.0;\n    return vec3(p, k) * missing;\n}\n"
    text = _error(src)
    assert text.splitlines()[0] == "u.glsl:5:25: error: 'missing': undeclared identifier"
    assert text.splitlines()[2].index("^") == len("   5 | ") + 24


def test_es300_input_is_validated_as_es300() -> None:
    # implicit int -> float conversion is GLSL 330 but not ES 3.00
    src = "#version 300 es\nprecision highp float;\nvec3 shade(vec2 p) { float x = 1; return vec3(x); }\n"
    text = _error(src)
    assert text.startswith("u.glsl:3:") and "GLSL 300 es" in text
    parse_shader(src.replace("#version 300 es\n", "#version 330\n"))  # fine in GLSL 330


@pytest.mark.parametrize("version", ["110", "120", "150", "330", "100", "300 es"])
def test_line_numbers_in_every_version(version: str) -> None:
    # desktop GLSL before 3.30 counts #line differently; the mapping must not shift
    src = f"#version {version}\n// two\nfloat shade(vec2 p) {{\n  return p.x + missing;\n}}\n"
    assert _error(src).startswith("u.glsl:4:16: error: 'missing'")
