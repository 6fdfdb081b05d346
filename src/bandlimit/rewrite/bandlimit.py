"""The band-limiting rewrite: replace chosen candidate sites with their band-limited forms.

Bottom-up over the DAG: every node is rebuilt over its rewritten arguments; at a chosen site the
rebuilt node is replaced by its band-limited form, whose width `w` is the footprint of the
*original* argument (the footprint analysis follows the source's dataflow, as the paper's does)
times the site's coefficient. What each site does:

- `call` sites: the rule's helper `bl_NAME(args..., w)`; before general composition, composite
  patterns with exact forms of their own are matched (`patterns.py`), when their inner sites are
  chosen too.
- `product` sites (`a * b` of varying factors, squares included): `E[ab] = E[a]E[b] + Cov(a, b)`,
  with the first-order covariance `σ²(∂a/∂x·∂b/∂x + ∂a/∂y·∂b/∂y)` from derivatives of the
  *band-limited* factors (jacobian footprint). With the paper's footprint only squares are
  sites, and `a·a → a² + w²` (Table 1).
- `select` sites: both branches blended by the band-limited step of the condition (paper §6).
- With a shutter (`analysis/time_kernel.py`) a helper of a moving argument is the mean of K
  helpers, one per part of the shutter (`_over_shutter`), and a product of such factors is
  averaged per part, both factors at the same instant (`joint`).
- `texture`, `gabor`, `noise` sites (`sites.py`): `textureGrad` with the coordinate's footprint
  (`texture.py`), the exact convolution of a Gabor kernel and the Gaussian attenuation of a
  lattice-noise call (`noise.py`), a lighting term's average over the normals of the pixel
  (`lighting.py`); a `sampled` site is the average of its original
  sub-expression at k offsets inside the footprint (`sampled.py`). The `adhoc` configuration
  turns `step` sites into `smoothstep` over `fwidth` instead.

`Switches` (`switches.py`) decide how a site's on/off bit and coefficient enter the IR. The pass
reads the analyses' bundle (`analyses.py`) and matches nothing itself: each site carries its
rule and pattern. It is the `RewriteContext` (`context.py`) the builders of the special forms
take.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.derivatives import Derivatives
from bandlimit.analysis.footprint import Footprint, JacobianFootprint, ScreenInputs
from bandlimit.analysis.lattice import NoiseStats
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import InlinedCall
from bandlimit.rewrite.analyses import Analyses, analyse
from bandlimit.rewrite.cells import cell_average
from bandlimit.rewrite.distance_sites import distance_threshold
from bandlimit.rewrite.fusion import fuse_helpers
from bandlimit.rewrite.lighting import light_form
from bandlimit.rewrite.moments import MOMENT_RULES, Moments
from bandlimit.rewrite.noise import folded_scale, gabor_kernel, lattice_noise, residual_variance
from bandlimit.rewrite.options import FractVariant, RewriteOptions
from bandlimit.rewrite.patterns import build_pattern
from bandlimit.rewrite.rules import Matched, helper_name
from bandlimit.rewrite.sampled import sampled_mean
from bandlimit.rewrite.select_pulses import pulse_probability
from bandlimit.rewrite.sites import find_sites
from bandlimit.rewrite.spelling import affine
from bandlimit.rewrite.switches import SITE_COEF, SITE_ON, Switches, UniformSwitches
from bandlimit.rewrite.texture import adhoc_step, texture_lookup

__all__ = ["SITE_COEF", "SITE_ON", "Analyses", "BandLimiter", "FractVariant", "RewriteOptions",
           "Rewritten", "Switches", "UniformSwitches", "analyse", "band_limit", "find_sites"]


@dataclass
class Rewritten:
    """The band-limited result plus what the back end and the report need."""

    result: Node
    screen: ScreenInputs
    sites: list[Site]
    helpers: set[str] = field(default_factory=set)
    notes: dict[Node, str] = field(default_factory=dict)
    uniforms: list[Node] = field(default_factory=list)
    names: dict[Node, str] = field(default_factory=dict)  # user names carried to the new nodes
    # each replaced call site's node -> (the rule or pattern used, its original smoothed argument)
    applied: dict[Node, tuple[str, Node]] = field(default_factory=dict)
    # the sites whose width (or, at a product, mean) the variance model gave (`moments.py`)
    modelled: frozenset[int] = frozenset()


class BandLimiter:
    """One rewrite of one DAG under one set of switches, over the analyses of that DAG."""

    def __init__(self, analyses: Analyses, switches: Switches,
                 lines: Mapping[Node, int] | None = None):
        self.analyses, self._switches = analyses, switches
        self.lines = lines or {}
        self.new: dict[Node, Node] = {}
        self.notes: dict[Node, str] = {}
        self.chain: dict[Node, tuple[Node, Node]] = {}  # helper call -> (d/du, u), for covariances
        self.applied: dict[Node, tuple[str, Node]] = {}
        screen = analyses.screen
        self.value_dx = Derivatives({analyses.point: screen.seed(screen.dpdx)}, envelope=False,
                                    helper_chain=self.chain.get)
        self.value_dy = Derivatives({analyses.point: screen.seed(screen.dpdy)}, envelope=False,
                                    helper_chain=self.chain.get)
        fp = analyses.footprint  # motion blur: the clock is a third axis (jacobian only)
        clock = fp.time if isinstance(fp, JacobianFootprint) else None
        self.time_variance = clock.variance if clock is not None else 0.0
        self.value_dt = (Derivatives({clock.uniform: ir.fconst(1.0)}, envelope=False,
                                     helper_chain=self.chain.get) if clock is not None else None)
        self.clock = clock
        # a width from the footprint of a moving argument -> (the original, the coefficient)
        self.moving: dict[Node, tuple[Node, Node]] = {}
        self.parts: dict[Node, tuple[Node, ...]] = {}  # a helper over the shutter -> its parts
        # the model is wanted for fract polynomials and for the residual variance of noise sites
        model = bool(analyses.polynomials) or analyses.variance_model and bool(analyses.table.noise)
        self.moments = Moments(self, analyses.polynomials) if model else None
        # the cheap forms' own model (moments under their box), for `cheap_model` sites
        self.cheap_moments = Moments(self, analyses.polynomials, cheap=True) if model else None
        self.modelled: set[int] = set()  # sites whose width or mean the variance model gives

    # -- the RewriteContext protocol (context.py) ----------------------------------------------
    @property
    def options(self) -> RewriteOptions:
        return self.analyses.options

    @property
    def switches(self) -> Switches:
        return self._switches

    @property
    def footprint(self) -> Footprint:
        return self.analyses.footprint

    @property
    def noise_stats(self) -> Mapping[Node, NoiseStats]:
        return self.analyses.noise_stats

    def varies(self, original: Node) -> bool:
        return self.analyses.varies(original)

    def rewritten(self, original: Node) -> Node:
        return self.new[original]

    def rebuilt(self, original: Node) -> Node:
        return ir.rebuild(original, lambda n, _: self.new.get(n))

    def width(self, original: Node, site: Site) -> Node:
        """The standard deviation of an original sub-expression under the pixel kernel — the
        variance model's where it has one (`moments.py`), else the footprint — times the
        site's coefficient."""
        # a cheap form (the error–cost search's) takes the footprint: the variance model's
        # moments cost more than the whole form (circles1: 244 of its 270 ops); `cheap_model`
        # the cheap model's width (the moments under the cheap forms' box)
        moments = self._moments_for(site)
        w = moments.spread(original) if moments is not None else None
        modelled = w is not None
        if modelled:
            self.modelled.add(site.index)
        w = self.footprint.width(original) if w is None else w
        coef = self.switches.coefficient(site)
        out = w if coef.op == Op.CONST and coef.attr == (1.0,) else ir.mul(w, coef)
        if self.clock is not None and not modelled:
            self.moving[out] = (original, coef)
        return out

    def noise_variance(self, original: Node) -> Node | None:
        site = self.analyses.site_at.get(original)
        if site is None or site.kind != "noise":
            return None
        return residual_variance(self, site, self.analyses.table.noise[original])

    def _moments_for(self, site: Site) -> Moments | None:
        """The variance model a site takes its width or mean from under its form: the cheap
        one for `cheap_model`, none for `cheap` (the footprint), else the exact one."""
        form = dict(self.options.site_fract).get(site.index)
        if form == "cheap_model":
            return self.cheap_moments
        return None if form == "cheap" else self.moments

    def helper(self, rule: str, ty: ir.Type, args: Sequence[Node], w: Node, smoothed: Node,
               site: Site | None = None) -> Node:
        variant: str | None = self.options.fract
        variants = dict(self.options.site_fract)  # the search's per-site choice wins
        if site is not None and site.index in variants:
            variant = variants[site.index]
        name = helper_name(rule, variant)
        moving = self._moving(w)
        w = _match_width(w, smoothed.type)
        if moving is not None:
            mixed = self._over_shutter(name, ty, args, w, smoothed, *moving)
            if mixed is not None:
                return mixed
        return self._call(name, ty, args, w, smoothed)

    def _moving(self, w: Node) -> tuple[Node, Node, float] | None:
        """(original, coefficient, scale) of a width that `width` took from a moving argument's
        footprint, or that times a constant (a pattern's `w·½` for its argument `a·½`)."""
        if w in self.moving:
            return (*self.moving[w], 1.0)
        if (w.op == Op.MUL and w.args[0] in self.moving and w.args[1].op == Op.CONST
                and w.args[1].type == ir.FLOAT):
            return (*self.moving[w.args[0]], float(w.args[1].attr[0]))
        return None

    def _call(self, name: str, ty: ir.Type, args: Sequence[Node], w: Node,
              smoothed: Node) -> Node:
        call = ir.helper(name, ty, [*args, w])
        if self.options.covariance and self.options.footprint == "jacobian":
            self.chain_rule(call, ir.helper(name + "_dx", ty, [*args, w]), smoothed)
        return call

    def _over_shutter(self, name: str, ty: ir.Type, args: Sequence[Node], w: Node,
                      smoothed: Node, original: Node, coef: Node, scale: float) -> Node | None:
        """A helper of a moving argument as the mean of K = `shutter_steps` helpers, one per equal
        part of the shutter: the argument shifted to the part's centre (by ∂a/∂t·τ_k), the
        width keeping the part's own T²/(12K²) of the time variance. The parts' spread gives
        back the rest (T²(K²−1)/(12K²)), so the variance is unchanged, and the mixture is
        nearer the box than one Gaussian (what a moving edge shows: `time_kernel.py`)."""
        k = self.options.shutter_steps
        slope = (self.footprint.slope_in_time(original)
                 if isinstance(self.footprint, JacobianFootprint) else None)
        if k < 2 or slope is None or self.clock is None or slope.type != smoothed.type:
            return None
        slope = slope if scale == 1.0 else ir.mul(slope, ir.fconst(scale))
        at = next((i for i, a in enumerate(args) if a is smoothed), None)
        if at is None and smoothed.op == Op.SUB:  # x − edge: shifting x shifts the difference
            at = next((i for i, a in enumerate(args) if a is smoothed.args[0]), None)
        if at is None or args[at].type != smoothed.type:
            return None
        shutter = self.clock.shutter
        spread = ir.mul(ir.mul(slope, slope),
                        ir.fconst(shutter * shutter * (k * k - 1) / (12.0 * k * k)))
        if not (coef.op == Op.CONST and coef.attr == (1.0,)):
            spread = ir.mul(spread, ir.mul(coef, coef))
        part = ir.call("sqrt", [ir.call("max", [ir.sub(ir.mul(w, w), spread),
                                               ir.const(0.0, w.type)])])
        calls = []
        for j in range(k):
            shift = ir.mul(slope, ir.fconst(shutter * ((j + 0.5) / k - 0.5)))
            moved = [ir.add(a, shift) if i == at else a for i, a in enumerate(args)]
            # first order: each part's slope is the argument's own (the shift along the motion
            # is not differentiated: that would be a second derivative)
            calls.append(self._call(name, ty, moved, part, smoothed))
        total = calls[0]
        for call in calls[1:]:
            total = ir.add(total, call)
        mean = ir.mul(total, ir.const(1.0 / k, ty))
        self.parts[mean] = tuple(calls)
        return mean

    def chain_rule(self, call: Node, slope: Node, smoothed: Node) -> None:
        self.chain[call] = (slope, smoothed)

    def record(self, site: Site, rule: str, smoothed: Node) -> None:
        # The first wins: a pattern's fallback composition, built only for the search variant,
        # does not overwrite it.
        self.applied.setdefault(site.node, (rule, smoothed))

    def composed(self, site: Site, n: Node) -> Node:
        matched = _matched(site)
        args = tuple(self.new[a] for a in n.args)
        self.record(site, matched.name, matched.smoothed)
        moments = self._moments_for(site)
        if moments is not None and not moments.cheap:
            of_distance = distance_threshold(self, moments, site, matched, n)
            if of_distance is not None:
                return of_distance
        width = self.width(matched.smoothed, site)
        if matched.name == "abs" and moments is not None and not moments.cheap:
            scale = self._folded_scale(matched.smoothed)
            width = width if scale is None else ir.mul(width, ir.fconst(scale))
        return self.helper(matched.name, n.type, matched.helper_args(args), width,
                           matched.smoothed_of(args), site)

    def _folded_scale(self, x: Node) -> float | None:
        """`noise.folded_scale` where `x` is `k·n` of a lattice-noise site `n` whose faded spread
        the variance model has (`abs(snoise(st))`); `n` itself first (its `130·dot` peels)."""
        base, _, offset = (x, 1.0, 0.0) if x in self.analyses.table.noise else affine(x)
        noise = self.analyses.table.noise.get(base)
        site = self.analyses.site_at.get(base)
        if noise is None or site is None or site.kind != "noise" or offset != 0.0 \
                or self.noise_variance(base) is None:
            return None
        return folded_scale(self, noise)

    def covariance(self, a: Node, b: Node, within: bool = False) -> Node | None:
        """Cov(a, b)/σ² to first order: the spatial terms, plus the time term ∂a/∂t·∂b/∂t
        scaled by Var(t)/σ² with a shutter (time is independent of the pixel kernel); `within`:
        of one part of the shutter (`joint`), whose variance is Var(t)/K²."""
        ax, ay = self.slopes(a)
        bx, by = self.slopes(b)
        terms = [ir.mul(p, q) for p, q in ((ax, bx), (ay, by)) if p is not None and q is not None]
        if self.value_dt is not None:
            at, bt = self.value_dt.of(a), self.value_dt.of(b)
            if at is not None and bt is not None:
                parts = self.options.shutter_steps if within else 1
                scale = self.time_variance / (parts * parts * self.options.sigma**2)
                terms.append(ir.mul(ir.mul(at, bt), ir.fconst(scale)))
        if not terms:
            return None
        total = terms[0]
        for t in terms[1:]:
            total = ir.add(total, t)
        return total

    def joint(self, a: Node, b: Node) -> Node | None:
        """E[a·b] over the shutter's parts when both factors are built on helpers over the
        shutter (`_over_shutter`): the mean over parts k of a_k·b_k, each factor with its
        helpers' part k — the same instant for both, so factors that move together (a rotation
        moves both coordinates of a checker) keep their correlation in time, which a product of
        the two time averages loses. None when either factor has no such helper."""
        if not self.parts:
            return None
        if not (any(n in self.parts for n in topological(a))
                and any(n in self.parts for n in topological(b))):
            return None
        total: Node | None = None
        for k in range(self.options.shutter_steps):
            def part(n: Node, _: tuple[Node, ...], k: int = k) -> Node | None:
                return self.parts[n][k] if n in self.parts else None
            term = ir.mul(ir.rebuild(a, part), ir.rebuild(b, part))
            total = term if total is None else ir.add(total, term)
        assert total is not None
        return ir.mul(total, ir.const(1.0 / self.options.shutter_steps, total.type))

    def slopes(self, value: Node) -> tuple[Node | None, Node | None]:
        return self.value_dx.of(value), self.value_dy.of(value)

    # -- the pass ------------------------------------------------------------------------------
    def run(self) -> Node:
        site_at = self.analyses.site_at
        for n in topological(self.analyses.root):
            args = tuple(self.new[a] for a in n.args)
            plain = n if args == n.args else Node(n.op, n.type, args, n.attr)
            site = site_at.get(n)
            if site is None:
                self.new[n] = plain
                continue
            on = self.switches.on(site)
            if on.op == Op.CONST and not on.attr[0]:
                self.new[n] = plain
                continue
            limited = self._bounded(site, n, self._site(site, n, plain))
            self.new[n] = ir.select(on, limited, plain)
            line = self.lines.get(n)
            where = f" (line {line})" if line else ""
            self.notes[limited] = f"band-limited {site.rule}{where} [site {site.index}]"
        return self.new[self.analyses.root]

    def _bounded(self, site: Site, n: Node, limited: Node) -> Node:
        """Clamp a site's band-limited value to the range of the node it replaces: a Gaussian
        average of a bounded function is bounded by it, whatever the model of its argument."""
        if (isinstance(site.matched, Matched) and site.matched.rule.self_bounded
                or limited.op == Op.CONST):
            return limited
        lo, hi = self.analyses.ranges.get(n, (-math.inf, math.inf))
        if math.isfinite(lo) and math.isfinite(hi):
            return ir.call("clamp", [limited, ir.fconst(lo), ir.fconst(hi)])
        if math.isfinite(lo):
            return ir.call("max", [limited, ir.fconst(lo)])
        if math.isfinite(hi):
            return ir.call("min", [limited, ir.fconst(hi)])
        return limited

    def _site(self, site: Site, n: Node, plain: Node) -> Node:
        table = self.analyses.table
        if site.kind == "texture":
            return texture_lookup(self, site, n, plain.args)
        if site.kind == "gabor":
            return gabor_kernel(self, site, table.gabor[n])
        if site.kind == "noise":
            return lattice_noise(self, site, plain, table.noise[n])
        if site.kind == "cell":
            return cell_average(self, site, table.cells[n])
        if site.kind == "lighting":
            return light_form(self, site, table.lighting[n])
        if site.kind == "sampled":
            spread = ir.mul(ir.fconst(self.options.sigma), self.switches.coefficient(site))
            return sampled_mean(n, self.analyses.screen, spread,
                                self._switches.samples_at(site, self.options.samples))
        if site.kind == "call" and self.options.adhoc:
            return adhoc_step(plain.args)
        if site.kind == "call":
            pattern = _matched(site).pattern
            found = build_pattern(self, site, n, pattern) if pattern is not None else None
            return found if found is not None else self.composed(site, n)
        if site.kind == "product":
            return self._product(site, n, plain.args)
        return self._select(site, n, plain.args)

    def _product(self, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
        a, b = args
        product = ir.mul(a, b)
        if self.options.footprint == "paper":  # Table 1: a² + w²
            w = self.width(n.args[0], site)
            return ir.add(product, ir.mul(w, w))
        moments = self._moments_for(site)
        if moments is not None:
            modelled = moments.square_mean(*n.args)
            if modelled is not None:
                self.modelled.add(site.index)
                poly = moments.poly(n)
                if poly is not None:  # a polynomial of one fract: exact for an affine argument
                    # (the cheap model's box moments: recorded as the box fract, inexact)
                    self.record(site, "fract_cheap" if moments.cheap
                                else MOMENT_RULES[poly.degree - 1], poly.source)
                return modelled
        joint = self.joint(a, b)  # with a shutter: factors at the same instant
        cov = self.covariance(a, b, within=joint is not None)
        mean = product if joint is None else joint
        if cov is None:
            return mean
        sigma2 = self.options.sigma**2
        limited = ir.add(mean, cov if sigma2 == 1.0 else ir.mul(cov, ir.fconst(sigma2)))
        # First order: the covariance term itself is not differentiated again. (Doing so would
        # nest derivatives of derivatives, which grows exponentially with the depth of
        # products, e.g. in an unrolled iteration z = z*z + c.)
        for derivatives in (self.value_dx, self.value_dy, self.value_dt):
            if derivatives is not None:
                derivatives.memo[limited] = derivatives.of(product)
        return limited

    def _select(self, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
        cond = n.args[0]
        weight = self._probability(site, cond)
        _, a, b = args
        return ir.add(b, ir.mul(ir.sub(a, b), weight))

    def _probability(self, site: Site, cond: Node) -> Node:
        """The band-limited probability that a condition of float comparisons holds (a
        post-order walk with an explicit stack, left operand first, as the recursion would:
        a chain of thousands of && is deeper than Python's recursion limit)."""
        one = ir.fconst(1.0)
        done: list[Node] = []  # the probabilities of the finished operands, in order
        stack: list[tuple[Node, bool]] = [(cond, False)]
        while stack:
            c, expanded = stack.pop()
            if c.op in (Op.AND, Op.OR, Op.NOT) and not expanded:
                stack.append((c, True))
                stack.extend((a, False) for a in reversed(c.args))
            elif c.op == Op.NOT:
                done.append(ir.sub(one, done.pop()))
            elif c.op in (Op.AND, Op.OR):
                q = done.pop()
                p = done.pop()
                pq = ir.mul(p, q)
                done.append(pq if c.op == Op.AND else ir.sub(ir.add(p, q), pq))
            else:
                done.append(self._step_probability(site, c))
        (p,) = done
        return p

    def _step_probability(self, site: Site, cond: Node) -> Node:
        lo, hi = cond.args if cond.op in (Op.LT, Op.LE) else reversed(cond.args)
        train = pulse_probability(self, site, cond, self._probability)
        if train is not None:
            return train
        lo_new, hi_new = self.new[lo], self.new[hi]  # P(lo < hi) = step(lo, hi)
        return self.helper("step", ir.FLOAT, [lo_new, hi_new], self.width(ir.sub(hi, lo), site),
                           ir.sub(hi_new, lo_new), site)


def _matched(site: Site) -> Matched:
    assert isinstance(site.matched, Matched), f"call site {site.index} carries no rule"
    return site.matched


def _match_width(w: Node, ty: ir.Type) -> Node:
    """Helpers take `w` of their smoothed argument's type (componentwise)."""
    if w.type == ty:
        return w
    if w.type.is_scalar and ty.is_vector:
        return ir.construct(ty, [w])
    return w


def band_limit(root: Node, point: Node, options: RewriteOptions, switches: Switches,
               lines: Mapping[Node, int] | None = None,
               names: Mapping[Node, str] | None = None,
               calls: Mapping[Node, InlinedCall] | None = None,
               analyses: Analyses | None = None) -> Rewritten:
    """Rewrite the DAG under `root` (spatial input `point`) with the chosen sites replaced;
    `names` (the user's variable names) are carried over to the nodes that replace them;
    `calls` (the front end's inlined user calls) lets lattice-noise calls be sites;
    `analyses` (of this DAG under these options) saves computing them again."""
    if analyses is None:
        analyses = analyse(root, point, options, calls)
    assert analyses.root is root and analyses.options == options, "analyses of another rewrite"
    limiter = BandLimiter(analyses, switches, lines)
    fused = fuse_helpers(limiter.run())
    result = fused.root
    uniforms = ([switches.on_array, switches.coef_array]
                if isinstance(switches, UniformSwitches) else [])
    live_nodes = set(topological(result))
    used = {n.attr for n in live_nodes if n.op == Op.HELPER}  # patterns drop inner helpers
    live = fused.notes(limiter.notes, live_nodes)
    new_names: dict[Node, str] = {}
    for old, name in (names or {}).items():
        new = limiter.new.get(old)
        new = fused.moved.get(new, new) if new is not None else None
        if new is not None and new in live_nodes and new.op not in (Op.CONST, Op.INPUT, Op.UNIFORM):
            new_names.setdefault(new, name)
    return Rewritten(result, analyses.screen, analyses.sites, used, live, uniforms, new_names,
                     limiter.applied, frozenset(limiter.modelled))
