"""Every rule's numpy reference against brute-force numerical convolution (issue 3's acceptance).

One table-driven test: for each rule and each sample of its uniform parameters, the reference
on a grid of x ∈ [−20, 20] and w ∈ [1e-3, 10] must match the convolution of the *original*
function with the rule's kernel (Gaussian; box or tent for the paper's fract2/fract3) to the
rule's tolerance (1e-4; 1e-3 for the truncated Fourier fract), relative where values exceed 1.
The convolution is Gauss–Legendre on pieces split at every breakpoint of the original (its
test row below) and at most one length unit long; smooth originals use Gauss–Hermite of
order 200. Also: derivatives against finite differences, the w → 0 and w → ∞ limits. The
breakpoints are the rule record's own (`Rule.breaks`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from bandlimit.rewrite import periodic_cheap as pc
from bandlimit.rewrite import periodic_forms as pf
from bandlimit.rewrite.rules import DEFAULT_FRACT, RULES, Rule, rule

X_GRID = np.concatenate([np.linspace(-20.0, 20.0, 97), [-1e-3, 1e-3, 0.499, 0.501, 2.999, 3.001]])
W_GRID = np.geomspace(1e-3, 10.0, 13)
GL_NODES, GL_WEIGHTS = np.polynomial.legendre.leggauss(16)
GH_NODES, GH_WEIGHTS = np.polynomial.hermite_e.hermegauss(200)
GH_WEIGHTS = GH_WEIGHTS / np.sqrt(2.0 * np.pi)
T_MAX = 9.0  # the Gaussian beyond ±9σ weighs < 1e-18


def full_args(r: Rule, sample: tuple[float, ...], x: np.ndarray) -> list[np.ndarray | float]:
    """The rule's arguments in GLSL order: `x` at the smooth position, `sample` elsewhere."""
    it = iter(sample)
    return [x if i == r.smooth_arg else next(it) for i in range(r.arity)]


def _kernel(kind: str, w: float, period: float | None = None
            ) -> tuple[float, Callable[[np.ndarray], np.ndarray], tuple[float, ...]]:
    """(half-support, density of the offset, the density's own kinks) of a kernel of std w
    (the periodic box: of std w up to half-width period/2, the cheap forms')."""
    if kind in ("box", "periodic_box"):
        h = np.sqrt(3.0) * w
        if kind == "periodic_box":
            assert period is not None
            h = min(h, 0.5 * period)
        return h, lambda t: np.full_like(t, 1.0 / (2.0 * h)), ()
    if kind == "epanechnikov":
        a = np.sqrt(5.0) * w
        return a, lambda t: np.maximum(0.75 * (1.0 - (t / a) ** 2) / a, 0.0), ()
    if kind == "tent":
        h = np.sqrt(6.0) * w
        return h, lambda t: np.maximum(1.0 - np.abs(t) / h, 0.0) / h, (0.0,)
    return T_MAX * w, lambda t: np.exp(-0.5 * (t / w) ** 2) / (w * np.sqrt(2.0 * np.pi)), ()


def convolve(r: Rule, sample: tuple[float, ...], x: float, w: float) -> float:
    """∫ original(y) k(x − y) dy by piecewise Gauss–Legendre (Gauss–Hermite if smooth)."""
    breaks = r.breaks(*sample)
    f = lambda y: r.original(*full_args(r, sample, y))  # noqa: E731
    if breaks.smooth and r.kernel == "gaussian":
        return float(np.sum(GH_WEIGHTS * f(x + w * GH_NODES)))
    half, density, own = _kernel(r.kernel, w, breaks.period)
    lo, hi = x - half, x + half
    step = min(w, 1.0)
    pts = np.unique(np.concatenate([[lo, hi], np.arange(lo, hi, step), breaks.within(lo, hi),
                                    [x + o for o in own]]))
    a, b = pts[:-1, None], pts[1:, None]
    y = 0.5 * (b - a) * GL_NODES + 0.5 * (a + b)
    return float(np.sum(0.5 * (b - a) * GL_WEIGHTS * f(y) * density(y - x)))


def _cases() -> list[tuple[Rule, tuple[float, ...]]]:
    return [(r, s) for r in RULES for s in r.samples]


def _id(case: tuple[Rule, tuple[float, ...]]) -> str:
    r, s = case
    return r.name + ("" if not s else "-" + ",".join(f"{v:g}" for v in s))


@pytest.mark.parametrize("case", _cases(), ids=_id)
def test_reference_matches_numerical_convolution(case: tuple[Rule, tuple[float, ...]]) -> None:
    r, sample = case
    worst = 0.0
    for w in W_GRID:
        ref = r.reference(*full_args(r, sample, X_GRID), w)
        quad = np.array([convolve(r, sample, float(x), float(w)) for x in X_GRID])
        err = np.abs(ref - quad) / np.maximum(1.0, np.abs(quad))
        worst = max(worst, float(err.max()))
    assert worst <= r.tolerance, f"{_id(case)}: max error {worst:.3g} > {r.tolerance:g}"
    # and not vacuously: where the original varies, band-limiting changes it somewhere
    orig = r.original(*full_args(r, sample, X_GRID))
    if r.helper is not None and np.ptp(orig) > 0:
        assert np.abs(r.reference(*full_args(r, sample, X_GRID), 1.0) - orig).max() > 1e-3


def _has_jumps(r: Rule, sample: tuple[float, ...]) -> bool:
    y = np.linspace(-3.0, 3.0, 600001)
    return bool(np.abs(np.diff(r.original(*full_args(r, sample, y)))).max() > 0.05)


def slope_scale(r: Rule, sample: tuple[float, ...], w: np.ndarray | float) -> np.ndarray:
    """The natural size of f̂': 1, or ~1/w where the original jumps (a smoothed step's peak)."""
    w = np.asarray(w, dtype=np.float64)
    return np.maximum(1.0, 1.0 / np.maximum(w, 1e-3)) if _has_jumps(r, sample) else np.ones_like(w)


@pytest.mark.parametrize("case", _cases(), ids=_id)
def test_derivative_matches_finite_differences(case: tuple[Rule, tuple[float, ...]]) -> None:
    r, sample = case
    breaks = r.breaks(*sample)
    for w in W_GRID:
        h = 1e-3 * min(w, 1.0)
        at = lambda x: r.reference(*full_args(r, sample, x), w)  # noqa: E731
        d = r.derivative(*full_args(r, sample, X_GRID), w)
        central = (at(X_GRID + h) - at(X_GRID - h)) / (2.0 * h)
        err = np.abs(d - central)
        scale = np.maximum(np.abs(d), slope_scale(r, sample, w))
        ok = err <= 1e-5 * scale
        if r.kernel != "gaussian":
            # a compact kernel's own kinks (box edges; tent edges and centre) crossing a jump
            # make f̂' kink or jump there, where differences do not converge: skip those x
            half = _kernel(r.kernel, w, breaks.period)[0]
            kinks = np.concatenate([breaks.within(-25.0, 25.0) + o for o in (-half, 0.0, half)])
            ok |= np.min(np.abs(X_GRID[:, None] - kinks[None, :]), axis=1) < 3.0 * h
        assert ok.all(), f"{_id(case)} at w={w:g}: {err[~ok].max():.3g}"


@pytest.mark.parametrize("case", _cases(), ids=_id)
def test_limits(case: tuple[Rule, tuple[float, ...]]) -> None:
    """w = 0 gives the original away from its breakpoints; a huge w the period's mean."""
    r, sample = case
    x = np.linspace(-7.3, 7.3, 2001)
    breaks = r.breaks(*sample).within(-10.0, 10.0)
    # the cheap pulse train and rise hold their box at half-width ≥ BOX_MIN_H (float32
    # cancellation): an edge ramps over that, so their w → 0 limit is the original beyond it
    # (docs/builtins.md)
    floored = r.name in ("pulsetrain_cheap", "smoothstep_fract_cheap")
    margin = pc.BOX_MIN_H if floored else 1e-6
    away = np.min(np.abs(x[:, None] - breaks[None, :]), axis=1) > margin if breaks.size else np.ones_like(x, bool)
    for w in (0.0, 1e-9):
        value = r.reference(*full_args(r, sample, x), w)
        assert np.isfinite(value).all() and np.isfinite(r.derivative(*full_args(r, sample, x), w)).all()
        orig = r.original(*full_args(r, sample, x))
        # an approximation of the original itself (tanh's fit), not of the kernel, keeps its error
        tol = r.tolerance if not r.exact and r.kernel == "gaussian" and r.variant_of is None else 1e-9
        if r.name == "smoothstep_fract_cheap":  # and on the rise the held box's mean is off its
            tol = (pc.BOX_MIN_H / (sample[1] - sample[0])) ** 2  # value by h²·max|g''|/6
        assert np.abs(value - orig)[away].max() <= tol * max(1.0, np.abs(orig).max())
    breaks_row = r.breaks(*sample)
    if breaks_row.period is not None and (r.variant_of or r.name) not in ("floor", "ceil", "trunc", "round"):
        p = breaks_row.period
        y = (np.arange(2_000_000) + 0.5) * (p / 2_000_000)  # midpoints: exact at the jumps
        mean = float(np.mean(r.original(*full_args(r, sample, y))))
        for w in (1e3, 1e6):  # the box kernel's sinc spectrum leaves a ripple ~ 1/(8·√12·w)
            tol = 1e-6 if r.kernel != "box" else 1e-4
            assert np.abs(r.reference(*full_args(r, sample, x), w) - mean).max() < tol


def _max_error_vs_gaussian(name: str) -> float:
    x = np.linspace(-2.0, 2.0, 4001)
    return max(float(np.abs(rule(name).reference(x, w) - pf.fract(x, w)).max()) for w in W_GRID)


def test_default_fract_is_the_most_accurate_variant() -> None:
    """The documented reason for the default: the theta-series fract is exact to float64."""
    errors = {n: _max_error_vs_gaussian(n) for n in ("fract_fourier", "fract_box", "fract_tent")}
    assert rule(DEFAULT_FRACT).exact and rule(DEFAULT_FRACT).name == "fract"
    assert 1e-4 < errors["fract_fourier"] <= 1e-3  # its documented truncation bound
    assert errors["fract_box"] > errors["fract_tent"] > errors["fract_fourier"]
    assert pf.fourier_terms(1e-3) == 450 and pf.fourier_terms(5e-4) == 0 and pf.fourier_terms(2.0) == 1


def test_wide_expansions_agree_with_the_exact_forms(monkeypatch: pytest.MonkeyPatch) -> None:
    """Smoothstep's and clamp's large-w series (their moments μ1, μ3, μ5 and the midpoint
    terms) agree with the plain forms where both are valid: a check finer than quadrature."""
    from bandlimit.rewrite import closed_forms as cf

    x = np.linspace(-40.0, 40.0, 1601)
    for sigma in (3.0, 5.0, 10.0, 20.0):
        values = {}
        for switch in (1e9, 0.0):  # never / always the expansion
            monkeypatch.setattr(cf, "_SMOOTHSTEP_EXPANSION_SIGMA", switch)
            monkeypatch.setattr(cf, "_CLAMP_EXPANSION_RATIO", switch)
            values[switch] = (cf.smoothstep(-0.5, 1.5, x, 2.0 * sigma), cf.smoothstep_dx(-0.5, 1.5, x, 2.0 * sigma),
                              cf.clamp(x, -0.5, 1.5, 2.0 * sigma * 3.0))
        for exact, series in zip(values[1e9], values[0.0]):
            assert np.abs(exact - series).max() < 1e-9
