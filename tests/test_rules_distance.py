"""The distance and SDF-combinator rules (issue 14, item 3; docs/builtins.md, "Distances and SDF
combinators"): the gamma match of a distance, Clark's moments of the max of two correlated
Gaussians, the folded normal, against sampling; their float32 corners on llvmpipe; and what the
compiler makes of dots, rings and unions against the supersampled ground truth.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import special

import bandlimit.ir as ir
from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.context import gl_context
from bandlimit.render.evaluate import evaluate
from bandlimit.render.quad import FloatTarget, compile_quad, draw
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite import distance_forms as df
from bandlimit.rewrite import periodic_forms as pf
from bandlimit.rewrite.distance_sites import NARROW_RAMP, SMALL_DISC
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.polynomials import FractPolynomials
from bandlimit.rewrite.sites import find_sites

RNG = np.random.default_rng(14)


def _sampled_length(mean: np.ndarray, cov: np.ndarray, n: int = 400_000) -> tuple[float, float]:
    q = RNG.multivariate_normal(mean, cov, size=n)
    d = np.einsum("ij,ij->i", q, q)
    return float(np.sqrt(d).mean()), float(d.var())


def test_gamma_ratio_fit_is_within_its_stated_error() -> None:
    s = np.geomspace(1e-4, 1e4, 2000)
    k = 1.0 / s
    exact = np.exp(special.gammaln(k + 0.5) - special.gammaln(k)) / np.sqrt(k)
    r2, _ = df._ratio_sq(s)
    assert np.abs(np.sqrt(r2) / exact - 1.0).max() < 4.6e-4


@pytest.mark.parametrize("offset", [0.0, 0.5, 1.0, 2.0, 4.0])
def test_length_of_a_gaussian_vector_matches_sampling(offset: float) -> None:
    """Isotropic 2D Gaussian (the Rice mean): within 0.015 σ; exact at the centre (Rayleigh)."""
    mean, cov = np.array([offset, 0.0]), np.eye(2)
    sampled, _ = _sampled_length(mean, cov)
    ed = offset**2 + 2.0
    vd = 4.0 * offset**2 + 4.0  # Σ 4m²v + 2v² with v = 1
    assert abs(float(df.sqrt_mean(ed, vd)) - sampled) < 0.015
    if offset == 0.0:
        assert float(df.sqrt_mean(ed, vd)) == pytest.approx(np.sqrt(np.pi / 2.0), rel=5e-4)


def test_far_field_dot_distance_matches_the_square() -> None:
    """q = fract(p) − ½ over many cells: uniform on the unit square; E[D] = 1/6 and
    Var D = 2(1/80 − 1/144) exactly, and the match gives E[L] within 2% of 0.3826."""
    q = RNG.uniform(-0.5, 0.5, size=(1_000_000, 2))
    true = float(np.hypot(q[:, 0], q[:, 1]).mean())
    got = float(df.sqrt_mean(1.0 / 6.0, 2.0 * (1.0 / 80.0 - 1.0 / 144.0)))
    assert abs(got - true) / true < 0.02
    assert abs(got - true) < abs(np.sqrt(1.0 / 6.0) - true) / 3.0  # far better than √E[D]


@pytest.mark.parametrize("rho", [-0.6, 0.0, 0.8, 0.99])
def test_clark_max_and_min_of_correlated_gaussians(rho: float) -> None:
    """E[max(A, B)] = max(a, b) + kink(a − b, θ) and E[min] likewise, θ the sd of A − B."""
    sa, sb, a, b = 0.7, 1.3, 0.4, -0.2
    cov = np.array([[sa * sa, rho * sa * sb], [rho * sa * sb, sb * sb]])
    x = RNG.multivariate_normal([a, b], cov, size=1_000_000)
    theta = np.sqrt(sa * sa + sb * sb - 2.0 * rho * sa * sb)
    tol = 4.0 * x.std() / np.sqrt(len(x))
    assert abs(float(cf.max_(a, b, theta)) - float(np.max(x, axis=1).mean())) < tol
    assert abs(float(cf.min_(a, b, theta)) - float(np.min(x, axis=1).mean())) < tol


def _clark_second(a: float, b: float, va: float, vb: float) -> float:
    """Clark's E[max²] for independent A, B (the variance model's form, docs/builtins.md)."""
    theta = np.sqrt(va + vb)
    z = (a - b) / theta
    pa, pb = special.ndtr(z), special.ndtr(-z)
    dens = theta * np.exp(-0.5 * z * z) / np.sqrt(2.0 * np.pi)
    return float((a * a + va) * pa + (b * b + vb) * pb + (a + b) * dens)


def test_clark_second_moment_matches_sampling() -> None:
    a, b, va, vb = 0.3, -0.1, 0.5, 0.2
    x = np.maximum(RNG.normal(a, np.sqrt(va), 1_000_000), RNG.normal(b, np.sqrt(vb), 1_000_000))
    assert _clark_second(a, b, va, vb) == pytest.approx(float((x * x).mean()), abs=5e-3)


# -- float32 corners on llvmpipe -------------------------------------------------------------------
_CORNERS = [  # (helper call, expected, absolute tolerance)
    ("bl_sqrt_mean(0.0, 0.0)", 0.0, 0.0),
    ("bl_sqrt_mean(0.0, 1.0)", 0.0, 1e-6),  # D = 0 in mean: L = 0
    ("bl_sqrt_mean(4.0, 0.0)", 2.0, 1e-6),  # no spread: √m
    ("bl_sqrt_mean(2.0, 4.0)", np.sqrt(np.pi / 2.0), 1e-3),  # Rayleigh, σ = 1
    ("bl_sqrt_mean(1e8, 1e-6)", 1e4, 1.0),
    ("bl_sqrt_mean(1e-30, 1e30)", 0.0, 1e-6),  # huge w against a tiny mean
    ("bl_sqrt_mean(2e12, 4e24)", 1.2533141e6, 2e3),  # w = 1e6
    ("bl_sqrt_var(2.0, 4.0)", 2.0 - np.pi / 2.0, 2e-3),  # Rayleigh (2 − π/2)σ², to m·9e-4
    ("bl_sqrt_var(1.0, 1e-6)", 2.5e-7, 1e-9),  # narrow D: the delta method's v/4m, no cancellation
    ("bl_sqrt_var(0.0, 1.0)", 0.0, 1e-6),
    ("bl_sqrt_var(1e-30, 1e30)", 0.0, 1e-6),
    ("bl_max2(0.3, -0.2, 0.0)", 0.3, 0.0),  # θ → 0: max itself
    ("bl_max2(0.3, 0.3, 1e-30)", 0.3, 1e-6),
    ("bl_min2(0.3, -0.2, 0.0)", -0.2, 0.0),
    ("bl_max2(1e4, -1e4, 1e-3)", 1e4, 0.0),  # far from the kink: no cancellation
    ("bl_max2(0.0, 0.0, 1e6)", 1e6 / np.sqrt(2.0 * np.pi), 1.0),  # huge θ: θφ(0)
    ("bl_min2(0.0, 0.0, 1e6)", -1e6 / np.sqrt(2.0 * np.pi), 1.0),
    ("bl_length(0.0, 0.0)", 0.0, 0.0),
    ("bl_dot_self(1e4, 1e-3)", 1e8, 1e2),
]


def test_helpers_float32_corners() -> None:
    names = ["bl_sqrt_mean", "bl_sqrt_var", "bl_max2", "bl_min2", "bl_length", "bl_dot_self"]
    rows = "\n".join(f"    if (i == {k}) v = {call};" for k, (call, _, _) in enumerate(_CORNERS))
    source = ("#version 330\nout vec4 bl_out;\n" + helper_source(names) + "\nvoid main() {\n"
              "    int i = int(gl_FragCoord.x);\n    float v = 0.0;\n" + rows +
              "\n    bl_out = vec4(v, 0.0, 0.0, 1.0);\n}\n")
    ctx = gl_context()
    out = ctx.texture((len(_CORNERS), 1), 4, dtype="f4")
    target = FloatTarget(ctx.framebuffer(color_attachments=[out]), len(_CORNERS), 1)
    draw(compile_quad(source), target, {})
    got = target.read()[0, :, 0].astype(np.float64)
    assert np.isfinite(got).all()
    for (call, want, tol), value in zip(_CORNERS, got, strict=True):
        assert abs(value - want) <= tol + 1e-6 * abs(want), f"{call} = {value}, want {want}"


# -- thresholds of a squared distance (docs/builtins.md, "Thresholds of a squared distance") -----
def _shifted_fract_moments(mu: float, w: float, c: float) -> tuple[float, float]:
    """(E[q²], Var q²) of q = c − fract(X), X ~ N(mu, w²), from the exact fract moments."""
    f1, f2, f3, f4 = (float(g(mu, w)) for g in (pf.fract, pf.fract_sq, pf.fract_cube,
                                                  pf.fract_pow4))
    q2 = c * c - 2.0 * c * f1 + f2
    q4 = c**4 - 4.0 * c**3 * f1 + 6.0 * c * c * f2 - 4.0 * c * f3 + f4
    return q2, q4 - q2 * q2


def _disc_errors(ratios: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    """|error| of P(D < e), D = |c − fract(P)|², P ~ N(mu, w²I), for the step of the distance
    L = √D at √e (L's gamma-matched mean and spread) and for the Gaussian of D itself, against
    sampling; e = ratio × D's far-field mean, dots on and off the cell's centre and edge, from
    one pixel per dot (w = 0.01) to many dots per pixel (w = 3)."""
    ours, gaussian_d = [], []
    for c in ((0.5, 0.5), (0.5, 0.45), (0.0, 0.5)):
        far = sum(1.0 / 3.0 - ci + ci * ci for ci in c)  # E[(c − f)²], f uniform
        for w in (0.01, 0.03, 0.1, 0.3, 3.0):
            for mu in ((0.5, 0.5), (0.52, 0.47), (0.05, 0.95)):
                p = np.asarray(mu) + w * RNG.standard_normal((40_000, 2))
                d = np.sum((np.asarray(c) - (p - np.floor(p))) ** 2, axis=1)
                parts = [_shifted_fract_moments(mu[i], w, c[i]) for i in range(2)]
                ed, vd = sum(m for m, _ in parts), sum(v for _, v in parts)
                el, sl = df.sqrt_mean(ed, vd), np.sqrt(df.sqrt_var(ed, vd))
                for ratio in ratios:
                    e = ratio * far
                    truth = float((d < e).mean())
                    ours.append(abs(1.0 - float(cf.step(np.sqrt(e), el, sl)) - truth))
                    gaussian_d.append(abs(1.0 - float(cf.step(e, ed, np.sqrt(vd))) - truth))
    return np.asarray(ours), np.asarray(gaussian_d)


def test_threshold_of_a_small_disc_matches_sampling() -> None:
    """Discs up to SMALL_DISC of D's far-field mean (where the rule applies): the distance's
    Gaussian beats the Gaussian of D, whose mass below D = 0 swamps a small dot's area far away
    (measured with more samples: mean error 0.004–0.022 against 0.026–0.047)."""
    ours, gaussian_d = _disc_errors((0.01, 0.03, 0.06, SMALL_DISC))
    assert ours.mean() < 0.03 and ours.max() < 0.11, (ours.mean(), ours.max())
    assert ours.mean() < 0.6 * gaussian_d.mean() and ours.max() < gaussian_d.max()


def test_larger_discs_keep_the_gaussian_of_d() -> None:
    """Above SMALL_DISC the Gaussian of D is the better one (why the rule stops there): two
    moments cannot give the distance the density that starts linearly at L = 0."""
    ours, gaussian_d = _disc_errors((0.15, 0.3))
    assert gaussian_d.mean() < ours.mean(), (gaussian_d.mean(), ours.mean())


def test_narrow_ramp_in_the_distance_changes_the_shape_by_its_bound() -> None:
    """smoothstep(a², b², L²) against smoothstep(a, b, L) over the ramp: at most 0.02 at
    ρ = a/b = NARROW_RAMP (the rule's condition), about 0.2·(1 − ρ) for ρ near 1."""
    t = np.linspace(0.0, 1.0, 20001)
    for rho in (NARROW_RAMP, 0.95, 0.99):
        dist = rho + t * (1.0 - rho)  # b = 1
        gap = np.abs(cf.smoothstep(rho * rho, 1.0, dist * dist, 0.0)
                     - cf.smoothstep(rho, 1.0, dist, 0.0))
        assert gap.max() <= 0.02 and gap.max() <= 0.2 * (1.0 - rho), (rho, gap.max())


def test_poly_of_a_component_through_a_vector_offset() -> None:
    """A component of `fract(p) + vec2(0.0, 0.05)` is a polynomial of that component's fract
    (the vector is none: its constant is no splat), so Var(q²) of a dot is exact."""
    p = ir.input_("p", ir.VEC2)
    f = ir.call("fract", [ir.mul(p, ir.fconst(5.0))])
    q = ir.sub(ir.const(0.5, ir.VEC2), ir.add(f, ir.const((0.0, 0.05), ir.VEC2)))
    polys = FractPolynomials([f])
    assert polys.poly(q) is None
    found = polys.poly(ir.component(q, 1))
    assert found is not None
    assert found.source == ir.component(ir.mul(p, ir.fconst(5.0)), 1)
    assert found.coeffs == pytest.approx((0.45, -1.0))


# -- sites and the compiled shaders ---------------------------------------------------------------
def _rules(body: str) -> list[str]:
    program = parse_shader(f"float shade(vec2 p) {{\n{body}\n}}\n", "t.glsl")
    return [s.rule for s in find_sites(program.result, program.input, RewriteOptions(),
                                       program.calls)]


def test_sites_of_distances_and_combinators() -> None:
    assert _rules("    return length(fract(p) - 0.5);") == ["fract", "length"]
    assert _rules("    vec2 q = fract(p) - 0.5;\n    return dot(q, q);") == ["fract", "dot_self"]
    assert _rules("    return distance(fract(p), vec2(0.5));") == ["fract", "distance"]
    assert _rules("    return dot(p, vec2(1.0, 2.0));") == []  # linear: nothing to smooth
    assert _rules("    return max(p.x, p.y);") == ["max2"]
    assert _rules("    return min(p.x, 0.5);") == ["min"]  # one varying: the constant form


DOTS = """float shade(vec2 p) {
    float d = length(fract(p * 1.5) - 0.5);
    return smoothstep(0.3, 0.29, d);
}
"""
DOTS_DOT = """float shade(vec2 p) {
    vec2 q = fract(p * 2.0) - 0.5;
    return step(dot(q, q), 0.09);
}
"""
# a narrow smoothstep of a scaled squared distance, the dots off the tile's centre by a vector
# constant (the Book of Shaders' brick-tile dots spell it so)
DOTS_NARROW = """float shade(vec2 p) {
    vec2 pos = vec2(0.5) - (fract(p * 2.0) + vec2(0.05, -0.1));
    return 1.0 - smoothstep(0.0297, 0.0303, dot(pos, pos) * 3.0);
}
"""
RING = """float shade(vec2 p) {
    float d = abs(length(fract(p * 1.5) - vec2(0.5)) - 0.3);
    return 1.0 - step(0.05, d);
}
"""


def test_the_distance_threshold_only_for_small_discs() -> None:
    """DOTS_NARROW's disc (D-edge 0.01, far-field mean 0.179) is thresholded on the distance; the
    same dots five times larger keep the Gaussian of D (and its exact moments)."""
    options = CompileOptions(as_shade=True)
    small = compile_program(parse_shader(DOTS_NARROW, "t.glsl"), options).glsl
    large = compile_program(parse_shader(DOTS_NARROW.replace("0.0297, 0.0303", "0.1485, 0.1515"),
                                         "t.glsl"), options).glsl
    assert "bl_sqrt_mean(" in small and "bl_sqrt_mean(" not in large
    # one moments call per component of the fract, shared by q's variance and Var(q_i²)
    # (the component's width is the component of the vector's: it was two calls each)
    for glsl in (small, large):
        assert glsl.split("shade_bl(vec2 p, vec2 dpdx")[1].count("bl_fract_moments(") == 2


@pytest.mark.parametrize("source", [DOTS, DOTS_DOT, DOTS_NARROW, RING],
                         ids=["dots", "dot", "dots_narrow", "ring"])
def test_compiled_dots_and_rings_beat_16_spp(source: str) -> None:
    """The whole chain (fract → distance → threshold), every site on: below 16 spp's error.
    Without the distance sites the fract site alone (length(fract̂ − ½) → 0 far away) left the
    dots at 3.5 times 16 spp's error."""
    options = CompileOptions(as_shade=True)  # unverified: every site on
    compiled = compile_program(parse_shader(source, "t.glsl"), options).glsl
    result = evaluate(source, compiled, resolution=64, gt_spp=256, frames=1,
                      timing_resolution=None, progress=False)
    l2 = result.methods["bandlimited"].l2
    assert l2 < result.methods["16spp"].l2, l2


def test_a_running_min_is_no_pair_of_sdfs() -> None:
    """min(md, d) over unrolled cells (Voronoi): the links of the chain are no min2 sites."""
    body = ("    float md = 10.0;\n    for (int i = 0; i < 3; i++) {\n"
            "        md = min(md, length(p - vec2(float(i), 0.5)));\n    }\n    return md;")
    assert "min2" not in _rules(body)
    assert "min2" in _rules("    return min(length(p), p.x - 0.5);")
