"""Per-pixel inputs (issue 16, item 1): three.js `ShaderMaterial` and WebGL2 fragment shaders
reading `varying`/`in` values, and `shade(vec3 p)` solid textures.

Each compiles to a drop-in with the input's interface (derivatives from `dFdx`/`dFdy` of the
varying) that glslangValidator accepts as its host compiles it, renders on the plane with the
inputs bound by role (`bandlimit.inputs`), and beats one sample per pixel; the three.js checker
measures the same as its `shade(vec2 p)` form. An input the plane cannot bind is exit 2 at its
declaration.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from bandlimit.back.glsl import EmitOptions, emit_program, emitted_errors
from bandlimit.cli import main
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.inputs import THREE_FRAGMENT_PRELUDE, role_of
from bandlimit.render.evaluate import EvalResult, evaluate
from bandlimit.render.groundtruth import GroundTruthCache
from bandlimit.sources import entry_inputs, shade_source

INPUTS = Path(__file__).resolve().parent / "inputs"


def _text(name: str) -> str:
    return (INPUTS / name).read_text()


def _compiled(name: str) -> tuple[str, str]:
    """The compiled text of an example, and its original in shade form (as `eval` draws it)."""
    program = parse_shader(_text(name), str(INPUTS / name))
    glsl = compile_program(program, CompileOptions()).glsl
    if program.entry.kind == "main":
        assert emitted_errors(glsl, program) == []
    else:  # the drop-in `shade_bl(p)` called as a host would, with a vec2 or vec3 point
        point = "vec3(gl_FragCoord.xy, 1.0)" if program.entry.varyings else "gl_FragCoord.xy"
        main = f"out vec4 o_;\nvoid main() {{ o_ = vec4(shade_bl({point}), 1.0); }}\n"
        assert errors("#version 330\n" + glsl + main) == []
    shade = emit_program(program, EmitOptions(as_kind="shade"))
    assert emitted_errors(shade, program, EmitOptions(as_kind="shade")) == []
    return glsl, shade


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> GroundTruthCache:
    return GroundTruthCache(tmp_path_factory.mktemp("gt"))


def _score(original: str, candidate: str, cache: GroundTruthCache) -> EvalResult:
    return evaluate(original, candidate, resolution=64, gt_spp=256, cache=cache, progress=False,
                    timing_resolution=None, frames=1)


# -- the front end and the drop-in ------------------------------------------------------------

def test_three_material_keeps_its_interface() -> None:
    glsl, _ = _compiled("three_checker.glsl")
    assert "#version" not in glsl and "precision" not in glsl  # three.js supplies both
    assert "varying vec2 vUv;" in glsl and "varying vec3 vNormal;" in glsl
    assert re.search(r"gl_FragColor = shade_bl\(vUv, dFdx\(vUv\), dFdy\(vUv\), vNormal\);", glsl)
    assert "vec4 shade_bl(vec2 vUv, vec2 dpdx, vec2 dpdy, vec3 vNormal)" in glsl
    assert "out vec4" not in glsl


def test_three_material_passes_glslang_as_three_compiles_it() -> None:
    glsl, _ = _compiled("three_checker.glsl")
    assert errors(THREE_FRAGMENT_PRELUDE + glsl) == []
    assert errors(glsl) != []  # not ES 1.00 on its own: it is three.js's (a real check above)


def test_three_injected_uniforms_are_understood_and_left_to_three() -> None:
    src = ("varying vec3 vWorldPosition;\nvarying vec3 vNormal;\nvarying vec2 vUv;\n"
           "void main() {\n  vec3 v = normalize(cameraPosition - vWorldPosition);\n"
           "  float rim = 1.0 - max(dot(normalize(vNormal), v), 0.0);\n"
           "  float s = step(0.5, fract(vUv.x * 10.0));\n"
           "  gl_FragColor = vec4(vec3(s) + 0.2 * rim, 1.0);\n}\n")
    program = parse_shader(src, "rim.glsl")
    assert program.input.attr == "vUv"  # the UV, not the first declared
    assert [n.attr for n in program.held] == ["vWorldPosition", "vNormal"]
    result = compile_program(program)
    assert "uniform vec3 cameraPosition" not in result.glsl
    assert emitted_errors(result.glsl, program) == []
    assert "input 'vNormal' held constant" in result.report and not result.exact


def test_webgl2_shader_keeps_version_input_and_output() -> None:
    glsl, _ = _compiled("webgl2_stripes.glsl")
    assert "in vec2 uv;" in glsl and "out vec4 color;" in glsl
    assert "color = shade_bl(uv, dFdx(uv), dFdy(uv));" in glsl
    program = parse_shader(_text("webgl2_stripes.glsl"), "w.glsl")
    es = compile_program(program, CompileOptions(target="es300")).glsl
    assert es.startswith("#version 300 es\nprecision highp float;")
    assert emitted_errors(es, program, EmitOptions(target="es300")) == []


def test_solid_texture_takes_vec3_derivatives() -> None:
    glsl, shade = _compiled("solid_noise.glsl")
    assert "vec3 shade_bl(vec3 p, vec3 dpdx, vec3 dpdy)" in glsl
    assert "vec3 shade_bl(vec3 p) {\n    return shade_bl(p, dFdx(p), dFdy(p));" in glsl
    assert "vec3 shade(vec3 p)" in shade
    assert [(i.type, i.name) for i in entry_inputs(glsl)] == [("vec3", "p"), ("vec3", "dpdx"),
                                                               ("vec3", "dpdy")]


@pytest.mark.parametrize(("name", "glsl_type", "role"), [
    ("vUv", "vec2", "uv"), ("uv", "vec2", "uv"), ("vPosition", "vec3", "position"),
    ("vWorldPosition", "vec3", "position"), ("vPos", "vec3", "position"), ("p", "vec3", "position"),
    ("vNormal", "vec3", "normal"), ("v_normal", "vec3", "normal"), ("vColor", "vec3", None),
    ("noiseCoord", "vec3", None), ("vColor", "vec4", None), ("vFog", "float", None)])
def test_roles(name: str, glsl_type: str, role: str | None) -> None:
    assert role_of(name, glsl_type) == role


@pytest.mark.parametrize(("decl", "message"), [
    ("varying mat3 vTBN;", "the input 'vTBN' is a mat3"),
    ("varying vec2 vUvs[2];", "the input 'vUvs' is a vec2[]"),
])
def test_inputs_we_cannot_take_are_diagnostics(decl: str, message: str) -> None:
    src = f"{decl}\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n"
    with pytest.raises(BandlimitError) as err:
        parse_shader(src, "bad.glsl")
    d = err.value.diagnostics[0]
    assert message in d.message and d.span is not None and d.span.line == 1


def test_frag_coord_beside_varyings_is_a_diagnostic() -> None:
    src = "varying vec2 vUv;\nvoid main() {\n  gl_FragColor = vec4(gl_FragCoord.x * vUv.x);\n}\n"
    with pytest.raises(BandlimitError) as err:
        parse_shader(src, "fc.glsl")
    d = err.value.diagnostics[0]
    assert "gl_FragCoord together with" in d.message and d.span is not None and d.span.line == 3


# -- rendering on the plane --------------------------------------------------------------------

def test_three_checker_matches_its_shade_form_and_beats_1spp(cache: GroundTruthCache) -> None:
    glsl, original = _compiled("three_checker.glsl")
    assert "vec4 shade(vec2 vUv, vec3 vNormal)" in original
    plain, plain_original = _compiled("three_checker_shade.glsl")
    varying = _score(original, glsl, cache).methods
    reference = _score(plain_original, plain, cache).methods
    assert varying["bandlimited"].l2 < 0.5 * varying["1spp"].l2
    assert varying["bandlimited"].l2 < varying["16spp"].l2
    assert varying["bandlimited"].l2 == pytest.approx(reference["bandlimited"].l2, rel=0.02)
    assert varying["1spp"].l2 == pytest.approx(reference["1spp"].l2, rel=0.02)


def test_webgl2_and_solid_texture_beat_1spp(cache: GroundTruthCache) -> None:
    for name in ("webgl2_stripes.glsl", "solid_noise.glsl"):
        glsl, original = _compiled(name)
        m = _score(original, glsl, cache).methods
        assert m["bandlimited"].l2 < 0.5 * m["1spp"].l2, name


def test_unbindable_varying_is_exit_2_at_its_declaration(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = INPUTS / "three_unbound.glsl"
    with pytest.raises(BandlimitError) as err:
        shade_source(path)
    span = err.value.diagnostics[0].span
    assert span is not None and (span.line, span.col) == (2, 14)
    code = main(["render", str(path), "-o", str(tmp_path / "x.png"), "--res", "16"])
    assert code == 2
    assert f"{path}:2:14: error: the input 'vColor' (vec4) has no value on the plane" in \
        capsys.readouterr().err
    compiled = tmp_path / "unbound_bl.glsl"
    assert main(["compile", str(path), "-o", str(compiled), "--no-verify"]) == 0  # a drop-in
    code = main(["render", str(compiled), "-o", str(tmp_path / "y.png"), "--res", "16"])
    assert code == 2 and re.search(r"unbound_bl\.glsl:\d+:\d+: error: the input 'vColor'",
                                   capsys.readouterr().err)


def test_flat_integer_inputs_are_held_and_never_the_coordinate() -> None:
    src = ("#version 330\nflat in int id;\nin vec2 uv;\nout vec4 c;\n"
           "void main() { c = vec4(step(0.5, fract(uv.x * 4.0)) * float(id)); }\n")
    program = parse_shader(src, "flat.glsl")
    assert program.input.attr == "uv" and [n.attr for n in program.held] == ["id"]
    glsl = compile_program(program).glsl
    assert "flat in int id;" in glsl and "c = shade_bl(uv, dFdx(uv), dFdy(uv), id);" in glsl
    assert emitted_errors(glsl, program) == []
    with pytest.raises(BandlimitError) as err:
        parse_shader("#version 330\nflat in int id;\nout vec4 c;\n"
                     "void main() { c = vec4(float(id)); }\n", "ints.glsl")
    assert "every in/varying input is an integer" in err.value.diagnostics[0].message


def test_three_material_with_a_texture_validates() -> None:
    src = ("uniform sampler2D map;\nvarying vec2 vUv;\n"
           "void main() { gl_FragColor = texture2D(map, vUv * 4.0); }\n")
    program = parse_shader(src, "map.glsl")
    glsl = compile_program(program).glsl
    assert "textureGrad(map" in glsl and emitted_errors(glsl, program) == []
