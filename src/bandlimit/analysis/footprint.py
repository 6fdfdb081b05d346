"""Footprints: the Gaussian standard deviation `w` of any expression under the pixel kernel.

The pixel kernel is a Gaussian of σ pixels in screen space. Mapped through the shader's input,
an argument `a(p)` that is locally affine has standard deviation `σ·|∇a|`, with `∇a` its
screen-space gradient (`∂a/∂x`, `∂a/∂y`). Two models (DESIGN §3):

- `jacobian` (default): `w = σ·sqrt((∂a/∂x)² + (∂a/∂y)²)` from forward-mode derivatives
  (`derivatives.py`) seeded with the explicit `dpdx`, `dpdy` of the input; no hardware
  derivatives are needed.
- `paper`: Dorn et al. §3.2 and §4.2: axis-aligned widths of the input components,
  `w_s = |∂s/∂x| + |∂s/∂y|`, and a static dataflow estimate per node: sums for ±, |c|·w for
  products/quotients with a constant, the product/quotient of spacings otherwise, and the average
  of the non-zero input spacings for everything else.

Both return IR nodes (componentwise for vectors), so the width is computed in the emitted shader.

With a shutter (`time_kernel.py`) the jacobian footprint has a third, independent dimension:
`w² = σ²·|∇a|² + (∂a/∂t)²·T²/12`, `∂a/∂t` seeded with 1 at the time uniform.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import bandlimit.ir as ir
from bandlimit.analysis.derivatives import Derivatives, average
from bandlimit.analysis.time_kernel import TimeKernel
from bandlimit.ir import Node
from bandlimit.ir.build import branch
from bandlimit.ir.node import unvisited
from bandlimit.ir.ops import Op

FootprintModel = Literal["jacobian", "paper"]


@dataclass(frozen=True)
class ScreenInputs:
    """The spatial input and its screen derivatives, as IR input nodes."""

    point: Node
    dpdx: Node
    dpdy: Node

    @staticmethod
    def for_input(point: Node) -> ScreenInputs:
        """`dpdx`, `dpdy` inputs: vec2 for `gl_FragCoord` (its x, y vary), else of the spatial
        input's own type (a vec2 coordinate, a solid texture's vec3 point, a float varying)."""
        t = ir.VEC2 if point.attr == "gl_FragCoord" else point.type
        return ScreenInputs(point, ir.input_("dpdx", t), ir.input_("dpdy", t))

    def seed(self, axis: Node) -> Node:
        """The derivative of the spatial input along one axis, in the input's own type."""
        if self.point.type == axis.type:
            return axis
        zeros = [ir.fconst(0.0)] * (self.point.type.n - axis.type.n)
        return ir.construct(self.point.type, [axis, *zeros])


FADE_THRESHOLD = 1.0 / 1024.0  # below this attenuation an octave of noise is its mean


def fade_gain(w: Node, frequency: float) -> Node:
    """`exp(−π² f0² |w|²)`: the Gaussian attenuation of a noise of frequency `f0` (cycles per
    lattice unit) under a footprint of standard deviation `w` in its lattice coordinate."""
    norm = ir.call("dot", [w, w]) if w.type.is_vector else ir.mul(w, w)
    return ir.call("exp", [ir.mul(norm, ir.fconst(-(math.pi * frequency) ** 2))])


def fade_live(gain: Node) -> Node:
    """Whether an octave of attenuation `gain` still shows: `gain > FADE_THRESHOLD`."""
    return ir.binary("gt", gain, ir.fconst(FADE_THRESHOLD))


def gabor_live(alpha: Node, jx: Node, jy: Node) -> Node:
    """Whether a Gabor kernel `exp(−α|d|²)·cos(k·d + φ)` under the footprint `S = jx jxᵀ +
    jy jyᵀ` of `d` still shows: its filtered amplitude is at most `det(I + 2αS)^(−½)`
    (`bl_gabor`; the other factors are ≤ 1), so it is below `FADE_THRESHOLD` once
    `det(I + 2αS) = 1 + 2α tr S + 4α² det[jx jy]²` exceeds `FADE_THRESHOLD⁻²`. Spelled
    term for term as `bl_gabor.glsl` computes it, so that the optimiser reuses the test's
    values inside the kernels (an `if` the pixel takes then costs little more than before)."""
    x, y = (lambda v: ir.swizzle(v, (0,))), (lambda v: ir.swizzle(v, (1,)))
    s11 = ir.add(ir.mul(x(jx), x(jx)), ir.mul(x(jy), x(jy)))
    s22 = ir.add(ir.mul(y(jx), y(jx)), ir.mul(y(jy), y(jy)))
    cross = ir.sub(ir.mul(x(jx), y(jy)), ir.mul(y(jx), x(jy)))
    two_alpha = ir.mul(ir.fconst(2.0), alpha)
    four_alpha2 = ir.mul(ir.mul(ir.fconst(4.0), alpha), alpha)
    det = ir.add(ir.add(ir.fconst(1.0), ir.mul(two_alpha, ir.add(s11, s22))),
                 ir.mul(ir.mul(four_alpha2, cross), cross))
    return ir.binary("lt", det, ir.fconst(FADE_THRESHOLD ** -2))


@dataclass(frozen=True)
class NoiseCap:
    """A noise value, its standard deviation (inf: unknown) and, for a lattice noise that
    fades, its lattice coordinate and frequency (`rewrite/noise.py`); for a Gabor noise, the
    envelope `α` and offset `d` of each of its kernels (it fades where they all have)."""

    node: Node
    std: float
    lattice: Node | None = None
    frequency: float = 0.0
    kernels: tuple[tuple[Node, Node], ...] = ()


def _unsigned(dx: Node | None, dy: Node | None) -> tuple[Node | None, Node | None]:
    """Slopes `sign(x)·a`, `sign(x)·b` (an `abs`, `derivatives.py`) without the common sign:
    it squares away in the width (except where x is exactly 0), and computing it costs x."""
    if (dx is None or dy is None or dx.op != Op.MUL or dy.op != Op.MUL
            or dx.args[0] is not dy.args[0] or dx.args[0].op != Op.CALL
            or dx.args[0].attr != "sign"):
        return dx, dy
    return _unsigned(dx.args[1], dy.args[1])


def _hypot(dx: Node | None, dy: Node | None, like: Node) -> Node:
    dx, dy = _unsigned(dx, dy)
    terms = [ir.mul(d, d) for d in (dx, dy) if d is not None]
    if not terms:
        return ir.const(0.0, like.type)
    total = terms[0] if len(terms) == 1 else ir.add(terms[0], terms[1])
    return ir.call("sqrt", [total])


@dataclass
class JacobianFootprint:
    """`cells`: lattice cell indices (`floor` nodes that feed a hash) — constant over their
    cell, so slope 0 instead of the envelope's 1: what moves with the footprint is the point
    inside the cell (`q − cell`), not the cell.

    `caps`: noise values with their standard deviation. A noise's screen gradient says how
    far its value moves across a pixel only while the pixel is small next to its lattice; once
    it spans many cells the value within the pixel is spread like the noise itself, however
    steep. So the gradient of such a node is scaled so that `σ·|∇n|` never exceeds its
    standard deviation (what later sites, e.g. a palette lookup of the noise, then smooth by).
    A lattice noise that fades (`NoiseCap.lattice`) has slope 0 where its attenuation is below
    `FADE_THRESHOLD`: there its band-limited value is its mean, a constant; the slopes are a
    branch on the same condition as the value's (`rewrite/noise.py`), so they share its `if`
    and a faded octave's slopes are never computed."""

    screen: ScreenInputs
    sigma: float = 1.0
    cells: frozenset[Node] = frozenset()
    caps: tuple[NoiseCap, ...] = ()
    time: TimeKernel | None = None  # motion blur: the clock's derivative is a third axis
    dx: Derivatives = field(init=False)
    dy: Derivatives = field(init=False)
    dt: Derivatives | None = field(init=False)

    def __post_init__(self) -> None:
        zero: dict[Node, Node | None] = {c: None for c in self.cells}
        self.dx = Derivatives({**zero, self.screen.point: self.screen.seed(self.screen.dpdx)})
        self.dy = Derivatives({**zero, self.screen.point: self.screen.seed(self.screen.dpdy)})
        self.dt = (Derivatives({**zero, self.time.uniform: ir.fconst(1.0)})
                   if self.time is not None else None)
        for cap in self.caps:  # inner noises first (the caller orders them)
            self._cap(cap)

    def _cap(self, cap: NoiseCap) -> None:
        node = cap.node
        dx, dy = self.dx.of(node), self.dy.of(node)
        dt = self.dt.of(node) if self.dt is not None else None
        if dx is None and dy is None and dt is None:
            return
        live = (fade_live(fade_gain(self.width(cap.lattice), cap.frequency))
                if cap.lattice is not None else self._gabor_live(cap))  # before slopes change
        if math.isfinite(cap.std):
            width = self.width(node)
            limit = ir.const(cap.std, node.type)
            scale = ir.call("min", [ir.const(1.0, node.type), ir.div(
                limit, ir.call("max", [width, ir.const(1e-30, node.type)]))])
            dx = ir.mul(dx, scale) if dx is not None else None
            dy = ir.mul(dy, scale) if dy is not None else None
            dt = ir.mul(dt, scale) if dt is not None else None
        if live is not None:
            dx = branch(live, dx, ir.const(0.0, dx.type)) if dx is not None else None
            dy = branch(live, dy, ir.const(0.0, dy.type)) if dy is not None else None
            dt = branch(live, dt, ir.const(0.0, dt.type)) if dt is not None else None
        self.dx.memo[node], self.dy.memo[node] = dx, dy
        if self.dt is not None:
            self.dt.memo[node] = dt

    def _gabor_live(self, cap: NoiseCap) -> Node | None:
        """Whether any kernel of a Gabor noise still shows (`gabor_live` on each distinct
        envelope and footprint: the kernels of one layer share one)."""
        conds: dict[Node, None] = {}
        for alpha, d in cap.kernels:
            jx, jy = (ir.const(0.0, d.type) if s is None else s
                      for s in (self.dx.of(d), self.dy.of(d)))
            if self.sigma != 1.0:
                jx, jy = ir.mul(jx, ir.fconst(self.sigma)), ir.mul(jy, ir.fconst(self.sigma))
            conds[gabor_live(alpha, jx, jy)] = None
        live: Node | None = None
        for c in conds:
            live = c if live is None else ir.binary("or", live, c)
        return live

    def gradient(self, node: Node) -> tuple[Node | None, Node | None]:
        return self.dx.of(node), self.dy.of(node)

    def slope_in_time(self, node: Node) -> Node | None:
        """∂node/∂t (None without a shutter, or where it is identically zero)."""
        return self.dt.of(node) if self.dt is not None else None

    def width(self, node: Node) -> Node:
        """σ·|∇node|, componentwise; with a shutter sqrt(σ²|∇node|² + (∂node/∂t)²·Var(t))."""
        dx, dy = self.gradient(node)
        dt = self.slope_in_time(node)
        if dt is not None:
            assert self.time is not None
            s, tau = ir.fconst(self.sigma), ir.fconst(self.time.std)
            scaled = [ir.mul(d, s) if self.sigma != 1.0 else d for d in (dx, dy) if d is not None]
            return _hypot_all([*scaled, ir.mul(dt, tau)], node)
        w = _hypot(dx, dy, node)
        return w if self.sigma == 1.0 else ir.mul(w, ir.fconst(self.sigma))


def _hypot_all(terms: list[Node], like: Node) -> Node:
    """sqrt(Σ t²) of the present terms (broadcast to `like`'s type)."""
    total: Node | None = None
    for t in terms:
        sq = ir.mul(t, t)
        sq = sq if sq.type == like.type or not like.type.is_vector else ir.construct(
            like.type, [sq])
        total = sq if total is None else ir.add(total, sq)
    return ir.call("sqrt", [total]) if total is not None else ir.const(0.0, like.type)


@dataclass
class PaperFootprint:
    screen: ScreenInputs
    sigma: float = 1.0
    memo: dict[Node, Node | None] = field(default_factory=dict)

    def __post_init__(self) -> None:
        p = self.screen.point
        d_x, d_y = self.screen.dpdx, self.screen.dpdy
        widths = ir.add(ir.call("abs", [d_x]), ir.call("abs", [d_y]))  # (w_s, w_t)
        self.memo[p] = self.screen.seed(widths) if p.type != widths.type else widths

    def spacing(self, root: Node) -> Node | None:
        for node in unvisited(root, self.memo):
            self.memo[node] = self._spacing(node)
        return self.memo[root]

    def width(self, node: Node) -> Node:
        s = self.spacing(node)
        if s is None:
            return ir.const(0.0, node.type)
        return s if self.sigma == 1.0 else ir.mul(s, ir.fconst(self.sigma))

    def _spacing(self, n: Node) -> Node | None:
        if n.type.scalar != "float" or n.op in (Op.CONST, Op.UNIFORM, Op.INPUT):
            return None
        ss = [self.memo.get(a) if a.type.scalar == "float" else None for a in n.args]
        if all(s is None for s in ss):
            return None
        if n.op in (Op.SWIZZLE, Op.INDEX):
            s0 = ss[0]  # not None: the only float argument (an index is an integer)
            assert s0 is not None
            return ir.swizzle(s0, n.attr) if n.op == Op.SWIZZLE else ir.index(s0, n.args[1])
        if n.op == Op.CONSTRUCT:
            parts = [s if s is not None else ir.const(0.0, a.type.with_scalar("float"))
                     for a, s in zip(n.args, ss)]
            return ir.construct(n.type, parts)
        if n.op == Op.NEG:
            return ss[0]
        if n.op in (Op.ADD, Op.SUB):
            present = [_widen(s, n.type) for s in ss if s is not None]
            return present[0] if len(present) == 1 else ir.add(present[0], present[1])
        if n.op in (Op.MUL, Op.DIV) and not (n.args[0].type.is_matrix or n.args[1].type.is_matrix):
            (a, b), (sa, sb) = n.args, ss
            if sa is not None and sb is not None:
                return _widen(ir.mul(sa, sb) if n.op == Op.MUL else ir.div(sa, sb), n.type)
            if sb is None:  # a·c or a/c: scale by |c|
                assert sa is not None  # not both None (checked above)
                c = ir.call("abs", [b])
                return _widen(ir.mul(sa, c) if n.op == Op.MUL else ir.div(sa, c), n.type)
            if n.op == Op.MUL:
                return _widen(ir.mul(sb, ir.call("abs", [a])), n.type)
        # Everything else: the average of the non-zero input spacings.
        return average([s for s in ss if s is not None and _fits(s, n.type)], n.type)


def _fits(s: Node, ty: ir.Type) -> bool:
    return s.type == ty or s.type.is_scalar


def _widen(s: Node, ty: ir.Type) -> Node:
    return ir.construct(ty, [s]) if s.type != ty and s.type.is_scalar and ty.is_vector else s


Footprint = JacobianFootprint | PaperFootprint


def make_footprint(model: FootprintModel, screen: ScreenInputs, sigma: float = 1.0,
                   cells: frozenset[Node] = frozenset(),
                   caps: tuple[NoiseCap, ...] = (), time: TimeKernel | None = None) -> Footprint:
    if model == "jacobian":
        return JacobianFootprint(screen, sigma, cells, caps, time)
    if time is not None:
        raise ValueError("a shutter needs the jacobian footprint")
    if model == "paper":
        return PaperFootprint(screen, sigma)
    raise ValueError(f"unknown footprint model {model!r}")
