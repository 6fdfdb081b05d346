"""Numpy references of the two-dimensional band-limited forms (not rows of the rule table).

`gabor` is the Gaussian convolution of a Gabor kernel `exp(−α|d|²)·cos(kᵀd + φ)` over a
Gaussian `d ~ N(μ, S)`, `S = jx·jxᵀ + jy·jyᵀ` (the kernel's slope vectors along the screen
axes, already scaled by σ): completing the square,
`det(I + 2αS)^(−½)·exp(−α μᵀMμ − ½ kᵀMSk)·cos(kᵀMμ + φ)`, `M = (I + 2αS)⁻¹`
(`rewrite/noise.py`). `gabor_original` is the kernel itself; both broadcast over leading axes
(vectors in the last axis).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]


def gabor_original(d: npt.ArrayLike, alpha: npt.ArrayLike, k: npt.ArrayLike,
                   phase: npt.ArrayLike) -> Array:
    d, k = np.asarray(d, dtype=np.float64), np.asarray(k, dtype=np.float64)
    envelope = np.exp(-np.asarray(alpha) * np.sum(d * d, axis=-1))
    return envelope * np.cos(np.sum(k * d, axis=-1) + phase)


def gabor(mu: npt.ArrayLike, alpha: npt.ArrayLike, k: npt.ArrayLike, phase: npt.ArrayLike,
          jx: npt.ArrayLike, jy: npt.ArrayLike) -> Array:
    mu, k = np.asarray(mu, dtype=np.float64), np.asarray(k, dtype=np.float64)
    jx, jy = np.asarray(jx, dtype=np.float64), np.asarray(jy, dtype=np.float64)
    a = np.asarray(alpha, dtype=np.float64)
    s11 = jx[..., 0] ** 2 + jy[..., 0] ** 2
    s12 = jx[..., 0] * jx[..., 1] + jy[..., 0] * jy[..., 1]
    s22 = jx[..., 1] ** 2 + jy[..., 1] ** 2
    a11, a12, a22 = 1.0 + 2.0 * a * s11, 2.0 * a * s12, 1.0 + 2.0 * a * s22
    cross = jx[..., 0] * jy[..., 1] - jx[..., 1] * jy[..., 0]
    det = 1.0 + 2.0 * a * (s11 + s22) + 4.0 * a * a * cross * cross  # = a11·a22 − a12²
    # M = (I + 2αS)⁻¹ = [[a22, −a12], [−a12, a11]] / det
    mx = (a22 * mu[..., 0] - a12 * mu[..., 1]) / det
    my = (-a12 * mu[..., 0] + a11 * mu[..., 1]) / det
    sk0 = s11 * k[..., 0] + s12 * k[..., 1]
    sk1 = s12 * k[..., 0] + s22 * k[..., 1]
    msk0 = (a22 * sk0 - a12 * sk1) / det
    msk1 = (-a12 * sk0 + a11 * sk1) / det
    quad = mu[..., 0] * mx + mu[..., 1] * my
    spread = k[..., 0] * msk0 + k[..., 1] * msk1
    shift = k[..., 0] * mx + k[..., 1] * my
    return np.exp(-a * quad - 0.5 * spread) * np.cos(shift + phase) / np.sqrt(det)
