"""Band-limited forms of noise: lattice noise by its Gaussian attenuation, Gabor kernels exactly.

**Lattice noise** (value, Perlin; a `noise` site, `analysis/lattice.py`). A stationary noise
`n(l)` with mean `m` and power spectrum `P(ν)` over its lattice coordinate `l`, filtered by a
Gaussian of covariance `S` in `l`, keeps each frequency with gain `exp(−2π² νᵀSν)`. The
least-squares scalar model of the filtered noise is `m + a·(n − m)` with
`a = E_P[exp(−2π² νᵀSν)]`; for an isotropic spectrum concentrated around `|ν| = f0` and
`S` of trace `tr S` over a plane, `a ≈ exp(−2π² f0² tr(S)/2)`. The compiler measures `m`
and `f0` of each noise by sampling it in numpy (`analysis/lattice.calibrate`: value noise
gives f0 ≈ 0.37, gradient noise ≈ 0.6 cycles per lattice unit); where the noise cannot be
evaluated, `m` is the midpoint of its value range (0 when unbounded) and f0 = 0.5. The site's
coefficient (tuned by Nelder–Mead) scales `w`. In an octave sum every call is its own site with
its own lattice footprint, so octaves fade one after another as the footprint grows: the
spatially varying loop bound of DESIGN §3. Once `a` < `FADE_THRESHOLD` the octave is exactly
its mean, and it costs nothing: the fade is a real branch (`ir.build.branch`; the back end
writes an `if` holding the octave's own work), so a pixel runs its octaves up to the first
faded one and skips the rest. The footprint slopes of a faded octave are zero and sit in the
same `if` (`analysis/footprint.py`, `NoiseCap`), so they are not differentiated either.
What the fade removes, `σ²(1 − a²)` (`residual_variance`), is the octave's spread about its
faded value under the pixel kernel; the variance model (`moments.py`) reads it, so that `abs`
of a faded octave is the folded-normal mean `σ√(2/π)` rather than `|m|` (docs/builtins.md).

**Gabor kernels** (a `gabor` site, `analysis/gabor.py`). For `d ~ N(μ, S)`,
`E[exp(−α|d|²)·cos(kᵀd + φ)] = det(I + 2αS)^(−½) · exp(−α μᵀMμ − ½ kᵀMSk) · cos(kᵀMμ + φ)`
with `M = (I + 2αS)⁻¹` (completing the square in the Gaussian integral; Lagae et al. 2009
filter their kernels the same way). `S = σ²(JₓJₓᵀ + J_yJ_yᵀ)` from the slopes of `d` along
the screen axes (derivatives almost everywhere: the impulse positions are constant over a
cell), times the site's coefficient squared; under the paper's footprint `S` is diagonal,
`diag(w_s², w_t²)`. `bl_gabor(μ, α, k, φ, jx, jy)` takes the two scaled slope vectors.
Its value is at most `det(I + 2αS)^(−½)` in magnitude (the other factors are ≤ 1), so a kernel
whose `det(I + 2αS)` exceeds `FADE_THRESHOLD⁻²` is 0 and costs nothing: a real branch
(`analysis/footprint.gabor_live`) around `K · bl_gabor(...)`, its hashes and offsets. The
kernels of one layer of Gabor noise share `α` and the slopes of `d` (those of the layer's
coordinate), so they share one condition and one `if`; the layer's own footprint slopes
(what a palette lookup of the noise is smoothed by) are zero where it has faded and sit in the
same `if` (`NoiseCap.kernels`), as a lattice octave's do.
"""

from __future__ import annotations

import math

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.footprint import fade_gain, fade_live, gabor_live
from bandlimit.analysis.gabor import GaborKernel
from bandlimit.analysis.lattice import LatticeNoise, NoiseStats, calibrate
from bandlimit.ir import Node
from bandlimit.ir.build import branch
from bandlimit.ir.ops import Op
from bandlimit.rewrite.context import RewriteContext


def _gain(lim: RewriteContext, site: Site, noise: LatticeNoise) -> tuple[NoiseStats, Node]:
    """The noise's statistics and its attenuation `a` under the site's footprint (one node for
    the site's value and its residual variance: nodes are interned)."""
    stats = lim.noise_stats.get(noise.node) or calibrate(noise, 0.0)
    return stats, fade_gain(lim.width(noise.lattice, site), stats.frequency)


def lattice_noise(lim: RewriteContext, site: Site, plain: Node, noise: LatticeNoise) -> Node:
    """`m + a·(n − m)`, `a = exp(−π² f0² |w|²)` with `w` the lattice coordinate's footprint;
    exactly `m` where `a` is negligible."""
    stats, gain = _gain(lim, site, noise)
    mean = ir.const(stats.mean if len(stats.mean) > 1 else stats.mean[0], noise.node.type)
    gain_t = gain if plain.type.is_scalar else ir.construct(plain.type, [gain])
    faded = ir.add(mean, ir.mul(gain_t, ir.sub(plain, mean)))
    return branch(fade_live(gain), faded, mean)


def residual_variance(lim: RewriteContext, site: Site, noise: LatticeNoise) -> Node | None:
    """The variance the fade removes, `σ²(1 − a²)`: what the noise still varies by under the
    pixel kernel about its filtered value `m + a(n − m)` (whose variance is `a²σ²`), for the
    variance model (`moments.py`: `abs` of it is then the folded normal mean, a square `μ² + v`).
    None for a vector noise or one whose spread was not measured."""
    stats, gain = _gain(lim, site, noise)
    if not (noise.node.type == ir.FLOAT and stats.measured and math.isfinite(stats.std)):
        return None
    return ir.mul(ir.fconst(stats.std**2), ir.sub(ir.fconst(1.0), ir.mul(gain, gain)))


def folded_scale(lim: RewriteContext, noise: LatticeNoise) -> float | None:
    """`κ = E|n| / (σ√(2/π))` for `abs` of a zero-mean scalar noise (turbulence), or None. The
    folded normal of the faded octave, `bl_abs(μ, s)`, tends to `s√(2/π)` where the octave
    fades (μ → 0, s → σ): the Gaussian's mean absolute value, where the noise's own is the
    measured E|n|. Widening s by κ makes that limit exact and leaves `|μ|` at s = 0; 2D simplex
    noise (nearly uniform in shape) has κ = 1.082. A noise of nonzero mean (value noise in
    [0, 1]) has no such limit of its own (`bl_abs(m, κs)` is not E|n|), so None."""
    stats = lim.noise_stats.get(noise.node) or calibrate(noise, 0.0)
    if not (noise.node.type == ir.FLOAT and stats.measured and math.isfinite(stats.std)
            and stats.std > 0.0 and math.isfinite(stats.deviation)
            and abs(stats.mean[0]) <= ZERO_MEAN * stats.std):
        return None
    return stats.deviation / (stats.std * math.sqrt(2.0 / math.pi))


ZERO_MEAN = 0.05  # |m| ≤ 0.05σ: a gradient or simplex noise (measured m = −0.0007, σ = 0.47)


def _slopes(lim: RewriteContext, site: Site, d: Node) -> tuple[Node, Node]:
    """σ·c·∂d/∂x and σ·c·∂d/∂y (or the paper's axis-aligned widths as two axes)."""
    if lim.options.footprint == "paper":
        w = lim.width(d, site)
        return (ir.construct(ir.VEC2, [ir.swizzle(w, (0,)), ir.fconst(0.0)]),
                ir.construct(ir.VEC2, [ir.fconst(0.0), ir.swizzle(w, (1,))]))
    scale = ir.mul(lim.switches.coefficient(site), ir.fconst(lim.options.sigma))
    zero = ir.const(0.0, ir.VEC2)
    dx, dy = lim.slopes(d)
    if scale.op == Op.CONST and scale.attr == (1.0,):
        # the footprint's own slope nodes: the fade of the noise's slopes (`NoiseCap.kernels`)
        # then tests the very condition the kernels do, and shares their `if`
        return (dx if dx is not None else zero, dy if dy is not None else zero)
    return (ir.mul(dx, scale) if dx is not None else zero,
            ir.mul(dy, scale) if dy is not None else zero)


def gabor_kernel(lim: RewriteContext, site: Site, kernel: GaborKernel) -> Node:
    """K · bl_gabor(d, α, k, φ, jx, jy); exactly 0 where the kernel has faded."""
    jx, jy = _slopes(lim, site, kernel.d)
    value = ir.helper("bl_gabor", ir.FLOAT,
                      [kernel.d, kernel.alpha, kernel.k, kernel.phase, jx, jy])
    for factor in kernel.factors:
        value = ir.mul(factor, value)
    return branch(gabor_live(kernel.alpha, jx, jy), value, ir.fconst(0.0))
