"""The candidate sites of one rewrite configuration, in genome order.

Beyond the generic kinds of `analysis/candidates.py` (built-in calls, products, φ-merges):

- `texture`: `texture(sampler, uv)` with a varying `uv` (→ `textureGrad` with the footprint);
- `gabor`: a Gabor kernel product (`analysis/gabor.py`; → its exact Gaussian convolution);
- `noise`: an inlined call that is lattice noise (`analysis/lattice.py`; → its attenuation);
- `lighting`: a Blinn–Phong lobe or Lambert ramp of a varying unit normal (`lighting.py`; → its
  average over the normals of the pixel), under the jacobian footprint;
- `sampled` (with `RewriteOptions.sampled`): a residue with no closed form, a loop's min-distance
  reduction or a per-cell hash value (`sampled.py`; → its average at k offsets), numbered last.

A Gabor or noise site stands for everything it is made of: the sites inside it
(reachable from the result only through it) are not candidates of their own. Nodes that feed a
hash are never sites, nor are the hash outputs themselves (`hashes`): a band-limited cell index
hashes to garbage, and a band-limited hash is its mean. Under the jacobian footprint, a call or
select whose argument has no slope at all (a function of hash outputs) is not a site either. The
`adhoc` configuration has only `step` sites (the hand-written `smoothstep`/`fwidth` idiom).

Each call site is matched here, once: it carries its rule-table record and the original argument
it smooths (`rules.Matched`), and the composite pattern rooted at it (`patterns.py`) if any.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field, replace

import bandlimit.ir as ir
from bandlimit.analysis.candidates import (
    Site,
    SiteKind,
    candidate_sites,
    condition_leaves,
    past_hard_edges,
)
from bandlimit.analysis.cells import CellFunction, cell_functions
from bandlimit.analysis.dependence import input_dependence
from bandlimit.analysis.footprint import Footprint, JacobianFootprint, ScreenInputs
from bandlimit.analysis.gabor import GaborKernel, gabor_kernels
from bandlimit.analysis.lattice import (
    LatticeNoise,
    cell_indices,
    hash_nodes,
    hashed_nodes,
    interior,
    lattice_noises,
)
from bandlimit.analysis.ranges import FULL, Interval, value_ranges
from bandlimit.analysis.value_structure import Structure, ValueStructure, value_structure
from bandlimit.ir import Node
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import InlinedCall
from bandlimit.rewrite.discrete import affine_over_range, constant_per_cell, frozen, site_form
from bandlimit.rewrite.distance_sites import match_distance
from bandlimit.rewrite.lighting import LightTerm, light_terms, lobe_ramps
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.rewrite.patterns import match_pattern
from bandlimit.rewrite.polar import linear_to_output, match_polar, of_angle
from bandlimit.rewrite.rules import Matched, match_call
from bandlimit.rewrite.sampled import sampled_roots

Varies = Callable[[Node], bool]
Dependence = Mapping[Node, frozenset[int]]


@dataclass(frozen=True)
class SiteTable:
    """The sites, and what the special kinds matched (keyed by the site's node)."""

    sites: list[Site]
    gabor: Mapping[Node, GaborKernel] = field(default_factory=dict)
    noise: Mapping[Node, LatticeNoise] = field(default_factory=dict)
    cells: Mapping[Node, CellFunction] = field(default_factory=dict)
    lighting: Mapping[Node, LightTerm] = field(default_factory=dict)


def is_texture_site(node: Node, varies: Varies) -> bool:
    return (node.op == Op.CALL and node.attr == "texture" and len(node.args) == 2
            and node.args[0].type.scalar == "sampler2D" and varies(node.args[1]))


@dataclass(frozen=True, slots=True)
class _Texture:
    name: str = "texture"


def _order(root: Node) -> Callable[[Site], int]:
    position = {n: i for i, n in enumerate(topological(root))}
    return lambda site: position[site.node]


def structured(options: RewriteOptions) -> bool:
    """Whether the value structure decides sites (not in the paper's or the ad hoc configs)."""
    return (options.hashes and options.footprint == "jacobian" and not options.table1_only
            and not options.adhoc)


def zero_slope(root: Node, options: RewriteOptions, structure: ValueStructure | None,
               dependence: Dependence) -> frozenset[Node]:
    """What the footprint holds constant: the lattice cell ids, and with the value structure
    its cell ids, hash outputs and the discontinuous calls left alone on piecewise-constant
    arguments (`discrete.constant_per_cell`)."""
    cells = cell_indices(root) if options.hashes else frozenset()
    if structure is None:
        return cells
    varies: Varies = lambda n: bool(dependence[n])  # noqa: E731
    return cells | structure.zero_slope() | constant_per_cell(root, structure, varies,
                                                              options.patterns)


def feeding_hashes(root: Node, structure: ValueStructure | None) -> frozenset[Node]:
    """What feeds a hash: `lattice.hashed_nodes` and, with the value structure, its hashes'
    inputs (so that value noise over any hash is lattice noise) less the roundings inside a
    hash (`mod289`'s `floor(x / 289)`): only a cell id is a lattice's cell."""
    hashed = hashed_nodes(root)
    if structure is None:
        return hashed
    inside = {n for n in structure.hashed if n.op == Op.CALL and n.attr == "floor"
              and structure.piecewise(n.args[0])}
    return hashed | (structure.hashed - inside)


def site_table(root: Node, point: Node, options: RewriteOptions,
               calls: Mapping[Node, InlinedCall] | None, dependence: Dependence,
               footprint: Footprint, structure: ValueStructure | None = None,
               ranges: Mapping[Node, Interval] | None = None) -> SiteTable:
    """Every candidate site under the options, numbered in topological order; `dependence`,
    `footprint`, `structure` (the value structure, None: none) and `ranges` (with the
    structure) are the analyses' (`analyses.py`)."""
    if options.adhoc:
        def step_only(node: Node, varies: Varies) -> Matched | None:
            matched = match_call(node, varies)
            return matched if matched is not None and matched.name == "step" else None
        return SiteTable(candidate_sites(root, point, step_only, ["call"], dependence))

    def call_site(node: Node, varies: Varies) -> Matched | _Texture | None:
        if options.textures and is_texture_site(node, varies):
            return _Texture()
        return match_call(node, varies, options.table1_only)

    kinds: list[SiteKind] = ["call"]
    if options.footprint == "jacobian" and options.covariance:
        kinds.append("product")
    if options.selects:
        kinds.append("select")
    sites = candidate_sites(root, point, call_site, kinds, dependence)
    if options.footprint == "paper":
        # Table 1's x² row: squares are sites under the paper's model too.
        sites += [s for s in candidate_sites(root, point, lambda n, v: None, ["product"],
                                             dependence)
                  if s.rule == "square"]
    sites = [Site(s.index, s.node, "texture", s.rule) if s.rule == "texture" else s for s in sites]

    gabor = {k.node: k for k in gabor_kernels(root, point)} if options.gabor else {}
    noise = _noises(root, point, options, calls, dependence, gabor, structure)
    lights, ramps = _lights(root, options, dependence)
    special = set(gabor) | set(noise) | set(lights)
    inside = (interior(root, set(gabor) | set(noise)) if gabor or noise else frozenset()) | ramps
    hashed = hashed_nodes(root) | hash_nodes(root) if options.hashes else frozenset()
    if structure is not None:
        hashed = (hashed | structure.hashed | structure.hashes) - structure.white
    kept = [s for s in sites if s.node not in special and s.node not in inside
            and s.node not in hashed]
    if options.footprint == "jacobian":
        kept = [s for s in kept if _has_footprint(s, footprint)]
    kept += [s for s in _structural_sites(gabor, noise, lights) if s.node not in inside]
    merged = sorted(kept, key=_order(root))
    cells: dict[Node, CellFunction] = {}
    if structure is not None:
        merged, cells = _structured(root, merged, structure, ranges or {}, dependence,
                                    options.patterns, inside)
    numbered = [Site(i, s.node, s.kind, s.rule, s.matched) for i, s in enumerate(merged)]
    if options.patterns:
        numbered = _with_patterns(numbered, lambda n: bool(dependence[n]))
    numbered = _with_polar(numbered, root)
    if structure is not None:
        numbered = _with_forms(numbered, structure)
    if options.sampled:  # numbered last: the other sites keep their indices
        numbered += _sampled_sites(root, len(numbered), dependence, structure,
                                   special | inside, cells)
    return _table(numbered, gabor, noise, cells, lights)


def _structural_sites(gabor: Mapping[Node, GaborKernel], noise: Mapping[Node, LatticeNoise],
                      lights: Mapping[Node, LightTerm]) -> list[Site]:
    """The sites matched by structure, not by a call's rule: Gabor kernels, lattice noises,
    lighting terms (numbered later)."""
    return ([Site(0, n, "gabor", "gabor") for n in gabor]
            + [Site(0, n, "noise", "noise") for n in noise]
            + [Site(0, n, "lighting", t.kind) for n, t in lights.items()])


def _table(sites: list[Site], gabor: Mapping[Node, GaborKernel],
           noise: Mapping[Node, LatticeNoise], cells: Mapping[Node, CellFunction],
           lights: Mapping[Node, LightTerm]) -> SiteTable:
    """The sites and what their special kinds matched, for the sites that are left."""
    live = {s.node for s in sites}
    return SiteTable(sites, {n: k for n, k in gabor.items() if n in live},
                     {n: f for n, f in noise.items() if n in live},
                     {n: f for n, f in cells.items() if n in live},
                     {n: t for n, t in lights.items() if n in live})


def _structured(root: Node, sites: list[Site], structure: ValueStructure,
                ranges: Mapping[Node, Interval], dependence: Dependence, patterns: bool,
                inside: frozenset[Node]) -> tuple[list[Site], dict[Node, CellFunction]]:
    """What the value structure decides: the sites less the frozen ones, plus the per-cell
    functions (`analysis/cells.py`), less whatever reaches the output only through a hard
    comparison (`candidates.past_hard_edges`)."""
    sites = _unfrozen(sites, structure, _range_of(ranges), lambda n: bool(dependence[n]),
                      patterns)
    cells = {f.node: f for f in cell_functions(root, structure, {s.node for s in sites}, inside)}
    sites = sorted(sites + [Site(0, n, "cell", "cell") for n in cells], key=_order(root))
    soft = past_hard_edges(root, [s.node for s in sites if s.kind == "select"])
    return [s for s in sites if s.node in soft], cells


def _sampled_sites(root: Node, first: int, dependence: Dependence,
                   structure: ValueStructure | None, taken: Collection[Node],
                   cells: Collection[Node]) -> list[Site]:
    """The sampled rule's sites (`sampled.py`), numbered from `first`, none inside a Gabor or
    lattice-noise site (`taken`). Inside a noise that verification keeps, a sampled site
    changes nothing the attenuation leaves and costs k copies, and verification keeps such
    ties (Book of Shaders 3d-cnoise: 774 → 6766 instructions, above 16 spp's 5474). A per-cell
    value that is a `cell` site already (`cells`: its kernel-weighted average) is not offered."""
    roots = [n for n in sampled_roots(root, lambda n: bool(dependence[n]), structure, taken)
             if n not in cells]  # a per-cell value that is a `cell` site already
    return [Site(first + i, n, "sampled", "sampled") for i, n in enumerate(roots)]


def _noises(root: Node, point: Node, options: RewriteOptions,
            calls: Mapping[Node, InlinedCall] | None, dependence: Dependence,
            gabor: Mapping[Node, GaborKernel],
            structure: ValueStructure | None) -> dict[Node, LatticeNoise]:
    if not (options.noise and calls):
        return {}
    return {f.node: f for f in lattice_noises(root, point, calls, lambda n: bool(dependence[n]),
                                              exclude=gabor,
                                              hashed=feeding_hashes(root, structure))}


def _lights(root: Node, options: RewriteOptions,
            dependence: Dependence) -> tuple[dict[Node, LightTerm], frozenset[Node]]:
    """The lighting terms (`lighting.py`; their forms need the normal's slopes) and the ramps
    only their lobes read. Unlike a Gabor or noise site's, what builds a lit normal stays a
    candidate: the band-limited bump is the mean normal."""
    if options.footprint != "jacobian" or options.table1_only:
        return {}, frozenset()
    lights = light_terms(root, lambda n: bool(dependence[n]))
    return lights, lobe_ramps(root, lights)


def _with_patterns(sites: list[Site], varies: Varies) -> list[Site]:
    """The sites, each call site with the composite pattern rooted at it (if any)."""
    at = {s.node: s for s in sites}

    def site_at(node: Node, rule: str) -> Site | None:
        site = at.get(node)
        return site if site is not None and site.rule == rule else None

    out = []
    for s in sites:
        if isinstance(s.matched, Matched):
            found = (match_pattern(s.rule, s.node, varies, site_at)
                     or match_distance(s.rule, s.node, varies, site_at))
            if found is not None:
                s = replace(s, matched=replace(s.matched, pattern=found))
        out.append(s)
    return out


def _with_polar(sites: list[Site], root: Node) -> list[Site]:
    """Each call site without a composite pattern, with `polar.py`'s form (a varying-weight mix,
    a function of an angle across its seam) if it has one."""
    out = []
    linear = linear_to_output(root) if any(of_angle(s.node) for s in sites) else frozenset()
    for s in sites:
        if isinstance(s.matched, Matched) and s.matched.pattern is None:
            found = match_polar(s.rule, s.node, s.matched, linear)
            if found is not None:
                s = replace(s, matched=replace(s.matched, pattern=found))
        out.append(s)
    return out


def _range_of(ranges: Mapping[Node, Interval]) -> Callable[[Node], Interval]:
    return lambda n: ranges.get(n, FULL)


def _frozen_site(site: Site, structure: ValueStructure,
                 ranges: Callable[[Node], Interval]) -> list[Node] | None:
    """The roots of what a site leaves unsmoothed (itself included), or None if it stays: a
    discontinuous call on a discrete or plateaued argument with no exact form (`discrete.py`);
    nothing more for a call on a uniform argument or a piecewise-affine call that is affine
    over its argument's range (both already exact)."""
    if site.kind != "call" or not isinstance(site.matched, Matched):
        return None
    if (structure.of(site.matched.smoothed) == Structure.UNIFORM
            or affine_over_range(site.matched, site.node, ranges)):
        return []
    return [site.node] if frozen(site.node, structure) else None


def _unfrozen(sites: list[Site], structure: ValueStructure, ranges: Callable[[Node], Interval],
              varies: Varies, patterns: bool) -> list[Site]:
    """The sites less the frozen ones and every site under them; a site whose composite
    pattern matches (`patterns.py`, over these sites) is never frozen."""
    at = {s.node: s for s in sites}

    def site_at(node: Node, rule: str) -> Site | None:
        site = at.get(node)
        return site if site is not None and site.rule == rule else None

    roots: list[Node] = []
    dropped: set[Node] = set()
    for s in sites:
        found = _frozen_site(s, structure, ranges)
        if found is None or patterns and match_pattern(s.rule, s.node, varies, site_at):
            continue
        dropped.add(s.node)
        roots.extend(found)
    below = set(topological(roots)) if roots else set()
    return [s for s in sites if s.node not in dropped and s.node not in below]


def _with_forms(sites: list[Site], structure: ValueStructure) -> list[Site]:
    """Each call site without a composite pattern, with its exact discrete form (if any)."""
    out = []
    for s in sites:
        if s.kind == "call" and isinstance(s.matched, Matched) and s.matched.pattern is None:
            former = site_form(s.node, structure)
            if former is not None:
                s = replace(s, matched=replace(s.matched, pattern=former(s)))
        out.append(s)
    return out


def _comparison_differences(cond: Node) -> list[Node]:
    out = []
    for c in condition_leaves(cond):
        lo, hi = c.args if c.op in (Op.LT, Op.LE) else reversed(c.args)
        out.append(ir.sub(hi, lo))
    return out


def _has_footprint(site: Site, footprint: Footprint) -> bool:
    """Whether a call or select site's smoothed argument moves across the footprint at all: a
    function of hash outputs alone (constant over each cell, `lattice.hash_nodes`) has a
    footprint of zero, and band-limiting it would change nothing."""
    if site.kind == "select":
        args = _comparison_differences(site.node.args[0])
    elif site.kind == "call" and isinstance(site.matched, Matched):
        args = [site.matched.smoothed]
    else:
        return True
    assert isinstance(footprint, JacobianFootprint)
    return not args or any(g is not None for a in args for g in footprint.gradient(a))


def find_sites(root: Node, point: Node, options: RewriteOptions,
               calls: Mapping[Node, InlinedCall] | None = None) -> list[Site]:
    """The candidate sites under the rewrite's options, in genome order (the compiler takes
    them from its analyses; this is for callers that want the sites alone)."""
    dependence = input_dependence(root, point)
    structure = value_structure(root, dependence) if structured(options) else None
    footprint = JacobianFootprint(ScreenInputs.for_input(point),
                                  cells=zero_slope(root, options, structure, dependence))
    ranges = value_ranges(root) if structure is not None else None
    return site_table(root, point, options, calls, dependence, footprint, structure, ranges).sites


def past_hard_selects(root: Node, sites: list[Site], on: frozenset[int]) -> frozenset[int]:
    """The sites of `on` that still reach the output when only the select sites of `on` are
    blended: a site below the condition of a select left hard only moves its edge
    (`candidates.past_hard_edges`), so a set of sites is measured and emitted without it
    (fuzz seed 715, reduced: `abs(p.y) < 1.0 ? …` with the select off and the abs on)."""
    while True:
        blended = [s.node for s in sites if s.kind == "select" and s.index in on]
        soft = past_hard_edges(root, blended)
        kept = frozenset(i for i in on if sites[i].node in soft)
        if kept == on:
            return kept
        on = kept


def site_argument(site: Site, table: SiteTable) -> Node:
    """The original expression whose footprint a site's band-limited form uses (dumps, reports);
    for a select, its condition (the caller takes the comparison's difference)."""
    if site.kind == "texture":
        return site.node.args[1]
    if site.kind == "gabor":
        return table.gabor[site.node].d
    if site.kind == "noise":
        return table.noise[site.node].lattice
    if site.kind == "lighting":
        return table.lighting[site.node].normal
    if site.kind == "sampled":
        return site.node
    if isinstance(site.matched, Matched):
        return site.matched.smoothed
    return site.node.args[0]
