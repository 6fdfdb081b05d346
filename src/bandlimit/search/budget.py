"""The error–cost search's cost side (issue 15, item 4; docs/search.md, "The error–cost
search").

With a cost bound or `--pareto`, each site chooses among approximations, not just on or off:
gene 0 keeps the original, 1 is the configured band-limited form and 2… the site's other forms,
passed to the rewrite as `RewriteOptions.site_fract`: at a plain `fract` call site the rule
table's other `fract` variants (the exact theta series, box, tent, the adaptive Fourier series;
`rules.py`), and at any site whose helper has one, the `cheap` form (no exp, one regime: the
box capped at a period for fract, floor and the pulse trains, smoothstep for step, sign and the
φ-merges), which the unbounded compile never emits. The genomes with every such site cheap
(the others replaced, or kept) are evaluated first (`cheap_genomes`): under a tight bound they
are often the only band-limited outputs that fit.

Cost is the static cost model's (`render.cost`): SPIR-V instructions on the heaviest path of
the `shade_bl` form. Counting every candidate by compiling SPIR-V takes a third of a second or
more, so the search prices a genome by an estimate (`CostModel.estimate`): its plain IR
operations plus what its helper calls cost, each helper priced from real counts as it first
appears. The bound is checked on the real count of the emitted output (`CostModel.real`,
cached per genome), and a genome that violates it is never returned: the next best by error
is counted instead, and the original (which costs what the shader costs) is the last resort.

The Pareto front of error against static cost (`tune --pareto`, as Yang & Barnes 2018 report
theirs): a genome dominates another when it is no worse in both training error and cost and
better in one. The front is taken twice: first over every rendered genome by its estimated
cost, then its members (at most `MAX_COUNTED`, spread over the front) are counted for real and
the front is taken again over the real counts, which is what the log reports (both numbers
per point).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import TypeVar

from bandlimit.analysis.candidates import Site
from bandlimit.compiler import CompileOptions, Result, analyses_of, compile_program
from bandlimit.defaults import BASELINE_SPP
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.ir.node import topological
from bandlimit.ir.ops import Op
from bandlimit.ir.program import Program
from bandlimit.render.cost import shader_cost
from bandlimit.rewrite.analyses import Analyses
from bandlimit.rewrite.options import CHEAP_FORMS, RewriteOptions, SiteForm
from bandlimit.rewrite.rules import variants_of
from bandlimit.search.genetic import Genome, genome_text

FRACT_VARIANTS: tuple[SiteForm | None, ...] = (None, "box", "tent", "fourier")  # None: exact
CHEAP: SiteForm = "cheap"
CHEAP_MODEL: SiteForm = "cheap_model"  # the cheap form over the cheap variance model's width
# the rule whose helper a site's pattern calls, where it is not the pattern's own name
_PATTERN_HELPER = {"checker": "pulsetrain"}
INFEASIBLE = 1e6  # the fitness of a genome over the bound: above any L2, ordered by its excess
REAL_TRIES = 8  # genomes whose real count is taken before falling back to the original
# A genome estimated from NEAR_BOUND/2 below the bound to NEAR_BOUND above it is counted for
# real before it is rendered or refused, for at most NEAR_SECONDS of counting per search (a
# count takes 0.3 s on color_circles, 3 s on noise2, whose genetic search more would starve):
# the estimate is ±15% on most genomes, so near the bound it cannot tell (color_circles: one
# genome estimated at 233 ops counts 202 ≤ 208, another estimated at 196 counts 221), and the
# search should spend its renders on genomes that can be returned.
NEAR_BOUND = 0.2
NEAR_SECONDS = 4.0

K = TypeVar("K")
Alternatives = tuple[tuple[SiteForm | None, ...], ...]  # per site, the forms of genes 2…
Counter = Callable[[str], int]  # shade_bl text → heaviest-path ops


@dataclass(frozen=True)
class CostBound:
    """What the search optimises cost against: `max_cost` × the original's ops,
    `max_cost_16spp` × the supersampling loop's (both: the tighter), and whether to report
    the Pareto front of error against cost."""

    max_cost: float | None = None
    max_cost_16spp: float | None = None
    pareto: bool = False

    def __post_init__(self) -> None:
        for bound in (self.max_cost, self.max_cost_16spp):
            if bound is not None and not bound > 0:
                raise ValueError("a cost bound must be positive")

    @property
    def bounded(self) -> bool:
        return self.max_cost is not None or self.max_cost_16spp is not None

    @property
    def active(self) -> bool:
        return self.bounded or self.pareto

    def limit(self, original_ops: int, supersampled_ops: int) -> float | None:
        """The bound in heaviest-path instructions, or None without one."""
        limits = [b * ops for b, ops in ((self.max_cost, original_ops),
                                         (self.max_cost_16spp, supersampled_ops))
                  if b is not None]
        return min(limits) if limits else None


def _helper_rules(site: Site) -> tuple[str, ...]:
    """The rules whose helpers a site's band-limited form calls: its own, its pattern's, and
    step for a φ-merge (the band-limited step of its condition)."""
    if site.kind == "select":
        return ("step",)
    if site.kind != "call":
        return ()
    pattern = getattr(site.matched, "pattern", None)
    name = pattern.pattern.name if pattern is not None else site.rule
    return (site.rule, _PATTERN_HELPER.get(name, name))


def site_alternatives(search: Result, rewrite: RewriteOptions) -> Alternatives:
    """Per site the forms its genes 2… select: the `fract` variants other than the configured
    one at plain `fract` call sites, then `cheap` where a rule the site calls has that form."""
    if rewrite.adhoc:
        return ((),) * len(search.rewritten.sites)
    configured = rewrite.fract
    others = tuple(v for v in FRACT_VARIANTS if v != configured)
    out: list[tuple[SiteForm | None, ...]] = []
    modelled = search.rewritten.modelled
    for s in search.rewritten.sites:
        forms = others if s.kind == "call" and s.rule == "fract" else ()
        if any(CHEAP in variants_of(r) for r in _helper_rules(s)):
            forms = (*forms, CHEAP)
        # the cheap model where the variance model gives the site its width (or its mean):
        # the cheap form over it where there is one, else the site's own (a sin's attenuation)
        if s.index in modelled:
            forms = (*forms, CHEAP_MODEL)
        out.append(forms)
    return tuple(out)


def cheap_genomes(alternatives: Alternatives, kinds: Sequence[str] = ()) -> tuple[Genome, ...]:
    """The seeds of the error–cost search: every site with a cheap form at it, the others
    replaced; the others kept; only the sites whose alternatives are cheap forms alone (steps,
    signs, pulse trains, sines: no fract) cheap, the rest kept (circles: the disc's edge
    smoothed, its cell coordinates not); the same with the product sites' means from the cheap
    model (`kinds`: each site's kind; color_circles: the squares of its cell coordinates); and
    the cheap model at every site that has it, the rest kept."""
    def gene(form: SiteForm, a: tuple[SiteForm | None, ...]) -> int | None:
        return 2 + a.index(form) if form in a else None

    def kept(genes: Sequence[int | None]) -> Genome:
        return tuple(0 if g is None else g for g in genes)

    cheap = [gene(CHEAP, a) for a in alternatives]
    model = [gene(CHEAP_MODEL, a) for a in alternatives]
    if all(g is None for g in cheap + model):
        return ()
    outer = [g if set(a) <= set(CHEAP_FORMS) else None for g, a in zip(cheap, alternatives)]
    products = [m if k == "product" else o for o, m, k in
                zip(outer, model, (*kinds, *[""] * (len(outer) - len(kinds))))]
    genomes = (tuple(1 if g is None else g for g in cheap), kept(cheap), kept(outer),
               kept(products), kept(model))
    return tuple(g for g in dict.fromkeys(genomes) if any(g))


def choice_counts(alternatives: Alternatives) -> tuple[int, ...]:
    return tuple(2 + len(a) for a in alternatives)


def assignment(genome: Sequence[int], alternatives: Alternatives
               ) -> tuple[tuple[int, SiteForm | None], ...]:
    """The per-site variants a genome selects (`RewriteOptions.site_fract`)."""
    return tuple((i, alternatives[i][g - 2]) for i, g in enumerate(genome) if g >= 2)


def genome_rewrite(rewrite: RewriteOptions, genome: Sequence[int],
                   alternatives: Alternatives) -> RewriteOptions:
    chosen = assignment(genome, alternatives)
    return replace(rewrite, site_fract=chosen) if chosen else rewrite


def _ops(text: str) -> int:
    return shader_cost(text).ops


_FREE = frozenset({Op.CONST, Op.INPUT, Op.UNIFORM})
Helper = tuple[str, str]  # (helper name, type): what one call of it costs


@dataclass(frozen=True)
class Shape:
    """What the estimate reads of one output: its plain operations (IR nodes outside helper
    bodies, each about one instruction) and every helper call."""

    plain: int
    helpers: tuple[Helper, ...]

    @staticmethod
    def of(result: Result) -> Shape:
        nodes = topological(result.rewritten.result)
        plain = sum(1 for n in nodes if n.op not in _FREE and n.op != Op.HELPER)
        return Shape(plain, tuple(sorted((str(n.attr), str(n.type))
                                         for n in nodes if n.op == Op.HELPER)))


@dataclass
class CostModel:
    """Real counts of a program's outputs, and the estimate of a genome's the search uses.

    The estimate compiles the genome (milliseconds for a small shader, no SPIR-V) and adds its
    plain operations to what its helper calls cost. A helper's cost is learnt from real
    counts: the first output that calls helpers not yet priced is counted for real, and what
    its count leaves over its plain operations and the priced helpers is shared among the new
    ones. So patterns (one fused helper for several sites) and shared derivatives are priced
    as the output has them, which an estimate adding up sites counted alone is not."""

    program: Program
    rewrite: RewriteOptions
    alternatives: Alternatives
    original: int  # ops of the original at one sample
    supersampled: int  # ops of its supersampling loop
    count: Counter = _ops

    def __post_init__(self) -> None:
        self._real: dict[tuple[Genome, tuple[tuple[int, float], ...]], int] = {}
        self._estimates: dict[Genome, float] = {}
        self._analyses: dict[RewriteOptions, Analyses] = {}
        self.helper_cost: dict[Helper, float] = {}
        n = len(self.alternatives)
        self.none = self.real((0,) * n)
        # Each alternative priced alone first: learnt beside other new helpers, the 512-term
        # Fourier loop would be shared out as if it cost what they do, and a cheap step learnt
        # beside bl_fract_moments as if it cost half of that (circles1: its 35-op genome was
        # estimated over the bound and never rendered).
        for i, alts in enumerate(self.alternatives):
            for gene in range(2, 2 + len(alts)):
                self.estimate(tuple(gene if j == i else 0 for j in range(n)))

    @staticmethod
    def of(program: Program, original_text: str, rewrite: RewriteOptions,
           alternatives: Alternatives, samples: int = BASELINE_SPP,
           count: Counter = _ops) -> CostModel:
        return CostModel(program, rewrite, alternatives, shader_cost(original_text).ops,
                         shader_cost(original_text, samples).ops, count)

    def compile_options(self, genome: Sequence[int],
                        coefficients: Mapping[int, float] | None = None) -> CompileOptions:
        return CompileOptions(rewrite=genome_rewrite(self.rewrite, genome, self.alternatives),
                              sites=tuple(i for i, g in enumerate(genome) if g),
                              coefficients=dict(coefficients or {}), as_shade=True)

    def _compile(self, genome: Sequence[int],
                 coefficients: Mapping[int, float] | None = None) -> Result:
        options = self.compile_options(genome, coefficients)
        if options.rewrite not in self._analyses:  # once per set of variants, not per genome
            self._analyses[options.rewrite] = analyses_of(self.program, options.rewrite)
        return compile_program(self.program, options, self._analyses[options.rewrite])

    def real(self, genome: Sequence[int], coefficients: Mapping[int, float] | None = None) -> int:
        """The static count of the output a genome (and its coefficients) emits."""
        key = (tuple(int(g) for g in genome), tuple(sorted((coefficients or {}).items())))
        if key not in self._real:
            self._real[key] = self.count(self._compile(genome, coefficients).glsl)
        return self._real[key]

    def known(self, genome: Sequence[int]) -> int | None:
        """The real count of a genome's output (coefficients 1) if it was taken, else None."""
        return self._real.get((tuple(int(g) for g in genome), ()))

    def estimate(self, genome: Sequence[int]) -> float:
        key = tuple(int(g) for g in genome)
        if key not in self._estimates:
            shape = Shape.of(self._compile(key))
            new = [h for h in shape.helpers if h not in self.helper_cost]
            if new:
                known = sum(self.helper_cost[h] for h in shape.helpers if h not in new)
                share = max(self.real(key) - shape.plain - known, 0.0) / len(new)
                self.helper_cost.update((h, share) for h in new)
            self._estimates[key] = float(shape.plain + sum(self.helper_cost[h]
                                                           for h in shape.helpers))
        return self._estimates[key]

    @property
    def counted(self) -> int:
        """How many outputs were compiled to SPIR-V and counted."""
        return len(self._real)


class BudgetedFitness:
    """The training error of a genome whose estimated cost is within `limit`; a genome over
    it is not rendered and scores `INFEASIBLE` plus its relative excess, so the genetic
    search is steered back towards the bound. `errors` holds every rendered genome's."""

    def __init__(self, error: Callable[[Genome], float], model: CostModel,
                 limit: float | None) -> None:
        self.error, self.model, self.limit = error, model, limit
        self.errors: dict[Genome, float] = {}
        self.near_counts = 0  # genomes near the bound counted for real, and the time it took
        self.near_seconds = 0.0
        self._scores: dict[Genome, float] = {}

    def __call__(self, genome: Genome) -> float:
        if genome not in self._scores:
            self._scores[genome] = self._score(genome)
        return self._scores[genome]

    def _score(self, genome: Genome) -> float:
        estimate = self.model.estimate(genome)
        if self.limit is not None and not self._fits(genome, estimate):
            return INFEASIBLE + max(estimate, self.model.known(genome) or 0) / self.limit
        value = self.error(genome)
        self.errors[genome] = value
        return value

    def _fits(self, genome: Genome, estimate: float) -> bool:
        """Whether a genome is within the bound: by its real count where that is known or the
        estimate is near the bound (while counts are left), else by the estimate."""
        assert self.limit is not None
        known = self.model.known(genome)
        near = -0.5 * NEAR_BOUND <= estimate / self.limit - 1.0 <= NEAR_BOUND
        if known is None and near and self.near_seconds < NEAR_SECONDS:
            start = time.monotonic()
            known = self.model.real(genome)
            self.near_counts += 1
            self.near_seconds += time.monotonic() - start
        return (known if known is not None else estimate) <= self.limit


@dataclass(frozen=True)
class Choice:
    genome: Genome
    ops: int  # its real count
    notes: tuple[str, ...]  # what the check rejected, and any fallback


def choose_within(errors: Mapping[Genome, float], model: CostModel, limit: float,
                  tries: int = REAL_TRIES) -> Choice:
    """The lowest-error rendered genome whose real count is within `limit`, counting at most
    `tries` in order of error; else the original, if it fits; else a diagnostic. A rejected
    genome teaches how far the estimate ran low (the largest ratio so far of what its count
    and its estimate add to the original's), and a genome whose estimate so scaled is over the
    limit is passed over without a count."""
    ranked = sorted((g for g, e in errors.items() if e < INFEASIBLE),
                    key=lambda g: (errors[g], model.estimate(g), g))
    notes: list[str] = []
    scale, counted = 1.0, 0
    for genome in ranked:
        if counted == tries:
            break
        known = model.known(genome)
        if known is not None and known <= limit:  # counted already (near the bound)
            return Choice(genome, known, tuple(notes))
        estimate = model.estimate(genome)
        if known is not None or model.none + (estimate - model.none) * scale > limit:
            continue
        ops = model.real(genome)
        counted += 1
        if ops <= limit:
            return Choice(genome, ops, tuple(notes))
        scale = max(scale, (ops - model.none) / max(estimate - model.none, 1.0))
        notes.append(f"genome {genome_text(genome)} estimated {estimate:.0f} ops but counts "
                     f"{ops} > the bound {limit:.0f}: rejected")
    none = (False,) * len(model.alternatives)
    ops = model.real(none)
    if ops > limit:
        raise BandlimitError([Diagnostic(
            f"the cost bound ({limit:.0f} ops) is below the original's own cost ({ops} ops)",
            path="<tune>", hint="raise --max-cost / --max-cost-16spp")])
    notes.append("no candidate within the cost bound was found: the original is returned")
    return Choice(none, ops, tuple(notes))


MAX_COUNTED = 24  # real counts per front (a third of a second or more each)


@dataclass(frozen=True)
class ParetoPoint:
    genome: Genome
    error: float  # mean L2 on the training views
    ops: int  # real heaviest-path count of its output
    estimate: float  # the additive estimate the search used


def non_dominated(points: Iterable[tuple[K, float, float]], tolerance: float = 0.0
                  ) -> list[tuple[K, float, float]]:
    """The (key, error, cost) points no other point dominates, by increasing cost (equal
    points: the first in cost-then-error order stays). With `tolerance`, a costlier point
    must also lower the error by more than that fraction (the GA's tie tolerance: 0.1% is
    far below the ground truth's noise)."""
    front: list[tuple[K, float, float]] = []
    for key, error, cost in sorted(points, key=lambda p: (p[2], p[1])):
        if not front or error < front[-1][1] * (1.0 - tolerance):
            if front and front[-1][2] == cost:  # same cost, lower error: replaces it
                front.pop()
            front.append((key, error, cost))
    return front


def _spread(items: Sequence[K], count: int) -> list[K]:
    if len(items) <= count or count < 2:
        return list(items[:max(count, 0)]) if count < 2 else list(items)
    step = (len(items) - 1) / (count - 1)
    return [items[round(k * step)] for k in range(count)]


def pareto_front(errors: Mapping[Genome, float], model: CostModel,
                 counted: int = MAX_COUNTED, tolerance: float = 0.0) -> tuple[ParetoPoint, ...]:
    """The front of the rendered genomes, over real counts (see the module docstring)."""
    rendered = [(g, e, model.estimate(g)) for g, e in errors.items() if e < INFEASIBLE]
    estimated = _spread(non_dominated(rendered, tolerance), counted)
    real = non_dominated(((g, e, float(model.real(g))) for g, e, _ in estimated), tolerance)
    return tuple(ParetoPoint(g, e, int(c), model.estimate(g)) for g, e, c in real)
