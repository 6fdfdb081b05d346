"""Simplex noise (issue 14 item 4, issue 15 item 3): `mod289`/`permute` polynomial hashes are
data in either spelling and with any constants, simplex noise (2D and 3D, skewed cells) is a
lattice-noise site per octave, its fade to the mean agrees with numerical sampling of the noise
under the Gaussian pixel kernel, and the emitted shader validates, is finite and skips faded
octaves."""

from __future__ import annotations

import math
import re
import shutil

import numpy as np
import pytest
from scipy.stats import norm

from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.lattice import LatticeNoise, calibrate, lattice_noises
from bandlimit.analysis.numeric import evaluate
from bandlimit.analysis.value_structure import Structure, value_structure
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.ir import Program
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite.sites import feeding_hashes, find_sites

TOOLS = all(shutil.which(t) for t in ("glslangValidator", "spirv-opt", "spirv-dis"))

MOD_SPELLINGS = {  # mod(x, M) as written in the wild
    "builtin": "mod(x, {M})",
    "reciprocal": "x - floor(x * (1.0 / {M})) * {M}",
    "quotient": "x - floor(x / {M}) * {M}",
}
CONSTANTS = [(289.0, 34.0, 1.0), (307.0, 17.0, 3.0), (1009.0, 51.0, 7.0)]


def _hash_prelude(spelling: str, m: float, a: float, b: float, t: str = "float") -> str:
    body = MOD_SPELLINGS[spelling].format(M=f"{m:.1f}")
    return (f"{t} mm({t} x) {{ return {body}; }}\n"
            f"{t} perm({t} x) {{ return mm(((x * {a:.1f}) + {b:.1f}) * x); }}\n")


def _program(body: str, prelude: str = "") -> Program:
    return parse_shader(f"{prelude}vec3 shade(vec2 p) {{ return vec3({body}); }}\n", "t.glsl")


@pytest.mark.parametrize("spelling", sorted(MOD_SPELLINGS))
@pytest.mark.parametrize("m, a, b", CONSTANTS)
def test_permute_is_a_hash_in_any_spelling_with_any_constants(
        spelling: str, m: float, a: float, b: float) -> None:
    program = _program(f"perm(perm(floor(p.x * 3.0)) + floor(p.y)) / {m:.1f}",
                       _hash_prelude(spelling, m, a, b))
    table = value_structure(program.result, input_dependence(program.result, program.input))
    floors = [n for n in topological(program.result) if n.op == Op.CALL and n.attr == "floor"
              and table.of(n.args[0]) == Structure.GENERAL]
    assert len(floors) == 2 and set(floors) <= table.cells  # the cell ids: slope 0
    assert table.hashes and table.piecewise(program.result)


@pytest.mark.parametrize("body", [
    "mod(floor(p.x) + floor(p.y), 2.0)",  # a checker: linear
    "mod(floor(p.x) * floor(p.x), 2.0)",  # a parity: mod(i², 2) = mod(i, 2)
    "mod(floor(p.x) * 34.0 + 1.0, 289.0) / 289.0",  # linear: a ramp over the cells
    "mod(dot(p, p), 1.0)",  # rings: not of cell ids
])
def test_linear_short_period_and_continuous_mods_are_not_hashes(body: str) -> None:
    program = _program(body)
    table = value_structure(program.result, input_dependence(program.result, program.input))
    assert not table.hashes and not table.cells


def _simplex2(spelling: str, m: float = 289.0, a: float = 34.0, b: float = 1.0) -> str:
    """2D simplex noise (skewed cells, three corners, (0.5 − r²)⁴ kernels), four octaves."""
    return _hash_prelude(spelling, m, a, b, "vec3") + """
float simplex(vec2 v) {
    vec2 i = floor(v + dot(v, vec2(0.366025404)));
    vec2 x0 = v - i + dot(i, vec2(0.211324865));
    vec2 o = x0.x > x0.y ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    vec2 x1 = x0 - o + 0.211324865;
    vec2 x2 = x0 - 1.0 + 2.0 * 0.211324865;
    vec3 c = mm(vec3(i, 0.0));
    vec3 h = perm(perm(c.y + vec3(0.0, o.y, 1.0)) + c.x + vec3(0.0, o.x, 1.0));
    vec3 gx = 2.0 * fract(h / 41.0) - 1.0;
    vec3 gy = abs(gx) - 0.5;
    gx = gx - floor(gx + 0.5);
    vec3 w = max(0.5 - vec3(dot(x0, x0), dot(x1, x1), dot(x2, x2)), 0.0);
    w = w * w;
    w = w * w;
    return 130.0 * dot(w, vec3(gx.x * x0.x + gy.x * x0.y, gx.y * x1.x + gy.y * x1.y,
                               gx.z * x2.x + gy.z * x2.y));
}
vec3 shade(vec2 p) {
    float f = 0.0;
    float amp = 0.5;
    vec2 q = p * 1.5;
    for (int k = 0; k < 4; k++) {
        f += amp * simplex(q);
        q = q * 2.03 + 1.7;
        amp *= 0.5;
    }
    return mix(vec3(0.1, 0.2, 0.4), vec3(0.9, 0.9, 1.0), 0.5 + 0.5 * f);
}
"""


SIMPLEX3 = """vec4 perm4(vec4 x) { return mod(((x * 34.0) + 1.0) * x, 289.0); }
float simplex3(vec3 v) {
    vec3 i = floor(v + dot(v, vec3(1.0 / 3.0)));
    vec3 x0 = v - i + dot(i, vec3(1.0 / 6.0));
    vec3 g = step(x0.yzx, x0.xyz);
    vec3 l = 1.0 - g;
    vec3 i1 = min(g, l.zxy);
    vec3 i2 = max(g, l.zxy);
    vec3 x1 = x0 - i1 + 1.0 / 6.0;
    vec3 x2 = x0 - i2 + 1.0 / 3.0;
    vec3 x3 = x0 - 0.5;
    vec3 c = mod(i, 289.0);
    vec4 h = perm4(perm4(perm4(c.z + vec4(0.0, i1.z, i2.z, 1.0))
                         + c.y + vec4(0.0, i1.y, i2.y, 1.0)) + c.x + vec4(0.0, i1.x, i2.x, 1.0));
    vec4 gx = fract(h / 7.0) * 2.0 - 1.0;
    vec4 gy = fract(h / 49.0) * 2.0 - 1.0;
    vec4 gz = 1.0 - abs(gx) - abs(gy);
    vec4 w = max(0.6 - vec4(dot(x0, x0), dot(x1, x1), dot(x2, x2), dot(x3, x3)), 0.0);
    w = w * w;
    w = w * w;
    vec4 d = vec4(dot(vec3(gx.x, gy.x, gz.x), x0), dot(vec3(gx.y, gy.y, gz.y), x1),
                  dot(vec3(gx.z, gy.z, gz.z), x2), dot(vec3(gx.w, gy.w, gz.w), x3));
    return 32.0 * dot(w, d);
}
uniform float u_time;
vec3 shade(vec2 p) { return vec3(0.5 + 0.5 * simplex3(vec3(p * 6.0, u_time))); }
"""


def _noises(source: str) -> list[LatticeNoise]:
    program = parse_shader(source, "t.glsl")
    dependence = input_dependence(program.result, program.input)
    hashed = feeding_hashes(program.result, value_structure(program.result, dependence))
    return lattice_noises(program.result, program.input, program.calls,
                          lambda n: bool(dependence[n]), hashed=hashed)


@pytest.mark.parametrize("source, octaves", [
    *[(_simplex2(s), 4) for s in sorted(MOD_SPELLINGS)],
    (_simplex2("builtin", 307.0, 17.0, 3.0), 4), (SIMPLEX3, 1)])
def test_simplex_noise_is_one_noise_site_per_octave(source: str, octaves: int) -> None:
    program = parse_shader(source, "t.glsl")
    sites = find_sites(program.result, program.input, CompileOptions().rewrite, program.calls)
    assert [s.kind for s in sites] == ["noise"] * octaves  # nothing inside is a site
    found = _noises(source)
    assert [f.function for f in found] == [found[0].function] * octaves
    # the lattice coordinate is the call's argument, not the skewed cell coordinate
    assert all(f.lattice.type.n in (2, 3) and f.lattice.op != Op.CALL for f in found)


def test_a_shape_that_reads_its_argument_beside_a_simplex_noise_is_not_the_noise() -> None:
    # a ring with a noisy border: `shape` hashes the floor of an affine map of its argument
    # too, but reads the argument itself (`length`), so only the inner call is noise
    source = _simplex2("builtin").split("vec3 shade(vec2 p)")[0] + """
float shape(vec2 v) { return smoothstep(0.3, 0.31, length(v) + 0.1 * simplex(v * 4.0)); }
vec3 shade(vec2 p) { return vec3(shape(p - 0.5)); }
"""
    assert [f.function for f in _noises(source)] == ["simplex"]


WIDTHS = (0.05, 0.1, 0.2, 0.35, 0.6)


def _sampled_gain(noise: LatticeNoise, mean: float, w: float,
                  rng: np.random.Generator) -> tuple[float, float, float, float, float]:
    """The noise filtered by a Gaussian of std `w` per axis in the screen plane of its lattice
    (x, y), by stratified sampling (16² quantiles per pixel) at random centres: the
    least-squares gain `a` of n̂ − m on n − m, and the RMS error of m + g·(n − m) for g = the
    model's gain, the sampled `a`, 1 (unfiltered) and 0 (the mean)."""
    dims = noise.lattice.type.n
    q = norm.ppf((np.arange(16) + 0.5) / 16)
    stencil = np.stack(np.meshgrid(q, q), -1).reshape(-1, 2) * w
    centres = rng.uniform(-300.0, 300.0, (1200, dims))
    points = np.repeat(centres, len(stencil), 0)
    points[:, :2] += np.tile(stencil, (len(centres), 1))
    values = evaluate(noise.node, {noise.lattice: points.astype(np.float32)})
    filtered = np.asarray(values, np.float64).reshape(len(centres), -1).mean(1) - mean
    plain = np.asarray(evaluate(noise.node, {noise.lattice: centres.astype(np.float32)}),
                       np.float64)[:, 0] - mean
    gain = float(np.sum(filtered * plain) / np.sum(plain * plain))
    stats = calibrate(noise, 0.0)
    model = math.exp(-2.0 * math.pi**2 * stats.frequency**2 * w * w)  # fade_gain, |w|² = 2w²

    def rms(g: float) -> float:
        return float(np.sqrt(np.mean((filtered - g * plain) ** 2)))

    return gain, rms(model), rms(gain), rms(1.0), rms(0.0)


@pytest.mark.parametrize("source", [_simplex2("builtin"), SIMPLEX3], ids=["2d", "3d"])
def test_the_fade_against_sampling_under_the_gaussian_kernel(source: str) -> None:
    noise = _noises(source)[0]
    stats = calibrate(noise, 99.0)
    assert stats.measured and abs(stats.mean[0]) < 0.01 and 0.6 < stats.frequency < 1.0
    rng = np.random.default_rng(20261225)
    for w in WIDTHS:
        model = math.exp(-2.0 * math.pi**2 * stats.frequency**2 * w * w)
        gain, err, best, unfiltered, flat = _sampled_gain(noise, stats.mean[0], w, rng)
        # measured (2D | 3D): the sampled gain is 0.95, 0.81, 0.45, 0.15, 0.03 | 0.96, 0.85,
        # 0.55, 0.24, 0.08 at these widths; the Gaussian model's is within 0.093 of it
        assert abs(model - gain) < 0.1, (w, model, gain)
        # close to the best scalar fade, and better than either the plain noise or its mean
        assert err <= 1.15 * best + 1e-3, (w, err, best)
        assert err <= min(unfiltered, flat) + 1e-3, (w, err, unfiltered, flat)


def _compiled(source: str) -> str:
    return compile_program(parse_shader(source, "t.glsl"), CompileOptions(as_shade=True)).glsl


@pytest.mark.parametrize("source", [_simplex2("reciprocal"), SIMPLEX3], ids=["2d", "3d"])
def test_the_emitted_shader_validates_is_finite_and_fades_to_the_mean(source: str) -> None:
    from bandlimit.render.evaluate import render_view
    from bandlimit.render.scene import SCENE

    glsl = _compiled(source)
    body = glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert body.count("band-limited noise") == (4 if "simplex(" in source else 1)
    assert "if (" in body  # the fade is a real branch
    views = SCENE.views("train")
    for view in (views[0], views[-1]):
        image = render_view(glsl, view, resolution=32, progress=False)
        assert np.all(np.isfinite(image))
    # where the footprint spans many cells every octave is its mean (≈ 0): the colour of 0.5
    from bandlimit.render.quad import render_fragment

    fragment = ("#version 330\nout vec4 o;\n" + glsl.split("vec3 shade_bl(vec2 p) {")[0]
                + "void main() {\n    vec2 p = gl_FragCoord.xy * 37.0;\n"
                "    o = vec4(shade_bl(p, vec2(40.0, 0.0), vec2(0.0, 40.0)), 1.0);\n}\n")
    if TOOLS:
        from bandlimit.glslang import errors

        assert not errors(fragment)  # glslangValidator accepts the emitted code
    far = render_fragment(fragment, 8, 8)[..., :3].reshape(-1, 3)
    want = (0.5 * np.array([0.1, 0.2, 0.4]) + 0.5 * np.array([0.9, 0.9, 1.0])
            if "simplex(" in source else np.full(3, 0.5))
    np.testing.assert_allclose(far, np.tile(want, (len(far), 1)), atol=0.01)


@pytest.mark.skipif(not TOOLS, reason="the cost model needs glslang-tools and spirv-tools")
def test_faded_octaves_cost_less_at_the_far_views() -> None:
    from bandlimit.render.cost import dynamic_cost, shader_cost

    glsl = _compiled(_simplex2("builtin"))
    far = dynamic_cost(glsl)
    # measured on the corpus's simplex_noise_fbm: 407 on the heaviest path, 74 at the far views
    assert far.paths > 1 and far.ops < 0.5 * shader_cost(glsl).ops


@pytest.mark.parametrize("source", [_simplex2("builtin"), SIMPLEX3], ids=["2d", "3d"])
def test_abs_of_a_fading_octave_takes_the_noise_own_mean_deviation(source: str) -> None:
    """`abs` of a faded octave is the folded normal `bl_abs(μ, κs)`, s² = σ²(1 − a²), widened by
    κ = E|n|/(σ√(2/π)) (`noise.folded_scale`) so that where the octave fades it is the noise's
    own E|n|: 2D simplex noise is nearly uniform in shape (κ = 1.081; turbulence was 7.6% too
    dark there), the 3D slice nearly Gaussian (κ = 1.004). Against stratified sampling of E|n|
    under the Gaussian kernel (measured, 2D: RMS 0.0173 → 0.0164 at w = 0.05, 0.0384 → 0.0340
    at 0.2, 0.0219 → 0.0130 at 0.6, 0.0202 → 0.0093 at 3; the far mean 0.229 → 0.248 for
    the sampled 0.247)."""
    noise = _noises(source)[0]
    stats = calibrate(noise, 0.0)
    kappa = stats.deviation / (stats.std * math.sqrt(2.0 / math.pi))
    assert (1.05 < kappa < 1.11) if source is not SIMPLEX3 else (0.98 < kappa < 1.03), kappa
    rng = np.random.default_rng(20261226)
    dims = noise.lattice.type.n
    q = norm.ppf((np.arange(16) + 0.5) / 16)
    for w in (0.05, 0.2, 0.6, 3.0):
        stencil = np.stack(np.meshgrid(q, q), -1).reshape(-1, 2) * w
        centres = rng.uniform(-300.0, 300.0, (500, dims))
        points = np.repeat(centres, len(stencil), 0)
        points[:, :2] += np.tile(stencil, (len(centres), 1))
        values = np.asarray(evaluate(noise.node, {noise.lattice: points.astype(np.float32)}),
                            np.float64).reshape(len(centres), -1)
        plain = np.asarray(evaluate(noise.node, {noise.lattice: centres.astype(np.float32)}),
                           np.float64)[:, 0]
        truth = np.abs(values).mean(1)
        a = math.exp(-2.0 * math.pi**2 * stats.frequency**2 * w * w)
        mu = stats.mean[0] + a * (plain - stats.mean[0])
        s = math.sqrt(stats.std**2 * (1.0 - a * a))
        ours, gaussian = cf.abs_(mu, kappa * s), cf.abs_(mu, s)
        rms = [float(np.sqrt(np.mean((x - truth) ** 2))) for x in (ours, gaussian)]
        assert rms[0] <= rms[1] + 2e-4, (w, rms)
        if w >= 0.6:  # faded: the mean is the noise's E|n|
            assert abs(float(ours.mean() - truth.mean())) < 0.02 * stats.std, w
    if source is SIMPLEX3:
        return
    # the emitted abs of the octave: its residual width times κ
    glsl = _compiled(source.split("vec3 shade(vec2 p)")[0]
                     + "vec3 shade(vec2 p) { return vec3(abs(simplex(p * 4.0))); }\n")
    body = glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    widened = re.findall(r"bl_abs\([^;]*\* (\d\.\d+)\)", body)
    assert widened and abs(float(widened[0]) - kappa) < 1e-5, widened
