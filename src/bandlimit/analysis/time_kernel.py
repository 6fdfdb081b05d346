"""Time as a third kernel dimension: motion blur over a shutter interval (`--shutter T`).

An animated shader reads a time uniform (`TIME_UNIFORMS`). A camera whose shutter is open over
`[t0 − T/2, t0 + T/2]` records the average of the frame over that interval: a *box* in time,
independent of the pixel's spatial kernel. Every closed form here is a Gaussian convolution, so
the box enters as the Gaussian of the same variance (moment matching, as the box and tent `fract`
variants match a width in space): `Var(t) = T²/12`, std `T/√12`.

For an argument `a(p, t)` that is locally affine in both, `δp` (the pixel kernel mapped through
the Jacobian) and `δt` are independent, so

    Var(a) = σ²·((∂a/∂x)² + (∂a/∂y)²) + (∂a/∂t)²·T²/12,
    Cov(a, b) = σ²·(∂a/∂x·∂b/∂x + ∂a/∂y·∂b/∂y) + ∂a/∂t·∂b/∂t·T²/12.

The variance is exact for an affine argument whatever the shape of the kernels; the Gaussian
stands in for the box only in the *shape* of the argument's distribution (a box convolved with
a Gaussian: close to a Gaussian once the spatial part is not negligible, a flat-topped ramp
when motion dominates). So a helper of a moving argument may be the mean of K helpers
(`shutter_steps`, default `DEFAULT_SHUTTER_STEPS` = 1), one per equal part of the shutter: its
argument moved to the part's centre, its width keeping the part's `T²/(12K²)`; the centres'
spread gives back the rest, so the variance stays exact while the shape nears the box
(docs/compiler.md, "Motion blur", measures K). `∂a/∂t` is the forward-mode derivative
(`derivatives.py`) seeded with 1 at the time uniform.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from bandlimit.defaults import MAX_SHUTTER_STEPS, SHUTTER_STEPS
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.inputs import TIME_UNIFORMS
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op

MAX_SHUTTER = 1e4  # seconds (or whatever the shader's clock counts); a float32 time still resolves
# Helpers per moving site: the shutter cut into K equal parts, each part's Gaussian at its centre
# (`BandLimiter._over_shutter`). Measured on a scrolling pulse train seen close up (motion
# dominating the footprint, docs/compiler.md "Motion blur"): L2 0.046 (K = 1), 0.021 (2),
# 0.013 (3), 0.009 (4) against 0.028 for 16 space × time samples; but K helpers cost K times
# one, so the default is 1 (`defaults.SHUTTER_STEPS`) and more parts are asked for.
DEFAULT_SHUTTER_STEPS = SHUTTER_STEPS


@dataclass(frozen=True)
class TimeKernel:
    """The time uniform of a program and the shutter interval it is averaged over."""

    uniform: Node  # the float UNIFORM node the shader's clock is
    shutter: float  # T: the interval [t0 − T/2, t0 + T/2], t0 the uniform's value

    @property
    def variance(self) -> float:
        """`T²/12`: the variance of the box over the shutter (its Gaussian stand-in's too)."""
        return self.shutter * self.shutter / 12.0

    @property
    def std(self) -> float:
        return math.sqrt(self.variance)


def check_shutter(shutter: float, steps: int = DEFAULT_SHUTTER_STEPS) -> None:
    if not (math.isfinite(shutter) and 0.0 <= shutter <= MAX_SHUTTER):
        raise ValueError(f"the shutter interval must be a finite number in [0, {MAX_SHUTTER:g}], "
                         f"not {shutter!r}")
    if not 1 <= steps <= MAX_SHUTTER_STEPS:
        raise ValueError(f"the shutter steps must be 1 to {MAX_SHUTTER_STEPS}, not {steps!r}")


def time_uniforms(root: Node) -> list[Node]:
    """The float uniforms under `root` named like a clock, in `TIME_UNIFORMS` order."""
    found = {n.attr: n for n in topological(root)
             if n.op == Op.UNIFORM and n.attr in TIME_UNIFORMS and n.type.glsl == "float"}
    return [found[name] for name in TIME_UNIFORMS if name in found]


def time_kernel(root: Node, shutter: float) -> TimeKernel | None:
    """The time kernel of the program under `root` for `shutter` (None when `shutter` is 0).

    A shutter on a shader that reads no clock is an error (exit 2), not a silent no-op: the
    user asked for motion blur, and the usual cause is a clock under another name, which a
    blur-free output would hide. Two clocks at once are ambiguous and an error too."""
    check_shutter(shutter)
    if shutter == 0.0:
        return None
    clocks = time_uniforms(root)
    if len(clocks) == 1:
        return TimeKernel(clocks[0], shutter)
    names = ", ".join(TIME_UNIFORMS)
    if not clocks:
        raise BandlimitError([Diagnostic(
            "the shader reads no time uniform, so there is no motion to blur",
            path="--shutter",
            hint=f"a time uniform is a float named {names}; rename the shader's clock to one "
                 "of them, or drop --shutter")])
    raise BandlimitError([Diagnostic(
        f"the shader reads several time uniforms ({_names(clocks)}); which one is the clock "
        "is ambiguous", path="--shutter",
        hint="read one clock (e.g. `float time = iTime;` instead of a second uniform)")])


def _names(nodes: Iterable[Node]) -> str:
    return ", ".join(str(n.attr) for n in nodes)
