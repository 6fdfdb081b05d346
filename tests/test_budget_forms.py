"""The cheap forms of the error–cost search (issue 15's `--max-cost-16spp 0.25` acceptance):
their distance from the exact Gaussian forms, float32 behaviour, that only the search's genes
reach them, and that they fit the bound where the exact forms did not.

Their convolution against numerical quadrature with their own kernels (the periodic box,
Epanechnikov), the GLSL helpers against the numpy references on the grid and the float32
corners are the table-driven tests' (`test_rules_reference.py`, `test_helpers_glsl.py`)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.glslang import errors
from bandlimit.render.cost import shader_cost
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite import originals as og
from bandlimit.rewrite import periodic_cheap as pc
from bandlimit.rewrite import periodic_forms as pf
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.rules import RULES, table_rule, variants_of
from bandlimit.search.budget import cheap_genomes, genome_rewrite, site_alternatives
from bandlimit.shaders import SUITE_A, SUITE_B, builtin_path

X = np.linspace(-1.5, 1.5, 6001)  # two periods and a half, 5e-4 apart
W = np.geomspace(1e-3, 10.0, 40)
# the stated max |error| against the exact Gaussian form (docs/builtins.md, "Cheap forms"), and
# what the measurement gave: each bound holds, with a few percent to spare
STATED = {"fract_cheap": 0.062, "floor_cheap": 0.062, "pulsetrain_cheap": 0.123,
          "step_cheap": 0.032, "sign_cheap": 0.063, "smoothstep_cheap": 0.058,
          "smoothstep_fract_cheap": 0.123,
          "sin_cheap": 0.0, "cos_cheap": 0.0}  # sin, cos: the same convolution, unreduced


def _worst(cheap, exact) -> float:  # type: ignore[no-untyped-def]
    return max(float(np.abs(cheap(w) - exact(w)).max()) for w in W)


def test_every_cheap_rule_states_its_error() -> None:
    assert {r.name for r in RULES if r.name.endswith("_cheap")} == set(STATED)


@pytest.mark.parametrize("name", ["fract_cheap", "floor_cheap"])
def test_box_fract_and_floor_error_against_the_gaussian(name: str) -> None:
    base = name.removesuffix("_cheap")
    cheap, exact = table_rule(base, "cheap").reference, table_rule(base).reference
    worst = _worst(lambda w: cheap(X, w), lambda w: exact(X, w))
    assert 0.05 < worst <= STATED[name]
    # the uncapped box (the paper's fract2) is further off: its sinc sidelobes ring
    assert _worst(lambda w: pf.fract_box(X, w), lambda w: pf.fract(X, w)) > 0.09


@pytest.mark.parametrize("c", [0.1, 0.25, 0.5, 0.9])
def test_box_pulse_train_error_against_the_gaussian(c: float) -> None:
    worst = _worst(lambda w: pc.pulsetrain_cheap(X, c, w), lambda w: pf.pulsetrain(X, c, w))
    assert 0.1 < worst <= STATED["pulsetrain_cheap"]


def test_smoothstep_error_against_the_gaussian() -> None:
    z = np.linspace(-8.0, 8.0, 160001)
    assert 0.03 < np.abs(cf.step_cheap(0.0, z, 1.0) - cf.normcdf(z)).max() <= STATED["step_cheap"]
    assert np.abs(cf.sign_cheap(z, 1.0) - cf.sign(z, 1.0)).max() <= STATED["sign_cheap"]
    # its kernel has the Gaussian's variance: the slope integrates to 1 with second moment w²
    w = 0.7
    d = np.linspace(-3.0, 3.0, 600001)
    k = cf.step_cheap_dx(0.0, d, w)
    step = d[1] - d[0]
    assert abs(np.sum(k) * step - 1.0) < 1e-5 and abs(np.sum(k * d * d) * step - w * w) < 1e-5


@pytest.mark.parametrize(("e0", "e1"), [(0.0, 1.0), (0.3, 0.31), (2.0, -1.0)])
def test_box_smoothstep_error_against_the_gaussian(e0: float, e1: float) -> None:
    worst = _worst(lambda w: cf.smoothstep_cheap(e0, e1, X, w),
                   lambda w: cf.smoothstep(e0, e1, X, w))
    assert 0.045 < worst <= STATED["smoothstep_cheap"]


# the rule's samples, wood's two ring edges, and a rise narrow enough to be nearly the upper
# pulse train (where the bound is reached: the pulse train's)
RISES = [(0.0, 0.12), (0.55, 0.7), (0.2, 1.0), (0.0, 1.0), (0.55, 0.75), (0.85, 1.0),
         (0.5, 0.5001)]


def test_box_rise_error_against_the_gaussian() -> None:
    worst = {(a, b): max(float(np.abs(pc.smoothstep_fract_cheap(X, a, b, w)
                                      - pf.smoothstep_fract(X, a, b, w)).max()) for w in W)
             for a, b in RISES}
    assert all(0.075 < e <= STATED["smoothstep_fract_cheap"] for e in worst.values()), worst
    assert worst[(0.5, 0.5001)] > 0.12  # a step: the box pulse train's own distance


def test_box_rise_matches_numerical_convolution_with_the_capped_box() -> None:
    """Midpoint quadrature of smoothstep(a, b, fract(y)) over [x − h, x + h], h = clamp(√3·w,
    1e-3, ½), from the floor (w = 0) to far above the cap; the derivative is the difference
    of the ends over the width."""
    x = np.linspace(-2.0, 2.0, 801)
    t = (np.arange(40000) + 0.5) / 40000 * 2.0 - 1.0  # midpoints of [−1, 1]
    for a, b in RISES[:6]:
        for w in (0.0, 1e-4, 1e-3, 0.02, 0.1, 0.2886, 0.5, 1e3):
            h = min(max(np.sqrt(3.0) * w, pc.BOX_MIN_H), 0.5)
            y = x[:, None] + h * t[None, :]
            want = np.mean(og.smoothstep(a, b, y - np.floor(y)), axis=1)
            # midpoint error: ≤ 1/40000 where the drop is inside the box, far less elsewhere
            np.testing.assert_allclose(pc.smoothstep_fract_cheap(x, a, b, w), want, atol=3e-5,
                                       err_msg=f"{(a, b, w)}")
        h = np.sqrt(3.0) * 0.07
        ends = og.smoothstep(a, b, np.array([x + h, x - h]) % 1.0)
        np.testing.assert_allclose(pc.smoothstep_fract_cheap_dx(x, a, b, 0.07),
                                   (ends[0] - ends[1]) / (2.0 * h), atol=1e-9)


def _smoothstep_fract_cheap_f32(x: np.ndarray, a: float, b: float, w: float) -> np.ndarray:
    """bl_smoothstep_fract_cheap's arithmetic in float32, operation by operation."""
    f = np.float32
    x, ta, tb = x.astype(f), f(a), f(b)
    d = np.maximum(tb - ta, f(1e-30))
    k = f(1.0) / d
    u = x - np.floor(x)
    h = np.clip(f(1.73205080757) * f(w), f(1e-3), f(0.5))
    nh, nl = np.floor(u + h), np.floor(u - h)
    fh, fl = u + h - nh, u - h - nl
    sh, sl = (np.clip((e - ta) * k, f(0.0), f(1.0)) for e in (fh, fl))
    rh = d * sh * sh * sh * (f(1.0) - f(0.5) * sh) + np.maximum(fh - tb, f(0.0))
    rl = d * sl * sl * sl * (f(1.0) - f(0.5) * sl) + np.maximum(fl - tb, f(0.0))
    return (rh - rl + (f(1.0) - f(0.5) * (ta + tb)) * (nh - nl)) * (f(0.5) / h)


@pytest.mark.parametrize("w", [0.0, 1e-9, 1e-4, 1e-3, 0.05, 0.2886, 2.0, 1e4])
def test_box_rise_in_float32(w: float) -> None:
    """|x| up to 1e4 (fract(x) is exact there), zero width (the box held at 1e-3), a width far
    above the period (the mean): float32 holds the difference of the integral to 1e-4."""
    x = np.random.default_rng(2).uniform(-1e4, 1e4, 100000).astype(np.float32)
    x[:6] = (0.0, 1.0, -1e4, 1e4, 0.55, 9999.75)  # the drop, the rise's foot and top
    for a, b in RISES:
        got = _smoothstep_fract_cheap_f32(x, a, b, w)
        # (the value may leave [0, 1] by that rounding: the rule does not claim its range)
        assert np.isfinite(got).all() and (got >= -1e-4).all() and (got <= 1.0 + 1e-4).all()
        want = pc.smoothstep_fract_cheap(x.astype(np.float64), a, b, w)
        assert np.abs(got - want).max() < 1e-4, (a, b)
        if w >= 1.0:  # the box one period wide: the period's mean
            assert np.abs(got - (1.0 - 0.5 * (a + b))).max() < 1e-6


def _smoothstep_cheap_f32(e0: float, e1: float, x: np.ndarray, w: float) -> np.ndarray:
    """bl_smoothstep_cheap's arithmetic in float32, operation by operation."""
    f = np.float32
    x, e0_, e1_ = x.astype(f), f(e0), f(e1)
    d = e1_ - e0_
    ad = np.maximum(np.abs(d), f(1e-30))
    sd = (f(2.0) * f(d >= 0) - f(1.0)) * ad
    t = (x - e0_) / sd
    r = np.maximum(f(1.73205080757) * f(w) / ad, f(1e-30))
    lo = np.clip(r - t, f(0.0), f(2.0) * r)
    hi = np.clip(t + r - f(1.0), f(0.0), f(2.0) * r)
    length = np.maximum(f(2.0) * r - lo - hi, f(0.0))
    c = t + f(0.5) * (lo - hi)
    q = f(0.5) * length
    mean = c * c * (f(3.0) - f(2.0) * c) + q * q * (f(1.0) - f(2.0) * c)
    return (length * mean + hi) * (f(0.5) / r)


@pytest.mark.parametrize("w", [0.0, 1e-9, 1e-6, 1e-4, 0.05, 2.0, 1e4])
def test_box_smoothstep_has_no_cancellation_in_float32(w: float) -> None:
    """As the box narrows the value tends to smoothstep itself in float32 too (a difference of
    the integral t³ − t⁴/2 over 2r would be off by ~1e-7/r: 0.1 at r = 1e-6)."""
    x = np.random.default_rng(1).uniform(-3.0, 4.0, 100000).astype(np.float32)
    x[:4] = (0.0, 1.0, 0.5, -1e4)
    for e0, e1 in ((0.0, 1.0), (0.3, 0.31), (2.0, -1.0)):
        got = _smoothstep_cheap_f32(e0, e1, x, w)
        assert np.isfinite(got).all() and (got >= 0.0).all() and (got <= 1.0 + 1e-6).all()
        want = cf.smoothstep_cheap(e0, e1, x.astype(np.float64), w)
        assert np.abs(got - want).max() < 2e-6, (e0, e1)


def test_box_moments_match_numerical_convolution() -> None:
    """E[fract^k], k = 1..4, under the capped box (the cheap variance model), against midpoint
    quadrature of fract(y)^k over the box (split at the jumps), from w = 0 to far above the
    cap; the first moment is fract_cheap's, and a box one period wide gives 1/(k + 1)."""
    x = np.linspace(-2.0, 2.0, 1601)
    for w in (1e-6, 1e-3, 0.02, 0.1, 0.2, 0.2886, 0.3, 1.0, 1e3):
        got = pc.fract_moments_cheap(x, w)
        h = min(np.sqrt(3.0) * w, 0.5)
        t = (np.arange(20000) + 0.5) / 20000 * 2.0 - 1.0  # midpoints of [−1, 1]
        y = x[:, None] + h * t[None, :]
        f = y - np.floor(y)
        want = np.stack([np.mean(f**k, axis=1) for k in range(1, 5)], -1)
        # midpoint error: ~1/20000 of the box where a jump is inside it, else far smaller
        np.testing.assert_allclose(got, want, atol=2e-4 if h > 1e-3 else 1e-5, err_msg=f"w={w}")
        np.testing.assert_allclose(got[:, 0], pc.fract_cheap(x, w), atol=1e-12)
    np.testing.assert_allclose(pc.fract_moments_cheap(x, 10.0), np.broadcast_to(
        [1 / 2, 1 / 3, 1 / 4, 1 / 5], (x.size, 4)), atol=1e-12)
    # w = 0: fract's powers themselves away from the jumps
    away = np.abs(x - np.round(x)) > 1e-9
    np.testing.assert_allclose(pc.fract_moments_cheap(x, 0.0)[away],
                               np.stack([(x - np.floor(x)) ** k for k in range(1, 5)], -1)[away],
                               atol=1e-12)


def test_box_moments_helper_matches_numpy_in_float32() -> None:
    """bl_fract_moments_cheap(x, w) against the numpy reference, from w = 0 to 1e3 and |x| up
    to 1e4 (the grid of bl_fract_moments' test): polynomial means only, no cancellation."""
    from bandlimit.render.quad import render_fragment

    n = 64
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="xy")
    x = (i - 32) * 313.0 + i * (5.0 / 128.0) + j * (95.0 / 256.0)
    w = np.where(j == 0, 0.0, 10.0 ** (-4.0 + 7.0 * j / (n - 1))).astype(np.float32)
    source = "#version 330\nout vec4 o;\n" + helper_source(["bl_fract_moments_cheap"]) + """
void main() {
    vec2 ij = floor(gl_FragCoord.xy);
    float x = (ij.x - 32.0) * 313.0 + ij.x * (5.0 / 128.0) + ij.y * (95.0 / 256.0);
    float w = ij.y == 0.0 ? 0.0 : pow(10.0, -4.0 + 7.0 * ij.y / 63.0);
    o = bl_fract_moments_cheap(x, w);
}
"""
    got = render_fragment(source, n, n)
    np.testing.assert_allclose(got, pc.fract_moments_cheap(x.astype(np.float64),
                                                           w.astype(np.float64)), atol=2e-6)


def _fract_cheap_f32(x: np.ndarray, w: float) -> np.ndarray:
    """bl_fract_cheap's arithmetic in float32, operation by operation."""
    f = np.float32
    x = x.astype(f)
    u = x - np.floor(x)
    h = np.clip(f(1.73205080757) * f(w), f(1e-30), f(0.5))
    n = np.floor(u + h)
    j = n - np.floor(u - h)
    a = u - n
    return a + j * (f(0.5) + (f(1.0) - j - f(2.0) * a) * (f(0.25) / h))


@pytest.mark.parametrize("w", [0.0, 1e-7, 1e-5, 1e-3, 0.1, 0.4, 1e3])
def test_box_fract_has_no_cancellation_in_float32(w: float) -> None:
    """The J-form needs no narrow-width branch: at every width, and |x| up to 1e4, float32
    holds it to 1e-7 (the difference-of-integrals form loses all digits as h → 0)."""
    x = np.random.default_rng(0).uniform(-1e4, 1e4, 100000).astype(np.float32)
    x[:4] = (0.0, 1.0, -1e4, 1e4)  # jumps: the value there is ½ at any width > 0
    got = _fract_cheap_f32(x, w)
    assert np.isfinite(got).all()
    assert np.abs(got - pc.fract_cheap(x.astype(np.float64), w)).max() < 1e-7


@pytest.mark.slow
def test_only_the_search_reaches_the_cheap_forms() -> None:
    """Default outputs never call a cheap helper; the global fract option does not either."""
    for name in (*SUITE_A, "checker1", *SUITE_B):
        path = builtin_path(name)
        assert path is not None
        program = load_shader(path)
        for rewrite in (RewriteOptions(), RewriteOptions(fract="box")):
            text = compile_program(program, CompileOptions(rewrite=rewrite, as_shade=True)).glsl
            assert "_cheap" not in text, name


def test_alternatives_offer_cheap_where_a_helper_has_it() -> None:
    assert variants_of("fract") == ("fourier", "box", "tent", "cheap")
    assert variants_of("step") == ("cheap",) and variants_of("abs") == ()
    program = load_shader(builtin_path("checker2"))  # type: ignore[arg-type]
    search = compile_program(program, CompileOptions(search_variant=True, as_shade=True))
    alternatives = site_alternatives(search, RewriteOptions())
    rules = [s.rule for s in search.sites]
    assert rules == ["fract", "step", "fract", "step", "product", "product"]
    # the steps of fract take their width from the variance model: the cheap model is a gene
    assert alternatives[1] == ("cheap", "cheap_model") and alternatives[4] == ()
    assert alternatives[0][-1] == "cheap"
    kinds = [s.kind for s in search.sites]
    assert cheap_genomes(alternatives, kinds) == ((5, 2, 5, 2, 1, 1), (5, 2, 5, 2, 0, 0),
                                                  (0, 2, 0, 2, 0, 0), (0, 3, 0, 3, 0, 0))
    assert site_alternatives(search, RewriteOptions(adhoc=True)) == ((),) * 6


# (shader, its cheap genome with the other sites kept: fits 1/4 of 16 spp; the exact form's
# count as a bar it must beat)
FITS = [("ridges", (5,), "bl_fract_cheap"), ("pulse", (5, 2), "bl_pulsetrain_cheap"),
        ("checker2", (5, 2, 5, 2, 0, 0), "bl_pulsetrain_cheap"),
        ("checker1", (2, 2, 2, 2, 0, 0), "bl_floor_cheap"),
        ("circles1", (0, 0, 0, 0, 2), "bl_step_cheap"),
        ("wood", (0, 0, 0, 0, 2, 2, 0, 0), "bl_smoothstep_cheap"),
        # the fract band-limited too: its ring profile is the periodic rise's site
        ("wood", (0, 0, 0, 1, 2, 2, 0, 0), "bl_smoothstep_fract_cheap"),
        # the cheap model: the squares' means and the disc's width from the box moments
        ("color_circles", (0, 0, 0, 2, 0, 2, 0, 0, 3, 0, 0), "bl_fract_moments_cheap")]


@pytest.mark.parametrize(("name", "genome", "helper"), FITS, ids=[f"{f[0]}-{f[2]}" for f in FITS])
def test_cheap_genomes_fit_a_quarter_of_16spp_and_validate(name: str, genome: tuple[int, ...],
                                                            helper: str) -> None:
    program = load_shader(builtin_path(name))  # type: ignore[arg-type]
    rewrite = RewriteOptions()
    search = compile_program(program, CompileOptions(rewrite=rewrite, search_variant=True,
                                                     as_shade=True))
    alternatives = site_alternatives(search, rewrite)
    options = CompileOptions(rewrite=genome_rewrite(rewrite, genome, alternatives),
                             sites=tuple(i for i, g in enumerate(genome) if g), as_shade=True)
    result = compile_program(program, options)
    # no exp in the cheap helper (wood's noise fades have theirs, outside the cheap sites)
    assert f"{helper}(" in result.glsl and ("exp(" not in result.glsl or name == "wood")
    assert "exp(" not in helper_source([helper])
    # the output passes the validator (as the goldens are checked: shade_bl(p) in a main)
    wrapped = ("#version 330\n" + compile_program(program, replace(options, as_shade=False)).glsl
               + "out vec4 o;\nvoid main() { o = vec4(shade_bl(gl_FragCoord.xy), 1.0); }\n")
    assert errors(wrapped) == []
    original = emit_program(program, EmitOptions(as_kind="shade"))
    bound = 0.25 * shader_cost(original, 16).ops
    exact = compile_program(program, CompileOptions(as_shade=True)).glsl
    assert shader_cost(result.glsl).ops <= bound < shader_cost(exact).ops
    # the report says what the cheap form is: an approximation
    assert not any(s.exact for s in result.sites if genome[s.index] >= 2)
