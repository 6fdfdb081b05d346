"""Large generated shaders compile correctly (issue 12, "compile time linear"; issue 17).

What used to break on them: RecursionError in the front end past ~500 terms, and quadratic
walks (the Namer, derivatives, lattice-noise detection, calibration). Timings are benchmarks
(`scripts/bench_compile_time.py`), not assertions; these tests check the *output*: it validates,
computes the value an independent reference predicts (the IR in numpy at the large size, the
GPU on the emitted text at a size llvmpipe compiles quickly), and names every value uniquely.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from bandlimit import ir
from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.lattice import calibrate, lattice_noises, measure
from bandlimit.analysis.numeric import evaluate
from bandlimit.compiler import Result, compile_shader
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.render.quad import render_fragment

TERMS = 2000
WIDTH = 32  # pixels rendered along x
PIXEL = 0.0625  # dpdx.x: each term fract(k·x) then has a footprint of k·PIXEL


def _factor(i: int) -> float:
    return 1.0 + 0.01 * i


def _sum_shader(n: int) -> str:
    """One expression: fract(p.x*k_0) + fract(p.x*k_1) + ... (a left-deep chain n long)."""
    body = " + ".join(f"fract(p.x * {_factor(i):.2f})" for i in range(n))
    return f"vec3 shade(vec2 p) {{\n    float s = {body};\n    return vec3(s / {n}.0);\n}}\n"


def _accumulated_shader(n: int) -> str:
    """The same terms, one `s += ...` statement each: n SSA values share the name `s`."""
    lines = "".join(f"    s += fract(p.x * {_factor(i):.2f});\n" for i in range(n))
    return f"vec3 shade(vec2 p) {{\n    float s = 0.0;\n{lines}    return vec3(s / {n}.0);\n}}\n"


def _gaussian_fract(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """E[fract(x + w·Z)], Z ~ N(0, 1), from fract's Fourier series (each harmonic n is
    attenuated by exp(−2π²n²w²)); independent of the compiler's helpers."""
    n = np.arange(1, 400)[:, None]
    attenuation = np.exp(-2 * np.pi**2 * n**2 * w[None, :] ** 2)
    terms = np.sin(2 * np.pi * n * x[None, :]) * attenuation / (np.pi * n)
    return 0.5 - terms.sum(axis=0)


def _points() -> np.ndarray:
    x = np.arange(WIDTH) * 0.37 - 3.1
    return np.stack([x, np.full_like(x, 0.5)], axis=1).astype(np.float32)


def _reference(n: int) -> np.ndarray:
    """The exact band-limited value of the sum shaders at `_points()` under dpdx = (PIXEL, 0),
    dpdy = 0: the mean of E[fract(k·x + k·PIXEL·Z)] over the terms."""
    x = _points()[:, 0].astype(np.float64)
    return np.mean([_gaussian_fract(_factor(i) * x, np.full_like(x, _factor(i) * PIXEL))
                    for i in range(n)], axis=0)


def _band_limited_value(result: Result) -> np.ndarray:
    """The compiled IR evaluated in numpy at `_points()`, each helper call replaced by the
    reference value of its arguments (every helper here is a `bl_fract`)."""
    root = result.rewritten.result
    count = WIDTH
    env: dict[Node, np.ndarray] = {
        result.program.input: _points(),
        ir.input_("dpdx", ir.VEC2): np.tile(np.float32([PIXEL, 0.0]), (count, 1)),
        ir.input_("dpdy", ir.VEC2): np.zeros((count, 2), np.float32),
    }
    helpers = [n for n in topological(root) if n.op == "helper"]
    assert {h.attr for h in helpers} == {"bl_fract"}
    for h in helpers:
        x, w = (evaluate(a, env)[:, 0].astype(np.float64) for a in h.args)
        env[h] = _gaussian_fract(x, w)[:, None]
    return evaluate(root, env)[:, 0]


@pytest.mark.slow
def test_a_2000_term_sum_is_every_term_band_limited_exactly() -> None:
    result = compile_shader(_sum_shader(TERMS), "sum.glsl")
    assert len(result.sites) == TERMS and all(s.chosen and s.rule == "fract" for s in result.sites)
    assert result.exact  # a sum of exact forms of affine arguments
    assert errors(_explicit_footprint(result.glsl)) == []
    np.testing.assert_allclose(_band_limited_value(result), _reference(TERMS), atol=2e-5)


@pytest.mark.slow
def test_a_2000_statement_sum_names_each_value_once() -> None:
    text = _accumulated_shader(TERMS)
    result = compile_shader(text, "acc.glsl")
    assert errors(_explicit_footprint(result.glsl)) == []
    declared = re.findall(r"^\s*float (\w+) =", result.glsl, re.MULTILINE)
    sums = [name for name in declared if re.fullmatch(r"s(_\d+)?", name)]
    assert sums == ["s"] + [f"s_{i}" for i in range(1, TERMS)]
    assert len(declared) == len(set(declared))
    np.testing.assert_allclose(_band_limited_value(result), _reference(TERMS), atol=2e-5)
    assert compile_shader(text, "acc.glsl").glsl == result.glsl  # deterministic


def _explicit_footprint(glsl: str) -> str:
    """A fragment shader calling shade_bl(p, dpdx, dpdy) at `_points()` (pixel i of a row):
    dpdx = (PIXEL, 0), dpdy = 0."""
    body = "\n".join(line for line in glsl.splitlines() if not line.startswith("#version"))
    return (f"#version 330\n{body}\nout vec4 o;\nvoid main() {{\n"
            f"    vec2 p = vec2(floor(gl_FragCoord.x) * 0.37 - 3.1, 0.5);\n"
            f"    o = vec4(shade_bl(p, vec2({PIXEL}, 0.0), vec2(0.0)), 1.0);\n}}\n")


@pytest.mark.slow
def test_the_emitted_text_renders_the_value_of_its_ir() -> None:
    """The GPU agrees with the numpy reference on the emitted text (a size llvmpipe compiles
    in seconds: its own compile time grows faster than ours)."""
    n = 150
    result = compile_shader(_accumulated_shader(n), "acc.glsl")
    got = render_fragment(_explicit_footprint(result.glsl), WIDTH, 1)[0, :, 0]
    np.testing.assert_allclose(got, _reference(n), atol=2e-4)


FBM = """
float hash(vec2 c) { return fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453); }
float vnoise(vec2 q) {
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}
vec3 shade(vec2 p) {
    float sum = 0.0;
    for (int i = 0; i < OCTAVES; i++) {
        sum += 0.5 * vnoise(p * 3.0);
        p = mat2(0.8, 0.6, -0.6, 0.8) * p * 1.01 + vec2(1.7, 9.2);
    }
    return vec3(sum);
}
"""


@pytest.mark.slow
def test_a_256_octave_fbm_has_one_noise_site_per_octave() -> None:
    result = compile_shader(FBM.replace("OCTAVES", "256"), "fbm.glsl")
    assert [s.rule for s in result.sites] == ["noise"] * 256
    assert errors(_explicit_footprint(result.glsl)) == []


def test_octaves_of_one_noise_are_calibrated_once_with_the_same_result() -> None:
    program = parse_shader(FBM.replace("OCTAVES", "3"))
    deps = input_dependence(program.result, program.input)
    octaves = lattice_noises(program.result, program.input, program.calls, lambda n: bool(deps[n]))
    assert len(octaves) == 3 and len({o.lattice for o in octaves}) == 3
    stats = [calibrate(o, 0.0) for o in octaves]
    assert stats[0] is stats[1] is stats[2]  # one measurement, shared
    assert stats[0] == measure(octaves[2])  # what measuring this very octave gives


def test_deeply_nested_sources_lower_without_recursion_errors() -> None:
    nested = "(" * 1500 + "p.x" + ")" * 1500
    calls = "sin(" * 1200 + "p.x" + ")" * 1200
    for expr in (nested, calls, " + ".join(["(p.x + (p.y + (p.x * 2.0)))"] * 600)):
        program = parse_shader(f"vec3 shade(vec2 p) {{ return vec3({expr}); }}")
        assert program.result.type.n == 3


def test_a_2000_operand_and_chain_compiles() -> None:
    """`c_0 && c_1 && ...` nests 2000 deep: the condition walks (smooth_condition, the site
    table's comparison differences, the rewrite's probability) used to recurse once per operand
    and raised RecursionError past ~1000; glslang accepts 20 000."""
    n = 2000
    cond = " && ".join(f"p.x > {0.0005 * i:.4f}" for i in range(n))
    text = f"vec3 shade(vec2 p) {{\n    float s = ({cond}) ? 1.0 : 0.0;\n    return vec3(s);\n}}\n"
    result = compile_shader(text, "and.glsl")
    assert [s.kind for s in result.sites] == ["select"]
    assert result.sites[0].chosen
    body = result.glsl[result.glsl.index("vec3 shade_bl"):]
    thresholds = [float(m) for m in re.findall(r"\bbl_step\(([0-9.e-]+), p\.x", body)]
    # one step per comparison, left to right as the recursion produced them
    assert thresholds == [float(f"{0.0005 * i:.4f}") for i in range(n)]
    assert errors(_explicit_footprint(result.glsl)) == []
