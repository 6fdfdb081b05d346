"""The rule table: one frozen record per band-limited built-in or composite form.

A record (`rule.Rule`) is everything about one rule: the calls it replaces (`CallMatch`: the
GLSL built-in, which argument is smoothed, which must be uniform or constant), its GLSL helper
`bl_NAME(params…, w)` (and the `bl_NAME_dx` twin the covariance terms use), its numpy original,
reference (`closed_forms`, `periodic_forms`, `periodic_cheap`) and derivative, whether it is an
exact Gaussian convolution, its measured cost, whether its value stays within the original's
range, and the original's breakpoints (the reference tests' quadrature). Adding a built-in =
one record here and its `.glsl` helper files (docs/compiler.md, "Adding a built-in");
`tests/test_rules_complete.py` fails while any part is missing.

Conventions every rule follows:

- `params` are the helper's arguments in order; `smooth_arg` indexes the one that carries the
  footprint; `w` (its Gaussian standard deviation, type T) comes last. The rule is exact only
  when the call's `uniform` arguments are uniform over the image (constants or uniforms) and
  the smooth argument is affine in the spatial input; `step(edge, x)` is the exception, exact
  for any affine `x − edge` with w its footprint.
- `kernel` is the kernel the reference convolves with: `"gaussian"` (exact rules and the
  truncated Fourier `fract`), `"box"` or `"tent"` (the paper's fract2, fract3),
  `"periodic_box"` or `"epanechnikov"` (the error–cost search's cheap forms). `tolerance` is
  the reference's max abs error against numerical convolution with that kernel.
- `cost` is the helper's GPU time relative to the plain built-in (or the original pattern),
  measured by `scripts/bench_helpers.py` on llvmpipe (256×256, 64 calls per pixel, w
  log-spread over [1e-3, 1]) and rounded to two significant digits (±20% run to run;
  docs/builtins.md has the table); 1.0 for linear rules, which need no helper.
- `helper is None` marks a linear rule: the band-limited value is the original applied to
  the band-limited arguments (identity, mix with constant t).
- The first record whose `call` matches a call wins (`saturate` before `clamp`); the fract
  variants are picked by the `fract` option, and the `_cheap` variants of fract, floor, the
  pulse train, step, sign, smoothstep, the periodic rise smoothstep(a, b, fract(x)), sin and
  cos by the error–cost search per site, never by matching.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType, ModuleType

import numpy as np

from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite import distance_forms as df
from bandlimit.rewrite import idioms
from bandlimit.rewrite import originals as og
from bandlimit.rewrite import periodic_cheap as pc
from bandlimit.rewrite import periodic_forms as pf
from bandlimit.rewrite.options import helper_form
from bandlimit.rewrite.rule import (
    SMOOTH,
    UNIT,
    Breaks,
    CallMatch,
    Kernel,
    Matched,
    NumpyFn,
    Rule,
    Varies,
)

__all__ = ["DEFAULT_FRACT", "RULES", "RULES_BY_NAME", "Breaks", "CallMatch", "Matched", "Rule",
           "helper_name", "helpers", "in_table1", "is_exact", "match_call", "rule",
           "rules_for_builtin", "table_rule", "variants_of"]


def _home(key: str) -> ModuleType:
    """The module that defines the numpy function `key` (not one that imports it)."""
    return next((m for m in (pf, pc) if getattr(getattr(m, key, None), "__module__", None)
                 == m.__name__), cf)


def _rule(name: str, params: str, doc: str, original: NumpyFn, *, cost: float,
          breaks: Callable[..., Breaks], bounded: bool = False, ref: str | None = None,
          helper: bool = True, smooth_arg: int = 0, exact: bool = True,
          call: CallMatch | None = None, pattern: str = "", kernel: Kernel = "gaussian",
          tolerance: float = 1e-4, table1: bool = False, variant_of: str | None = None,
          samples: tuple[tuple[float, ...], ...] = ((),)) -> Rule:
    """A rule whose numpy functions are `NAME` and `NAME_dx` of `periodic_forms`,
    `periodic_cheap` or `closed_forms` (`ref` names them otherwise). `cost` and `breaks` have
    no default: a rule without them is incomplete."""
    key = ref or name
    module = _home(key)
    return Rule(
        name=name, helper=f"bl_{name}" if helper else None,
        params=tuple(p.strip() for p in params.split(",")), smooth_arg=smooth_arg,
        original=original, reference=getattr(module, key),
        derivative=getattr(module, f"{key.rstrip('_')}_dx"), exact=exact, cost=cost,
        self_bounded=bounded, breaks=breaks, doc=doc, call=call, pattern=pattern, kernel=kernel,
        tolerance=tolerance, table1=table1, variant_of=variant_of, samples=samples,
    )


def _smooth() -> Breaks:
    return SMOOTH


def _unit() -> Breaks:
    return UNIT


def _at_zero() -> Breaks:
    return Breaks((0.0,))


def _at(*points: float) -> Breaks:
    return Breaks(points)


def _pulses(c: float) -> Breaks:
    return Breaks((0.0, c), 1.0)


_FRACT = CallMatch("fract")

RULES: tuple[Rule, ...] = (
    # --- Table 1 ---------------------------------------------------------------------------
    _rule("x", "x", "x ↦ x: the kernel has mean x", ref="identity", helper=False,
          original=og.identity, pattern="x", table1=True, cost=1.0, breaks=_smooth),
    _rule("square", "x", "x² + w²", original=og.square, pattern="x * x; pow(x, 2.0)", table1=True,
          call=CallMatch("pow", consts=((1, 2.0),), keep=(0,)), cost=1.2, breaks=_smooth),
    _rule("fract", "x", "exact Gaussian: the theta series u + 1 − Φ(u/w) − Φ((u−1)/w) for "
          "w < 0.18, ½ − Σ_{n≤4} e^{−2π²n²w²} sin(2πnx)/(πn) above (u = fract(x))",
          original=og.fract, call=_FRACT, pattern="fract(x)", table1=True, cost=16.0,
          bounded=True, breaks=_unit),
    _rule("fract_fourier", "x", "fract1: ½ − Σ_{n≤N} e^{−2π²n²w²} sin(2πnx)/(πn), N = ⌈0.45/w⌉ "
          "(tail ≤ E1(4)/2π ≈ 6e-4), fract(x) where N > 512", original=og.fract,
          call=_FRACT, pattern="fract(x)", exact=False, tolerance=1e-3, table1=True,
          variant_of="fract", cost=140.0, bounded=True, breaks=_unit),
    _rule("fract_box", "x", "fract2: the box of width √12·w, (F(x + √3w) − F(x − √3w))/(√12·w), "
          "F(y) = (floor(y) + fract(y)²)/2", original=og.fract, call=_FRACT,
          pattern="fract(x)", exact=False, kernel="box", table1=True, variant_of="fract",
          cost=1.9, bounded=True, breaks=_unit),
    _rule("fract_tent", "x",
          "fract3: the tent of half-width h = √6·w, (G(x+h) − 2G(x) + G(x−h))/h², "
          "G(y) = (3y² + 2f³ − 3f² + f − y)/12, f = fract(y)", original=og.fract, call=_FRACT,
          pattern="fract(x)", exact=False, kernel="tent", table1=True, variant_of="fract",
          cost=5.0, bounded=True, breaks=_unit),
    _rule("abs", "x", "x·erf(x/(w√2)) + w√(2/π)·e^{−x²/2w²} = |x| + 2·kink(x)", ref="abs_",
          original=np.abs, call=CallMatch("abs"), pattern="abs(x)", table1=True, cost=7.4,
          breaks=_at_zero),
    _rule("floor", "x", "x − fract̂(x, w)", original=np.floor, call=CallMatch("floor"),
          pattern="floor(x)", table1=True, cost=17.0, breaks=_unit),
    _rule("ceil", "x", "floor̂(x, w) + 1", original=np.ceil, call=CallMatch("ceil"),
          pattern="ceil(x)", table1=True, cost=16.0, breaks=_unit),
    _rule("cos", "x", "cos(x)·e^{−w²/2}; cos(k·u + b) is the same with x = k·u + b, w = |k|·w_u",
          original=np.cos, call=CallMatch("cos"), pattern="cos(x)", table1=True, cost=2.0,
          bounded=True, breaks=_smooth),
    _rule("sin", "x", "sin(x)·e^{−w²/2}; sin(k·u + b) is the same with x = k·u + b, w = |k|·w_u",
          original=np.sin, call=CallMatch("sin"), pattern="sin(x)", table1=True, cost=1.8,
          bounded=True, breaks=_smooth),
    _rule("saturate", "x", "½(x·erf(x/(w√2)) − (x−1)·erf((x−1)/(w√2)) + w√(2/π)(e^{−x²/2w²} − "
          "e^{−(x−1)²/2w²}) + 1) = clamp(x, 0, 1) + kink(x) − kink(x − 1)", original=og.saturate,
          call=CallMatch("clamp", consts=((1, 0.0), (2, 1.0)), keep=(0,)),
          pattern="clamp(x, 0.0, 1.0)", table1=True, cost=19.0, bounded=True,
          breaks=lambda: _at(0.0, 1.0)),
    _rule("step", "edge, x", "Φ((x − edge)/w) = ½(1 + erf((x − edge)/(w√2))); exact for varying "
          "edge with w the footprint of x − edge", smooth_arg=1, original=og.step,
          call=CallMatch("step", smooth=1, edge=0), pattern="step(edge, x)", table1=True,
          samples=((-1.3,), (0.0,), (0.5,), (2.5,)), cost=5.3, bounded=True, breaks=_at),
    _rule("trunc", "x", "floor̂(x, w) + 1 − step̂(0, x, w)", original=np.trunc,
          call=CallMatch("trunc"), pattern="trunc(x)", table1=True, cost=20.0, breaks=_unit),
    # --- beyond the paper ------------------------------------------------------------------
    _rule("round", "x", "floor̂(x + ½, w)", ref="round_", original=og.round_,
          call=CallMatch("round"), pattern="round(x)", cost=16.0,
          breaks=lambda: Breaks((0.5,), 1.0)),
    _rule("mod", "x, c", "c·fract̂(x/c, w/|c|)", original=og.mod,
          call=CallMatch("mod", uniform=(1,)),
          pattern="mod(x, c)", samples=((1.0,), (2.5,), (0.3,), (-1.5,)), cost=16.0,
          breaks=lambda c: Breaks((0.0,), abs(c))),
    _rule("sign", "x", "erf(x/(w√2)) = 2Φ(x/w) − 1", original=np.sign, call=CallMatch("sign"),
          pattern="sign(x)", cost=5.4, bounded=True, breaks=_at_zero),
    _rule("clamp", "x, lo, hi", "lo + relu(x − lo) − relu(x − hi), relu(y) = y·Φ(y/w) + w·φ(y/w); "
          "as clamp(x, lo, hi) + kink(x − lo) − kink(x − hi), and a midpoint expansion "
          "for w ≫ hi − lo",
          original=og.clamp, call=CallMatch("clamp", uniform=(1, 2)), pattern="clamp(x, lo, hi)",
          samples=((0.0, 1.0), (-0.5, 0.7), (-3.0, 2.0), (1.0, 1.01)), cost=18.0, bounded=True,
          breaks=_at),
    _rule("min", "x, c", "x − relu(x − c) = min(x, c) − kink(x − c)", ref="min_", original=og.min_,
          call=CallMatch("min", uniform=(1,), commutes=True), pattern="min(x, c)",
          samples=((-1.0,), (0.0,), (2.5,)), cost=6.8, breaks=_at),
    _rule("max", "x, c", "c + relu(x − c) = max(x, c) + kink(x − c)", ref="max_", original=og.max_,
          call=CallMatch("max", uniform=(1,), commutes=True), pattern="max(x, c)",
          samples=((-1.0,), (0.0,), (2.5,)), cost=6.8, breaks=_at),
    _rule("smoothstep", "e0, e1, x", "t = (x − e0)/(e1 − e0) ~ N(m, s²), s = w/|e1 − e0|: "
          "P(t ≥ 1) + 3E[t²; 0 ≤ t < 1] − 2E[t³; 0 ≤ t < 1] from truncated normal "
          "moments; a centred "
          "step plus odd-moment corrections for s ≫ 1", smooth_arg=2, original=og.smoothstep,
          call=CallMatch("smoothstep", smooth=2, uniform=(0, 1)), pattern="smoothstep(e0, e1, x)",
          samples=((0.0, 1.0), (-0.5, 1.5), (2.0, -1.0), (0.3, 0.31)), cost=20.0, bounded=True,
          breaks=_at),
    _rule("cube", "x", "x³ + 3x·w²", original=og.cube, pattern="x * x * x; pow(x, 3.0)",
          call=CallMatch("pow", consts=((1, 3.0),), keep=(0,)), cost=1.3, breaks=_smooth),
    _rule("pow4", "x", "x⁴ + 6x²w² + 3w⁴", original=og.pow4, pattern="x * x * x * x; pow(x, 4.0)",
          call=CallMatch("pow", consts=((1, 4.0),), keep=(0,)), cost=1.2, breaks=_smooth),
    _rule("exp", "x", "e^{x + w²/2} (GLSL: w capped at 2, exponent at 80)", original=np.exp,
          call=CallMatch("exp"), pattern="exp(x)", cost=1.3, breaks=_smooth),
    _rule("tanh", "x", "Σ_k a_k·erf(c_k·x/√(1 + 2c_k²w²)), k ≤ 5: the exact convolution of the "
          "minimax fit tanh(x) ≈ Σ_k a_k·erf(c_k·x), so within the fit's error 1.4e-6 of E[tanh X]",
          original=np.tanh, call=CallMatch("tanh"), pattern="tanh(x)", exact=False,
          tolerance=2e-6, cost=8.4, bounded=True,
          # smooth, but a near-step at the scale of a wide kernel: quadrature splits at 0
          breaks=_at_zero),
    _rule("mix", "a, b, t", "mix(â, b̂, t): linear in a and b for constant t", helper=False,
          original=og.mix, pattern="mix(a, b, t)", samples=((1.0, 0.25), (-2.0, 0.7)), cost=1.0,
          breaks=lambda b, t: SMOOTH),
    _rule("pulse", "a, b, x", "Φ((x − a)/w) − Φ((x − b)/w)", smooth_arg=2, original=og.pulse,
          pattern="step(a, x) - step(b, x)", samples=((-1.0, 0.5), (0.2, 0.3), (2.0, 5.0)),
          cost=8.8, breaks=_at),
    # --- SDF combinators of two varying values (distance_moments.py: their variances) -------
    # After the one-varying min/max rows (which match first); `edge` makes the smoothed value
    # a − b, whose footprint is θ = sd(a − b): the correlation of a and b is in it.
    _rule("max2", "a, b", "E[max(A, B)] = E[B] + E[relu(A − B)] = max(a, b) + kink(a − b) with "
          "w = θ = sd(A − B) (Clark 1961: aΦ(α) + bΦ(−α) + θφ(α), α = (a − b)/θ), exact for "
          "Gaussian A − B", ref="max_", original=og.max_,
          call=CallMatch("max", smooth=0, edge=1, unchained=True), pattern="max(a, b)",
          samples=((-1.0,), (0.0,), (2.5,)), cost=6.8, breaks=_at),
    _rule("min2", "a, b", "E[min(A, B)] = E[A] − E[relu(A − B)] = min(a, b) − kink(a − b) with "
          "w = θ = sd(A − B), exact for Gaussian A − B", ref="min_", original=og.min_,
          call=CallMatch("min", smooth=0, edge=1, unchained=True), pattern="min(a, b)",
          samples=((-1.0,), (0.0,), (2.5,)), cost=6.8, breaks=_at),
    # distances: componentwise helpers; a vector argument's call is built from the squared
    # distance's moments (distance_sites.py), its width from the variance model
    Rule(name="length", helper="bl_length", params=("x",), smooth_arg=0, original=np.abs,
         reference=cf.abs_, derivative=cf.abs_dx, exact=True, cost=7.4,
         self_bounded=False, breaks=_at_zero, call=CallMatch("length"), pattern="length(x)",
         doc="float: the folded normal |x| + 2·kink(x); vector q: E[√D] by the gamma match of "
             "D = dot(q, q), √E[D]·r(E[D]²/Var D), r(k) = Γ(k + ½)/(Γ(k)√k), "
             "E[D] = Σ(m_i² + w_i²)"),
    Rule(name="distance", helper="bl_distance", params=("a", "b"), smooth_arg=0,
         original=df.distance_original, reference=df.distance, derivative=df.distance_dx,
         exact=True, cost=7.4, self_bounded=False, breaks=_at,
         call=CallMatch("distance", smooth=0, edge=1), pattern="distance(a, b)",
         samples=((-1.0,), (0.0,), (2.5,)),
         doc="lengtĥ(a − b) with w the footprint of a − b"),
    Rule(name="dot_self", helper="bl_dot_self", params=("x",), smooth_arg=0,
         original=df.dot_self_original, reference=df.dot_self, derivative=df.dot_self_dx,
         exact=True, cost=1.2, self_bounded=False, breaks=_smooth,
         call=CallMatch("dot", same=True, keep=(0,)), pattern="dot(x, x)",
         doc="E[dot(Q, Q)] = dot(q, q) + Σ w_i², exact for any distribution of q"),
    # --- composite patterns (patterns.py matches them before general composition) ----------
    _rule("pulsetrain", "x, c", "step(fract(x), c) = floor(x) − floor(x − c) = c − fract(x) + "
          "fract(x − c), c ∈ [0, 1]: c − fract̂(x, w) + fract̂(x − c, w)", original=og.pulsetrain,
          pattern="step(fract(x), c)", samples=((0.0,), (0.25,), (0.5,), (0.9,), (1.0,)),
          cost=24.0, breaks=_pulses),
    _rule("pulsetrain_upper", "x, c", "step(c, fract(x)) = 1 − step(fract(x), c) a.e.: "
          "1 − pulsetrain̂(x, c, w)", original=og.pulsetrain_upper, pattern="step(c, fract(x))",
          samples=((0.25,), (0.5,), (0.75,)), cost=24.0, breaks=_pulses),
    _rule("smoothstep_fract", "x, a, b", "smoothstep(a, b, fract(x)), 0 ≤ a < b ≤ 1: with "
          "t = fract(x), Σ_j smoothstep̂(a + j, b + j, t, w) − Φ((t − j − 1)/w) over the periods "
          "within 6w + 1 of t; above w = 0.75 the mean 1 − (a + b)/2 (first harmonic < 5e-6)",
          original=og.smoothstep_fract, pattern="smoothstep(a, b, fract(x))",
          samples=((0.0, 0.12), (0.55, 0.7), (0.2, 1.0), (0.0, 1.0)), cost=120.0,
          breaks=lambda a, b: Breaks((0.0, a, b), 1.0)),
    _rule("triangle", "x", "abs(fract(x) − ½): three smoothed kinks of |t|, t = fract(x) − ½, for "
          "small w; ¼ − Σ_{n odd} 2e^{−2π²n²w²} cos(2πnt)/(π²n²) above", original=og.triangle,
          pattern="abs(fract(x) - 0.5)", cost=20.0, breaks=lambda: Breaks((0.0,), 0.5)),
    _rule("fract_sq", "x", "fract(x)²: fract² − fract + 1/6 is continuous with kinks only, so "
          "u² + w² − Σ abŝ(u − m) + … near the centred u; 1/3 + Σ e^{−2π²n²w²}(cos 2πnx/(π²n²) − "
          "sin 2πnx/(πn)) above", original=og.fract_sq, pattern="fract(x) * fract(x)", cost=20.0,
          breaks=_unit),
    # fract³ and fract⁴: with fract and fract², the moments E[fract^k] of the variance model
    _rule("fract_cube", "x", "fract(x)³: near the centred u, E[X³] = u³ + 3uw² minus the truncated "
          "moments of D(y) = 3y² + 3y + 1 above the jump at 1, plus those below the "
          "jumps at 0 and −1; "
          "1/4 + Σ_{n≤3} e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx), (A_n, B_n) = 2(Re, −Im) "
          "∫_0^1 t³e^{−2πint} dt, above", original=og.fract_cube,
          pattern="fract(x) * fract(x) * fract(x)", cost=20.0, breaks=_unit),
    _rule("fract_pow4", "x", "fract(x)⁴: near the centred u, E[X⁴] = u⁴ + 6u²w² + 3w⁴ minus the "
          "truncated moments of D(y) = 4y³ + 6y² + 4y + 1 above the jump at 1, plus those below "
          "the jumps at 0 and −1; 1/5 + Σ_{n≤3} e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx), (A_n, "
          "B_n) = 2(Re, −Im) ∫_0^1 t⁴e^{−2πint} dt, above", original=og.fract_pow4,
          pattern="fract(x) * fract(x) * fract(x) * fract(x)", cost=21.0, breaks=_unit),
    # --- cheap forms: genes of the error–cost search only (search/budget.py), no exp --------
    # Picked per site by `RewriteOptions.site_fract` (variant "cheap"), never by matching and
    # never by default; their `cost` is a first estimate (the search prices them by real
    # SPIR-V counts).
    _rule("fract_cheap", "x", "the box of half-width h = min(√3·w, ½): "
          "a + J·(½ + (1 − J − 2a)/4h), u = fract(x), n = floor(u + h), J = n − floor(u − h) "
          "(the jumps inside), a = u − n; within 0.061 of the Gaussian's", original=og.fract,
          call=_FRACT, pattern="fract(x)",
          exact=False, kernel="periodic_box", variant_of="fract", cost=1.5, bounded=True,
          breaks=_unit),
    _rule("floor_cheap", "x", "x − fract_cheap(x, w)", original=np.floor, call=CallMatch("floor"),
          pattern="floor(x)", exact=False, kernel="periodic_box", variant_of="floor", cost=1.6,
          breaks=_unit),
    _rule("pulsetrain_cheap", "x, c", "the box of half-width h = clamp(√3·w, 10⁻³, ½): "
          "c + (S(u + h) − S(u − h))/2h, S(y) = min(f, c) − c·f, f = fract(y), u = fract(x); "
          "within 0.122 of the Gaussian's", original=og.pulsetrain, pattern="step(fract(x), c)",
          samples=((0.0,), (0.25,), (0.5,), (0.9,), (1.0,)), exact=False,
          kernel="periodic_box", variant_of="pulsetrain", cost=2.0, breaks=_pulses),
    _rule("step_cheap", "edge, x", "smoothstep(−√5·w, √5·w, x − edge): the Epanechnikov kernel "
          "of std w; within 0.032 of Φ", smooth_arg=1, original=og.step,
          call=CallMatch("step", smooth=1, edge=0), pattern="step(edge, x)",
          samples=((-1.3,), (0.0,), (0.5,), (2.5,)), exact=False, kernel="epanechnikov",
          variant_of="step", cost=1.2, bounded=True, breaks=_at),
    _rule("sign_cheap", "x", "2·smoothstep(−√5·w, √5·w, x) − 1; within 0.063 of erf",
          original=np.sign, call=CallMatch("sign"), pattern="sign(x)", exact=False,
          kernel="epanechnikov", variant_of="sign", cost=1.2, bounded=True, breaks=_at_zero),
    # the same exact convolutions as sin and cos, less bl_reduce2pi (7 of bl_sin's 10 ops): the
    # argument reaches the GPU's sin as the original's does (docs/builtins.md, "Cheap forms")
    _rule("sin_cheap", "x", "sin(x)·e^{−w²/2} with sin(x) unreduced, as the original's",
          ref="sin", original=np.sin, call=CallMatch("sin"), pattern="sin(x)", variant_of="sin",
          cost=1.2, bounded=True, breaks=_smooth),
    _rule("cos_cheap", "x", "cos(x)·e^{−w²/2} with cos(x) unreduced, as the original's",
          ref="cos", original=np.cos, call=CallMatch("cos"), pattern="cos(x)", variant_of="cos",
          cost=1.2, bounded=True, breaks=_smooth),
    _rule("smoothstep_cheap", "e0, e1, x", "smoothstep averaged over a box of half-width "
          "r = √3·w/|e1 − e0| in t = (x − e0)/(e1 − e0): (L·(c²(3 − 2c) + q²(1 − 2c)) + hi)/2r, "
          "hi and lo the box's parts above 1 and below 0, L = 2r − lo − hi, c = t + (lo − hi)/2, "
          "q = L/2; within 0.058 of the Gaussian's", smooth_arg=2, original=og.smoothstep,
          call=CallMatch("smoothstep", smooth=2, uniform=(0, 1)), pattern="smoothstep(e0, e1, x)",
          samples=((0.0, 1.0), (-0.5, 1.5), (2.0, -1.0), (0.3, 0.31)), exact=False, kernel="box",
          variant_of="smoothstep", cost=1.5, bounded=True, breaks=_at),
    _rule("smoothstep_fract_cheap", "x, a, b", "smoothstep(a, b, fract(x)) averaged over a box "
          "of half-width h = clamp(√3·w, 10⁻³, ½): (R(f₊) − R(f₋) + m·(n₊ − n₋))/2h, "
          "n± = ⌊u ± h⌋, f± = u ± h − n±, u = fract(x), m = 1 − (a + b)/2, "
          "R(f) = d·s³(1 − s/2) + max(f − b, 0), d = b − a, s = clamp((f − a)/d, 0, 1); "
          "within 0.122 of the Gaussian's (the pulse train's bound, as b − a → 0)",
          original=og.smoothstep_fract, pattern="smoothstep(a, b, fract(x))",
          samples=((0.0, 0.12), (0.55, 0.7), (0.2, 1.0), (0.0, 1.0)), exact=False,
          kernel="periodic_box", variant_of="smoothstep_fract", cost=3.0,
          breaks=lambda a, b: Breaks((0.0, a, b), 1.0)),
    # --- idioms of real shaders (idioms.py; docs/builtins.md, "Idioms of real shaders") -------
    idioms.idiom_rule(
        "smoothstep_edge", "e0, e1, x", "smoothstep(f + c0, f + c1, x) = S((x − e0)/(c1 − c0)) "
        "depends on x − e0 alone: the uniform-edge form with w the footprint of x − e0",
        ref="smoothstep", smooth_arg=2, original=og.smoothstep, pattern="smoothstep(e0, e1, x)",
        call=idioms.MovingEdges("smoothstep", smooth=2, edge=0,
                                example="smoothstep(p.y - 0.25, p.y + 0.25, p.x * 3.0)"),
        samples=((0.0, 1.0), (-0.5, 1.5), (2.0, -1.0), (0.3, 0.31)), cost=20.0, bounded=True,
        breaks=_at),
    idioms.idiom_rule(
        "smoothstep_aa", "e0, e1, x", "smoothstep(−k·fwidth(d), k·fwidth(d), d): the edges move "
        "only through screen derivatives, held over the pixel: the uniform-edge form of d",
        ref="smoothstep", smooth_arg=2, original=og.smoothstep, pattern="smoothstep(e0, e1, x)",
        call=idioms.ScreenEdges("smoothstep", smooth=2,
                                example="smoothstep(-fwidth(p.x), fwidth(p.x), p.x * 3.0)"),
        samples=((0.0, 1.0), (-0.5, 1.5), (2.0, -1.0), (0.3, 0.31)), cost=20.0, bounded=True,
        breaks=_at),
    idioms.idiom_rule(
        "pown", "x, n", "E[Xⁿ] = Mₙ, Mⱼ = x·Mⱼ₋₁ + (j − 1)w²·Mⱼ₋₂, M₀ = 1, M₁ = x (n = 5..8)",
        original=idioms.idiom_forms.pown_original, pattern="pow(x, n)",
        call=idioms.ConstExponent("pow", uniform=(1,), above=4.5, below=8.5, integer=True),
        samples=((5.0,), (6.0,), (8.0,)), cost=1.6, breaks=lambda n: SMOOTH),
    idioms.idiom_rule(
        "powp", "x, p", "E[max(X, 0)^p] ≈ Φ(z)·m₁^p·R^{p(p−1)/2}, z = x/w, m₁ = x + wλ, "
        "λ = φ(z)/Φ(z), R = 1 + (1 − λ(z + λ))/(z + λ)² (0 < p < 2, z clamped to [−3, 10⁶])",
        original=idioms.idiom_forms.powp_original, pattern="pow(x, p)", exact=False,
        tolerance=3e-2, call=idioms.ConstExponent("pow", uniform=(1,), above=0.0,
                                                   below=2.0),
        samples=((0.5,), (0.25,), (1.5,), (1.0 / 2.2,)), cost=6.2,
        breaks=lambda p: _at_zero()),
    idioms.idiom_rule(
        "sqrt", "x", "powp̂(x, ½, w); not for sums of squares (distances)",
        original=idioms.idiom_forms.sqrt_original, pattern="sqrt(x)", exact=False,
        tolerance=3e-2, call=idioms.NotADistance("sqrt"), cost=18.0, breaks=_at_zero),
    # --- polar coordinates and mixes (polar.py; docs/builtins.md, "Polar coordinates and mixes")
    # after `mix` (linear, no call): a varying weight on varying colours is a product
    idioms.idiom_rule(
        "mix_weight", "a, b, t", "mix(â, b̂, t̂) + Cov(t, b − a): a + t(b − a) is a product where "
        "t and a or b vary; the covariance to first order from the band-limited slopes",
        helper=False, smooth_arg=2, original=og.mix, pattern="mix(a, b, t)", exact=False,
        call=idioms.VaryingWeight("mix", smooth=2, example="mix(p.y, p.y * 2.0, p.x * 3.0)"),
        samples=((1.0, 0.25), (-2.0, 0.7)), cost=1.0, breaks=lambda a, b: SMOOTH),
)

RULES_BY_NAME: Mapping[str, Rule] = MappingProxyType({r.name: r for r in RULES})
# the exact theta-series fract: the best accuracy at a cost between fract2 and fract1
DEFAULT_FRACT = "fract"
_MATCHING = tuple(r for r in RULES if r.call is not None and r.variant_of is None)


def rule(name: str) -> Rule:
    """The rule called `name` (`KeyError` naming the known ones otherwise)."""
    try:
        return RULES_BY_NAME[name]
    except KeyError:
        raise KeyError(f"no rule {name!r}; known: {', '.join(RULES_BY_NAME)}") from None


def rules_for_builtin(builtin: str) -> tuple[Rule, ...]:
    """Every rule replacing calls of GLSL built-in `builtin` (variants included)."""
    return tuple(r for r in RULES if r.builtin == builtin)


def helpers() -> tuple[str, ...]:
    """Every helper the table names, values and derivatives."""
    return tuple(h for r in RULES if r.helper for h in (r.helper, r.derivative_helper) if h)


def match_call(node: Node, varies: Varies, table1_only: bool = False) -> Matched | None:
    """The first rule that band-limits this call node (what the site carries), or None."""
    if node.op != Op.CALL or node.type.scalar != "float":
        return None
    for r in _MATCHING:
        if r.builtin != node.attr or (table1_only and not r.table1):
            continue
        assert r.call is not None
        found = r.call.positions(node.args, varies)
        if found is not None:
            smooth, order = found
            matched = Matched(r, smooth, order, node.args[smooth])
            return Matched(r, smooth, order, matched.smoothed_of(node.args))
    return None


def table_rule(name: str, fract_variant: str | None = None) -> Rule:
    """The record for a site's rule name; `fract` picks the chosen variant, and so does any
    rule with a record of that variant (`floor_cheap`: the search's per-site forms)."""
    fract_variant = helper_form(fract_variant)
    if name == "fract" and fract_variant:
        name = f"fract_{fract_variant}"
    elif fract_variant:
        variant = RULES_BY_NAME.get(f"{name}_{fract_variant}")
        if variant is not None and variant.variant_of == name:
            return variant
    return RULES_BY_NAME[name]


def variants_of(name: str) -> tuple[str, ...]:
    """The variant names of rule `name` (`("fourier", "box", "tent", "cheap")` for fract)."""
    return tuple(r.name[len(name) + 1:] for r in RULES if r.variant_of == name)


def helper_name(name: str, fract_variant: str | None = None) -> str:
    """`bl_floor` for rule `floor`; `fract` picks the variant (`bl_fract_box`, ...)."""
    helper = table_rule(name, fract_variant).helper
    if helper is None:
        raise ValueError(f"rule {name!r} is linear and has no helper")
    return helper


def is_exact(name: str, fract_variant: str | None = None) -> bool:
    return name in RULES_BY_NAME and table_rule(name, fract_variant).exact


def in_table1(name: str) -> bool:
    return name in RULES_BY_NAME and RULES_BY_NAME[name].table1
