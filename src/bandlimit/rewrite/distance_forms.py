"""Numpy references of the distance rules (`length`, `distance`, `dot(q, q)`; issue 14, item 3).

A vector `q` under the pixel kernel has a squared length `D = dot(q, q)` of mean
`E[D] = Σ (m_i² + w_i²)`, exact for any distribution of the components. The distance `√D` is
matched to a gamma distribution of D's mean and variance (Patnaik's approximation of the
noncentral chi-square): `E[√D] = √E[D]·r(k)`, `k = E[D]²/Var D`, `r(k) = Γ(k + ½)/(Γ(k)√k)`,
the ratio fitted as `r² ≈ (1 + a s)/(1 + (a + ¼)s + (a/π)s²)` in `s = 1/k` (relative error of r
under 4.6e-4, exact limits at s → 0 and s → ∞). The helpers' componentwise (scalar) form, the
one these references describe, is `length(x) = |x|` for a Gaussian x: `E[D] = x² + w²`,
`Var D = 4x²w² + 2w⁴`, i.e. `s = 2t(2 − t)` with `t = w²/(x² + w²)` (no overflow); it is within
0.032·w of the exact folded normal. Vector calls are built in `distance_sites.py`.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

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


def _parts(x: npt.ArrayLike, w: npt.ArrayLike) -> tuple[Array, Array, Array]:
    """(x, E[D], t = w²/E[D]) of the scalar case, t = 0 where E[D] = 0."""
    x = np.asarray(x, dtype=np.float64)
    w = np.asarray(w, dtype=np.float64)
    ed = x * x + w * w
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(ed > 0.0, w * w / np.where(ed > 0.0, ed, 1.0), 0.0)
    return x, ed, t


def length(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E|X| for X ~ N(x, w²) by the gamma match of X² (the componentwise `bl_length`)."""
    _, ed, t = _parts(x, w)
    r2, _ = _ratio_sq(2.0 * t * (2.0 - t))
    return np.sqrt(ed * r2)


def length_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """d/dx of `length`: (x/√E[D])·(r − 4t(1 − t)·(dr²/ds)/r)."""
    x, ed, t = _parts(x, w)
    r2, dr2 = _ratio_sq(2.0 * t * (2.0 - t))
    r = np.sqrt(r2)
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = np.where(ed > 0.0, x / np.sqrt(np.where(ed > 0.0, ed, 1.0)), 0.0)
    return unit * (r - 4.0 * t * (1.0 - t) * dr2 / r)


def distance(a: npt.ArrayLike, b: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """E|A − b| for A ~ N(a, w²): `length(a − b, w)`."""
    return length(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64), w)


def distance_dx(a: npt.ArrayLike, b: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return length_dx(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64), w)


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
