"""Numpy references of `fract` and everything built on it: floor, ceil, trunc, round, mod, and
the composite patterns (pulse trains, the triangle wave, fract², fract³, fract⁴).

Same conventions as `closed_forms.py`. The exact Gaussian `fract` is a theta-function series
that converges fast one way or the other: for small w as a sum over the jumps near x
(`x + 2 − Σ_k Φ((x−k)/w)` around x), for large w as the Fourier series of Table 1 (the
factor `e^{−2π²n²w²}` kills the terms). The reference switches at w = 0.25, where both
are exact to double precision. `fract_fourier`, `fract_box` and `fract_tent` are the paper's
three approximations (Table 1's fract1–fract3), with the kernels moment-matched to w. The
error–cost search's cheap periodic forms are `periodic_cheap.py`'s.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from bandlimit.rewrite.closed_forms import (
    TINY,
    Array,
    abs_,
    abs_dx,
    density,
    f64,
    normcdf,
    normpdf,
    smoothstep,
    smoothstep_dx,
    step,
    step_dx,
    zscore,
)

_SWITCH_W = 0.25  # spatial sums below, Fourier series above (both exact there)
_FOURIER_TERMS = 9  # e^{−2π²·81·w²} < 1e-43 for w ≥ 0.25


def _reduce(x: npt.ArrayLike) -> Array:
    """x − floor(x) ∈ [0, 1): every form below is periodic."""
    x = f64(x)
    return x - np.floor(x)


def _centred(x: npt.ArrayLike) -> Array:
    """x − round(x) ∈ [−½, ½)."""
    x = f64(x)
    return x - np.floor(x + 0.5)


def _series(u: Array, w: Array, coef_sin: npt.ArrayLike, coef_cos: npt.ArrayLike,
            harmonics: npt.ArrayLike) -> Array:
    """Σ_n e^{−2π²n²w²}(s_n sin 2πnu + c_n cos 2πnu) over the given harmonics n."""
    n = f64(harmonics)
    shape = (1,) * u.ndim + (-1,)
    n, cs, cc = (f64(v).reshape(shape) for v in (n, coef_sin, coef_cos))
    arg = 2.0 * np.pi * n * u[..., None]
    damp = np.exp(-2.0 * np.pi**2 * n * n * (w * w)[..., None])
    return np.sum(damp * (cs * np.sin(arg) + cc * np.cos(arg)), axis=-1)


def _harmonics() -> Array:
    return np.arange(1, _FOURIER_TERMS + 1, dtype=np.float64)


# --- fract, exact -----------------------------------------------------------------------------


def fract(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E[fract(x + wZ)]: `u − Σ_k jumps` for small w, ½ − Σ e^{−2π²n²w²} sin(2πnu)/(πn) above."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    k = np.arange(1, 4, dtype=np.float64)
    # floor(y) = Σ_{k≥1} H(y − k) − Σ_{k≥0} H(−k − y); only |k| ≤ 3 reach u ∈ [0, 1) for w < ¼
    jumps = sum(normcdf(zscore(u - kk, w)) - normcdf(zscore(-(kk - 1.0) - u, w)) for kk in k)
    n = _harmonics()
    fourier = 0.5 - _series(u, w, 1.0 / (np.pi * n), 0.0 * n, n)
    return np.where(w < _SWITCH_W, u - jumps, fourier)


def comb(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """Σ_k N(x − k; w²) = 1 + 2Σ e^{−2π²n²w²} cos 2πnx: the smoothed Dirac comb, floor's slope."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    spatial = sum(density(u - kk, w) for kk in np.arange(-2.0, 4.0))
    n = _harmonics()
    fourier = 1.0 + _series(u, w, 0.0 * n, 2.0 + 0.0 * n, n)
    return np.where(w < _SWITCH_W, spatial, fourier)


def fract_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """1 − comb: slope 1 between the smoothed jumps."""
    return 1.0 - comb(x, w)


def floor(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x − fract̂(x, w) (Table 1)."""
    return f64(x) - fract(x, w)


def floor_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return comb(x, w)


def ceil(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """floor̂(x, w) + 1 (Table 1; ceil = floor + 1 except on the integers)."""
    return floor(x, w) + 1.0


def ceil_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return comb(x, w)


def trunc(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """floor̂(x, w) + 1 − step̂(0, x, w) (Table 1: trunc = floor + 1 for x < 0)."""
    return floor(x, w) + 1.0 - step(0.0, x, w)


def trunc_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return comb(x, w) - step_dx(0.0, x, w)


def round_(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """floor̂(x + ½, w) (round's halfway rule is a null set)."""
    return floor(f64(x) + 0.5, w)


def round_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return comb(f64(x) + 0.5, w)


def mod(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """mod(x, c) = c·fract(x/c), so c·fract̂(x/c, w/|c|) (c ≠ 0; any sign)."""
    c = f64(c)
    cs = np.where(np.abs(c) < TINY, TINY, c)
    return cs * fract(f64(x) / cs, f64(w) / np.abs(cs))


def mod_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    c = f64(c)
    cs = np.where(np.abs(c) < TINY, TINY, c)
    return fract_dx(f64(x) / cs, f64(w) / np.abs(cs))


# --- the paper's approximations: fract1 (Fourier), fract2 (box), fract3 (tent) ---------------

FOURIER_BOUND = 0.45  # N = ⌈0.45/w⌉ terms bound the truncated tail by (1/2π)·E1(4.0) ≈ 6e-4
FOURIER_MAX_TERMS = 512


def fourier_terms(w: npt.ArrayLike) -> Array:
    """The truncation of fract1: ⌈0.45/w⌉ terms, 0 when that exceeds 512 (w < 8.8e-4)."""
    need = np.ceil(FOURIER_BOUND / np.maximum(f64(w), TINY))
    return np.where(need > FOURIER_MAX_TERMS, 0.0, np.maximum(need, 1.0))


def _damped_harmonics(x: npt.ArrayLike, w: npt.ArrayLike,
                      term: Callable[[int, Array, Array], Array]) -> tuple[Array, Array, Array]:
    """u = x mod 1, the term count N of `fourier_terms` and Σ_{n≤N} term(n, u, e^{−2π²n²w²})."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    terms = fourier_terms(w)
    total = np.zeros_like(u)
    for n in range(1, int(terms.max(initial=0.0)) + 1):
        on = terms >= n
        total += np.where(on, term(n, u, np.exp(-2.0 * (np.pi * n * w) ** 2)), 0.0)
    return u, terms, total


def fract_fourier(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """½ − Σ_{n≤N} e^{−2π²n²w²} sin(2πnx)/(πn), N = ⌈0.45/w⌉; fract(x) where N would pass 512."""
    u, terms, total = _damped_harmonics(
        x, w, lambda n, u, damp: damp * np.sin(2.0 * np.pi * n * u) / (np.pi * n))
    return np.where(terms == 0.0, u, 0.5 - total)


def fract_fourier_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    _, terms, total = _damped_harmonics(x, w, lambda n, u, damp: damp * np.cos(2.0 * np.pi * n * u))
    return np.where(terms == 0.0, 1.0, -2.0 * total)


BOX_WIDTH = np.sqrt(12.0)  # a box of width √12·w has variance w²
TENT_HALF_WIDTH = np.sqrt(6.0)  # a tent of half-width √6·w has variance w²


def _fract_integral(y: Array) -> Array:
    """∫_0^y fract = (floor(y) + fract(y)²)/2."""
    f = y - np.floor(y)
    return 0.5 * (np.floor(y) + f * f)


def _fract_integral2(y: Array) -> Array:
    """∫_0^y ∫_0^t fract, up to an affine term: (3y² + 2f³ − 3f² + f − y)/12 (Table 1, fract3)."""
    f = y - np.floor(y)
    return (3.0 * y * y + 2.0 * f**3 - 3.0 * f * f + f - y) / 12.0


def fract_box(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract averaged over a box of width √12·w (Table 1, fract2): the difference of its integral.

    With half-width h ≤ ½ only the jump at 0 of the centred u can be inside:
    `u + 1 − clamp((u/h + 1)/2, 0, 1)`, free of the integral's cancellation for small h."""
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    h = 0.5 * BOX_WIDTH * w
    narrow = u + 1.0 - np.clip(0.5 * (zscore(u, h) + 1.0), 0.0, 1.0)
    hs = np.maximum(h, TINY)
    wide = (_fract_integral(u + hs) - _fract_integral(u - hs)) / (2.0 * hs)
    return np.where(h <= 0.5, narrow, wide)


def fract_box_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    h = 0.5 * BOX_WIDTH * w
    hs = np.maximum(h, TINY)
    inside = np.abs(u) < h
    narrow = 1.0 - np.where(inside, 1.0, 0.0) / (2.0 * hs)
    jumps = np.floor(u + hs) - np.floor(u - hs)
    wide = 1.0 - jumps / (2.0 * hs)
    return np.where(h <= 0.5, narrow, wide)


def _tent_cdf(s: Array) -> Array:
    s = np.clip(s, -1.0, 1.0)
    return np.where(s <= 0.0, 0.5 * (1.0 + s) ** 2, 1.0 - 0.5 * (1.0 - s) ** 2)


def fract_tent(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract averaged over a tent of half-width √6·w (Table 1, fract3): a second difference of
    its second integral; for half-width ≤ ½, `u + 1 − T(u/h)` with T the tent's CDF."""
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    h = TENT_HALF_WIDTH * w
    narrow = u + 1.0 - _tent_cdf(zscore(u, h))
    hs = np.maximum(h, TINY)
    wide = ((_fract_integral2(u + hs) - 2.0 * _fract_integral2(u) + _fract_integral2(u - hs))
            / (hs * hs))
    return np.where(h <= 0.5, narrow, wide)


def fract_tent_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    h = TENT_HALF_WIDTH * w
    hs = np.maximum(h, TINY)
    narrow = 1.0 - np.maximum(1.0 - np.abs(zscore(u, h)), 0.0) / hs
    wide = ((_fract_integral(u + hs) - 2.0 * _fract_integral(u) + _fract_integral(u - hs))
            / (hs * hs))
    return np.where(h <= 0.5, narrow, wide)


# --- composite patterns -----------------------------------------------------------------------


def pulsetrain(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """step(fract(x), c): 1 on [k, k + c). It is floor(x) − floor(x − c) = c − fract(x) +
    fract(x − c) for c ∈ [0, 1] (c is clamped there: outside, the pattern is constant)."""
    x, c = f64(x), np.clip(f64(c), 0.0, 1.0)
    return c - fract(x, w) + fract(x - c, w)


def pulsetrain_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    x, c = f64(x), np.clip(f64(c), 0.0, 1.0)
    return comb(x, w) - comb(x - c, w)


def pulsetrain_upper(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """step(c, fract(x)) = 1 − step(fract(x), c) almost everywhere."""
    return 1.0 - pulsetrain(x, c, w)


def pulsetrain_upper_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return -pulsetrain_dx(x, c, w)


_RISE_WIDE_W = 1.0  # from here on the first harmonic is under e^{−2π²}/π < 1e-9: the mean


def _rises(x: npt.ArrayLike, w: npt.ArrayLike) -> tuple[Array, Array, Array]:
    """(t, w, j): t = fract(x), w capped at `_RISE_WIDE_W` and the period offsets j, −K..K,
    whose terms reach t ∈ [0, 1) (K = 8·w + 2: every other term is below 1e-15), on a
    trailing axis."""
    t, w = np.broadcast_arrays(_reduce(x), np.minimum(f64(w), _RISE_WIDE_W))
    reach = int(np.ceil(8.0 * float(np.max(w, initial=0.0)))) + 2
    j = np.arange(-reach, reach + 1, dtype=np.float64)
    return t[..., None], w[..., None], j


def smoothstep_fract(x: npt.ArrayLike, a: npt.ArrayLike, b: npt.ArrayLike,
                     w: npt.ArrayLike) -> Array:
    """smoothstep(a, b, fract(x)), 0 ≤ a < b ≤ 1: per period a rise at [j + a, j + b] and a
    drop back at j + 1, so with t = fract(x) it is Σ_j [S(a + j, b + j, t) − H(t − j − 1)]
    (the terms vanish away from t: both are 1 below, 0 above), each term smoothed exactly."""
    wide = np.broadcast_arrays(f64(x), f64(w))[1] >= _RISE_WIDE_W
    t, w, j = _rises(x, w)
    a, b = (np.broadcast_to(f64(e), t.shape[:-1])[..., None] for e in (a, b))
    terms = smoothstep(a + j, b + j, t, w) - normcdf(zscore(t - j - 1.0, w))
    mean = 1.0 - 0.5 * (a[..., 0] + b[..., 0])
    return np.where(wide, mean, np.sum(terms, axis=-1))


def smoothstep_fract_dx(x: npt.ArrayLike, a: npt.ArrayLike, b: npt.ArrayLike,
                        w: npt.ArrayLike) -> Array:
    wide = np.broadcast_arrays(f64(x), f64(w))[1] >= _RISE_WIDE_W
    t, w, j = _rises(x, w)
    a, b = (np.broadcast_to(f64(e), t.shape[:-1])[..., None] for e in (a, b))
    terms = smoothstep_dx(a + j, b + j, t, w) - density(t - j - 1.0, w)
    return np.where(wide, 0.0, np.sum(terms, axis=-1))


_TRI_KINKS = np.arange(-6, 7, dtype=np.float64)  # m: kinks at t = m/2, sign (−1)^m
_TRI_CONST = -3.0  # −Σ_{m=1}^{6} (−1)^m m, so that the truncated sum is 0 at t = 0


def triangle(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """abs(fract(x) − ½): with t = fract(x) − ½, |t| = C + Σ_m (−1)^m |t − m/2| near t (a sum of
    smoothed kinks) for small w; ¼ − Σ_{n odd} 2e^{−2π²n²w²} cos(2πnt)/(π²n²) above."""
    t, w = np.broadcast_arrays(_reduce(x) - 0.5, f64(w))
    spatial = _TRI_CONST + sum((-1.0) ** m * abs_(t - 0.5 * m, w) for m in _TRI_KINKS)
    n = 2.0 * np.arange(_FOURIER_TERMS) + 1.0
    fourier = 0.25 - _series(t, w, 0.0 * n, 2.0 / (np.pi * n) ** 2, n)
    return np.where(w < _SWITCH_W, spatial, fourier)


def triangle_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    t, w = np.broadcast_arrays(_reduce(x) - 0.5, f64(w))
    spatial = sum((-1.0) ** m * abs_dx(t - 0.5 * m, w) for m in _TRI_KINKS)
    n = 2.0 * np.arange(_FOURIER_TERMS) + 1.0
    fourier = _series(t, w, 4.0 / (np.pi * n), 0.0 * n, n)
    return np.where(w < _SWITCH_W, spatial, fourier)


_POWER_JUMPS = 3  # jumps 1..3 above and 0..−2 below u ∈ [−½, ½): the next are ≥ 10σ away for w < ¼


def _upper_moments(m: Array, w: Array, k: int) -> list[Array]:
    """T_j = E[Y^j; Y ≥ 0] for Y ~ N(m, w²), j < k: T_0 = Φ(m/w), T_1 = m·T_0 + w·φ(m/w),
    T_j = m·T_{j−1} + (j−1)w²·T_{j−2} (integration by parts)."""
    z = zscore(m, w)
    t = [normcdf(z), m * normcdf(z) + w * normpdf(z)]
    for j in range(2, k):
        t.append(m * t[j - 1] + (j - 1) * w * w * t[j - 2])
    return t[:k]


def _power_coefficients(k: int, n: Array) -> tuple[Array, Array]:
    """(sin, cos) Fourier coefficients of fract^k: 2·(−Im, Re) of I_k = ∫_0^1 t^k e^{−2πint} dt,
    I_j = (1 − j·I_{j−1})/a with a = −2πin, I_0 = 0."""
    a = -2j * np.pi * n
    i = np.zeros_like(a)
    for j in range(1, k + 1):
        i = (1.0 - j * i) / a
    return -2.0 * i.imag, 2.0 * i.real


def _fract_power(x: npt.ArrayLike, w: npt.ArrayLike, k: int) -> Array:
    """E[fract(X)^k], X ~ N(x, w²). Near the centred u, fract^k = X^k − Σ_{m≥1} [X ≥ m]·D(X − m)
    + Σ_{m≥0} [X < −m]·D(X + m) with D(y) = (y + 1)^k − y^k: the Gaussian moment E[X^k] plus
    truncated moments of D at each jump; above w = ¼ the Fourier series of fract^k."""
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    d = [math.comb(k, j) for j in range(k)]  # D(y) = Σ_j d_j y^j
    # E[X^k] = Σ_{i even} C(k, i) u^{k−i} w^i (i − 1)!!
    spatial = sum(math.comb(k, i) * math.prod(range(i - 1, 0, -2)) * u ** (k - i) * w**i
                  for i in range(0, k + 1, 2))
    for m in range(_POWER_JUMPS):
        above = _upper_moments(u - (m + 1.0), w, k)  # Y = X − (m + 1) ≥ 0
        below = _upper_moments(-(u + m), w, k)  # −Y for Y = X + m < 0: E[Y^j; Y < 0] = (−1)^j T_j
        spatial = spatial + sum(d[j] * ((-1.0) ** j * below[j] - above[j]) for j in range(k))
    n = _harmonics()
    fourier = 1.0 / (k + 1.0) + _series(u, w, *_power_coefficients(k, n), n)
    return np.where(w < _SWITCH_W, spatial, fourier)


def fract_sq(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract(x)²: u² + w² plus the truncated moments of 2y + 1 at the jumps near the centred u;
    above w = ¼ the series 1/3 + Σ e^{−2π²n²w²}(cos 2πnx/(π²n²) − sin 2πnx/(πn))."""
    return _fract_power(x, w, 2)


def fract_sq_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """d/dx E[fract^k] = k·E[fract^(k−1)] − comb (each jump drops by 1)."""
    return 2.0 * fract(x, w) - comb(x, w)


def fract_cube(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract(x)³: u³ + 3uw² plus the truncated moments of 3y² + 3y + 1 at the jumps near the
    centred u; above w = ¼, 1/4 + Σ e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx)."""
    return _fract_power(x, w, 3)


def fract_cube_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 3.0 * fract_sq(x, w) - comb(x, w)


def fract_pow4(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract(x)⁴: u⁴ + 6u²w² + 3w⁴ plus the truncated moments of 4y³ + 6y² + 4y + 1 at the jumps
    near the centred u; above w = ¼, 1/5 + Σ e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx)."""
    return _fract_power(x, w, 4)


def fract_pow4_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 4.0 * fract_cube(x, w) - comb(x, w)
