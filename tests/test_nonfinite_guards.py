"""Emitted code stays finite where footprints are huge (issue 13's fuzz findings).

Two root causes, each checked by direct GLSL evaluation on llvmpipe:
- `bl_exp` at a huge width: e^(x + w²/2) overflowed float32 downstream (`pow(exp(clamp(p.y,
  -3, 3)), 4)` → Inf, `tests/corpus/fuzz/seed232_*`); the width is now capped at 2, so the
  helper is at most e²·exp(x), and it is the exact convolution (numerical, below) up to the cap.
- forward-mode derivatives of `asin`/`acos` at |x| = 1: `inversesqrt(1 − x²)` was Inf where a
  clamp saturates, and Inf × the clamp's slope 0 was NaN (`seed292_*`); the slope factor is
  now kept finite, so the product is 0.
"""

from __future__ import annotations

import numpy as np
from test_helpers_glsl import draw_with_data

from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.rewrite import closed_forms

HEAD = "#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
FETCH = "vec4 a = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0);"


def _gauss_mean_of_exp(x: float, w: float) -> float:
    nodes, weights = np.polynomial.hermite_e.hermegauss(120)
    return float(np.sum(weights * np.exp(x + w * nodes)) / np.sqrt(2.0 * np.pi))


def test_bl_exp_is_finite_and_bounded_at_any_width() -> None:
    x = np.repeat(np.linspace(-3.0, 3.0, 13), 8)
    w = np.tile([0.0, 0.3, 1.0, 2.0, 10.0, 1e3, 1e6, 3e38], 13)
    data = np.zeros((1, len(x), 4), np.float32)
    data[0, :, 0], data[0, :, 1] = x, w
    src = (HEAD + helper_source(["bl_exp"]) + "void main() {\n    " + FETCH
           + "\n    float e = bl_exp(a.x, a.y);\n    bl_out = vec4(e, pow(e, 4.0) * e, 0.0, 0.0);\n}\n")
    out = draw_with_data(src, data)[0].astype(np.float64)
    assert np.isfinite(out[:, :2]).all()
    assert (out[:, 0] <= np.exp(x + 2.0) * (1 + 1e-5)).all()  # at most e² × the original
    assert np.allclose(out[:, 0], closed_forms.exp_capped(x, w), rtol=1e-5)
    narrow = w <= closed_forms.EXP_WIDTH_CAP  # the exact log-normal mean up to the cap
    quad = np.array([_gauss_mean_of_exp(a, b) for a, b in zip(x[narrow], w[narrow], strict=True)])
    assert np.allclose(out[narrow, 0], quad, rtol=1e-5)


def _shade_bl(source: str, p: np.ndarray, dp: np.ndarray) -> np.ndarray:
    """The compiled shader (every site replaced) evaluated at points p with dpdx = dpdy = dp."""
    glsl = compile_program(parse_shader(source, "guard.glsl"), CompileOptions(as_shade=True)).glsl
    data = np.zeros((1, len(p), 4), np.float32)
    data[0, :, :2], data[0, :, 2:] = p, dp
    main = ("void main() {\n    " + FETCH
            + "\n    bl_out = vec4(vec3(shade_bl(a.xy, a.zw, a.wz)), 1.0);\n}\n")
    return draw_with_data(HEAD + glsl + main, data)[0][:, :3].astype(np.float64)


def test_asin_of_a_saturated_clamp_has_a_zero_slope_not_nan() -> None:
    src = "vec3 shade(vec2 p) {\n    return vec3(0.0, sin(asin(clamp(p.y, -1.0, 1.0))), 0.0);\n}\n"
    y = np.array([-5.0, -1.0, -0.5, 0.0, 0.999, 1.0, 1.5, 40.0])
    p = np.stack([np.zeros_like(y), y], axis=1)
    for d in (1e-3, 0.1, 10.0):
        out = _shade_bl(src, p, np.full_like(p, d))
        assert np.isfinite(out).all(), (d, out[:, 1])
        if d < 0.01:  # the clamp's slope is 0 where it saturates: sin(asin(±1)) = ±1
            saturated = np.abs(y) > 1.0
            assert np.allclose(out[saturated, 1], np.sign(y[saturated]), atol=1e-5)


def test_acos_of_a_saturated_clamp_stays_finite() -> None:
    src = "float shade(vec2 p) {\n    return cos(acos(clamp(p.x * 3.0, -1.0, 1.0)));\n}\n"
    x = np.array([-2.0, -1.0 / 3.0, 0.0, 0.2, 1.0 / 3.0, 2.0])
    p = np.stack([x, np.zeros_like(x)], axis=1)
    out = _shade_bl(src, p, np.full_like(p, 0.05))
    assert np.isfinite(out).all()
    assert np.allclose(out[[0, -1], 0], [-1.0, 1.0], atol=1e-5)
