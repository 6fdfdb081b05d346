"""The rule table: one frozen record per band-limited built-in or composite pattern.

A rule says what a call (or matched pattern) becomes: the GLSL helper `bl_NAME(params…, w)`,
its numpy reference (`closed_forms`, `periodic_forms`) and derivative, whether it is an exact
Gaussian convolution, its measured cost and the paper's spacing rule for its result. Adding a
built-in = one record here, one `.glsl` file per helper and one row in the tests.

Conventions every rule follows:

- `params` are the GLSL arguments in order; `smooth_arg` indexes the one that carries the
  footprint; `w` (its Gaussian standard deviation, type T) comes last. The rule is exact only
  when the `uniform_params` are uniform over the image (constants or uniforms) and the smooth
  argument is affine in the spatial input; `step(edge, x)` is the exception, exact for any
  affine `x − edge` with w its footprint.
- `spacing` is the static rule of the paper's §4.2 for the result's sample spacing:
  `"arg"` — the smooth argument's (a call whose other inputs are uniform: the paper's
  "average of the non-zero input spacings" reduces to it); `"average"` — the average of the
  non-zero spacings of all arguments (step with varying edge, mix); `"product"` — powers
  written as products, where §4.2 multiplies the factors' spacings.
- `kernel` is the kernel the reference convolves with: `"gaussian"` (exact rules and the
  truncated Fourier `fract`), `"box"` or `"tent"` (the paper's fract2, fract3). `tolerance` is
  the reference's max abs error against numerical convolution with that kernel.
- `cost` is the helper's GPU time relative to the plain built-in (or the original pattern),
  measured by `scripts/bench_helpers.py` on llvmpipe and rounded (docs/builtins.md has the
  table); 1.0 for linear rules, which need no helper.
- `helper is None` marks a linear rule: the band-limited value is the original applied to
  the band-limited arguments (identity, mix with constant t).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

import numpy as np

from bandlimit.rewrite import closed_forms as cf
from bandlimit.rewrite import originals as og
from bandlimit.rewrite import periodic_forms as pf

Kernel = Literal["gaussian", "box", "tent"]
Spacing = Literal["arg", "average", "product"]
NumpyFn = Callable[..., np.ndarray]


@dataclass(frozen=True, slots=True)
class Rule:
    name: str
    helper: str | None  # GLSL helper name; None for linear rules
    params: tuple[str, ...]  # GLSL arguments in order (w is appended to the helper's)
    smooth_arg: int  # index of the band-limited argument in `params`
    original: NumpyFn  # the original function, `params` order
    reference: NumpyFn  # the band-limited value, (*params, w)
    derivative: NumpyFn  # d reference / d params[smooth_arg], (*params, w)
    exact: bool  # exact Gaussian convolution (True) or an approximation
    cost: float
    spacing: Spacing
    doc: str  # the closed form, in words and symbols
    builtin: str | None = None  # the GLSL built-in called with `params`; None for patterns
    pattern: str = ""  # the GLSL expression(s) the rule replaces, alternatives separated by "; "
    uniform_params: tuple[str, ...] = ()  # must be uniform over the image for exactness
    kernel: Kernel = "gaussian"
    tolerance: float = 1e-4
    table1: bool = False  # in the paper's Table 1
    variant_of: str | None = None  # "fract" for its alternative variants
    samples: tuple[tuple[float, ...], ...] = ((),)  # typical values of the other params (tests, bench)

    @property
    def derivative_helper(self) -> str | None:
        return f"{self.helper}_dx" if self.helper else None

    @property
    def arity(self) -> int:
        return len(self.params)


_PERIODIC = frozenset(n for n, v in vars(pf).items()
                      if callable(v) and getattr(v, "__module__", None) == pf.__name__)


def _rule(name: str, params: str, doc: str, original: NumpyFn, *, ref: str | None = None,
          helper: bool = True, smooth_arg: int = 0, exact: bool = True, spacing: Spacing = "arg",
          builtin: str | None = None, pattern: str = "", uniform_params: tuple[str, ...] = (),
          kernel: Kernel = "gaussian", tolerance: float = 1e-4, table1: bool = False,
          variant_of: str | None = None, samples: tuple[tuple[float, ...], ...] = ((),)) -> Rule:
    """A rule whose numpy functions are `NAME` and `NAME_dx` of `periodic_forms` or
    `closed_forms` (`ref` names them otherwise)."""
    key = ref or name
    module = pf if key in _PERIODIC else cf
    return Rule(
        name=name, helper=f"bl_{name}" if helper else None,
        params=tuple(p.strip() for p in params.split(",")), smooth_arg=smooth_arg,
        original=original, reference=getattr(module, key), derivative=getattr(module, f"{key.rstrip('_')}_dx"),
        exact=exact, cost=_COST.get(name, 1.0), spacing=spacing, doc=doc, builtin=builtin,
        pattern=pattern, uniform_params=uniform_params, kernel=kernel, tolerance=tolerance,
        table1=table1, variant_of=variant_of, samples=samples,
    )


# Measured by scripts/bench_helpers.py (llvmpipe, 256×256, 64 calls per pixel, w log-spread over
# [1e-3, 1]): helper frame time over the plain pattern's, two significant digits (±20% run to run).
_COST: dict[str, float] = {
    "square": 1.2, "fract": 16.0, "fract_fourier": 140.0, "fract_box": 1.9, "fract_tent": 5.0,
    "abs": 7.4, "floor": 17.0, "ceil": 16.0, "cos": 2.0, "sin": 1.8, "saturate": 19.0, "step": 5.3,
    "trunc": 20.0, "round": 16.0, "mod": 16.0, "sign": 5.4, "clamp": 18.0, "min": 6.8, "max": 6.8,
    "smoothstep": 20.0, "cube": 1.3, "pow4": 1.2, "exp": 1.3, "pulse": 8.8, "pulsetrain": 24.0,
    "pulsetrain_upper": 24.0, "triangle": 20.0, "fract_sq": 20.0, "fract_cube": 20.0,
    "fract_pow4": 21.0,
}


RULES: tuple[Rule, ...] = (
    # --- Table 1 ---------------------------------------------------------------------------
    _rule("x", "x", "x ↦ x: the kernel has mean x", ref="identity", helper=False,
          original=og.identity, pattern="x", table1=True),
    _rule("square", "x", "x² + w²", original=og.square, builtin=None, pattern="x * x; pow(x, 2.0)",
          spacing="product", table1=True),
    _rule("fract", "x", "exact Gaussian: the theta series u + 1 − Φ(u/w) − Φ((u−1)/w) for "
          "w < 0.18, ½ − Σ_{n≤4} e^{−2π²n²w²} sin(2πnx)/(πn) above (u = fract(x))",
          original=og.fract, builtin="fract", pattern="fract(x)", table1=True),
    _rule("fract_fourier", "x", "fract1: ½ − Σ_{n≤N} e^{−2π²n²w²} sin(2πnx)/(πn), N = ⌈0.45/w⌉ "
          "(tail ≤ E1(4)/2π ≈ 6e-4), fract(x) where N > 512", original=og.fract,
          builtin="fract", pattern="fract(x)", exact=False, tolerance=1e-3, table1=True,
          variant_of="fract"),
    _rule("fract_box", "x", "fract2: the box of width √12·w, (F(x + √3w) − F(x − √3w))/(√12·w), "
          "F(y) = (floor(y) + fract(y)²)/2", original=og.fract, builtin="fract",
          pattern="fract(x)", exact=False, kernel="box", table1=True, variant_of="fract"),
    _rule("fract_tent", "x", "fract3: the tent of half-width h = √6·w, (G(x+h) − 2G(x) + G(x−h))/h², "
          "G(y) = (3y² + 2f³ − 3f² + f − y)/12, f = fract(y)", original=og.fract, builtin="fract",
          pattern="fract(x)", exact=False, kernel="tent", table1=True, variant_of="fract"),
    _rule("abs", "x", "x·erf(x/(w√2)) + w√(2/π)·e^{−x²/2w²} = |x| + 2·kink(x)", ref="abs_",
          original=np.abs, builtin="abs", pattern="abs(x)", table1=True),
    _rule("floor", "x", "x − fract̂(x, w)", original=np.floor, builtin="floor", pattern="floor(x)",
          table1=True),
    _rule("ceil", "x", "floor̂(x, w) + 1", original=np.ceil, builtin="ceil", pattern="ceil(x)",
          table1=True),
    _rule("cos", "x", "cos(x)·e^{−w²/2}; cos(k·u + b) is the same with x = k·u + b, w = |k|·w_u",
          original=np.cos, builtin="cos", pattern="cos(x)", table1=True),
    _rule("sin", "x", "sin(x)·e^{−w²/2}; sin(k·u + b) is the same with x = k·u + b, w = |k|·w_u",
          original=np.sin, builtin="sin", pattern="sin(x)", table1=True),
    _rule("saturate", "x", "½(x·erf(x/(w√2)) − (x−1)·erf((x−1)/(w√2)) + w√(2/π)(e^{−x²/2w²} − "
          "e^{−(x−1)²/2w²}) + 1) = clamp(x, 0, 1) + kink(x) − kink(x − 1)", original=og.saturate,
          pattern="clamp(x, 0.0, 1.0)", table1=True),
    _rule("step", "edge, x", "Φ((x − edge)/w) = ½(1 + erf((x − edge)/(w√2))); exact for varying "
          "edge with w the footprint of x − edge", smooth_arg=1, original=og.step, builtin="step",
          pattern="step(edge, x)", spacing="average", table1=True,
          samples=((-1.3,), (0.0,), (0.5,), (2.5,))),
    _rule("trunc", "x", "floor̂(x, w) + 1 − step̂(0, x, w)", original=np.trunc, builtin="trunc",
          pattern="trunc(x)", table1=True),
    # --- beyond the paper ------------------------------------------------------------------
    _rule("round", "x", "floor̂(x + ½, w)", ref="round_", original=og.round_, builtin="round",
          pattern="round(x)"),
    _rule("mod", "x, c", "c·fract̂(x/c, w/|c|)", original=og.mod, builtin="mod", pattern="mod(x, c)",
          uniform_params=("c",), samples=((1.0,), (2.5,), (0.3,), (-1.5,))),
    _rule("sign", "x", "erf(x/(w√2)) = 2Φ(x/w) − 1", original=np.sign, builtin="sign",
          pattern="sign(x)"),
    _rule("clamp", "x, lo, hi", "lo + relu(x − lo) − relu(x − hi), relu(y) = y·Φ(y/w) + w·φ(y/w); "
          "as clamp(x, lo, hi) + kink(x − lo) − kink(x − hi), and a midpoint expansion for w ≫ hi − lo",
          original=og.clamp, builtin="clamp", pattern="clamp(x, lo, hi)", uniform_params=("lo", "hi"),
          samples=((0.0, 1.0), (-0.5, 0.7), (-3.0, 2.0), (1.0, 1.01))),
    _rule("min", "x, c", "x − relu(x − c) = min(x, c) − kink(x − c)", ref="min_", original=og.min_,
          builtin="min", pattern="min(x, c)", uniform_params=("c",), samples=((-1.0,), (0.0,), (2.5,))),
    _rule("max", "x, c", "c + relu(x − c) = max(x, c) + kink(x − c)", ref="max_", original=og.max_,
          builtin="max", pattern="max(x, c)", uniform_params=("c",), samples=((-1.0,), (0.0,), (2.5,))),
    _rule("smoothstep", "e0, e1, x", "t = (x − e0)/(e1 − e0) ~ N(m, s²), s = w/|e1 − e0|: "
          "P(t ≥ 1) + 3E[t²; 0 ≤ t < 1] − 2E[t³; 0 ≤ t < 1] from truncated normal moments; a centred "
          "step plus odd-moment corrections for s ≫ 1", smooth_arg=2, original=og.smoothstep,
          builtin="smoothstep", pattern="smoothstep(e0, e1, x)", uniform_params=("e0", "e1"),
          samples=((0.0, 1.0), (-0.5, 1.5), (2.0, -1.0), (0.3, 0.31))),
    _rule("cube", "x", "x³ + 3x·w²", original=og.cube, pattern="x * x * x; pow(x, 3.0)",
          spacing="product"),
    _rule("pow4", "x", "x⁴ + 6x²w² + 3w⁴", original=og.pow4, pattern="x * x * x * x; pow(x, 4.0)",
          spacing="product"),
    _rule("exp", "x", "e^{x + w²/2} (exponent capped at 80 in GLSL)", original=np.exp, builtin="exp",
          pattern="exp(x)"),
    _rule("mix", "a, b, t", "mix(â, b̂, t): linear in a and b for constant t", helper=False,
          original=og.mix, builtin="mix", pattern="mix(a, b, t)", uniform_params=("t",),
          spacing="average", samples=((1.0, 0.25), (-2.0, 0.7))),
    _rule("pulse", "a, b, x", "Φ((x − a)/w) − Φ((x − b)/w)", smooth_arg=2, original=og.pulse,
          pattern="step(a, x) - step(b, x)", uniform_params=("a", "b"),
          samples=((-1.0, 0.5), (0.2, 0.3), (2.0, 5.0))),
    # --- composite patterns (the compiler matches them before general composition) --------
    _rule("pulsetrain", "x, c", "step(fract(x), c) = floor(x) − floor(x − c) = c − fract(x) + "
          "fract(x − c), c ∈ [0, 1]: c − fract̂(x, w) + fract̂(x − c, w)", original=og.pulsetrain,
          pattern="step(fract(x), c)", uniform_params=("c",),
          samples=((0.0,), (0.25,), (0.5,), (0.9,), (1.0,))),
    _rule("pulsetrain_upper", "x, c", "step(c, fract(x)) = 1 − step(fract(x), c) a.e.: "
          "1 − pulsetrain̂(x, c, w)", original=og.pulsetrain_upper, pattern="step(c, fract(x))",
          uniform_params=("c",), samples=((0.25,), (0.5,), (0.75,))),
    _rule("triangle", "x", "abs(fract(x) − ½): three smoothed kinks of |t|, t = fract(x) − ½, for "
          "small w; ¼ − Σ_{n odd} 2e^{−2π²n²w²} cos(2πnt)/(π²n²) above", original=og.triangle,
          pattern="abs(fract(x) - 0.5)"),
    _rule("fract_sq", "x", "fract(x)²: fract² − fract + 1/6 is continuous with kinks only, so "
          "u² + w² − Σ abŝ(u − m) + … near the centred u; 1/3 + Σ e^{−2π²n²w²}(cos 2πnx/(π²n²) − "
          "sin 2πnx/(πn)) above", original=og.fract_sq, pattern="fract(x) * fract(x)"),
    # fract³ and fract⁴: with fract and fract², the moments E[fract^k] of the variance model
    _rule("fract_cube", "x", "fract(x)³: near the centred u, E[X³] = u³ + 3uw² minus the truncated "
          "moments of D(y) = 3y² + 3y + 1 above the jump at 1, plus those below the jumps at 0 and −1; "
          "1/4 + Σ_{n≤3} e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx), (A_n, B_n) = 2(Re, −Im) "
          "∫_0^1 t³e^{−2πint} dt, above", original=og.fract_cube, pattern="fract(x) * fract(x) * fract(x)"),
    _rule("fract_pow4", "x", "fract(x)⁴: near the centred u, E[X⁴] = u⁴ + 6u²w² + 3w⁴ minus the "
          "truncated moments of D(y) = 4y³ + 6y² + 4y + 1 above the jump at 1, plus those below the "
          "jumps at 0 and −1; 1/5 + Σ_{n≤3} e^{−2π²n²w²}(A_n cos 2πnx + B_n sin 2πnx), (A_n, B_n) = "
          "2(Re, −Im) ∫_0^1 t⁴e^{−2πint} dt, above", original=og.fract_pow4,
          pattern="fract(x) * fract(x) * fract(x) * fract(x)"),
)

RULES_BY_NAME: Mapping[str, Rule] = MappingProxyType({r.name: r for r in RULES})
DEFAULT_FRACT = "fract"  # the exact theta-series fract: the best accuracy at a cost between fract2 and fract1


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
