"""The record types of the rule table (`rules.py`): a rule, how it matches a call, where its
original breaks, and what a match found.

A `Rule` is everything the compiler and the tests know about one band-limited built-in or
composite form; `CallMatch` is the data that decides which GLSL calls it replaces; `Matched` is
the result of that decision at one call node, which the candidate site carries to the rewrite
(nothing matches twice). `Breaks` are the original's kinks and jumps: the numerical
convolution of the reference tests splits its quadrature there.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

import bandlimit.ir as ir
from bandlimit.ir import Node
from bandlimit.ir.ops import Op

if TYPE_CHECKING:
    from bandlimit.rewrite.patterns import PatternMatch

# periodic_box: the box of half-width min(√3·w, period/2); epanechnikov: 3/(4a)·(1 − (t/a)²) on
# [−a, a], a = √5·w (the cheap forms, rules.py)
Kernel = Literal["gaussian", "box", "tent", "periodic_box", "epanechnikov"]
NumpyFn = Callable[..., np.ndarray]
Varies = Callable[[Node], bool]


@dataclass(frozen=True, slots=True)
class Breaks:
    """Where the original has kinks or jumps (or turns too fast for Gauss–Hermite quadrature
    under a wide kernel): `points`, repeated with `period` if given."""

    points: tuple[float, ...] = ()
    period: float | None = None

    def within(self, lo: float, hi: float) -> np.ndarray:
        if self.period is None:
            pts = np.array(self.points, dtype=np.float64)
        else:
            k = np.arange(np.floor(lo / self.period) - 1, np.ceil(hi / self.period) + 2)
            pts = (k[:, None] * self.period + np.array(self.points)[None, :]).ravel()
        return pts[(pts > lo) & (pts < hi)]

    def any_within(self, lo: float, hi: float) -> bool:
        """Whether a break lies in (lo, hi), without listing the breaks of a range that spans
        billions of periods (`within` would allocate them all: a fuzzed `1e30 * x`)."""
        if self.period is not None and self.points and hi - lo > self.period:
            return True  # every period holds each of its points
        return len(self.within(lo, hi)) > 0

    @property
    def smooth(self) -> bool:
        return not self.points


SMOOTH = Breaks()
UNIT = Breaks((0.0,), 1.0)  # fract and everything built on it: a jump or kink at every integer


@dataclass(frozen=True, slots=True)
class CallMatch:
    """Which calls of GLSL built-in `builtin` a rule replaces, by argument position in the call:
    the argument at `smooth` must vary over the image, those at `uniform` must not, those in
    `consts` must be these constants; the helper takes the arguments at `keep` (all: None).

    `edge` (step): the smoothed value is `args[smooth] − args[edge]` and either may vary.
    `commutes` (min, max): exactly one of the two arguments varies; it is the smoothed one and
    goes first to the helper. `same` (dot(q, q)): the first two arguments are one node.
    `unchained` (min/max of two varying values): neither argument is itself a call of the same
    built-in — a running minimum over cells (Voronoi) is no pair of SDFs, and smoothing each
    link of it measured worse (corpus `voronoi_manhattan`)."""

    builtin: str
    smooth: int = 0
    uniform: tuple[int, ...] = ()
    consts: tuple[tuple[int, float], ...] = ()
    keep: tuple[int, ...] | None = None
    edge: int | None = None
    commutes: bool = False
    same: bool = False
    unchained: bool = False

    def positions(self, args: Sequence[Node], varies: Varies) -> tuple[int, tuple[int, ...]] | None:
        """(the smoothed argument's position, the helper's argument positions), or None when
        the call does not match."""
        order = tuple(range(len(args))) if self.keep is None else self.keep
        if self.same and args[0] != args[1]:
            return None
        if self.unchained and any(a.op == Op.CALL and a.attr == self.builtin for a in args[:2]):
            return None
        if self.commutes:
            if varies(args[0]) == varies(args[1]):
                return None
            first = 0 if varies(args[0]) else 1
            return first, (first, 1 - first)
        if self.edge is not None:
            moving = varies(args[self.smooth]) or varies(args[self.edge])
            return (self.smooth, order) if moving else None
        if not varies(args[self.smooth]) or any(varies(args[i]) for i in self.uniform):
            return None
        if any(ir.splat_value(args[i]) != value for i, value in self.consts):
            return None
        return self.smooth, order


@dataclass(frozen=True, slots=True)
class Rule:
    """One band-limited built-in or composite form (the conventions are `rules.py`'s)."""

    name: str
    helper: str | None  # GLSL helper name; None for linear rules
    params: tuple[str, ...]  # the helper's arguments in order (w is appended)
    smooth_arg: int  # index of the band-limited argument in `params`
    original: NumpyFn  # the original function, `params` order
    reference: NumpyFn  # the band-limited value, (*params, w)
    derivative: NumpyFn  # d reference / d params[smooth_arg], (*params, w)
    exact: bool  # exact Gaussian convolution (True) or an approximation
    cost: float  # helper time over the plain built-in's (scripts/bench_helpers.py)
    self_bounded: bool  # the helper stays within the original's range (no clamp after it)
    breaks: Callable[..., Breaks]  # the original's kinks and jumps, given the other params
    doc: str  # the closed form, in words and symbols
    call: CallMatch | None = None  # the calls it replaces; None for patterns and product forms
    pattern: str = ""  # the plain GLSL it replaces ("; "-separated; the cost script's baseline)
    kernel: Kernel = "gaussian"
    tolerance: float = 1e-4  # the reference's max abs error against numerical convolution
    table1: bool = False  # in the paper's Table 1
    variant_of: str | None = None  # "fract" for its alternative variants (chosen by option)
    samples: tuple[tuple[float, ...], ...] = ((),)  # typical values of the other params

    @property
    def derivative_helper(self) -> str | None:
        return f"{self.helper}_dx" if self.helper else None

    @property
    def arity(self) -> int:
        return len(self.params)

    @property
    def builtin(self) -> str | None:
        return self.call.builtin if self.call is not None else None


@dataclass(frozen=True, slots=True)
class Matched:
    """What a call site matched: its rule, the positions of the smoothed argument (and of the
    edge it is taken against) and of the helper's arguments, the original smoothed argument
    (whose footprint is the site's `w`), and the composite pattern at the site, if any."""

    rule: Rule
    smooth: int
    order: tuple[int, ...]
    smoothed: Node
    pattern: PatternMatch | None = None

    @property
    def name(self) -> str:
        return self.rule.name

    def smoothed_of(self, args: Sequence[Node]) -> Node:
        """The smoothed argument over `args` (the call's original or rewritten arguments)."""
        call = self.rule.call
        if call is None or call.edge is None:
            return args[self.smooth]
        edge, x = args[call.edge], args[self.smooth]
        return ir.sub(x, edge) if edge.type == x.type or edge.type.is_scalar else x

    def helper_args(self, args: Sequence[Node]) -> tuple[Node, ...]:
        return tuple(args[i] for i in self.order)
