"""Numpy references of the band-limited built-ins that are not periodic.

Each `f(..., w)` is `∫ f(x') N(x − x'; w²) dx'` in float64, vectorised, with the GLSL helper's
argument order: the built-in's own arguments (the band-limited one is named in the rule table),
then `w`, the Gaussian standard deviation of the band-limited argument. Each `f_dx` is the
derivative of that value with respect to the band-limited argument (the compiler's covariance
term needs it). `docs/builtins.md` derives every form; `periodic_forms.py` holds `fract` and its
relatives. Notation: `Φ`, `φ` the standard normal CDF and density, `z = (x − edge)/w`.

Where the plain closed form would cancel catastrophically (a clamp or smoothstep much narrower
than `w`), the reference switches to its asymptotic expansion at a point where the two agree
to ~1e-11; the GLSL helpers make the same switch earlier, for float32.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy import special

# --- building blocks: the standard normal and its smoothed kinks (mirror bl_zscore, bl_normcdf,
# bl_normpdf, bl_density, bl_kink). w = 0 is allowed: z is clamped to ±ZMAX, where Φ is 0 or 1
# and φ is 0 to double precision, so nothing divides by zero.

Array = npt.NDArray[np.float64]

TINY = 1e-30  # smallest w any helper divides by (a normal float32, unlike denormals)
ZMAX = 30.0  # |z| beyond which Φ(z) ∈ {0, 1} and φ(z) = 0, in float32 and float64 alike
INV_SQRT_2PI = 1.0 / np.sqrt(2.0 * np.pi)


def f64(x: npt.ArrayLike) -> Array:
    return np.asarray(x, dtype=np.float64)


def zscore(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x / w, safe for w = 0 (then ±ZMAX, or 0 at x = 0: the midpoint of a jump)."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.clip(f64(x) / np.maximum(f64(w), TINY), -ZMAX, ZMAX)


def normcdf(z: npt.ArrayLike) -> Array:
    """Φ(z) = ½(1 + erf(z/√2))."""
    return special.ndtr(f64(z))


def normpdf(z: npt.ArrayLike) -> Array:
    """φ(z) = e^{−z²/2}/√(2π)."""
    z = f64(z)
    return INV_SQRT_2PI * np.exp(-0.5 * z * z)


def density(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """N(x; w²) = φ(x/w)/w: the derivative of a smoothed unit step (finite for w = 0)."""
    return normpdf(zscore(x, w)) / np.maximum(f64(w), TINY)


def kink(y: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E[max(Y, 0)] − max(y, 0) for Y ~ N(y, w²): the smoothing excess of a unit ramp.

    `E[max(Y, 0)] = y·Φ(y/w) + w·φ(y/w)`; subtracting the ramp itself leaves
    `w·φ(z) − |y|·Φ(−|z|)`, which is even in y, localized at the kink, and free of the
    cancellation that `y·Φ + w·φ − y` suffers for |y| ≫ w."""
    y = f64(y)
    z = zscore(y, w)
    return f64(w) * normpdf(z) - np.abs(y) * normcdf(-np.abs(z))


# --- polynomials: E[(x + wZ)^n] --------------------------------------------------------------


def identity(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x ↦ x (Table 1): the Gaussian has mean x."""
    return f64(x) + 0.0 * f64(w)


def identity_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return np.ones(np.broadcast(f64(x), f64(w)).shape)


def square(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x² + w² (Table 1)."""
    x, w = f64(x), f64(w)
    return x * x + w * w


def square_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 2.0 * f64(x) + 0.0 * f64(w)


def cube(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x³ + 3xw² (odd Gaussian moments vanish)."""
    x, w = f64(x), f64(w)
    return x * (x * x + 3.0 * w * w)


def cube_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    x, w = f64(x), f64(w)
    return 3.0 * (x * x + w * w)


def pow4(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x⁴ + 6x²w² + 3w⁴ (E[Z⁴] = 3)."""
    x2, w2 = f64(x) ** 2, f64(w) ** 2
    return x2 * x2 + 6.0 * x2 * w2 + 3.0 * w2 * w2


def pow4_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    x, w = f64(x), f64(w)
    return 4.0 * x * (x * x + 3.0 * w * w)


# --- kinks and steps: erf forms ----------------------------------------------------------------


def abs_(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x·erf(x/(w√2)) + w√(2/π)·e^{−x²/2w²} (Table 1), written |x| + 2·kink(x)."""
    return np.abs(f64(x)) + 2.0 * kink(x, w)


def abs_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 2.0 * normcdf(zscore(x, w)) - 1.0


def sign(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """erf(x/(w√2)) = 2Φ(x/w) − 1."""
    return 2.0 * normcdf(zscore(x, w)) - 1.0


def sign_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 2.0 * density(x, w)


def step(edge: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """Φ((x − edge)/w) (Table 1). Exact for varying `edge` too, with w the std of x − edge."""
    return normcdf(zscore(f64(x) - f64(edge), w))


def step_dx(edge: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return density(f64(x) - f64(edge), w)


def pulse(a: npt.ArrayLike, b: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """step(a, x) − step(b, x) = Φ((x − a)/w) − Φ((x − b)/w)."""
    return step(a, x, w) - step(b, x, w)


def pulse_dx(a: npt.ArrayLike, b: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return step_dx(a, x, w) - step_dx(b, x, w)


def max_(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """max(x, c) = c + relu(x − c): max(x, c) + kink(x − c)."""
    x, c = f64(x), f64(c)
    return np.maximum(x, c) + kink(x - c, w)


def max_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return normcdf(zscore(f64(x) - f64(c), w))


def min_(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """min(x, c) = x − relu(x − c): min(x, c) − kink(x − c)."""
    x, c = f64(x), f64(c)
    return np.minimum(x, c) - kink(x - c, w)


def min_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return normcdf(zscore(f64(c) - f64(x), w))


# The clamp's plain form (two kinks) cancels when w ≫ hi − lo; beyond this ratio the reference
# uses the midpoint expansion of lo + ∫_lo^hi Φ((x − t)/w) dt (error ~ (L/w)⁶).
_CLAMP_EXPANSION_RATIO = 1e3


def clamp(x: npt.ArrayLike, lo: npt.ArrayLike, hi: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """lo + relu(x − lo) − relu(x − hi) (requires lo ≤ hi, as GLSL does)."""
    x, lo, hi, w = np.broadcast_arrays(f64(x), f64(lo), f64(hi), f64(w))
    plain = np.clip(x, lo, hi) + kink(x - lo, w) - kink(x - hi, w)
    span = hi - lo
    ws = np.maximum(w, TINY)
    z = (x - 0.5 * (lo + hi)) / ws
    phi = normpdf(z)
    r2 = (span / ws) ** 2
    expansion = lo + span * (normcdf(z) - r2 * z * phi / 24.0
                             - r2 * r2 * (z**3 - 3.0 * z) * phi / 1920.0)
    return np.where(w > _CLAMP_EXPANSION_RATIO * span, expansion, plain)


def clamp_dx(x: npt.ArrayLike, lo: npt.ArrayLike, hi: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return step(lo, x, w) - step(hi, x, w)


def saturate(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """clamp(x, 0, 1) (Table 1)."""
    return clamp(x, 0.0, 1.0, w)


def saturate_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return clamp_dx(x, 0.0, 1.0, w)


# --- smoothstep: a piecewise cubic --------------------------------------------------------------

# Odd moments ∫ (S(t) − H(t − ½))(t − ½)^k dt of smoothstep's difference from a centred step.
SMOOTHSTEP_MU1 = -1.0 / 40.0
SMOOTHSTEP_MU3 = -3.0 / 2240.0
SMOOTHSTEP_MU5 = -1.0 / 8064.0
# σ = w/|e1 − e0| beyond which the expansion is used (the two agree to 1e-11 there)
_SMOOTHSTEP_EXPANSION_SIGMA = 10.0


def _window_moments(m: Array, s: Array) -> tuple[Array, Array, Array, Array, Array]:
    """∫_α^β z^j φ(z) dz for j = 0..3 over the window t ∈ [0, 1) of t = m + sZ; and Φ(−β)."""
    a, b = zscore(-m, s), zscore(1.0 - m, s)
    pa, pb = normpdf(a), normpdf(b)
    m0 = normcdf(b) - normcdf(a)
    m1 = pa - pb
    m2 = m0 + a * pa - b * pb
    m3 = (a * a + 2.0) * pa - (b * b + 2.0) * pb
    return m0, m1, m2, m3, normcdf(-b)


def _smoothstep_frame(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike,
                      w: npt.ArrayLike) -> tuple[Array, ...]:
    e0, e1, x, w = np.broadcast_arrays(f64(e0), f64(e1), f64(x), f64(w))
    d = e1 - e0
    sgn = np.where(d < 0.0, -1.0, 1.0)
    ad = np.maximum(np.abs(d), TINY)
    m = np.clip((x - e0) * sgn / ad, -1e6, 1e6)  # t = (x − e0)/d; its std is w/|d|
    s = w / ad
    zeta = sgn * (x - 0.5 * (e0 + e1)) / np.maximum(w, TINY)
    r2 = np.where(w > 0.0, (ad / np.maximum(w, TINY)) ** 2, 0.0)  # 1/σ²
    return d, sgn, m, s, zeta, r2, w


def smoothstep(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E[S(t)] for t = (x − e0)/(e1 − e0) ~ N(m, σ²), S = 3t² − 2t³ clamped: truncated moments
    over [0, 1) plus P(t ≥ 1); for σ ≫ 1 a centred step plus its moment corrections."""
    d, sgn, m, s, zeta, r2, w = _smoothstep_frame(e0, e1, x, w)
    m0, m1, m2, m3, above = _window_moments(m, s)
    ey2 = m * m * m0 + 2.0 * m * s * m1 + s * s * m2
    ey3 = m**3 * m0 + 3.0 * m * m * s * m1 + 3.0 * m * s * s * m2 + s**3 * m3
    exact = above + 3.0 * ey2 - 2.0 * ey3
    phi = normpdf(zeta)
    he3, he5 = zeta**3 - 3.0 * zeta, zeta**5 - 10.0 * zeta**3 + 15.0 * zeta
    expansion = normcdf(zeta) + phi * (SMOOTHSTEP_MU1 * zeta * r2
                                       + SMOOTHSTEP_MU3 / 6.0 * he3 * r2**2
                                       + SMOOTHSTEP_MU5 / 120.0 * he5 * r2**3)
    return np.where(s > _SMOOTHSTEP_EXPANSION_SIGMA, expansion, exact)


def smoothstep_dx(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike,
                  w: npt.ArrayLike) -> Array:
    d, sgn, m, s, zeta, r2, w = _smoothstep_frame(e0, e1, x, w)
    m0, m1, m2, _, _ = _window_moments(m, s)
    ey1 = m * m0 + s * m1
    ey2 = m * m * m0 + 2.0 * m * s * m1 + s * s * m2
    exact = 6.0 * (ey1 - ey2) * sgn / np.maximum(np.abs(d), TINY)
    z2 = zeta * zeta
    he2, he4 = z2 - 1.0, z2 * z2 - 6.0 * z2 + 3.0
    he6 = z2**3 - 15.0 * z2 * z2 + 45.0 * z2 - 15.0
    series = (1.0 - SMOOTHSTEP_MU1 * he2 * r2 - SMOOTHSTEP_MU3 / 6.0 * he4 * r2**2
              - SMOOTHSTEP_MU5 / 120.0 * he6 * r2**3)
    expansion = sgn * density(f64(x) - 0.5 * (f64(e0) + f64(e1)), w) * series
    return np.where(s > _SMOOTHSTEP_EXPANSION_SIGMA, expansion, exact)


# --- smooth functions ------------------------------------------------------------------------


def sin(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """sin(x)·e^{−w²/2} (Table 1). For sin(k·u + b) pass x = k·u + b and its own w = |k|·w_u."""
    return np.sin(f64(x)) * np.exp(-0.5 * f64(w) ** 2)


def sin_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return np.cos(f64(x)) * np.exp(-0.5 * f64(w) ** 2)


def cos(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """cos(x)·e^{−w²/2} (Table 1)."""
    return np.cos(f64(x)) * np.exp(-0.5 * f64(w) ** 2)


def cos_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return -np.sin(f64(x)) * np.exp(-0.5 * f64(w) ** 2)


EXP_WIDTH_CAP = 2.0  # the GLSL helper uses min(w, 2): bl_exp.glsl says why


def exp(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """e^{x + w²/2}: the mean of a log-normal (the exact convolution; `bl_exp` caps w at
    `EXP_WIDTH_CAP`, and `exp_capped` is its reference)."""
    with np.errstate(over="ignore"):
        return np.exp(f64(x) + 0.5 * f64(w) ** 2)


def exp_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return exp(x, w)


def exp_capped(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """What `bl_exp` computes: the log-normal mean with the width capped, e^{x + min(w, 2)²/2}."""
    return exp(x, np.minimum(f64(w), EXP_WIDTH_CAP))


def mix(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """mix(a, b, t) = a + (b − a)·t with constant t: linear in a and b, so unchanged."""
    a, b, t = f64(a), f64(b), f64(t)
    return a + (b - a) * t + 0.0 * f64(w)


def mix_dx(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """d/da (b varies alike: its slope is t)."""
    return 1.0 - f64(t) + 0.0 * (f64(a) + f64(b) + f64(w))


# --- tanh: no closed form under a Gaussian; a fitted sum of erfs has one. tanh(x) ≈
# Σ a_k erf(c_k x) (Σ a_k = 1, a_k > 0, minimax on x ≥ 0; odd, so on all reals), and
# E[erf(c X)] = erf(c x / √(1 + 2c²w²)) for X ~ N(x, w²) exactly, so the smoothed sum is within
# the fit's own max error of E[tanh X] for every x and w (convolution with a probability
# density never increases a sup norm). docs/builtins.md gives the measured error.
# Five terms, fitted by least squares and then an L^p refinement (p up to 128) on [0, 12]:
# max |tanh(x) − Σ a_k erf(c_k x)| = 1.33e-6 (beyond 12 both are 1 to float64's 1e-10).
TANH_C = (0.41346223271850663, 0.5822541111184948, 0.815042001934341, 1.1355500162614844,
          1.5850280391942322)
TANH_A = (0.02395091029978276, 0.20822136351228757, 0.427663231162352, 0.2951376313072674,
          0.04502686371831022)


def tanh(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    x, w = f64(x), f64(w)
    return sum(a * special.erf(c * x / np.sqrt(1.0 + 2.0 * (c * w) ** 2))
               for a, c in zip(TANH_A, TANH_C, strict=True))


def tanh_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    x, w = f64(x), f64(w)
    total = np.zeros(np.broadcast(x, w).shape)
    for a, c in zip(TANH_A, TANH_C, strict=True):
        k = c / np.sqrt(1.0 + 2.0 * (c * w) ** 2)  # the erf's slope factor
        total = total + a * k * (2.0 / np.sqrt(np.pi)) * np.exp(-((k * x) ** 2))
    return total


# --- the cheap step: smoothstep, the exact step of an Epanechnikov kernel ---------------------
# smoothstep(−a, a, d) is the CDF of the density 3/(4a)·(1 − (t/a)²) on [−a, a] (its slope),
# whose variance is a²/5: with a = √5·w it is the step convolved with that kernel of standard
# deviation w, at most 0.032 from Φ(d/w), and one GLSL built-in with no exp (the error–cost
# search's `cheap` form of step, sign and the φ-merges).

SMOOTH_HALF_WIDTH = np.sqrt(5.0)


def _smooth_cdf(d: Array, w: npt.ArrayLike) -> Array:
    a = np.maximum(SMOOTH_HALF_WIDTH * f64(w), TINY)
    with np.errstate(over="ignore", invalid="ignore"):
        t = np.clip((d + a) / (2.0 * a), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _smooth_density(d: Array, w: npt.ArrayLike) -> Array:
    a = np.maximum(SMOOTH_HALF_WIDTH * f64(w), TINY)
    with np.errstate(over="ignore", invalid="ignore"):
        s = np.clip(d / a, -1.0, 1.0)
    return 0.75 * (1.0 - s * s) / a


def step_cheap(edge: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """smoothstep(−√5·w, √5·w, x − edge): step under the Epanechnikov kernel of std w."""
    return _smooth_cdf(f64(x) - f64(edge), w)


def step_cheap_dx(edge: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return _smooth_density(f64(x) - f64(edge), w)


def sign_cheap(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """2·step_cheap(0, x, w) − 1."""
    return 2.0 * _smooth_cdf(f64(x), w) - 1.0


def sign_cheap_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 2.0 * _smooth_density(f64(x), w)


# --- the cheap smoothstep: smoothstep averaged over a box of std w -----------------------------
# In t = (x − e0)/(e1 − e0) the box has half-width r = √3·w/|e1 − e0|. Of [t − r, t + r] the
# parts below 0 and above 1 are cut off, lo = clamp(r − t, 0, 2r) and hi = clamp(t + r − 1, 0,
# 2r); the rest, of length L = 2r − lo − hi (exactly 2r where nothing is cut) and centre
# c = t + (lo − hi)/2, holds the cubic 3τ² − 2τ³, whose mean over a uniform of half-width
# q = L/2 is 3c² + q² − 2c³ − 2cq². So (L·S(c, q) + hi)/2r: a mean of a polynomial, never a
# difference of its integral (which would lose ~1e-7/r to float32 as the box narrows). No exp,
# no branch: the error–cost search's cheap form of smoothstep.

BOX_HALF = np.sqrt(3.0)


def _smoothstep_box(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike, w: npt.ArrayLike
                    ) -> tuple[Array, Array, Array, Array, Array, Array]:
    """(L, c, q, hi, r, d) of the box in t (above)."""
    e0, e1, x, w = np.broadcast_arrays(f64(e0), f64(e1), f64(x), f64(w))
    d = e1 - e0
    ad = np.maximum(np.abs(d), TINY)
    t = (x - e0) / np.where(d < 0.0, -ad, ad)
    r = np.maximum(BOX_HALF * w / ad, TINY)
    lo = np.clip(r - t, 0.0, 2.0 * r)
    hi = np.clip(t + r - 1.0, 0.0, 2.0 * r)
    length = np.maximum(2.0 * r - lo - hi, 0.0)
    return length, t + 0.5 * (lo - hi), 0.5 * length, hi, r, np.where(d < 0.0, -ad, ad)


def smoothstep_cheap(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike,
                     w: npt.ArrayLike) -> Array:
    """smoothstep(e0, e1, x) averaged over a box of std w: (L·S(c, q) + hi)/2r (above)."""
    length, c, q, hi, r, _ = _smoothstep_box(e0, e1, x, w)
    mean = c * c * (3.0 - 2.0 * c) + q * q * (1.0 - 2.0 * c)
    return (length * mean + hi) / (2.0 * r)


def smoothstep_cheap_dx(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike,
                        w: npt.ArrayLike) -> Array:
    """d/dx: the mean of the slope 6τ(1 − τ) over the uncut part, 6(c − c² − q²/3)·L/2r, over
    e1 − e0 (again a polynomial mean, not a difference of values)."""
    length, c, q, _, r, d = _smoothstep_box(e0, e1, x, w)
    return 6.0 * (c * (1.0 - c) - q * q / 3.0) * length / (2.0 * r * d)
