"""Gabor kernels: the closed form of their Gaussian convolution (numpy and GLSL), and how the
compiler finds and replaces them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bandlimit.analysis.gabor import gabor_kernels
from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.quad import render_fragment
from bandlimit.rewrite.kernel_forms import gabor, gabor_original
from bandlimit.shaders import builtin_path

RNG = np.random.default_rng(20090801)


def quadrature(mu: np.ndarray, alpha: float, k: np.ndarray, phase: float, jx: np.ndarray,
               jy: np.ndarray, order: int = 90) -> float:
    """E[kernel(mu + jx·z1 + jy·z2)], z ~ N(0, I): tensor Gauss–Hermite (probabilists')."""
    z, w = np.polynomial.hermite_e.hermegauss(order)
    w = w / math.sqrt(2 * math.pi)
    z1, z2 = np.meshgrid(z, z, indexing="ij")
    d = mu + z1[..., None] * jx + z2[..., None] * jy
    return float(np.sum(np.outer(w, w) * gabor_original(d, alpha, k, phase)))


CASES = [
    # (mu, alpha, k, phase, jx, jy)
    (np.array([0.1, -0.2]), 16.0, np.array([6.0, 2.0]), 0.0, np.zeros(2), np.zeros(2)),
    (np.array([0.3, 0.1]), 16.0, np.array([6.0, 2.0]), 0.4, np.array([0.05, 0.0]), np.array([0.0, 0.05])),
    (np.array([-0.2, 0.4]), 3.0, np.array([-3.0, 5.5]), 1.1, np.array([0.2, 0.1]), np.array([-0.05, 0.3])),
    (np.array([0.0, 0.0]), 14.0, np.array([5.0, 0.0]), -0.3, np.array([0.3, 0.3]), np.array([0.3, 0.3])),  # rank 1
    (np.array([0.5, -0.5]), 40.0, np.array([0.0, 12.0]), 2.0, np.array([0.02, -0.01]), np.array([0.01, 0.04])),
]


@pytest.mark.parametrize("case", CASES)
def test_closed_form_matches_quadrature(case: tuple) -> None:  # type: ignore[type-arg]
    mu, alpha, k, phase, jx, jy = case
    exact = quadrature(mu, alpha, k, phase, jx, jy)
    assert gabor(mu, alpha, k, phase, jx, jy) == pytest.approx(exact, abs=1e-7)


def test_limits() -> None:
    mu, k = np.array([0.2, -0.1]), np.array([6.0, 2.0])
    zero = np.zeros(2)
    assert gabor(mu, 16.0, k, 0.3, zero, zero) == pytest.approx(gabor_original(mu, 16.0, k, 0.3))
    # a footprint far wider than the kernel: its integral times the Gaussian's density, ∝ 1/w²
    def wide(w: float) -> float:
        return float(gabor(mu, 16.0, k, 0.3, np.array([w, 0.0]), np.array([0.0, w])))
    integral = math.pi / 16.0 * math.exp(-np.dot(k, k) / 64.0) * math.cos(0.3)
    assert wide(50.0) == pytest.approx(integral / (2 * math.pi * 50.0**2), rel=1e-3)
    assert wide(100.0) == pytest.approx(wide(50.0) / 4, rel=1e-3)


def test_glsl_helper_matches_numpy() -> None:
    n = 32
    ij = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="xy"), -1).reshape(-1, 2) / n
    # the same deterministic parameters in numpy and GLSL, from the pixel position
    mu = np.stack([ij[:, 0] - 0.5, ij[:, 1] * 0.8 - 0.4], -1)
    alpha = 2.0 + 30.0 * ij[:, 0] * ij[:, 1]
    k = np.stack([8.0 * ij[:, 1] - 4.0, 6.0 - 9.0 * ij[:, 0]], -1)
    phase = 3.0 * ij[:, 0]
    jx = np.stack([0.4 * ij[:, 1] ** 2, 0.05 * ij[:, 0]], -1)
    jy = np.stack([-0.03 * ij[:, 0], 0.3 * ij[:, 0] * ij[:, 1]], -1)
    source = ("#version 330\nout vec4 o;\n" + helper_source(["bl_gabor"]) + """
void main() {
    vec2 ij = floor(gl_FragCoord.xy) / 32.0;
    vec2 mu = vec2(ij.x - 0.5, ij.y * 0.8 - 0.4);
    float alpha = 2.0 + 30.0 * ij.x * ij.y;
    vec2 k = vec2(8.0 * ij.y - 4.0, 6.0 - 9.0 * ij.x);
    float phase = 3.0 * ij.x;
    vec2 jx = vec2(0.4 * ij.y * ij.y, 0.05 * ij.x);
    vec2 jy = vec2(-0.03 * ij.x, 0.3 * ij.x * ij.y);
    o = vec4(bl_gabor(mu, alpha, k, phase, jx, jy));
}
""")
    got = render_fragment(source, n, n)[..., 0].reshape(-1)
    want = gabor(mu, alpha, k, phase, jx, jy)
    np.testing.assert_allclose(got, want, atol=2e-5)


KERNEL = """
vec3 shade(vec2 p) {
    vec2 c = floor(p);
    float h = fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453);
    vec2 d = p - c - vec2(h, 0.5);
    float v = (2.0 * h - 1.0) * exp(-16.0 * dot(d, d)) * %s;
    return vec3(v);
}
"""


@pytest.mark.parametrize(("wave", "phase"), [("cos(dot(vec2(6.0, 2.0), d))", 0.0),
                                             ("cos(3.0 * d.x + 1.0)", 1.0),
                                             ("sin(dot(d, vec2(6.0, 2.0)))", -math.pi / 2)])
def test_kernels_are_found(wave: str, phase: float) -> None:
    program = parse_shader(KERNEL % wave)
    kernels = gabor_kernels(program.result, program.input)
    assert len(kernels) == 1
    kernel = kernels[0]
    assert kernel.alpha.op == "const" and kernel.alpha.attr == (16.0,)
    assert kernel.phase.op == "const" and kernel.phase.attr[0] == pytest.approx(phase, abs=1e-6)
    assert len(kernel.factors) == 1  # the random weight, constant over the cell


def test_not_a_kernel_when_the_frequency_varies() -> None:
    program = parse_shader(KERNEL % "cos(dot(p, d))")  # chirp: k = p varies smoothly
    assert gabor_kernels(program.result, program.input) == []


def test_noise1_becomes_exact_kernels() -> None:
    path = builtin_path("noise1")
    assert path is not None
    result = compile_program(parse_shader(path.read_text(), str(path)))
    assert [s.rule for s in result.sites] == ["gabor"] * 16
    body = result.glsl.split("shade_bl(vec2 p, vec2 dpdx")[1]
    assert body.count("bl_gabor(") == 16 and "exp(-16.0" not in body
    off = compile_program(parse_shader(path.read_text(), str(path)), CompileOptions(sites="none"))
    assert "bl_gabor" not in off.glsl
