"""`abs` and squares of a fading lattice-noise octave (ridged / turbulence fBm): the noise site
gives the variance model its residual variance `σ²(1 − a²)` (what the fade removes), so `abs`
of it is the folded-normal mean and a square `μ² + v`, not |E n| = 0 where the footprint spans
many cells. Checked against numerical sampling of the noise under the Gaussian pixel kernel,
and in the emitted shader (validates, finite, the far field at E|n|)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from scipy.stats import norm

from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.lattice import LatticeNoise, calibrate, lattice_noises
from bandlimit.analysis.numeric import evaluate
from bandlimit.analysis.value_structure import value_structure
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite.sites import feeding_hashes

TOOLS = shutil.which("glslangValidator") is not None

# gradient noise with a sin hash (the common idiom), written for this test
GRADIENT = """
vec2 g2(vec2 c) {
    return -1.0 + 2.0 * fract(sin(vec2(dot(c, vec2(41.3, 289.1)), dot(c, vec2(173.9, 97.7))))
                              * 24634.6345);
}
float gnoise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(dot(g2(i), f), dot(g2(i + vec2(1.0, 0.0)), f - vec2(1.0, 0.0)), u.x),
               mix(dot(g2(i + vec2(0.0, 1.0)), f - vec2(0.0, 1.0)),
                   dot(g2(i + vec2(1.0, 1.0)), f - vec2(1.0, 1.0)), u.x), u.y);
}
"""
TURBULENCE = GRADIENT + """
vec3 shade(vec2 p) {
    float t = 0.0;
    float amp = 0.5;
    for (int i = 0; i < 4; i++) {
        t += amp * abs(gnoise(p));
        p *= 2.0;
        amp *= 0.5;
    }
    return vec3(t);
}
"""
RIDGED = GRADIENT + """
vec3 shade(vec2 p) {
    float r = 1.0 - abs(gnoise(p));
    return vec3(r * r);
}
"""


def _noise(source: str) -> LatticeNoise:
    program = parse_shader(source, "t.glsl")
    dependence = input_dependence(program.result, program.input)
    hashed = feeding_hashes(program.result, value_structure(program.result, dependence))
    return lattice_noises(program.result, program.input, program.calls,
                          lambda n: bool(dependence[n]), hashed=hashed)[0]


# narrow, mid, near the fade (a = 1/1024 at w ≈ 1.0 for f0 ≈ 0.6), far beyond it
WIDTHS = (0.05, 0.2, 0.5, 1.0, 3.0)


def _sampled(noise: LatticeNoise, w: float, rng: np.random.Generator
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """At random centres: the noise n, and E|n|, E[n²] under a Gaussian of std `w` per axis
    (stratified: 16² quantiles per centre)."""
    q = norm.ppf((np.arange(16) + 0.5) / 16)
    stencil = np.stack(np.meshgrid(q, q), -1).reshape(-1, 2) * w
    centres = rng.uniform(-300.0, 300.0, (800, 2))
    points = np.repeat(centres, len(stencil), 0) + np.tile(stencil, (len(centres), 1))
    values = np.asarray(evaluate(noise.node, {noise.lattice: points.astype(np.float32)}),
                        np.float64).reshape(len(centres), -1)
    plain = np.asarray(evaluate(noise.node, {noise.lattice: centres.astype(np.float32)}),
                       np.float64)[:, 0]
    return plain, np.abs(values).mean(1), (values**2).mean(1)


def test_abs_and_square_of_a_fading_noise_against_sampling() -> None:
    noise = _noise(TURBULENCE)
    stats = calibrate(noise, 0.0)
    assert stats.measured and abs(stats.mean[0]) < 0.01 and 0.1 < stats.std < 0.4
    m, s2 = stats.mean[0], stats.std**2
    rng = np.random.default_rng(20261225)
    for w in WIDTHS:
        plain, mean_abs, mean_sq = _sampled(noise, w, rng)
        a = math.exp(-2.0 * math.pi**2 * stats.frequency**2 * w * w)  # fade_gain, |w|² = 2w²
        mu = m + a * (plain - m)
        v = s2 * (1.0 - a * a)  # noise.residual_variance
        model = cf.abs_(mu, math.sqrt(v))
        before = np.abs(mu)  # what abs of the faded mean gave (its slope fades with it)

        def rms(x: np.ndarray, truth: np.ndarray) -> float:
            return float(np.sqrt(np.mean((x - truth) ** 2)))

        # measured (σ = 0.172): RMS error of abs, model | |μ| | the best constant, 0.0046 |
        # 0.0068 | 0.101 (w = 0.05), 0.027 | 0.047 | 0.068 (0.2), 0.033 | 0.110 | 0.036 (0.5),
        # 0.020 | 0.137 | 0.020 (1.0), 0.008 | 0.136 | 0.008 (3.0)
        err = rms(model, mean_abs)
        assert err <= rms(before, mean_abs) + 1e-3, w
        assert err <= rms(np.full_like(mean_abs, mean_abs.mean()), mean_abs) + 1e-3, w
        assert err < 0.04, (w, err)
        # the square: μ² + v (moments.square_mean); measured 0.0012 … 0.014 against μ²'s
        # 0.0014 … 0.032
        assert rms(mu * mu + v, mean_sq) <= rms(mu * mu, mean_sq) + 1e-4, w
        assert rms(mu * mu + v, mean_sq) < 0.02, (w, rms(mu * mu + v, mean_sq))
        if w >= 1.0:  # faded: the folded normal's E|X| = σ√(2/π) against the sampled E|n|
            assert abs(float(np.mean(model)) - float(np.mean(mean_abs))) < 0.1 * stats.std


def test_float32_corners_of_the_residual_width() -> None:
    # a = 1 (no footprint): the width is 0 and bl_abs is |x| exactly; a = 0: the width is σ
    x = np.float32([0.0, 1e-30, -0.3, 0.25])
    a = np.float32([1.0, 1.0, 0.0, 1e-20])
    w = np.sqrt(np.float32(0.05) * (np.float32(1.0) - a * a))
    assert np.all(np.isfinite(w)) and w[0] == 0.0 and w[2] > 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        got = cf.abs_(x, np.maximum(w, np.float32(1e-30)))
    assert np.all(np.isfinite(got))
    np.testing.assert_allclose(got[:2], np.abs(x[:2]), atol=1e-7)
    np.testing.assert_allclose(got[2], cf.abs_(-0.3, math.sqrt(0.05)), rtol=1e-6)


def _far(glsl: str, scale: float, footprint: float | None = None) -> np.ndarray:
    from bandlimit.render.quad import render_fragment

    d = scale if footprint is None else footprint
    fragment = ("#version 330\nout vec4 o;\n" + glsl.split("vec3 shade_bl(vec2 p) {")[0]
                + f"void main() {{\n    vec2 p = gl_FragCoord.xy * {scale};\n"
                f"    o = vec4(shade_bl(p, vec2({d}, 0.0), vec2(0.0, {d})), 1.0);\n}}\n")
    if TOOLS:
        from bandlimit.glslang import errors

        assert not errors(fragment)  # glslangValidator accepts the emitted code
    image = render_fragment(fragment, 8, 8)[..., :3].reshape(-1, 3)
    assert np.all(np.isfinite(image))
    return image


@pytest.mark.parametrize("source", [TURBULENCE, RIDGED], ids=["turbulence", "ridged"])
def test_the_emitted_shader_validates_and_keeps_the_far_mean(source: str) -> None:
    glsl = compile_program(parse_shader(source, "t.glsl"), CompileOptions(as_shade=True)).glsl
    body = glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert "bl_abs(" in body and "1.0 - " in body  # abs with the residual width σ²(1 − a²)
    noise = _noise(source)
    stats = calibrate(noise, 0.0)
    rng = np.random.default_rng(7)
    values = np.asarray(evaluate(noise.node, {noise.lattice: rng.uniform(
        -300.0, 300.0, (40000, 2)).astype(np.float32)}), np.float64)[:, 0]
    e_abs, e_sq = float(np.mean(np.abs(values))), float(np.mean(values**2))
    folded = stats.std * math.sqrt(2.0 / math.pi)  # E|X| of the model where every octave faded
    assert abs(folded - e_abs) < 0.1 * stats.std
    far = _far(glsl, 40.0)  # every octave faded (a footprint of 40 lattice units)
    if source is TURBULENCE:
        want = folded * (0.5 + 0.25 + 0.125 + 0.0625)
    else:  # E[(1 − |X|)²] = 1 − 2E|X| + E[X²] (the folded normal's variance model)
        want = 1.0 - 2.0 * folded + e_sq
    np.testing.assert_allclose(far, want, atol=0.01)
    near = _far(glsl, 0.01)  # no octave faded: |n| itself, finite
    assert float(near.max()) > 0.0
    # float32 corner: no footprint at all, a = 1 and the width √(σ²(1 − a²)) is exactly 0
    _far(glsl, 0.37, 0.0)
