"""Whole programs through the GLSL back end: entry-point forms, dialects, validation,
determinism, and literals that reach the GPU bit for bit."""

from __future__ import annotations

import os
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.back.glsl import EmitOptions, emit_program, emitted_errors, standalone
from bandlimit.ir.types import Type

ROOT = Path(__file__).resolve().parents[1]
KINDS = (None, "shade", "mainImage", "main")
TARGETS = ("glsl330", "es300")


def checker_program() -> ir.Program:
    """`vec3 shade(vec2 uv)`: a scaled, animated checker with user names and two uniforms."""
    uv = ir.input_("uv", ir.VEC2)
    scale = ir.uniform("u_scale", ir.FLOAT)
    time = ir.uniform("iTime", ir.FLOAT)
    q = ir.mul(uv, scale)
    cell = ir.call("floor", [q])
    parity = ir.call("mod", [ir.add(ir.component(cell, 0), ir.component(cell, 1)), ir.fconst(2.0)])
    glow = ir.add(ir.fconst(0.5), ir.mul(ir.fconst(0.5), ir.call("sin", [time])))
    col = ir.call("mix", [ir.const([0.1, 0.1, 0.2], ir.VEC3), ir.construct(ir.VEC3, [glow]),
                          ir.construct(ir.VEC3, [parity])])
    return ir.Program(
        ir.Entry("shade", "shade", "uv", ir.VEC3), uv, col,
        (ir.Uniform("u_scale", ir.FLOAT), ir.Uniform("iTime", ir.FLOAT, declared=False)),
        names={q: "q", cell: "cell", parity: "parity"},
    )


def shadertoy_program() -> ir.Program:
    """`mainImage`: a rotated, textured grid with Shadertoy's implicit uniforms."""
    fc = ir.input_("fragCoord", ir.VEC2)
    res = ir.uniform("iResolution", ir.VEC3)
    tex = ir.uniform("iChannel0", ir.SAMPLER2D)
    uv = ir.div(fc, ir.swizzle(res, (1, 1)))
    ang = ir.mul(ir.uniform("iTime", ir.FLOAT), ir.fconst(0.3))
    c, s = ir.call("cos", [ang]), ir.call("sin", [ang])
    rot = ir.construct(Type("float", 2, 2), [c, s, ir.neg(s), c])
    r = ir.mul(rot, uv)
    grid = ir.call("step", [ir.fconst(0.9), ir.call("fract", [ir.mul(r, ir.fconst(8.0))])])
    t = ir.call("texture", [tex, r])
    line = ir.call("max", [ir.component(grid, 0), ir.component(grid, 1)])
    rgb = ir.call("mix", [ir.swizzle(t, (0, 1, 2)), ir.const(1.0, ir.VEC3), line])
    out = ir.construct(ir.VEC4, [rgb, ir.fconst(1.0)])
    uniforms = tuple(ir.Uniform(n, ty, declared=False) for n, ty in (
        ("iResolution", ir.VEC3), ("iTime", ir.FLOAT), ("iChannel0", ir.SAMPLER2D)))
    return ir.Program(ir.Entry("mainImage", "mainImage", "fragCoord", ir.VEC4, "fragColor"),
                      fc, out, uniforms, names={uv: "uv", rot: "rot", r: "uv", line: "line"})


def hash_program() -> ir.Program:
    """Book-of-Shaders `main()`: an integer hash, a const palette, bools, writes gl_FragColor."""
    g = ir.input_("gl_FragCoord", ir.VEC4)
    st = ir.div(ir.swizzle(g, (0, 1)), ir.swizzle(ir.uniform("u_resolution", ir.VEC2), (0, 1)))
    cell = ir.construct(Type("uint", 2), [ir.call("floor", [ir.mul(st, ir.fconst(16.0))])])
    u = lambda v: ir.const(v, ir.UINT)  # noqa: E731
    h = ir.binary("bitxor", ir.mul(ir.component(cell, 0), u(1597334673)),
                  ir.mul(ir.component(cell, 1), u(3812015801)))
    h = ir.mul(ir.binary("bitxor", h, ir.binary("shr", h, u(16))), u(2246822519))
    k = ir.construct(ir.INT, [ir.binary("bitand", h, u(3))])
    palette = ir.const([1.0, 0.2, 0.1, 0.1, 0.8, 0.3, 0.2, 0.3, 1.0, -0.0, 1e-8, 3.4028235e38],
                       Type("float", 3, 1, 4))
    col = ir.index(palette, k)
    edge = ir.binary("or", ir.binary("lt", ir.call("fract", [ir.mul(ir.component(st, 0), ir.fconst(16.0))]),
                                      ir.fconst(0.05)),
                     ir.binary("ge", ir.call("fract", [ir.mul(ir.component(st, 1), ir.fconst(16.0))]),
                               ir.fconst(0.95)))
    col = ir.select(edge, ir.const(0.0, ir.VEC3), ir.call("clamp", [col, ir.fconst(0.0), ir.fconst(1.0)]))
    out = ir.construct(ir.VEC4, [col, ir.fconst(1.0)])
    return ir.Program(ir.Entry("main", "main", "gl_FragCoord", ir.VEC4, "gl_FragColor"), g, out,
                      (ir.Uniform("u_resolution", ir.VEC2), ir.Uniform("fragColor", ir.FLOAT)),
                      names={st: "st", h: "h", palette: "PALETTE", col: "col"})


PROGRAMS = {"checker": checker_program, "shadertoy": shadertoy_program, "hash": hash_program}


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_every_form_and_dialect_validates(name: str, kind: str | None, target: str) -> None:
    program = PROGRAMS[name]()
    ir.verify(program)
    options = EmitOptions(target, kind)  # type: ignore[arg-type]
    text = emit_program(program, options)
    assert emitted_errors(text, program, options) == [], standalone(text, program, options)


def test_validation_catches_broken_text() -> None:
    program = checker_program()
    text = emit_program(program).replace("floor(", "flor(")
    assert emitted_errors(text, program)


def test_shade_form_is_library_code() -> None:
    text = emit_program(checker_program())
    assert text.startswith("uniform float u_scale;\n\nvec3 shade(vec2 uv) {\n")
    assert "#version" not in text and "iTime;" not in text  # implicit uniform: the host's job
    assert "    vec2 q = uv * u_scale;\n" in text
    as_shade = emit_program(checker_program(), EmitOptions(as_kind="shade"))
    assert "uniform float iTime;" in as_shade  # the renderer sets it, so it is declared


def test_mainimage_keeps_the_users_names_and_leaves_implicit_uniforms() -> None:
    text = emit_program(shadertoy_program())
    assert "void mainImage(out vec4 fragColor, in vec2 fragCoord) {" in text
    assert "uniform" not in text
    assert "vec2 uv = fragCoord / iResolution.yy;" in text
    assert "vec2 uv_1 = rot * uv;" in text  # a second SSA value named uv
    assert text.rstrip().endswith("fragColor = vec4(mix(texture(iChannel0, uv_1).xyz, vec3(1.0), line), 1.0);\n}")
    shade = emit_program(shadertoy_program(), EmitOptions(as_kind="shade"))
    assert "vec4 shade(vec2 p) {" in shade and "fragCoord / iResolution.yy" not in shade
    assert "vec2 uv = p / iResolution.yy;" in shade
    assert "uniform sampler2D iChannel0;" in shade


def test_main_declares_its_output_without_clashes() -> None:
    text = emit_program(hash_program())
    assert text.startswith("#version 330\n\nuniform vec2 u_resolution;\nuniform float fragColor;\n")
    assert "out vec4 fragColor_1;" in text and "gl_FragColor" not in text
    assert "const vec3 PALETTE[4] = vec3[4](vec3(1.0, 0.2, 0.1)," in text
    assert "vec3(-0.0, 1e-08, 3.4028235e+38)" in text
    es = emit_program(hash_program(), EmitOptions("es300"))
    assert es.startswith("#version 300 es\nprecision highp float;\nprecision highp int;\n")
    shade = emit_program(hash_program(), EmitOptions(as_kind="shade"))
    assert "vec4 fragCoord = vec4(p, 0.5, 1.0);" in shade
    assert "vec2 st = fragCoord.xy / u_resolution;" in shade
    image = emit_program(checker_program(), EmitOptions(as_kind="main"))
    assert "vec2 q = gl_FragCoord.xy * u_scale;" in image
    assert "fragColor = vec4(mix(" in image


def test_preamble_sits_before_the_entry_and_its_names_are_not_shadowed() -> None:
    preamble = "float parity(float x) { return x; }\nfloat bl_floor(float x, float w) { return x; }\n"
    text = emit_program(checker_program(), preamble=preamble)
    assert text.index("uniform float u_scale;") < text.index("float parity(") < text.index("vec3 shade(")
    assert "float parity_1 = mod(" in text
    assert emitted_errors(text, checker_program()) == []


def test_output_is_deterministic_across_processes() -> None:
    script = (
        "import sys; sys.path[:0] = ['src', 'tests']\n"
        "import test_back_programs as t\n"
        "from bandlimit.back.glsl import EmitOptions, emit_program\n"
        "for name in sorted(t.PROGRAMS):\n"
        "    for kind in t.KINDS:\n"
        "        print(emit_program(t.PROGRAMS[name](), EmitOptions('es300', kind)))\n"
    )
    outs = []
    for seed in ("1", "2"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env,
                              capture_output=True, text=True, timeout=120, check=True)
        outs.append(proc.stdout)
    assert outs[0] == outs[1] and len(outs[0]) > 2000
    here = "".join(emit_program(PROGRAMS[n](), EmitOptions("es300", k)) + "\n"
                   for n in sorted(PROGRAMS) for k in KINDS)
    assert here == outs[0]


def test_literals_reach_the_gpu_bit_for_bit() -> None:
    from bandlimit.render.quad import render_fragment

    rng = np.random.default_rng(3)
    values = [float(v) for v in rng.standard_normal(40).astype(np.float32) * 10.0 ** rng.integers(-30, 30, 40)]
    values += [0.1, 1.0 / 3.0, 16777217.0, 3.4028235e38, 1.1754944e-38, -2.5, 0.0]
    values = [float(np.float32(v)) for v in values]
    g = ir.input_("gl_FragCoord", ir.VEC4)
    i = ir.construct(ir.INT, [ir.component(g, 0)])
    table = ir.const(values, Type("float", 1, 1, len(values)))
    out = ir.construct(ir.VEC4, [ir.index(table, i), ir.fconst(0.0), ir.fconst(0.0), ir.fconst(1.0)])
    program = ir.Program(ir.Entry("main", "main", "gl_FragCoord", ir.VEC4, "o"), g, out)
    image = render_fragment(emit_program(program), len(values), 1)
    got = image[0, :, 0]
    want = np.array(values, dtype=np.float32)
    assert [struct.pack("<f", v) for v in got] == [struct.pack("<f", v) for v in want]


def test_non_finite_constants_validate_and_render() -> None:
    from bandlimit.render.quad import render_fragment

    values = [1.0, float("inf"), float("-inf")]
    g = ir.input_("gl_FragCoord", ir.VEC4)
    i = ir.construct(ir.INT, [ir.component(g, 0)])
    table = ir.const(values, Type("float", 1, 1, 3))  # an array with inf cannot be `const`
    scale = ir.select(ir.binary("lt", ir.component(g, 1), ir.fconst(-1.0)),
                      ir.fconst(float("inf")), ir.fconst(1.0))
    out = ir.construct(ir.VEC4, [ir.mul(ir.index(table, i), scale), ir.fconst(0.0),
                                 ir.fconst(0.0), ir.fconst(1.0)])
    program = ir.Program(ir.Entry("main", "main", "gl_FragCoord", ir.VEC4, "o"), g, out)
    for target in TARGETS:
        text = emit_program(program, EmitOptions(target))  # type: ignore[arg-type]
        assert emitted_errors(text, program) == [], text
    text = emit_program(program)
    assert "float _t0[3] = float[3](1.0, uintBitsToFloat(0x7f800000u), uintBitsToFloat(0xff800000u));" in text
    assert list(render_fragment(text, 3, 1)[0, :, 0]) == values


def test_band_limited_bodies_reuse_the_function_emitter() -> None:
    """The band-limiting compiler's `shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`: three inputs,
    `helper` calls and a note on each replaced site, in a file that glslang accepts."""
    from bandlimit.back.glsl import Namer, emit_function
    from bandlimit.glslang import errors

    p, dx, dy = (ir.input_(n, ir.VEC2) for n in ("p", "dpdx", "dpdy"))
    x = ir.component(p, 0)
    w = ir.call("length", [ir.construct(ir.VEC2, [ir.component(dx, 0), ir.component(dy, 0)])])
    fl = ir.helper("bl_floor", ir.FLOAT, [x, w])
    fl2 = ir.helper("bl_floor", ir.FLOAT, [ir.add(x, ir.fconst(0.5)), w])
    value = ir.construct(ir.VEC3, [ir.sub(fl2, fl)])
    preamble = "float bl_floor(float x, float w) { return floor(x) + 0.0 * w; }\n"
    namer = Namer(["bl_floor", "shade_bl"])
    text = emit_function("vec3 shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)", {p: "p", dx: "dpdx", dy: "dpdy"},
                         value, {fl: "ss"}, {fl: "band-limited: floor (line 3)",
                                             fl2: "band-limited: floor (line 3)"}, namer)
    assert "    // band-limited: floor (line 3)\n    float ss = bl_floor(p.x, _t0);\n" in text
    assert "float _t0 = length(vec2(dpdx.x, dpdy.x));" in text
    assert text.count("// band-limited") == 2
    source = ("#version 330\n" + preamble + text + "out vec4 o;\n"
              "void main() { o = vec4(shade_bl(gl_FragCoord.xy, dFdx(gl_FragCoord.xy), dFdy(gl_FragCoord.xy)), 1.0); }\n")
    assert errors(source) == [], source
