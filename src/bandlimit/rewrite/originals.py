"""The original (un-band-limited) functions of the rule table, in numpy with GLSL semantics.

Each takes the GLSL arguments in order, like the built-in it models; the composite patterns
are the expressions the compiler matches (`step(fract(x), c)` as `pulsetrain(x, c)`). The
reference test convolves these numerically and compares with the closed forms.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from bandlimit.rewrite.closed_forms import Array, f64


def fract(x: npt.ArrayLike) -> Array:
    x = f64(x)
    return x - np.floor(x)


def step(edge: npt.ArrayLike, x: npt.ArrayLike) -> Array:
    """GLSL: 0.0 if x < edge, else 1.0."""
    return np.where(f64(x) < f64(edge), 0.0, 1.0)


def mod(x: npt.ArrayLike, c: npt.ArrayLike) -> Array:
    """GLSL: x − c·floor(x/c)."""
    x, c = f64(x), f64(c)
    return x - c * np.floor(x / c)


def clamp(x: npt.ArrayLike, lo: npt.ArrayLike, hi: npt.ArrayLike) -> Array:
    """GLSL: min(max(x, lo), hi)."""
    return np.minimum(np.maximum(f64(x), f64(lo)), f64(hi))


def saturate(x: npt.ArrayLike) -> Array:
    return clamp(x, 0.0, 1.0)


def smoothstep(e0: npt.ArrayLike, e1: npt.ArrayLike, x: npt.ArrayLike) -> Array:
    """GLSL: t = clamp((x − e0)/(e1 − e0), 0, 1); t²(3 − 2t)."""
    t = clamp((f64(x) - f64(e0)) / (f64(e1) - f64(e0)), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def pulse(a: npt.ArrayLike, b: npt.ArrayLike, x: npt.ArrayLike) -> Array:
    return step(a, x) - step(b, x)


def min_(x: npt.ArrayLike, c: npt.ArrayLike) -> Array:
    return np.minimum(f64(x), f64(c))


def max_(x: npt.ArrayLike, c: npt.ArrayLike) -> Array:
    return np.maximum(f64(x), f64(c))


def mix(a: npt.ArrayLike, b: npt.ArrayLike, t: npt.ArrayLike) -> Array:
    a, b, t = f64(a), f64(b), f64(t)
    return a * (1.0 - t) + b * t


def identity(x: npt.ArrayLike) -> Array:
    return f64(x)


def square(x: npt.ArrayLike) -> Array:
    return f64(x) ** 2


def cube(x: npt.ArrayLike) -> Array:
    return f64(x) ** 3


def pow4(x: npt.ArrayLike) -> Array:
    return f64(x) ** 4


def round_(x: npt.ArrayLike) -> Array:
    """GLSL leaves the halfway direction to the implementation; numpy rounds half to even."""
    return np.round(f64(x))


def pulsetrain(x: npt.ArrayLike, c: npt.ArrayLike) -> Array:
    """step(fract(x), c): 1 where fract(x) <= c."""
    return step(fract(x), c)


def pulsetrain_upper(x: npt.ArrayLike, c: npt.ArrayLike) -> Array:
    """step(c, fract(x)): 1 where fract(x) >= c."""
    return step(c, fract(x))


def smoothstep_fract(x: npt.ArrayLike, a: npt.ArrayLike, b: npt.ArrayLike) -> Array:
    """smoothstep(a, b, fract(x)), 0 ≤ a < b ≤ 1: a smooth rise once per period."""
    return smoothstep(a, b, fract(x))


def triangle(x: npt.ArrayLike) -> Array:
    """abs(fract(x) − 0.5)."""
    return np.abs(fract(x) - 0.5)


def fract_sq(x: npt.ArrayLike) -> Array:
    return fract(x) ** 2


def fract_cube(x: npt.ArrayLike) -> Array:
    return fract(x) ** 3


def fract_pow4(x: npt.ArrayLike) -> Array:
    return fract(x) ** 4
