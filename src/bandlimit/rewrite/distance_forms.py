"""Numpy references of the distance rules (`length`, `distance`, `dot(q, q)`; issue 14, item 3).

A vector `q` under the pixel kernel has a squared length `D = dot(q, q)` of mean
`E[D] = Σ (m_i² + w_i²)`, exact for any distribution of the components. The distance `√D` is
matched to a gamma distribution of D's mean and variance (Patnaik's approximation of the
noncentral chi-square): `E[√D] = √E[D]·r(k)`, `k = E[D]²/Var D`, `r(k) = Γ(k + ½)/(Γ(k)√k)`,
the ratio fitted as `r² ≈ (1 + a s)/(1 + (a + ¼)s + (a/π)s²)` in `s = 1/k` (relative error of r
under 4.6e-4, exact limits at s → 0 and s → ∞; `sqrt_mean`, GLSL `bl_sqrt_mean`). The rule
helpers' componentwise (float) form is exact: `length(x) = |x|`, the folded normal `bl_abs`.
Vector calls are built in `distance_sites.py`.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from bandlimit.rewrite import closed_forms as cf

Array = npt.NDArray[np.float64]

RATIO_A = 0.554673  # the fit's one free constant (bl_sqrt_mean.glsl, bl_length.glsl)


def _ratio_sq(s: Array) -> tuple[Array, Array]:
    """(r²(s), d r²/ds) of the fitted gamma ratio."""
    a, b, c = RATIO_A, RATIO_A + 0.25, RATIO_A / np.pi
    num, den = 1.0 + a * s, 1.0 + b * s + c * s * s
    return num / den, (a * den - num * (b + 2.0 * c * s)) / (den * den)


def sqrt_mean(ed: npt.ArrayLike, vd: npt.ArrayLike) -> Array:
    """E[√D] for D ≥ 0 of mean `ed` and variance `vd` (the gamma match)."""
    m = np.maximum(np.asarray(ed, dtype=np.float64), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(m > 0.0, np.maximum(np.asarray(vd, dtype=np.float64), 0.0)
                     / np.maximum(m * m, 1e-300), 0.0)
    r2, _ = _ratio_sq(np.minimum(s, 1e15))
    return np.sqrt(m * r2)


def sqrt_var(ed: npt.ArrayLike, vd: npt.ArrayLike) -> Array:
    """Var √D = E[D](1 − r²) of the same match, written without the cancellation
    (`bl_sqrt_var`): E[D](s/4 + (a/π)s²)/(1 + (a + ¼)s + (a/π)s²)."""
    m = np.maximum(np.asarray(ed, dtype=np.float64), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(m > 0.0, np.maximum(np.asarray(vd, dtype=np.float64), 0.0)
                     / np.maximum(m * m, 1e-300), 0.0)
    s = np.minimum(s, 1e15)
    c = RATIO_A / np.pi
    return m * (s * (0.25 + c * s)) / (1.0 + (RATIO_A + 0.25) * s + c * s * s)


def distance(a: npt.ArrayLike, b: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E|A − b| for A ~ N(a, w²): the folded normal of a − b."""
    return cf.abs_(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64), w)


def distance_dx(a: npt.ArrayLike, b: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return cf.abs_dx(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64), w)


def dot_self(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E[X²] = x² + w² (exact; for a vector, summed over the components)."""
    x, w = np.asarray(x, dtype=np.float64), np.asarray(w, dtype=np.float64)
    return x * x + w * w


def dot_self_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 2.0 * np.asarray(x, dtype=np.float64) + 0.0 * np.asarray(w, dtype=np.float64)


def distance_original(a: npt.ArrayLike, b: npt.ArrayLike) -> Array:
    return np.abs(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64))


def dot_self_original(x: npt.ArrayLike) -> Array:
    x = np.asarray(x, dtype=np.float64)
    return x * x
