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
- `texture`, `gabor`, `noise` sites (`sites.py`): `textureGrad` with the coordinate's footprint
  (`texture.py`), the exact convolution of a Gabor kernel and the Gaussian attenuation of a
  lattice-noise call (`noise.py`). The `adhoc` configuration turns `step` sites into
  `smoothstep` over `fwidth` instead.

`Switches` decide how a site's on/off bit and coefficient enter the IR: constants (the
specialized output; selects on constant conditions fold away, so an unchosen site costs
nothing) or uniform arrays (the search variant: one compile, every genome a uniform upload).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import bandlimit.ir as ir
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.derivatives import Derivatives
from bandlimit.analysis.footprint import ScreenInputs, make_footprint
from bandlimit.analysis.lattice import NoiseStats, calibrate, cell_indices, lattice_noises
from bandlimit.analysis.ranges import value_ranges
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.program import InlinedCall
from bandlimit.rewrite.call_rules import CallRule, match_call
from bandlimit.rewrite.moments import MOMENT_RULES, Moments
from bandlimit.rewrite.noise import gabor_kernel, lattice_noise
from bandlimit.rewrite.options import FractVariant, RewriteOptions
from bandlimit.rewrite.patterns import PatternContext, match_pattern
from bandlimit.rewrite.sites import find_sites, site_table
from bandlimit.rewrite.table import helper_name
from bandlimit.rewrite.texture import adhoc_step, texture_lookup

# Rules whose helpers already stay within the original function's range.
SELF_BOUNDED = frozenset({"fract", "step", "saturate", "clamp", "smoothstep", "sin", "cos", "sign"})
__all__ = ["BandLimiter", "FractVariant", "RewriteOptions", "Rewritten", "Switches",
           "UniformSwitches", "band_limit", "find_sites"]
SITE_ON = "bl_site_on"
SITE_COEF = "bl_site_coef"


class Switches:
    """Constant switches: the sites in `chosen` are on, with their coefficients."""

    def __init__(self, chosen: Sequence[int], coefficients: Mapping[int, float] | None = None):
        self.chosen = frozenset(chosen)
        self.coefficients = dict(coefficients or {})

    def on(self, site: Site) -> Node:
        return ir.bconst(site.index in self.chosen)

    def coefficient(self, site: Site) -> Node:
        return ir.fconst(self.coefficients.get(site.index, 1.0))


class UniformSwitches(Switches):
    """Every site's bit and coefficient read from `uniform float bl_site_on[N], bl_site_coef[N]`."""

    def __init__(self, count: int):
        super().__init__(())
        n = max(count, 1)
        self.on_array = ir.uniform(SITE_ON, ir.FLOAT.array_of(n))
        self.coef_array = ir.uniform(SITE_COEF, ir.FLOAT.array_of(n))

    def on(self, site: Site) -> Node:
        return ir.binary("gt", ir.index(self.on_array, ir.iconst(site.index)), ir.fconst(0.5))

    def coefficient(self, site: Site) -> Node:
        return ir.index(self.coef_array, ir.iconst(site.index))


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


class BandLimiter:
    """One rewrite of one DAG under one set of switches."""

    def __init__(self, root: Node, point: Node, options: RewriteOptions, switches: Switches,
                 lines: Mapping[Node, int] | None = None,
                 calls: Mapping[Node, InlinedCall] | None = None):
        self.root, self.point, self.options, self.switches = root, point, options, switches
        self.lines = lines or {}
        self.screen = ScreenInputs.for_input(point)
        cells = cell_indices(root) if options.hashes else frozenset()
        self.ranges = value_ranges(root)
        wanted = options.noise and not options.adhoc and options.footprint == "jacobian"
        self.noise_stats = self._noise_stats(root, point, calls) if wanted else {}
        caps = tuple((n, s.std) for n, s in self.noise_stats.items())
        self.footprint = make_footprint(options.footprint, self.screen, options.sigma, cells, caps)
        self.table = site_table(root, point, options, calls)
        self.sites = self.table.sites
        self.site_at = {s.node: s for s in self.sites}
        deps = input_dependence(root, point)
        self.varies = lambda n: bool(deps[n]) if n in deps else True  # noqa: E731
        self.new: dict[Node, Node] = {}
        self.notes: dict[Node, str] = {}
        self.chain: dict[Node, tuple[Node, Node]] = {}  # helper call -> (d/du, u), for covariances
        self.applied: dict[Node, tuple[str, Node]] = {}
        seed_x = {point: self.screen.seed(self.screen.dpdx)}
        seed_y = {point: self.screen.seed(self.screen.dpdy)}
        self.value_dx = Derivatives(seed_x, envelope=False, helper_chain=self.chain.get)
        self.value_dy = Derivatives(seed_y, envelope=False, helper_chain=self.chain.get)
        modelled = (options.moments and options.footprint == "jacobian" and not options.table1_only
                    and not options.adhoc)
        self.moments = Moments(self) if modelled else None

    def _noise_stats(self, root: Node, point: Node,
                     calls: Mapping[Node, InlinedCall] | None) -> dict[Node, NoiseStats]:
        """Every noise value (Gabor noise included), calibrated; inner ones first."""
        if not calls:
            return {}
        deps = input_dependence(root, point)
        found = lattice_noises(root, point, calls, lambda n: bool(deps[n]))
        return {f.node: calibrate(f, _midpoint(self.ranges, f.node)) for f in found}

    # -- building blocks used by site rules and patterns ------------------------------------
    def width(self, original: Node, site: Site) -> Node:
        """The standard deviation of an original sub-expression under the pixel kernel — the
        variance model's where it has one (`moments.py`), else the footprint — times the
        site's coefficient."""
        w = self.moments.spread(original) if self.moments is not None else None
        w = self.footprint.width(original) if w is None else w
        coef = self.switches.coefficient(site)
        return w if coef.op == "const" and coef.attr == (1.0,) else ir.mul(w, coef)

    def helper(self, rule: str, ty: ir.Type, args: Sequence[Node], w: Node, smoothed: Node) -> Node:
        """`bl_RULE(args..., w)`, recording its derivative for covariance terms."""
        name = helper_name(rule, self.options.fract)
        w = _match_width(w, smoothed.type)
        call = ir.helper(name, ty, [*args, w])
        if self.options.covariance and self.options.footprint == "jacobian":
            self.chain[call] = (ir.helper(name + "_dx", ty, [*args, w]), smoothed)
        return call

    def record(self, site: Site, rule: str, smoothed: Node) -> None:
        """Remember which rule (or pattern) replaced a call site and over which original argument
        (the exactness table reads it). The first wins: a pattern's fallback composition, built
        only for the search variant, does not overwrite it."""
        self.applied.setdefault(site.node, (rule, smoothed))

    def rewritten(self, original: Node) -> Node:
        return self.new[original]

    def rebuilt(self, original: Node) -> Node:
        """The rewrite of an original node, or of one built over original nodes (a swizzle the
        variance model made) from its arguments' rewrites."""
        return ir.rebuild(original, lambda n, _: self.new.get(n))

    # -- the pass ------------------------------------------------------------------------------
    def run(self) -> Node:
        for n in topological(self.root):
            args = tuple(self.new[a] for a in n.args)
            plain = n if args == n.args else Node(n.op, n.type, args, n.attr)
            site = self.site_at.get(n)
            if site is None:
                self.new[n] = plain
                continue
            on = self.switches.on(site)
            if on.op == "const" and not on.attr[0]:
                self.new[n] = plain
                continue
            limited = self._bounded(site, n, self._site(site, n, args))
            self.new[n] = ir.select(on, limited, plain)
            line = self.lines.get(n)
            self.notes[limited] = f"band-limited {site.rule}" + (f" (line {line})" if line else "") + f" [site {site.index}]"
        return self.new[self.root]

    def _bounded(self, site: Site, n: Node, limited: Node) -> Node:
        """Clamp a site's band-limited value to the range of the node it replaces: a Gaussian
        average of a bounded function is bounded by it, whatever the model of its argument."""
        if site.rule in SELF_BOUNDED or limited.op == "const":
            return limited
        lo, hi = self.ranges.get(n, (-math.inf, math.inf))
        if math.isfinite(lo) and math.isfinite(hi):
            return ir.call("clamp", [limited, ir.fconst(lo), ir.fconst(hi)])
        if math.isfinite(lo):
            return ir.call("max", [limited, ir.fconst(lo)])
        if math.isfinite(hi):
            return ir.call("min", [limited, ir.fconst(hi)])
        return limited

    def _site(self, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
        if site.kind == "texture":
            return texture_lookup(self, site, n, args)
        if site.kind == "gabor":
            return gabor_kernel(self, site, self.table.gabor[n])
        if site.kind == "noise":
            plain = n if args == n.args else Node(n.op, n.type, args, n.attr)
            return lattice_noise(self, site, plain, self.table.noise[n])
        if site.kind == "call" and self.options.adhoc:
            return adhoc_step(args)
        if site.kind == "call":
            rule = match_call(n, self.varies, self.options.table1_only)
            assert rule is not None
            if self.options.patterns:
                found = match_pattern(PatternContext(self, site), n)
                if found is not None:
                    return found
            return self._call(site, rule, n, args)
        if site.kind == "product":
            return self._product(site, n, args)
        return self._select(site, n, args)

    def _call(self, site: Site, rule: CallRule, n: Node, args: tuple[Node, ...]) -> Node:
        smoothed_orig = rule.smooth(n.args, self.varies)
        self.record(site, rule.rule, smoothed_orig)
        smoothed_new = rule.smooth(args, self.varies)
        helper_args = rule.helper_args(args, self.varies)
        return self.helper(rule.rule, n.type, helper_args, self.width(smoothed_orig, site), smoothed_new)

    def _product(self, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
        a, b = args
        product = ir.mul(a, b)
        if self.options.footprint == "paper":  # Table 1: a² + w²
            w = self.width(n.args[0], site)
            return ir.add(product, ir.mul(w, w))
        if self.moments is not None:
            modelled = self.moments.square_mean(*n.args)
            if modelled is not None:
                poly = self.moments.poly(n)
                if poly is not None:  # a polynomial of one fract: exact for an affine argument
                    self.record(site, MOMENT_RULES[poly.degree - 1], poly.source)
                return modelled
        cov = self._covariance(a, b)
        if cov is None:
            return product
        sigma2 = self.options.sigma**2
        limited = ir.add(product, cov if sigma2 == 1.0 else ir.mul(cov, ir.fconst(sigma2)))
        # First order: the covariance term itself is not differentiated again. (Doing so would
        # nest derivatives of derivatives, which grows exponentially with the depth of
        # products, e.g. in an unrolled iteration z = z*z + c.)
        for derivatives in (self.value_dx, self.value_dy):
            derivatives.memo[limited] = derivatives.of(product)
        return limited

    def _covariance(self, a: Node, b: Node) -> Node | None:
        ax, ay = self.value_dx.of(a), self.value_dy.of(a)
        bx, by = self.value_dx.of(b), self.value_dy.of(b)
        terms = [ir.mul(p, q) for p, q in ((ax, bx), (ay, by)) if p is not None and q is not None]
        if not terms:
            return None
        return terms[0] if len(terms) == 1 else ir.add(terms[0], terms[1])

    def _select(self, site: Site, n: Node, args: tuple[Node, ...]) -> Node:
        cond = n.args[0]
        weight = self._probability(site, cond)
        _, a, b = args
        return ir.add(b, ir.mul(ir.sub(a, b), weight))

    def _probability(self, site: Site, cond: Node) -> Node:
        """The band-limited probability that a condition of float comparisons holds."""
        one = ir.fconst(1.0)
        if cond.op in ("and", "or"):
            p, q = (self._probability(site, c) for c in cond.args)
            pq = ir.mul(p, q)
            return pq if cond.op == "and" else ir.sub(ir.add(p, q), pq)
        if cond.op == "not":
            return ir.sub(one, self._probability(site, cond.args[0]))
        lo, hi = cond.args if cond.op in ("lt", "le") else reversed(cond.args)
        lo_new, hi_new = self.new[lo], self.new[hi]  # P(lo < hi) = step(lo, hi)
        return self.helper("step", ir.FLOAT, [lo_new, hi_new], self.width(ir.sub(hi, lo), site),
                           ir.sub(hi_new, lo_new))


def _midpoint(ranges: Mapping[Node, tuple[float, float]], n: Node) -> float:
    lo, hi = ranges.get(n, (-math.inf, math.inf))
    return 0.5 * (lo + hi) if math.isfinite(lo) and math.isfinite(hi) else 0.0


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
               calls: Mapping[Node, InlinedCall] | None = None) -> Rewritten:
    """Rewrite the DAG under `root` (spatial input `point`) with the chosen sites replaced;
    `names` (the user's variable names) are carried over to the nodes that replace them;
    `calls` (the front end's inlined user calls) lets lattice-noise calls be sites."""
    limiter = BandLimiter(root, point, options, switches, lines, calls)
    result = limiter.run()
    uniforms = [switches.on_array, switches.coef_array] if isinstance(switches, UniformSwitches) else []
    live_nodes = set(topological(result))
    used = {n.attr for n in live_nodes if n.op == "helper"}  # patterns drop inner helpers
    live = {n: note for n, note in limiter.notes.items() if n in live_nodes}
    new_names: dict[Node, str] = {}
    for old, name in (names or {}).items():
        new = limiter.new.get(old)
        if new is not None and new in live_nodes and new.op not in ("const", "input", "uniform"):
            new_names.setdefault(new, name)
    return Rewritten(result, limiter.screen, limiter.sites, used, live, uniforms, new_names,
                     limiter.applied)
