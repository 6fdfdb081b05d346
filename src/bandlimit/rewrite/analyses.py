"""The analyses of one program under one set of rewrite options, computed once, as one frozen
bundle of side tables that the rewrite pass, the dumps and the exactness report all read.

In order (each uses the ones before it):

1. `dependence` — which spatial input components every node depends on (`varies`);
2. `ranges` — an interval for every node (a site's value is clamped to its node's range);
3. `noise_stats` — the mean, deviation and frequency of every lattice and Gabor noise value,
   calibrated in numpy (jacobian footprint with noise sites only);
4. `footprint` — the footprint model, its jacobian gradients capped by those deviations;
5. `structure` — what each node's values are: uniform, integer-valued, piecewise constant,
   bounded with plateaus (`analysis/value_structure.py`), and which nodes are hashes; its cell
   ids and hash outputs have slope 0 in the footprint (computed before it; None in the
   paper's, the Table 1 and the ad hoc configurations);
6. `table` — the candidate sites, each call site with its matched rule and pattern (or the
   exact discrete form the structure gives it, `discrete.py`);
7. `polynomials` — which nodes are polynomials of one fract site (the variance model).

`compile_program` builds the bundle and passes it to `band_limit`; `compiler.dump` prints any
stage from the same bundle, so what a dump shows is what the rewrite used.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from bandlimit.analysis.candidates import Site
from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.footprint import Footprint, NoiseCap, ScreenInputs, make_footprint
from bandlimit.analysis.gabor import gabor_kernels, kernel_sum
from bandlimit.analysis.lattice import NoiseStats, calibrate, lattice_noises
from bandlimit.analysis.ranges import value_ranges
from bandlimit.analysis.time_kernel import time_kernel
from bandlimit.analysis.value_structure import ValueStructure, value_structure
from bandlimit.ir import Node
from bandlimit.ir.program import InlinedCall
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.polynomials import FractPolynomials
from bandlimit.rewrite.sites import (
    SiteTable,
    feeding_hashes,
    site_table,
    structured,
    zero_slope,
)

Interval = tuple[float, float]


@dataclass(frozen=True)
class Analyses:
    """Side tables of the original DAG under `root` (spatial input `point`). The footprint
    and the polynomial table memoize what they are asked, functions of the original alone."""

    root: Node
    point: Node
    options: RewriteOptions
    screen: ScreenInputs
    dependence: Mapping[Node, frozenset[int]]
    ranges: Mapping[Node, Interval]
    noise_stats: Mapping[Node, NoiseStats]
    footprint: Footprint
    structure: ValueStructure | None
    table: SiteTable
    polynomials: FractPolynomials  # empty without the variance model
    variance_model: bool = False  # whether the variance model is on (noise residuals, fracts)
    site_at: Mapping[Node, Site] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "site_at", MappingProxyType({s.node: s for s in self.table.sites}))

    @property
    def sites(self) -> list[Site]:
        return self.table.sites

    def varies(self, node: Node) -> bool:
        """Whether a node depends on the spatial input (a node built after the analyses, not in
        the original DAG, is taken to vary)."""
        deps = self.dependence.get(node)
        return True if deps is None else bool(deps)


def analyse(root: Node, point: Node, options: RewriteOptions,
            calls: Mapping[Node, InlinedCall] | None = None) -> Analyses:
    """Every side table of the DAG under `root` for a rewrite under `options`; `calls` (the
    front end's inlined user calls) lets lattice-noise calls be sites."""
    screen = ScreenInputs.for_input(point)
    dependence = input_dependence(root, point)
    ranges = value_ranges(root)
    structure = value_structure(root, dependence) if structured(options) else None
    wanted = options.noise and not options.adhoc and options.footprint == "jacobian"
    hashed = feeding_hashes(root, structure)
    stats = (_noise_stats(root, point, calls, dependence, ranges, hashed) if wanted and calls
             else {})
    cells = zero_slope(root, options, structure, dependence)
    fades = _fading(root, point, options, calls, dependence, hashed) if stats and calls else {}
    kernels = _gabor_layers(root, point, options, stats, fades, dependence)
    caps = tuple(NoiseCap(n, s.std, fades.get(n), s.frequency, kernels.get(n, ()))
                 for n, s in stats.items())
    clock = time_kernel(root, options.shutter)
    footprint = make_footprint(options.footprint, screen, options.sigma, cells, caps, clock)
    table = site_table(root, point, options, calls, dependence, footprint, structure, ranges)
    modelled = (options.moments and options.footprint == "jacobian" and not options.table1_only
                and not options.adhoc)
    fracts = [s.node for s in table.sites if s.rule == "fract"]
    polys = FractPolynomials(fracts if modelled else ())
    return Analyses(root, point, options, screen, MappingProxyType(dependence),
                    MappingProxyType(ranges), MappingProxyType(stats), footprint, structure,
                    table, polys, modelled)


def _noise_stats(root: Node, point: Node, calls: Mapping[Node, InlinedCall],
                 dependence: Mapping[Node, frozenset[int]],
                 ranges: Mapping[Node, Interval],
                 hashed: frozenset[Node]) -> dict[Node, NoiseStats]:
    """Every noise value (Gabor noise included), calibrated; inner ones first."""
    found = lattice_noises(root, point, calls, lambda n: bool(dependence[n]), hashed=hashed)
    return {f.node: calibrate(f, _midpoint(ranges, f.node)) for f in found}


def _fading(root: Node, point: Node, options: RewriteOptions,
            calls: Mapping[Node, InlinedCall], dependence: Mapping[Node, frozenset[int]],
            hashed: frozenset[Node]) -> dict[Node, Node]:
    """The lattice coordinate of each noise that fades (a `noise` site's, not Gabor noise,
    whose kernels have exact forms): its slopes are zero where it has faded."""
    gabor = [k.node for k in gabor_kernels(root, point)] if options.gabor else []
    found = lattice_noises(root, point, calls, lambda n: bool(dependence[n]), exclude=gabor,
                           hashed=hashed)
    return {f.node: f.lattice for f in found}


def _gabor_layers(root: Node, point: Node, options: RewriteOptions,
                  stats: Mapping[Node, NoiseStats], fades: Mapping[Node, Node],
                  dependence: Mapping[Node, frozenset[int]]
                  ) -> dict[Node, tuple[tuple[Node, Node], ...]]:
    """The (α, d) of the kernels of each Gabor noise whose value is a sum of kernels and so
    fades with them (`gabor.kernel_sum`)."""
    if not options.gabor:
        return {}
    out: dict[Node, tuple[tuple[Node, Node], ...]] = {}
    for n in stats:
        if n in fades:
            continue
        kernels = kernel_sum(n, point, lambda m: bool(dependence.get(m, True)))
        if kernels:
            out[n] = tuple((k.alpha, k.d) for k in kernels)
    return out


def _midpoint(ranges: Mapping[Node, Interval], n: Node) -> float:
    lo, hi = ranges.get(n, (-math.inf, math.inf))
    return 0.5 * (lo + hi) if math.isfinite(lo) and math.isfinite(hi) else 0.0
