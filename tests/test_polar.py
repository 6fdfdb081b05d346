"""Polar coordinates and weighted mixes (`rewrite/polar.py`; docs/builtins.md, "Polar coordinates
and mixes"): the bounded variance of cos/sin of an angle, the seam of `atan(y, x)` and the
covariance of a varying mix weight, each against the original averaged over a Gaussian
footprint *in p* (not in θ)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

import bandlimit.ir as ir
from bandlimit.analysis.numeric import evaluate
from bandlimit.compiler import CompileOptions, compile_shader
from bandlimit.front.glsl import parse_shader
from bandlimit.render.quad import render_fragment
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.polar import angle_variance
from bandlimit.rewrite.rule import Matched
from bandlimit.rewrite.sites import find_sites

RNG = np.random.default_rng(1414)


def _rules(body: str) -> list[str]:
    program = parse_shader(f"float shade(vec2 p) {{\n{body}\n}}\n", "t.glsl")
    return [s.rule for s in find_sites(program.result, program.input, RewriteOptions(),
                                       program.calls)]


def test_sites_of_mixes_and_angles() -> None:
    assert _rules("    return mix(0.2, 0.7, fract(p.x));") == ["fract"]  # linear in t: no site
    assert _rules("    return mix(p.y, 0.7, fract(p.x));") == ["fract", "mix_weight"]
    assert _rules("    return mix(p.y, 0.7, 0.25);") == []  # constant t: linear
    # an angle needs no site of its own; its functions are the rules' sites
    assert _rules("    return cos(3.0 * atan(p.y, p.x));") == ["cos"]


# -- the variance model: cos and sin of an angle ---------------------------------------------------
@pytest.mark.parametrize("name", ["cos", "sin"])
def test_variance_of_cos_and_sin_is_the_gaussian_variance(name: str) -> None:
    """The IR `angle_variance` builds, evaluated in float32, against sampling U ~ N(u, w²); at
    w → 0 (the series branch) against the delta method w²·sin²u (w²·cos²u), relatively."""
    p = ir.input_("p", ir.VEC2)
    u = ir.mul(ir.call("atan", [ir.swizzle(p, (1,)), ir.swizzle(p, (0,))]), ir.fconst(3.0))
    w = ir.uniform("w", ir.FLOAT)
    model = SimpleNamespace(
        variance=lambda n: None,
        lim=SimpleNamespace(varies=lambda n: True, rebuilt=lambda n: n,
                            footprint=SimpleNamespace(width=lambda n: w)))
    v = angle_variance(model, ir.call(name, [u]))  # type: ignore[arg-type]
    assert v is not None
    us = np.array([0.3, 1.2, 2.9, -0.7, 0.0, 1.5707964], dtype=np.float32)
    ws = np.array([0.05, 0.4, 1.0, 2.5, 8.0, 0.7], dtype=np.float32)
    got = evaluate(v, {u: us[:, None], w: ws[:, None]})[:, 0].astype(np.float64)
    fn = np.cos if name == "cos" else np.sin
    z = RNG.standard_normal(2_000_000)
    for ui, wi, g in zip(us, ws, got, strict=True):
        sampled = float(fn(ui + wi * z).var())
        assert abs(g - sampled) < 2e-3, (ui, wi, g, sampled)
    assert got.max() <= 1.0 + 1e-6
    huge = evaluate(v, {u: us[:2, None], w: np.array([[1e30], [np.inf]], np.float32)})
    np.testing.assert_allclose(huge[:, 0], 0.5, atol=1e-6)  # the uniform angle's ½, never NaN
    tiny = np.full(4, 1e-3, dtype=np.float32)
    small = evaluate(v, {u: us[:4, None], w: tiny[:, None]})[:, 0].astype(np.float64)
    other = np.sin if name == "cos" else np.cos
    delta = 1e-6 * other(us[:4].astype(np.float64)) ** 2
    np.testing.assert_allclose(small, delta, rtol=2e-3, atol=1e-12)


# -- compiled shaders at probes: shade_bl(p, (w, 0), (0, w)) against the Gaussian in p -----------
def _probe_shader(glsl: str, points: np.ndarray, w: float) -> np.ndarray:
    """shade_bl's first component at each point (one pixel each) with footprint σ·w."""
    n = len(points)
    table = ", ".join(f"vec2({x:.9g}, {y:.9g})" for x, y in points)
    source = ("#version 330\nout vec4 o;\n" + glsl + f"""
const vec2 P[{n}] = vec2[{n}]({table});
void main() {{
    int i = int(gl_FragCoord.x);
    o = vec4(vec3(shade_bl(P[i], vec2({w:.9g}, 0.0), vec2(0.0, {w:.9g}))), 1.0);
}}
""")
    return render_fragment(source, n, 1)[0, :, 0].astype(np.float64)


def _sampled(fn: object, points: np.ndarray, w: float, n: int = 200_000) -> np.ndarray:
    z = RNG.standard_normal((n, 2)) * w
    out = []
    for p in points:
        q = p[None, :] + z
        out.append(float(np.mean(fn(q[:, 0], q[:, 1]))))  # type: ignore[operator]
    return np.array(out)


def _compiled(source: str, **rewrite: object) -> str:
    options = CompileOptions(rewrite=RewriteOptions(**rewrite))  # type: ignore[arg-type]
    return compile_shader(source, options=options).glsl


SEAM = """float shade(vec2 p) {
    float a = atan(p.y, p.x);
    return fract(a / 6.2831853 * 2.5);
}
"""


def test_a_function_of_the_angle_that_jumps_at_the_seam_is_smoothed_across_it() -> None:
    """fract(2.5·θ/2π) jumps by ½ across the ray y = 0, x < 0: near it the band-limited value is
    the Gaussian average in p within 0.01; without the seam term it keeps the jump (errors ~0.2)."""
    w = 0.05
    ys = np.array([-0.08, -0.04, -0.015, 0.0, 0.015, 0.04, 0.08, 0.02, -0.02])
    xs = np.array([-1.0] * 7 + [1.0, -0.3])  # two away from the seam: no change there
    points = np.stack([xs, ys], axis=1)
    truth = _sampled(lambda x, y: np.mod(np.arctan2(y, x) / (2 * np.pi) * 2.5, 1.0), points, w)
    got = _probe_shader(_compiled(SEAM), points, w)
    assert np.abs(got - truth).max() < 0.01, (got, truth)
    program = parse_shader(SEAM, "t.glsl")
    (site,) = find_sites(program.result, program.input, RewriteOptions(), program.calls)
    assert isinstance(site.matched, Matched) and site.matched.pattern is not None
    assert site.matched.pattern.pattern.name == "seam"


def test_an_integer_number_of_periods_has_no_seam() -> None:
    for body in ("    return fract(atan(p.y, p.x) / 6.2831853 * 3.0);",
                 "    return cos(atan(p.y, p.x) * 5.0);",
                 "    return step(0.5, fract(atan(p.y, p.x) * 1.2732395));"):  # 8 sectors
        program = parse_shader(f"float shade(vec2 p) {{\n{body}\n}}\n", "t.glsl")
        for s in find_sites(program.result, program.input, RewriteOptions(), program.calls):
            pattern = getattr(s.matched, "pattern", None)
            assert pattern is None or pattern.pattern.name != "seam", body


FLOWER = """float shade(vec2 p) {
    vec2 pos = fract(p) - vec2(0.5);
    float r = length(pos) * 2.0;
    float a = atan(pos.y, pos.x);
    float f = cos(a * 3.0) * 0.3 + 0.5;
    return 1.0 - smoothstep(f, f + 0.02, r);
}
"""


def _flower(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    px, py = x - np.floor(x) - 0.5, y - np.floor(y) - 0.5
    r = 2.0 * np.hypot(px, py)
    f = np.cos(3.0 * np.arctan2(py, px)) * 0.3 + 0.5
    t = np.clip((r - f) / 0.02, 0.0, 1.0)
    return 1.0 - t * t * (3.0 - 2.0 * t)


def test_a_polar_tiling_averages_to_its_area_far_away() -> None:
    """A flower per cell under a footprint of many cells: its mean is the area fraction
    (πE[f²]/4 = 0.24). The bounded variance of cos(3θ) keeps the threshold's width finite: 0.209
    (the Gaussian model of r − f); the envelope's width alone gave 0.14 to 0.46 (w = 1 and 6)."""
    points = np.array([[0.3, 0.1], [3.7, -2.2], [10.1, 5.5]])
    w = 6.0
    truth = _sampled(_flower, points, w)
    got = _probe_shader(_compiled(FLOWER), points, w)
    assert np.abs(got - truth).max() < 0.04, (got, truth)


MIX = """float shade(vec2 p) {
    return mix(p.x, -p.x, p.x);
}
"""


def test_a_mix_of_correlated_weight_and_colours_has_the_covariance() -> None:
    """mix(X, −X, X) = X − 2X²: E = x − 2(x² + w²) exactly (two affine factors: the first-order
    covariance is the whole covariance); mix(â, b̂, t̂) alone misses the −2w²."""
    points = np.array([[0.3, 0.0], [-1.2, 0.5], [2.0, 1.0]])
    w = 0.25
    got = _probe_shader(_compiled(MIX), points, w)
    x = points[:, 0]
    np.testing.assert_allclose(got, x - 2.0 * (x * x + w * w), atol=1e-5)


def test_the_seam_is_left_to_a_nonlinear_function_that_undoes_it() -> None:
    """|cos(2.5θ)| is continuous across the seam where cos(2.5θ) is not: no seam at the cos
    (smoothing its jump would blur |cos| to 0 along the ray); a linear use keeps it."""
    def patterns(body: str) -> list[str]:
        program = parse_shader(f"float shade(vec2 p) {{\n{body}\n}}\n", "t.glsl")
        return [s.matched.pattern.pattern.name
                for s in find_sites(program.result, program.input, RewriteOptions(), program.calls)
                if isinstance(s.matched, Matched) and s.matched.pattern is not None]
    assert "seam" not in patterns("    return abs(cos(2.5 * atan(p.y, p.x)));")
    assert "seam" in patterns("    return 0.5 + 0.5 * cos(2.5 * atan(p.y, p.x));")


GEAR = """float shade(vec2 p) {
    vec2 pos = fract(p) - vec2(0.5);
    float r = length(pos) * 2.0;
    float f = smoothstep(-0.5, 1.0, cos(atan(pos.y, pos.x) * 10.0)) * 0.2 + 0.5;
    return 1.0 - smoothstep(f, f + 0.02, r);
}
"""


def test_a_bounded_function_of_the_angle_keeps_a_bounded_width() -> None:
    """smoothstep of cos(10θ) has no Gaussian variance in the model; capped at (hi − lo)²/4 its
    width stays finite, and the gear per cell averages near its area far away: 0.24 and 0.22
    against 0.28 (uncapped: 0.50 at the first point, where the threshold's width has grown with
    the footprint)."""
    def gear(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        px, py = x - np.floor(x) - 0.5, y - np.floor(y) - 0.5
        c = np.clip((np.cos(10.0 * np.arctan2(py, px)) + 0.5) / 1.5, 0.0, 1.0)
        f = c * c * (3.0 - 2.0 * c) * 0.2 + 0.5
        t = np.clip((2.0 * np.hypot(px, py) - f) / 0.02, 0.0, 1.0)
        return 1.0 - t * t * (3.0 - 2.0 * t)
    points = np.array([[0.3, 0.1], [3.7, -2.2]])
    truth = _sampled(gear, points, 6.0)
    got = _probe_shader(_compiled(GEAR), points, 6.0)
    assert np.abs(got - truth).max() < 0.07, (got, truth)
