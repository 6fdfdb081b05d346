"""First smoke tests of the GLSL front end: the built-in shaders and the three entry forms."""

from __future__ import annotations

import pytest

from bandlimit.front.glsl import parse_shader
from bandlimit.ir import VEC2, VEC3, VEC4, input_, verify
from bandlimit.shaders import builtin_names, builtin_path


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_shaders_lower(name: str) -> None:
    path = builtin_path(name)
    assert path is not None
    prog = parse_shader(path.read_text(), str(path))
    verify(prog)
    assert prog.entry.kind == "shade"
    assert prog.input is input_("p", VEC2)
    assert prog.result.type == VEC3


def test_entry_forms() -> None:
    st = parse_shader("void mainImage(out vec4 c, in vec2 xy) { c = vec4(xy, iTime, 1.0); }")
    assert (st.entry.kind, st.entry.param, st.entry.out_name) == ("mainImage", "xy", "c")
    assert [u.name for u in st.uniforms] == ["iTime"] and not st.uniforms[0].declared
    main = parse_shader("#version 300 es\nprecision highp float;\nout vec4 o;\n"
                        "void main() { o = gl_FragCoord; }")
    assert (main.entry.kind, main.output_decl, main.dialect) == ("main", "o", "es300")
    assert main.result is input_("gl_FragCoord", VEC4)


def test_cli_check_reports_a_valid_shader(capsys: pytest.CaptureFixture[str]) -> None:
    from bandlimit.cli import main

    assert main(["check", "checker2"]) == 0
    out = capsys.readouterr().out
    assert "entry point   shade shade -> vec3" in out
    assert "functions     shade" in out
