"""Numpy references of the error–cost search's cheap periodic forms (docs/builtins.md, "Cheap
forms"): `fract`, `floor`, the pulse train and the periodic rise `smoothstep(a, b, fract(x))`
averaged over a box capped at half a period, and the moments of `fract` under that box (the
cheap variance model). No exp, one regime; the rule table's `_cheap` records (`rules.py`)
name them, and only the search's genes reach them.

Same conventions as `closed_forms.py` and `periodic_forms.py`.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from bandlimit.rewrite.closed_forms import TINY, Array, f64
from bandlimit.rewrite.originals import smoothstep as smoothstep_original
from bandlimit.rewrite.periodic_forms import BOX_WIDTH, _centred, _reduce

# --- cheap forms: the error–cost search's alternatives (no exp, one regime) -----------------
# The box of the moment-matched half-width √3·w, capped at half a period: a box one period wide
# averages every harmonic away, so for w ≥ 0.29 these return the mean (where the Gaussian's
# first harmonic is ≤ e^{−2π²/12} ≈ 0.19 and falling) instead of the uncapped box's sinc
# sidelobes (its fract rings by up to 0.07 at w ≈ 0.4). `fract_cheap` needs no guard (the jump
# count J makes it exact in float32 at any width); the pulse train divides a difference of its
# integral by the box width, so below half-width BOX_MIN_H the box is widened to it (an edge
# then ramps over ±1e-3 of its argument), which keeps float32 rounding under 1e-4.

BOX_HALF_WIDTH = 0.5 * BOX_WIDTH  # √3
BOX_MIN_H = 1e-3
PERIOD_HALF = 0.5


def _cheap_h(w: npt.ArrayLike, floor_h: float = TINY) -> Array:
    return np.clip(BOX_HALF_WIDTH * f64(w), floor_h, PERIOD_HALF)


def fract_cheap(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """fract averaged over a box of half-width h = min(√3·w, ½): of u = fract(x) (float32 then
    holds u ± h), with n = floor(u + h) and J = n − floor(u − h) the jumps inside the box,
    a + J·(½ + (1 − J − 2a)/(4h)), a = u − n; no cancellation at any h."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    h = _cheap_h(w)
    n = np.floor(u + h)
    j = n - np.floor(u - h)
    a = u - n
    return a + j * (0.5 + (1.0 - j - 2.0 * a) / (4.0 * h))


def fract_cheap_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """1 − J/(2h): slope 1 less the jumps inside the box over its width."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    h = _cheap_h(w)
    return 1.0 - (np.floor(u + h) - np.floor(u - h)) / (2.0 * h)


def floor_cheap(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """x − fract_cheap(x, w)."""
    return f64(x) - fract_cheap(x, w)


def floor_cheap_dx(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    return 1.0 - fract_cheap_dx(x, w)


# The variance model's moments E[fract^k], k = 1..4, under the same capped box (the error–cost
# search's cheap variance model, `bl_fract_moments_cheap`). With u = x − round(x) the box
# [u − h, u + h] lies in [−1, 1), where fract(X)^k = X^k + [X < 0]·D_k(X), D_k(y) = (y + 1)^k − y^k.
# E[X^k] is the uniform's (variance e = h²/3): u, u² + e, u³ + 3ue, u⁴ + 6u²e + 9e²/5; the part
# of the box below 0 has length L = clamp(h − u, 0, 2h), centre c = u − h + L/2 and half-width
# q = L/2, and adds L/2h times the uniform's mean of D_k there (E[y] = c, E[y²] = c² + q²/3,
# E[y³] = c³ + cq²). Means of polynomials only: no difference of integrals, so float32 keeps
# them at any h (L is exactly 0 or 2h away from the jump).

D_ROWS = np.array([[1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 0.0, 0.0], [1.0, 3.0, 3.0, 0.0],
                   [1.0, 4.0, 6.0, 4.0]])  # D_k(y) = Σ_j D_ROWS[k−1, j]·y^j


def fract_moments_cheap(x: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """(E[f], E[f²], E[f³], E[f⁴]) of f = fract(X), X uniform on the capped box of std w around
    x, along a last axis of 4 (above)."""
    u, w = np.broadcast_arrays(_centred(x), f64(w))
    h = _cheap_h(w)
    e = h * h / 3.0
    u2 = u * u
    m = np.stack([u, u2 + e, u * (u2 + 3.0 * e), u2 * u2 + e * (6.0 * u2 + 1.8 * e)], -1)
    length = np.clip(h - u, 0.0, 2.0 * h)
    q = 0.5 * length
    c = u - h + q
    y = np.stack([np.ones_like(c), c, c * c + q * q / 3.0, c * (c * c + q * q)], -1)
    return m + (length / (2.0 * h))[..., None] * (y @ D_ROWS.T)


def _pulse_ramp(y: Array, c: Array) -> Array:
    """S(y) = ∫_0^y (step(fract, c) − c) = min(f, c) − c·f, f = fract(y): periodic, bounded."""
    f = y - np.floor(y)
    return np.minimum(f, c) - c * f


def pulsetrain_cheap(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """step(fract(x), c) averaged over a box of half-width h = clamp(√3·w, 1e-3, ½):
    c + (S(u + h) − S(u − h))/(2h), u = fract(x), S the integral of the pulse less its mean."""
    x, c, w = np.broadcast_arrays(f64(x), np.clip(f64(c), 0.0, 1.0), f64(w))
    u = _reduce(x)
    h = _cheap_h(w, BOX_MIN_H)
    return c + (_pulse_ramp(u + h, c) - _pulse_ramp(u - h, c)) / (2.0 * h)


def pulsetrain_cheap_dx(x: npt.ArrayLike, c: npt.ArrayLike, w: npt.ArrayLike) -> Array:
    """(P(u + h) − P(u − h))/(2h): the pulse's values at the box's ends over its width."""
    x, c, w = np.broadcast_arrays(f64(x), np.clip(f64(c), 0.0, 1.0), f64(w))
    u = _reduce(x)
    h = _cheap_h(w, BOX_MIN_H)

    def pulse(y: Array) -> Array:
        return np.where(y - np.floor(y) < c, 1.0, 0.0)

    return (pulse(u + h) - pulse(u - h)) / (2.0 * h)


# The periodic rise g(y) = smoothstep(a, b, fract(y)), 0 ≤ a < b ≤ 1, under the same box as the
# pulse train: its integral is G(y) = m·⌊y⌋ + R(fract(y)), m = 1 − (a + b)/2 the period's mean
# and R(f) = ∫_0^f g = d·s³(1 − s/2) + max(f − b, 0), d = b − a, s = clamp((f − a)/d, 0, 1)
# (∫_0^s 3σ² − 2σ³ dσ = s³ − s⁴/2, and R(1) = d/2 + 1 − b = m), so the box mean is
# (R(f₊) − R(f₋) + m·(n₊ − n₋))/2h with n± = ⌊u ± h⌋, f± = u ± h − n±: the floors count
# the periods inside, and the mean's part m·f± never enters the difference. The same floor
# BOX_MIN_H on h as the pulse train's keeps float32 rounding under 1e-4 (docs/builtins.md).


def _rise_integral(f: Array, a: Array, b: Array) -> Array:
    """R(f) = ∫_0^f smoothstep(a, b, t) dt for f ∈ [0, 1]."""
    d = b - a
    s = np.clip((f - a) / d, 0.0, 1.0)
    return d * s**3 * (1.0 - 0.5 * s) + np.maximum(f - b, 0.0)


def _box_ends(x: npt.ArrayLike, w: npt.ArrayLike) -> tuple[Array, Array, Array, Array, Array]:
    """(u + h, u − h, their floors, h) for u = fract(x) and h = clamp(√3·w, BOX_MIN_H, ½)."""
    u, w = np.broadcast_arrays(_reduce(x), f64(w))
    h = _cheap_h(w, BOX_MIN_H)
    hi, lo = u + h, u - h
    return hi, lo, np.floor(hi), np.floor(lo), h


def smoothstep_fract_cheap(x: npt.ArrayLike, a: npt.ArrayLike, b: npt.ArrayLike,
                           w: npt.ArrayLike) -> Array:
    """smoothstep(a, b, fract(x)) averaged over a box of half-width h = clamp(√3·w, 1e-3, ½):
    (G(u + h) − G(u − h))/2h with G the integral above, u = fract(x)."""
    hi, lo, nh, nl, h = _box_ends(x, w)
    a, b = f64(a), f64(b)
    mean = 1.0 - 0.5 * (a + b)
    rise = _rise_integral(hi - nh, a, b) - _rise_integral(lo - nl, a, b)
    return (rise + mean * (nh - nl)) / (2.0 * h)


def smoothstep_fract_cheap_dx(x: npt.ArrayLike, a: npt.ArrayLike, b: npt.ArrayLike,
                              w: npt.ArrayLike) -> Array:
    """(g(u + h) − g(u − h))/2h: the rise's values at the box's ends over its width."""
    hi, lo, nh, nl, h = _box_ends(x, w)
    return (smoothstep_original(a, b, hi - nh) - smoothstep_original(a, b, lo - nl)) / (2.0 * h)
