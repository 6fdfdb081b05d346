"""How the idioms of real shaders are matched as calls: the antialiasing `smoothstep` whose edges
move with the pixel (the Book of Shaders' `plot`, polar shapes), and `pow`/`sqrt` of a varying
base. The rule records themselves are rows of `rules.py`; docs/builtins.md ("Idioms of real
shaders") derives their values.

`smoothstep(e0, e1, x)` depends on `x − e0` alone when the gap `e1 − e0` is the same at every
pixel: `S((x − e0)/(e1 − e0))`. Then its Gaussian average is `bl_smoothstep` with `w` the
footprint of `x − e0` (the same shift-invariance that makes `step(edge, x)` exact for a varying
edge). Edges that both move as `f + c0`, `f + c1` (`smoothstep(pct − 0.02, pct, st.y)`,
`smoothstep(f, f + 0.02, r)`) have that gap; the shader's own narrow transition is widened by
the kernel once, rather than the edge's variation being ignored.

The hand-written antialiasing step, `smoothstep(-fwidth(d), fwidth(d), d)` (or `±k·fwidth`,
`length(vec2(dFdx(d), dFdy(d)))`), has edges that move only through screen derivatives: the
hardware's, which are the same at one sample per pixel and in the supersampled ground truth, and
constant across a pixel for an affine `d`. Those edges are held, and the call is the
uniform-edge smoothstep of `d` with `d`'s own footprint: the shader's ramp widened once by the
kernel.

`pow(x, c)` with a constant exponent is an integer power (5..8; 2..4 are `square`, `cube`,
`pow4`) or a fractional one (0 < c < 2); `sqrt(x)` is the fractional power ½ unless its argument
is a sum of squares (a distance: the distance rules' and the variance model's, `moments.py`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.ops import Op
from bandlimit.rewrite import closed_forms, idiom_forms
from bandlimit.rewrite.rule import Breaks, CallMatch, NumpyFn, Rule, Varies
from bandlimit.rewrite.spelling import affine


def constant_gap(e0: Node, e1: Node) -> float | None:
    """`e1 − e0` when both are the same expression plus constants (`f − 0.02`, `f`), or None."""
    b0, k0, m0 = affine(e0)
    b1, k1, m1 = affine(e1)
    if b0 != b1 or k0 != k1:
        return None
    return m1 - m0


@dataclass(frozen=True, slots=True)
class MovingEdges(CallMatch):
    """`smoothstep(e0, e1, x)` whose edges vary with a constant, nonzero gap: the smoothed value
    is `x − e0` (`edge` = 0). Uniform edges are the plain `smoothstep` rule's (it comes first);
    `example` is a call this match accepts (the rule-completeness test writes it)."""

    example: str = ""

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        if len(args) != 3 or not (varies(args[0]) or varies(args[1])):
            return None
        gap = constant_gap(args[0], args[1])
        if gap is None or gap == 0.0:
            return None
        return self.smooth, (0, 1, 2)


@dataclass(frozen=True, slots=True)
class ConstExponent(CallMatch):
    """`pow(x, c)`, x varying, c a constant in (`above`, `below`), an integer if `integer`."""

    above: float = 0.0
    below: float = 2.0
    integer: bool = False

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        c = ir.splat_value(args[1]) if len(args) == 2 else None
        if c is None or not varies(args[0]) or not self.above < c < self.below:
            return None
        if (c == round(c)) != self.integer:
            return None
        return 0, (0, 1)


def _sum_of_squares(n: Node) -> bool:
    """`a*a + b*b …` or `dot(a, a)`: a squared distance."""
    if n.op in (Op.ADD, Op.SUB):
        return all(_sum_of_squares(a) for a in n.args)
    if n.op == Op.MUL:
        return n.args[0] == n.args[1]
    return n.op == Op.CALL and n.attr == "dot" and n.args[0] == n.args[1]


@dataclass(frozen=True, slots=True)
class NotADistance(CallMatch):
    """`sqrt(x)` of a varying x that is no sum of squares."""

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        if len(args) != 1 or not varies(args[0]) or _sum_of_squares(args[0]):
            return None
        return 0, (0,)


@dataclass(frozen=True, slots=True)
class VaryingWeight(CallMatch):
    """`mix(a, b, t)` whose weight `t` varies and whose `a` or `b` varies too: a product, whose
    mean needs the covariance of `t` and `b − a` (`polar.py` builds it). With uniform `a`, `b` the
    mix is linear in `t` and composes exactly (no site). `example` is a call this match accepts."""

    example: str = ""

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        if len(args) != 3 or args[2].type.scalar != "float" or not varies(args[2]) \
                or not (varies(args[0]) or varies(args[1])):
            return None
        return 2, (0, 1, 2)


_SCREEN_DERIVATIVES = frozenset({"dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse",
                                 "dFdyCoarse", "fwidthFine", "fwidthCoarse"})


def screen_derivative_only(n: Node) -> bool:
    """Whether every path from `n` to the spatial input passes through a screen derivative
    (`fwidth(d)`, `0.7 * length(vec2(dFdx(d), dFdy(d)))`): constant across a pixel to first
    order, and the same at one sample per pixel as under supersampling."""
    seen: dict[Node, bool] = {}
    stack = [n]
    while stack:  # post-order without recursion (expressions can be deep)
        m = stack[-1]
        if m in seen:
            stack.pop()
            continue
        if m.op == Op.CALL and m.attr in _SCREEN_DERIVATIVES:
            seen[m] = True
        elif m.op == Op.INPUT:
            seen[m] = False
        elif all(a in seen for a in m.args):
            seen[m] = all(seen[a] for a in m.args)
        else:
            stack.extend(a for a in m.args if a not in seen)
            continue
        stack.pop()
    return seen[n]


@dataclass(frozen=True, slots=True)
class ScreenEdges(CallMatch):
    """`smoothstep(e0, e1, x)` whose varying edges depend on the input only through screen
    derivatives (`screen_derivative_only`): the edges are held over the pixel and `x` is
    smoothed with its own footprint. `example` is a call this match accepts."""

    example: str = ""

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        if len(args) != 3 or not varies(args[2]) or not (varies(args[0]) or varies(args[1])):
            return None
        if not all(screen_derivative_only(e) for e in args[:2] if varies(e)):
            return None
        return self.smooth, (0, 1, 2)


def idiom_rule(name: str, params: str, doc: str, original: NumpyFn, *, cost: float,
               breaks: Callable[..., Breaks], call: CallMatch, pattern: str,
               ref: str | None = None, smooth_arg: int = 0, exact: bool = True,
               bounded: bool = False, tolerance: float = 1e-4, helper: bool = True,
               samples: tuple[tuple[float, ...], ...] = ((),)) -> Rule:
    """A rule of this module's idioms: its reference and derivative are `NAME`, `NAME_dx` of
    `idiom_forms` (or of `closed_forms`, where `ref` names a function there). `helper=False`:
    no GLSL helper, the rewrite builds the form (`polar.py`'s mix)."""
    key = ref or name
    module = idiom_forms if hasattr(idiom_forms, key) else closed_forms
    return Rule(name=name, helper=f"bl_{name}" if helper else None,
                params=tuple(p.strip() for p in params.split(",")),
                smooth_arg=smooth_arg, original=original, reference=getattr(module, key),
                derivative=getattr(module, f"{key}_dx"), exact=exact, cost=cost,
                self_bounded=bounded, breaks=breaks, doc=doc, call=call, pattern=pattern,
                tolerance=tolerance, samples=samples)
