"""Numpy originals, references and derivatives of the idiom rules (`idioms.py`, rows of
`rules.py`): powers of a varying base.

Each reference `f(..., w)` is the Gaussian average of its original for the band-limited
argument `x ~ N(x, w²)`, in the helper's argument order (docs/builtins.md, "Idioms of real
shaders", derives them):

- `pown(x, n)`, integer n: E[Xⁿ] by the Gaussian moment recurrence Mⱼ = x·Mⱼ₋₁ + (j−1)w²·Mⱼ₋₂
  (exact);
- `powp(x, p)`, 0 < p < 2, and `sqrt` (p = ½): E[max(X, 0)^p] by a two-moment fit: the mass
  P = Φ(x/w) above 0 times a log-normal matched to the conditional mean and variance of X there
  (approximate; within 3e-2 of the exact parabolic-cylinder form, relative above 1; exact for
  p = 1 and 2 where z ≥ −3).

GLSL leaves `pow(x, p)` undefined for x < 0; the originals here take the positive part for a
fractional p (what a clamped base gives), and xⁿ itself for an integer n (as `cube`, `pow4`).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from bandlimit.rewrite.closed_forms import TINY, Array, f64, normcdf, normpdf, zscore

# the conditional moments above 0 are taken at z ≥ −3: below, the mass Φ(z) < 1.4e-3 carries
# the value, and the float32 helper's Φ(z)-ratios would cancel (docs/builtins.md)
POWP_Z_FLOOR = -3.0
POWP_Z_CEIL = 1e6  # beyond, the conditional variance term (1/z²) is below float precision


# --- originals ----------------------------------------------------------------------------------
def pown_original(x: npt.ArrayLike, n: npt.ArrayLike) -> Array:
    return np.power(f64(x), np.rint(f64(n)))


def powp_original(x: npt.ArrayLike, p: npt.ArrayLike) -> Array:
    return np.power(np.maximum(f64(x), 0.0), f64(p))


def sqrt_original(x: npt.ArrayLike) -> Array:
    return np.sqrt(np.maximum(f64(x), 0.0))


# --- integer powers: Gaussian moments ------------------------------------------------------------
def _moments(x: Array, w: Array, n: int) -> list[Array]:
    """E[X^j], j = 0..n, for X ~ N(x, w²) (Stein's identity: E[Z·g(Z)] = E[g'(Z)])."""
    out = [np.ones_like(x), x]
    for j in range(2, n + 1):
        out.append(x * out[j - 1] + (j - 1) * w * w * out[j - 2])
    return out


def _moment_of_order(x: npt.ArrayLike, n: npt.ArrayLike, w: npt.ArrayLike, less: int) -> Array:
    """E[X^(n − less)] for each element's own integer n."""
    x, n, w = np.broadcast_arrays(f64(x), np.rint(f64(n)), f64(w))
    k = n.astype(np.int64) - less
    moments = _moments(x, w, max(int(k.max(initial=0)), 1))
    out = np.zeros_like(x)
    for j, m in enumerate(moments):
        out = np.where(k == j, m, out)
    return out


def pown(x: npt.ArrayLike, n: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return _moment_of_order(x, n, w, 0)


def pown_dx(x: npt.ArrayLike, n: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return np.rint(f64(n)) * _moment_of_order(x, n, w, 1)


# --- fractional powers of the positive part: a two-moment fit -------------------------------------
Mask = npt.NDArray[np.bool_]


def _powp_parts(x: Array, w: Array) -> tuple[Array, Array, Array, Array, Array, Mask]:
    """(P, m1, R, λ, zc, inside): the mass above 0, the conditional mean of X there, the ratio of
    its second moment to the mean squared, the inverse Mills ratio at the clamped z, that z, and
    where z is inside the clamp (the conditional moments move with x there)."""
    ws = np.maximum(w, TINY)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        z = np.clip(x / ws, POWP_Z_FLOOR, POWP_Z_CEIL)
    inside = (x > POWP_Z_FLOOR * ws) & (x < POWP_Z_CEIL * ws)
    lam = normpdf(z) / normcdf(z)
    u = z + lam
    ratio = 1.0 + (1.0 - lam * u) / (u * u)
    m1 = np.maximum(np.maximum(x, POWP_Z_FLOOR * ws) + ws * lam, 0.0)
    return normcdf(zscore(x, w)), f64(m1), f64(np.maximum(ratio, 1.0)), lam, f64(z), inside


def powp(x: npt.ArrayLike, p: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """P·m1^p·R^{p(p−1)/2}: the Bernoulli mass above 0 times the log-normal with the
    conditional mean m1 and second moment R·m1²."""
    x, p, w = np.broadcast_arrays(f64(x), f64(p), f64(w))
    mass, m1, ratio, _, _, _ = _powp_parts(x, w)
    return mass * np.power(m1, p) * np.power(ratio, 0.5 * p * (p - 1.0))


def powp_dx(x: npt.ArrayLike, p: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """d/dx of `powp` (the fit's own slope, term by term)."""
    x, p, w = np.broadcast_arrays(f64(x), f64(p), f64(w))
    ws = np.maximum(w, TINY)
    mass, m1, ratio, lam, z, inside = _powp_parts(x, w)
    e = 0.5 * p * (p - 1.0)
    u = z + lam
    du = 1.0 - lam * u  # d/dz (z + λ), λ' = −λ(z + λ)
    dq = lam * u * u - lam + lam * lam * u  # d/dz (1 − λu)
    dratio = (dq * u - 2.0 * (1.0 - lam * u) * du) / u**3
    dm1 = np.where(inside, du, np.where(x >= POWP_Z_CEIL * ws, 1.0, 0.0))
    dr = np.where(inside, dratio / ws, 0.0)
    m1s = np.maximum(m1, TINY)
    core = np.power(m1, p) * np.power(ratio, e)
    zr = zscore(x, w)
    dmass = np.where(np.abs(zr) < 30.0, normpdf(zr) / ws, 0.0)
    return (dmass * core + mass * p * np.power(m1s, p - 1.0) * dm1 * np.power(ratio, e)
            + mass * core * e * dr / ratio)


def sqrt(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return powp(x, 0.5, w)


def sqrt_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return powp_dx(x, 0.5, w)


# --- mix with a varying weight (polar.py builds it: the covariance needs the rewrite's slopes) ----
def mix_weight(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E[mix(a, b, T)], T ~ N(t, w²), for constant a, b: mix(a, b, t) (linear in t). Where a or b
    varies with t the rewrite adds their first-order covariance (docs/builtins.md)."""
    a, b, t = f64(a), f64(b), f64(t)
    return a + (b - a) * t + 0.0 * f64(w)


def mix_weight_dx(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike,
                  w: npt.ArrayLike) -> Array:
    """d/dt: b − a."""
    return f64(b) - f64(a) + 0.0 * (f64(t) + f64(w))
