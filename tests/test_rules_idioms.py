"""The idiom rules (`rewrite/idioms.py`, docs/builtins.md "Idioms of real shaders"): which calls
they match, their values against sampling and the exact closed forms, their float32 helpers at
the corners, and that a compiled shader using them validates and beats one sample per pixel.

(`tests/test_rules_reference.py` and `tests/test_helpers_glsl.py` hold every rule, these
included, to numerical convolution and to float32 agreement on the common grid.)
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import special

from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.glslang import errors
from bandlimit.render.evaluate import evaluate
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite import idiom_forms as forms
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.sites import find_sites


def _rules(body: str, uniforms: str = "") -> list[str]:
    source = f"{uniforms}float shade(vec2 p) {{\n{body}\n}}\n"
    program = parse_shader(source, "t.glsl")
    return [s.rule for s in find_sites(program.result, program.input, RewriteOptions(),
                                       program.calls)]


# -- matching -------------------------------------------------------------------------------------
@pytest.mark.parametrize(("body", "expected"), [
    ("float f = p.y * 0.3; return smoothstep(f - 0.02, f, p.x);", ["smoothstep_edge"]),
    ("float f = p.y * 0.3; return smoothstep(f, f + 0.02, p.x);", ["smoothstep_edge"]),
    ("float f = sin(p.y); return smoothstep(f + 0.02, f, p.x);", ["sin", "smoothstep_edge"]),
    ("return smoothstep(0.2, 0.3, p.x);", ["smoothstep"]),  # uniform edges: the plain rule
    ("float f = p.y; return smoothstep(0.9 * f, 1.1 * f, p.x);", []),  # the gap varies
    ("float f = p.y; return smoothstep(f, f, p.x);", []),  # no gap: a step of measure zero
    ("float d = p.x - 0.3; float w = fwidth(d); return smoothstep(w, -w, d);",
     ["smoothstep_aa"]),
    ("float d = p.x; float w = 0.7 * length(vec2(dFdx(d), dFdy(d)));"
     " return smoothstep(0.5 - w, 0.5 + w, d);", ["smoothstep_aa"]),
    ("float w = fwidth(p.x) + p.y; return smoothstep(-w, w, p.x);", []),  # p.y moves it
    ("return pow(p.x, 5.0);", ["pown"]),
    ("return pow(p.x, 8.0);", ["pown"]),
    ("return pow(p.x, 9.0);", []),
    ("return pow(p.x, 0.5);", ["powp"]),
    ("return pow(p.x, 1.0 / 2.2);", ["powp"]),
    ("return pow(p.x, 1.0);", []),
    ("return pow(p.x, 2.5);", []),
    ("return pow(2.0, p.x);", []),
    ("return sqrt(p.x);", ["sqrt"]),
    ("return sqrt(p.x * p.x + p.y * p.y);", []),  # a distance: not this rule's
    ("return sqrt(dot(p, p));", ["dot_self"]),  # the distance rules' dot(q, q), not sqrt
])
def test_the_idioms_match_what_they_mean(body: str, expected: list[str]) -> None:
    got = [r for r in _rules(body) if r not in ("product", "square")]
    assert got == expected, body


# -- values ---------------------------------------------------------------------------------------
def _pixel_samples(n: int = 400_000, sigma: float = 0.01) -> np.ndarray:
    return np.random.default_rng(7).normal(0.0, sigma, (n, 2))


@pytest.mark.parametrize(("slope", "c0", "c1"), [(0.8, -0.02, 0.0), (-1.5, 0.0, 0.02),
                                                 (3.0, 0.02, -0.01)])
def test_moving_edges_match_sampling_and_the_uniform_edge_width_does_not(
        slope: float, c0: float, c1: float) -> None:
    """smoothstep(f + c0, f + c1, x) with f = slope·y, x = p.x: the pixel-kernel mean by sampling
    is the rule's value with w the footprint of x − e0, not of x alone."""
    d = _pixel_samples()
    sigma = 0.01
    for x0, y0 in ((0.0, 0.0), (0.01, -0.004), (-0.015, 0.002)):
        x, f = x0 + d[:, 0], slope * (y0 + d[:, 1])
        sampled = float(np.mean(cf.smoothstep(f + c0, f + c1, x, 0.0)))
        e0, e1 = slope * y0 + c0, slope * y0 + c1
        w_moving = sigma * np.hypot(1.0, slope)  # |∇(x − e0)| = |(1, −slope)|
        ours = float(cf.smoothstep(e0, e1, x0, w_moving))
        plain = float(cf.smoothstep(e0, e1, x0, sigma))
        err = 4.0 / np.sqrt(len(d))  # ~4 standard errors of a mean of values in [0, 1]
        assert abs(ours - sampled) < err
        if abs(plain - sampled) > 0.02:
            assert abs(ours - sampled) < abs(plain - sampled) / 5


def _exact_positive_power(x: np.ndarray, p: float, w: float) -> np.ndarray:
    """E[max(X, 0)^p], X ~ N(x, w²): w^p·Γ(p + 1)·e^{−z²/4}·D_{−p−1}(−z)/√(2π)."""
    z = x / w
    return w**p * special.gamma(p + 1) / np.sqrt(2 * np.pi) * np.exp(-z * z / 4) \
        * special.pbdv(-p - 1, -z)[0]


@pytest.mark.parametrize("p", [0.25, 0.4, 1.0 / 2.2, 0.5, 1.5])
def test_fractional_power_is_within_its_bound_of_the_parabolic_cylinder_form(p: float) -> None:
    worst = 0.0
    for w in np.geomspace(1e-3, 10.0, 13):
        x = w * np.linspace(-25.0, 25.0, 501)
        exact = _exact_positive_power(x, p, w)
        worst = max(worst, float(np.max(np.abs(forms.powp(x, p, w) - exact)
                                        / np.maximum(1.0, np.abs(exact)))))
    assert worst < 3e-2  # the documented bound (docs/builtins.md)
    assert worst > 1e-3  # and not vacuous: it is a fit, not the exact form


def test_fractional_power_fit_is_exact_for_the_two_moments_of_the_positive_part() -> None:
    """At p = 1 and p = 2 the fit reproduces E[X₊] and E[X₊²] (its two matched moments), where
    z is inside the clamp of its conditional moments."""
    for w in (0.1, 0.7, 2.0):
        z = np.linspace(-2.9, 60.0, 301)
        x = z * w
        mean = w * (cf.normpdf(z) + z * cf.normcdf(z))
        second = w * w * ((z * z + 1.0) * cf.normcdf(z) + z * cf.normpdf(z))
        assert np.allclose(forms.powp(x, 1.0, w), mean, rtol=1e-9, atol=1e-12)
        assert np.allclose(forms.powp(x, 2.0, w), second, rtol=1e-9, atol=1e-12)


def test_integer_power_is_the_gaussian_moment() -> None:
    rng = np.random.default_rng(3)
    nodes, weights = np.polynomial.hermite_e.hermegauss(40)
    weights = weights / np.sqrt(2 * np.pi)
    for n in (5, 6, 7, 8):
        x, w = rng.uniform(-3, 3, 50), rng.uniform(0.0, 2.0, 50)
        quad = np.array([np.sum(weights * (a + b * nodes) ** n) for a, b in zip(x, w, strict=True)])
        assert np.allclose(forms.pown(x, float(n), w), quad, rtol=1e-10, atol=1e-10)


def test_float32_corners_of_the_power_helpers() -> None:
    """x = 0 at w = 0 (pow's own zero), huge and tiny z, huge x: finite and the original's
    value in the float32 helpers (the reference grid's corners are `test_helpers_glsl`'s)."""
    from tests.test_helpers_glsl import draw_with_data, helper_source

    args = np.array([[0.0, 0.0], [4.0, 0.0], [-4.0, 0.0], [1e4, 1e-7], [-1e4, 1e-7],
                     [0.0, 1e6], [3e30, 1.0], [1e-30, 1e-30]], np.float32)
    helpers = ["bl_powp", "bl_powp_dx", "bl_sqrt", "bl_sqrt_dx", "bl_pown", "bl_pown_dx"]
    calls = ("vec4(bl_powp(a.x, 0.5, a.y), bl_powp_dx(a.x, 0.5, a.y), bl_sqrt(a.x, a.y), "
             "bl_sqrt_dx(a.x, a.y))")
    source = ("#version 330\nuniform sampler2D bl_data;\nout vec4 bl_out;\n"
              + helper_source(helpers) + "\nvoid main() {\n"
              "    vec4 a = texelFetch(bl_data, ivec2(gl_FragCoord.xy), 0);\n"
              f"    bl_out = {calls};\n}}\n")
    data = np.zeros((1, len(args), 4), np.float32)
    data[0, :, :2] = args
    out = draw_with_data(source, data)[0].astype(np.float64)
    assert np.isfinite(out).all(), out
    expected = np.sqrt(np.maximum(args[:, 0].astype(np.float64), 0.0))
    small = args[:, 1] <= 1e-7
    assert np.allclose(out[small, 0], expected[small], rtol=1e-5, atol=1e-6)
    assert np.allclose(out[:, 2], out[:, 0])
    assert out[5, 0] == pytest.approx(forms.powp(0.0, 0.5, 1e6), rel=1e-4)


# -- whole shaders --------------------------------------------------------------------------------
ROTATED = """uniform float u_angle;
vec3 shade(vec2 p) {
    float a = %s;
    vec2 q = mat2(cos(a), sin(a), -sin(a), cos(a)) * p * 2.0;
    return vec3(fract(q.x * 4.0));
}
"""


@pytest.mark.parametrize("angle", ["0.6", "u_angle * 0.5 + 0.3"])
def test_a_rotation_by_a_constant_or_uniform_angle_stays_affine(angle: str) -> None:
    result = compile_program(parse_shader(ROTATED % angle, "rot.glsl"), CompileOptions())
    assert [s.rule for s in result.sites] == ["fract"]
    assert result.exact


PLOT = """float plot(vec2 st, float pct) {
    return smoothstep(pct - 0.02, pct, st.y) - smoothstep(pct, pct + 0.02, st.y);
}
vec3 shade(vec2 p) {
    vec2 st = fract(p * 0.25);
    float y = pow(st.x, 5.0);
    float pct = plot(st, y);
    return (1.0 - pct) * vec3(sqrt(st.x)) + pct * vec3(0.0, 1.0, 0.0);
}
"""


@pytest.mark.slow
def test_a_plotted_curve_validates_and_beats_one_sample() -> None:
    program = parse_shader(PLOT, "plot.glsl")
    result = compile_program(program, CompileOptions(as_shade=True))
    entry = "out vec4 bl_o;\nvoid main() { bl_o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }\n"
    assert errors("#version 330\n" + result.glsl + entry) == []
    rules = {s.rule for s in result.sites}
    assert {"smoothstep_edge", "pown", "sqrt"} <= rules
    assert "bl_smoothstep_edge" in result.glsl and "bl_pown" in result.glsl
    scores = evaluate(PLOT, result.glsl, resolution=64, gt_spp=256, frames=1,
                      timing_resolution=None, progress=False).methods
    assert scores["bandlimited"].l2 < 0.8 * scores["1spp"].l2


def test_a_power_of_a_bounded_base_has_a_bounded_range() -> None:
    """So a band-limited `pow` under a footprint wider than its base's range is clamped to the
    original's values (`rewrite/bandlimit.BandLimiter._bounded`), not left at E[X⁸] ~ 105w⁸."""
    from bandlimit.analysis.ranges import value_ranges

    for body, expected in (("pow(1.0 - abs(sin(p.x)), 8.0)", (0.0, 1.0)),
                           ("pow(fract(p.x) * 2.0, 0.5)", (0.0, np.sqrt(2.0))),
                           ("pow(p.x, 5.0)", (-np.inf, np.inf))):
        program = parse_shader(f"float shade(vec2 p) {{\n    return {body};\n}}\n", "t.glsl")
        lo, hi = value_ranges(program.result)[program.result]
        assert (lo, hi) == pytest.approx(expected), body
