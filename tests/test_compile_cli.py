"""`bandlimit compile` as a user runs it: outputs, options, refusals."""

from __future__ import annotations

from pathlib import Path

import pytest

from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_shader
from bandlimit.glslang import errors
from bandlimit.shaders import builtin_path

CHECKER2 = builtin_path("checker2")


def test_compile_writes_a_validating_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "c_bl.glsl"
    assert main(["compile", "checker2", "-o", str(out)]) == 0
    text = out.read_text()
    assert "vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)" in text and "vec3 shade_bl(vec2 p)" in text
    assert "// band-limited step (line 4) [site 1]" in text
    assert "6 candidate sites, 6 replaced" in capsys.readouterr().out
    assert errors("#version 330\n" + text + "out vec4 o; void main() { o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }") == []


def test_compile_refuses_to_overwrite_its_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = tmp_path / "s.glsl"
    original = CHECKER2.read_text()
    src.write_text(original)
    assert main(["compile", str(src), "-o", str(src)]) == 2
    assert "refusing to overwrite" in capsys.readouterr().err
    assert src.read_text() == original


def test_a_failed_compile_leaves_an_existing_output_untouched(tmp_path: Path) -> None:
    bad = tmp_path / "bad.glsl"
    bad.write_text("vec3 shade(vec2 p) { return vec3(undefined_thing); }\n")
    out = tmp_path / "out.glsl"
    out.write_text("keep me")
    assert main(["compile", str(bad), "-o", str(out)]) == 2
    assert out.read_text() == "keep me"
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temp left


def test_sites_option_selects_what_is_replaced(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o.glsl"
    assert main(["compile", "checker2", "-o", str(out), "--sites", "none"]) == 0
    assert "bl_" not in out.read_text().split("shade_bl")[0]  # no helper emitted
    assert main(["compile", "checker2", "-o", str(out), "--sites", "1,3"]) == 0
    assert "bl_step(" in out.read_text() and "bl_pulsetrain(" not in out.read_text()
    assert main(["compile", "checker2", "-o", str(out), "--sites", "9"]) == 2
    assert "no candidate site 9" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["compile", "checker2", "-o", str(out), "--sites", "a,b"])


@pytest.mark.parametrize("footprint", ["jacobian", "paper"])
@pytest.mark.parametrize("fract", ["fourier", "box", "tent"])
def test_options_reach_the_output(footprint: str, fract: str, tmp_path: Path) -> None:
    out = tmp_path / "o.glsl"
    assert main(["compile", "ridges", "-o", str(out), "--footprint", footprint, "--fract", fract,
                 "--target", "es300"]) == 0
    text = out.read_text()
    assert f"bl_fract_{fract}(" in text and f"footprint={footprint}" in text
    wrapped = ("#version 300 es\nprecision highp float;\n" + text +
               "out vec4 o; void main() { o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }")
    assert errors(wrapped) == []


def test_shadertoy_and_main_inputs_keep_their_entry_points() -> None:
    toy = compile_shader("void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(step(0.5, fract(f.x / 8.0))), 1.0); }\n")
    assert "void mainImage_bl(out vec4 c, in vec2 f)" in toy.glsl and "void mainImage(out vec4 c, in vec2 f)" in toy.glsl
    plain = compile_shader("#version 300 es\nprecision highp float;\nout vec4 color;\n"
                           "void main() { color = vec4(vec3(fract(gl_FragCoord.x / 8.0)), 1.0); }\n",
                           options=CompileOptions(target="es300"))
    assert plain.glsl.startswith("#version 300 es") and "void main()" in plain.glsl
    assert errors(plain.glsl) == []


SCALED_MATERIAL = """uniform vec2 scale;
varying vec2 vUv;
void main() {
    vec2 p = vUv * scale;
    float c = step(fract(p.x), 0.5) * step(fract(p.y), 0.5);
    gl_FragColor = vec4(vec3(c), 1.0);
}
"""


def test_verification_draws_with_the_uniforms_given(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    # a material whose uniform scale is 0 unless given: flat on every view, nothing helps
    src, out = tmp_path / "m.frag", tmp_path / "m_bl.frag"
    src.write_text(SCALED_MATERIAL)
    assert main(["compile", str(src), "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "verified with uniform 'scale' at 0 (not given)" in err and "bl_" not in out.read_text()
    assert main(["compile", str(src), "-o", str(out), "--uniform", "scale=8,8"]) == 0
    captured = capsys.readouterr()
    assert "not given" not in captured.err and "gl_FragColor = shade_bl(vUv, dFdx(vUv)" in \
        out.read_text()
    assert main(["compile", str(src), "-o", str(out), "--uniform", "nosuch=1"]) == 2


def test_verification_draws_on_the_geometry_given(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    # a UV material verified on the shipped mesh: its wide views are large enough to cover
    # the knot's tube (at 20² none is covered fully)
    src, out = tmp_path / "m.frag", tmp_path / "m_bl.frag"
    src.write_text(SCALED_MATERIAL)
    assert main(["compile", str(src), "-o", str(out), "--uniform", "scale=96,12",
                 "--geometry", "torusknot.obj"]) == 0
    captured = capsys.readouterr()
    assert "verified on 3 views of the torusknot.obj at 128² and 10 at 48²" in captured.out
    assert "cannot verify" not in captured.err and "shade_bl(vUv" in out.read_text()
    with pytest.raises(SystemExit) as exited:  # argparse's refusal: usage and exit 2
        main(["compile", str(src), "-o", str(out), "--geometry", "nosuch.obj"])
    assert exited.value.code == 2 and "no mesh file 'nosuch.obj'" in capsys.readouterr().err
