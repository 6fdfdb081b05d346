"""The variance model of fract polynomials (rewrite/moments.py), against numerical convolution."""

from __future__ import annotations

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.compiler import CompileOptions, compile_shader
from bandlimit.render.quad import render_fragment
from bandlimit.rewrite.moments import Poly
from bandlimit.rewrite.options import RewriteOptions

U = ir.input_("u", ir.FLOAT)


def test_poly_algebra() -> None:
    s = Poly(U, (-0.5, 1.0))  # fract(u) − ½
    assert s.times(s).coeffs == (0.25, -1.0, 1.0)
    assert s.times(s).times(s.times(s)).degree == 4
    assert s.plus(s, -1.0).coeffs == (0.0,)  # trailing zeros trimmed
    assert s.scaled(2.0).shifted(1.0).coeffs == (0.0, 2.0)


def test_linear_combinations_keep_constant_terms() -> None:
    """A constant term keeps its value times its coefficient (a zero variance stays zero)."""
    from bandlimit.rewrite.moments import _linear

    zero = _linear([(1.0, ir.fconst(0.0)), (1.0, ir.fconst(0.0))])
    assert zero.op == "const" and zero.attr == (0.0,)
    assert _linear([(0.25, ir.fconst(2.0)), (-1.0, ir.fconst(3.0))]).attr == (-2.5,)


SHADER = """
vec3 shade(vec2 p) {
    float s = fract(p.x * 3.0) - 0.5;
    float t = fract(p.y * 3.0) - 0.5;
    return vec3(s * s, step(s * s + t * t, 0.2), s * s * p.x);
}
"""
N = 32  # 32 × 32 probes: x and y spread over many periods, w log-spaced from 1e-3 to 10^0.5


def _probes() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    i, j = np.meshgrid(np.arange(N), np.arange(N), indexing="xy")
    # dyadic steps: the same float32 values in GLSL and numpy
    x = (-37.25 + i * 2.71875 + j * 0.013671875).astype(np.float32)
    y = (11.125 - i * 0.376953125 + j * 1.91015625).astype(np.float32)
    w = (10.0 ** (-3.0 + 3.5 * j / (N - 1))).astype(np.float32)  # std of p.x and p.y
    return x.astype(np.float64), y.astype(np.float64), w.astype(np.float64)


def _draw(options: RewriteOptions) -> np.ndarray:
    """shade_bl at each probe with the footprint dpdx = (w, 0), dpdy = (0, w)."""
    result = compile_shader(SHADER, options=CompileOptions(rewrite=options))
    source = "#version 330\nout vec4 o;\n" + result.glsl + """
void main() {
    vec2 ij = floor(gl_FragCoord.xy);
    float x = -37.25 + ij.x * 2.71875 + ij.y * 0.013671875;
    float y = 11.125 - ij.x * 0.376953125 + ij.y * 1.91015625;
    float w = pow(10.0, -3.0 + 3.5 * ij.y / 31.0);
    o = vec4(shade_bl(vec2(x, y), vec2(w, 0.0), vec2(0.0, w)), 1.0);
}
"""
    return render_fragment(source, N, N)


def _centred_square(v: np.ndarray) -> np.ndarray:
    s = 3.0 * v - np.floor(3.0 * v) - 0.5
    return s * s


@pytest.fixture(scope="module")
def drawn() -> np.ndarray:
    return _draw(RewriteOptions())


@pytest.fixture(scope="module")
def truth() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(E[s²], E[step(s² + t², 0.2)], w) by quadrature over the Gaussian footprint; where the
    footprint spans > 1.5 periods the disc's mean is its area fraction 0.2π (the rest of the
    Fourier series is below 1e-19)."""
    x, y, w = _probes()
    z = np.linspace(-7.0, 7.0, 40001)
    g = np.exp(-0.5 * z * z)
    g /= g.sum()
    square = (_centred_square(x[..., None] + w[..., None] * z) * g).sum(-1)
    zz = np.linspace(-6.0, 6.0, 301)
    gg = np.exp(-0.5 * zz * zz)
    gg /= gg.sum()
    sx = _centred_square(x[..., None] + w[..., None] * zz)
    sy = _centred_square(y[..., None] + w[..., None] * zz)
    inside = (sx[..., :, None] + sy[..., None, :] <= 0.2).astype(np.float64)
    disc = np.einsum("ijkl,k,l->ij", inside, gg, gg)
    return square, np.where(3.0 * w >= 1.5, 0.2 * np.pi, disc), w


def test_square_of_a_centred_fract_is_exact(drawn: np.ndarray, truth: tuple[np.ndarray, ...]) -> None:
    square, _, _ = truth
    np.testing.assert_allclose(drawn[..., 0], square, atol=1e-4)


def test_slope_of_the_moments_gives_the_exact_covariance(drawn: np.ndarray) -> None:
    """s²·x: a product site of a moment-computed square and the Gaussian x itself, composed as
    E[s²]·x + σ²·∂E[s²]·∂x — exact by Stein's lemma (Cov(g(X), X) = w²·E[g'(X)]) when the slope
    of bl_fract_moments is right."""
    x, _, w = _probes()
    z = np.linspace(-7.0, 7.0, 40001)
    g = np.exp(-0.5 * z * z)
    g /= g.sum()
    xs = x[..., None] + w[..., None] * z
    want = (_centred_square(xs) * xs * g).sum(-1)
    np.testing.assert_allclose(drawn[..., 2], want, atol=1e-4)


def test_disc_through_the_variance_of_its_argument(drawn: np.ndarray, truth: tuple[np.ndarray, ...]) -> None:
    """step(s² + t², r²): the step's width is the standard deviation of its argument, not its
    envelope's footprint; far out the Gaussian model of s² + t² is within 0.01 of the area."""
    _, disc, w = truth
    err = np.abs(drawn[..., 1] - disc)
    assert err[3.0 * w >= 1.5].max() < 0.01
    assert err.max() < 0.08
    # without the model the far field drifts and fract jumps flip whole discs
    old = np.abs(_draw(RewriteOptions(moments=False))[..., 1] - disc)
    assert old[3.0 * w >= 1.5].max() > 0.2 and old.max() > 0.5


def test_fract_moments_helper_matches_the_four_rules() -> None:
    """bl_fract_moments(x, w) is (fract, fract², fract³, fract⁴) band-limited at once: each
    component against the rule's numpy reference, from w = 0 to 1e3 and |x| up to 1e4."""
    from bandlimit.back.glsl.helper_library import helper_source
    from bandlimit.rewrite import periodic_forms as pf

    n = 64
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="xy")
    # exact in float32 on both sides (dyadic steps), from −1e4 to 1e4
    x = (i - 32) * 313.0 + i * (5.0 / 128.0) + j * (95.0 / 256.0)
    w = np.where(j == 0, 0.0, 10.0 ** (-4.0 + 7.0 * j / (n - 1))).astype(np.float32)
    source = "#version 330\nout vec4 o;\n" + helper_source(["bl_fract_moments"]) + """
void main() {
    vec2 ij = floor(gl_FragCoord.xy);
    float x = (ij.x - 32.0) * 313.0 + ij.x * (5.0 / 128.0) + ij.y * (95.0 / 256.0);
    float w = ij.y == 0.0 ? 0.0 : pow(10.0, -4.0 + 7.0 * ij.y / 63.0);
    o = bl_fract_moments(x, w);
}
"""
    got = render_fragment(source, n, n)
    xs, ws = x.astype(np.float64), w.astype(np.float64)
    for k, ref in enumerate((pf.fract, pf.fract_sq, pf.fract_cube, pf.fract_pow4)):
        np.testing.assert_allclose(got[..., k], ref(xs, ws), atol=2e-5, err_msg=f"k = {k + 1}")
