"""`bandlimit tune`: choose the sites to replace and their footprint coefficients (DESIGN §5).

1. Compile the shader's *search variant* once: every site's switch and coefficient is a
   uniform, so every candidate below is drawn by this one program.
2. Ground truth of the original on the training and validation views (cached on disk), and
   the 16-spp baseline for reference.
3. Genetic search over genomes (one bit per site) with fitness = mean L2 over the training
   views; exhaustive when 2^N fits (`genetic.py`).
4. Nelder–Mead over the log-coefficients the best genome's output reads (`simplex.py`; the
   search variant's `Result.liveness` says which, without another rewrite); coefficients
   are rounded to 4 significant digits, each is dropped (back to 1) when that does not
   raise the error, and they are kept only if they beat coefficient 1.
   The result is never worse than the none- or all-replaced genome on the training views.
5. The none-replaced, all-replaced, genetic-best and tuned candidates re-scored on the
   validation views, and the specialized output (no uniforms left) compiled: the run's
   second and last rewrite.

With a cost bound (`TuneOptions.cost`: `--max-cost`, `--max-cost-16spp`) or `--pareto`, the
search is the error–cost search of `budget.py`: sites also choose cheaper approximations, a
genome over the bound (by the static-cost estimate) is never rendered, the chosen genome is the
best whose *real* static count fits, the output's own count is checked once more (coefficients
dropped, then the original, if it does not fit; `warnings` say so), and `--pareto` adds the
front of error against cost (`budget.pareto_front`) to the result.

`budget_s` bounds the whole run: the genetic search gets `genetic_share` of what is left
after the ground truth, Nelder–Mead the rest less a reserve for step 5. A KeyboardInterrupt
during steps 3–4 stops the search; step 5 still runs, so the best result so far comes back.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from bandlimit.back.glsl import EmitOptions, Target, emit_program
from bandlimit.compiler import CompileOptions, Result, SiteReport, compile_program
from bandlimit.defaults import BASELINE_SPP, GROUND_TRUTH_SPP, RESOLUTION
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.ir.program import Program
from bandlimit.render.context import device_name, gl_context
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import score
from bandlimit.render.quad import UniformValue
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import Scene, View, training_scene
from bandlimit.rewrite.bandlimit import RewriteOptions
from bandlimit.rewrite.liveness import SiteLiveness
from bandlimit.search.budget import (
    Alternatives,
    BudgetedFitness,
    CostBound,
    CostModel,
    ParetoPoint,
    cheap_genomes,
    choice_counts,
    choose_within,
    genome_rewrite,
    pareto_front,
    site_alternatives,
)
from bandlimit.search.genetic import (
    GeneticOptions,
    GeneticResult,
    Genome,
    SearchLog,
    genetic_search,
    genome_text,
    switched,
)
from bandlimit.search.objective import Assignment, ChoiceObjective, Objective
from bandlimit.search.progress import TuneProgress
from bandlimit.search.simplex import SimplexOptions, SimplexResult, tune_coefficients
from bandlimit.search.verify import guard_validation

BASELINE_SEED = 0  # the 16-spp baseline's samples; the ground truth's seed must differ
CANDIDATES = ("none", "all", "genetic", "tuned")


@dataclass(frozen=True)
class TuneOptions:
    """The run's options; the two searches keep their own (`--seed` seeds both). A budget of
    either search caps the share of `budget_s` the run gives it."""

    genetic: GeneticOptions = GeneticOptions()
    simplex: SimplexOptions = SimplexOptions()
    budget_s: float | None = None  # wall clock for the whole run
    genetic_share: float = 0.5  # of the budget left after the ground truth, the GA's part
    resolution: int = RESOLUTION
    gt_spp: int = GROUND_TRUTH_SPP
    gt_seed: int = 1
    baseline_spp: int = BASELINE_SPP
    rewrite: RewriteOptions = RewriteOptions()
    target: Target = "glsl330"
    cost: CostBound = CostBound()  # the error–cost search's bound and Pareto switch

    def __post_init__(self) -> None:
        if self.gt_seed == BASELINE_SEED:
            raise ValueError("the ground truth's seed must differ from the baseline's "
                             f"({BASELINE_SEED})")
        if min(self.resolution, self.gt_spp, self.baseline_spp) < 1:
            raise ValueError("resolution and sample counts must be positive")
        if self.budget_s is not None and self.budget_s < 0:
            raise ValueError("the budget cannot be negative")


@dataclass(frozen=True)
class Errors:
    train: float
    validation: float


@dataclass(frozen=True)
class CostSummary:
    """The error–cost search's side of a result: static counts (heaviest-path SPIR-V ops)."""

    original: int
    supersampled: int
    limit: float | None  # the bound in ops; None: --pareto alone
    ops: int  # the returned output's real count
    estimate: float  # the search's estimate of its genome
    counted: int  # outputs compiled and counted
    alternatives: tuple[tuple[str, ...], ...]  # per site, the forms of genes 2…
    pareto: tuple[ParetoPoint, ...] = ()
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class TuneResult:
    """The specialized shader and everything the log records."""

    glsl: str
    genome: Genome
    coefficients: Mapping[int, float]  # replaced, tunable sites only; others are 1
    errors: Mapping[str, Errors]  # none, all, genetic, tuned and "{baseline_spp}spp"
    sites: tuple[SiteReport, ...]
    tunable: frozenset[int]
    genetic: GeneticResult = field(repr=False)
    simplex: SimplexResult | None
    evaluations: int  # candidates rendered on the training views
    evaluations_per_second: float
    timings: Mapping[str, float]
    device: str
    resolution: int
    stopped_early: str | None
    options: TuneOptions
    compiled: Result = field(repr=False, compare=False)
    warnings: tuple[str, ...] = ()
    cost: CostSummary | None = None


class _Clock:
    def __init__(self, budget_s: float | None) -> None:
        self.start = time.monotonic()
        self.deadline = self.start + budget_s if budget_s is not None else None
        self.timings: dict[str, float] = {}
        self._mark = self.start

    def lap(self, name: str) -> None:
        now = time.monotonic()
        self.timings[name] = now - self._mark
        self._mark = now

    def left(self, reserve: float = 0.0) -> float | None:
        return None if self.deadline is None else max(0.0,
                                                      self.deadline - time.monotonic() - reserve)


def _round(c: float) -> float:
    return float(f"{c:.4g}")


def _capped(budget: float | None, cap: float | None) -> float | None:
    return cap if budget is None else budget if cap is None else min(budget, cap)


@dataclass
class _Space:
    """What the genetic search searches: each site's number of forms and, for the error–cost
    search, the cost model, the bound in ops and the fitness that enforces it."""

    alternatives: Alternatives
    model: CostModel | None = None
    limit: float | None = None
    budgeted: BudgetedFitness | None = None
    kinds: tuple[str, ...] = ()  # each site's kind (the seeds tell products apart)

    def fits(self, genome: Genome) -> bool:
        return self.model is None or self.limit is None or self.model.real(genome) <= self.limit


def tune(program: Program, options: TuneOptions = TuneOptions(), *,
         uniforms: Mapping[str, UniformValue] | None = None,
         textures: Mapping[str, np.ndarray] | None = None, scene: Scene | None = None,
         cache: GroundTruthCache | None = None, progress: TuneProgress | None = None) -> TuneResult:
    """Search sites and coefficients of a lowered program against its ground truth, on
    `scene`'s training views with its validation views as the guard (default: the plane's
    `training_scene`, which shares no view with the bench's and `eval`'s)."""
    scene = scene or training_scene()
    report = progress or TuneProgress()
    clock = _Clock(options.budget_s)
    ctx = gl_context()
    size = (options.resolution, options.resolution)
    # The one rewrite the search reads: every genome is drawn by it, and its liveness says
    # which coefficients each genome reads (`rewrite/liveness.py`).
    search = compile_program(program, CompileOptions(rewrite=options.rewrite, search_variant=True,
                                                     as_shade=True))
    original_text = emit_program(program, EmitOptions(as_kind="shade"))
    original = Renderer(original_text, size, uniforms=uniforms, textures=textures, ctx=ctx)
    views = {"train": scene.views("train"), "validation": scene.views("validation")}
    clock.lap("compile")
    space = _space(program, original_text, search, options)
    clock.lap("cost")
    truth = _ground_truths(original, views, options, cache, report)
    clock.lap("ground_truth")
    baseline = Sampling("gaussian", options.baseline_spp, BASELINE_SEED, options.rewrite.sigma,
                        options.rewrite.shutter)  # with a shutter: space × time samples
    base_errors = Errors(*(score([original.render(v, baseline) for v in views[k]], truth[k]).l2
                           for k in ("train", "validation")))
    clock.lap("baseline")

    renderers: dict[Assignment, Renderer] = {
        (): Renderer(search.glsl, size, uniforms=uniforms, textures=textures, ctx=ctx)}

    def renderer(key: Assignment) -> Renderer:
        # a search variant per set of alternatives: a site's form is compiled in
        if key not in renderers:
            rewrite = genome_rewrite(options.rewrite, _genome_of(key, len(search.sites)),
                                     space.alternatives)
            text = compile_program(program, CompileOptions(rewrite=rewrite, search_variant=True,
                                                           as_shade=True)).glsl
            renderers[key] = Renderer(text, size, uniforms=uniforms, textures=textures, ctx=ctx)
        return renderers[key]
    train = ChoiceObjective(lambda k: Objective(renderer(k), views["train"], truth["train"],
                                                on_render=report.evaluated))
    validation = ChoiceObjective(lambda k: Objective(renderer(k), views["validation"],
                                                     truth["validation"]))
    if space.model is not None:
        space.budgeted = BudgetedFitness(train, space.model, space.limit)
    found = _search(len(search.sites), train, search.liveness, options, clock, report, space)
    clock.lap("simplex")
    return _finish(program, options, search, found, train, validation, base_errors, clock,
                   device_name(ctx), space)


def _genome_of(key: Assignment, n: int) -> Genome:
    genes = dict(key)
    return tuple(genes.get(i, 1) for i in range(n))


def _space(program: Program, original_text: str, search: Result, options: TuneOptions) -> _Space:
    """The plain search's space, or the error–cost search's with its cost model and bound."""
    if not options.cost.active:
        return _Space(((),) * len(search.sites))
    alternatives = site_alternatives(search, options.rewrite)
    model = CostModel.of(program, original_text, options.rewrite, alternatives,
                         options.baseline_spp)
    limit = options.cost.limit(model.original, model.supersampled)
    if limit is not None and model.none > limit:
        raise BandlimitError([Diagnostic(
            f"the cost bound ({limit:.0f} ops) is below the original's own cost "
            f"({model.none} ops)", path="<tune>", hint="raise --max-cost / --max-cost-16spp")])
    return _Space(alternatives, model, limit, kinds=tuple(s.kind for s in search.rewritten.sites))


def _ground_truths(original: Renderer, views: Mapping[str, tuple[View, ...]], options: TuneOptions,
                   cache: GroundTruthCache | None, report: TuneProgress
                   ) -> dict[str, tuple[np.ndarray, ...]]:
    """The original's ground truth on every view (cached on disk), with progress."""
    report.stage("ground truth", sum(len(v) for v in views.values()) * options.gt_spp)
    done = 0

    def gt_step(samples: int) -> None:
        nonlocal done
        done += samples
        report.update(done)
    return {name: tuple(ground_truth(original, v, options.gt_spp, options.gt_seed,
                                     options.rewrite.sigma, cache, gt_step,
                                     options.rewrite.shutter) for v in vs)
            for name, vs in views.items()}


@dataclass(frozen=True)
class _Found:
    """Steps 3–4's outcome: the genetic search, the genome taken on (under a bound: the best
    whose real count fits) and its coefficients."""

    ga: GeneticResult
    best: Genome
    simplex: SimplexResult | None
    coefficients: dict[int, float]
    stopped: str | None
    notes: tuple[str, ...] = ()


def _search(n: int, train: ChoiceObjective, liveness: SiteLiveness, options: TuneOptions,
            clock: _Clock, report: TuneProgress, space: _Space) -> _Found:
    """Steps 3–4: the genetic search, then Nelder–Mead over the coefficients the best genome
    reads; a KeyboardInterrupt ends either with the best found so far."""
    simplex_planned = options.simplex.restarts > 0 and bool(liveness.tunable)
    stopped: str | None = None
    ga: GeneticResult | None = None
    sx: SimplexResult | None = None
    coefficients: dict[int, float] = {}
    notes: tuple[str, ...] = ()
    best: Genome = (True,) * n
    try:
        share = options.genetic_share if simplex_planned else 1.0
        left = clock.left()
        report.stage("genetic search", None)
        genetic = replace(options.genetic, budget_s=_capped(options.genetic.budget_s,
                                                            None if left is None else left * share))
        model = space.model
        ga = genetic_search(n, space.budgeted or train, genetic,
                            on_step=lambda d, t: report.update(d, t),
                            choices=choice_counts(space.alternatives) if model else None,
                            cost=model.estimate if model else None,
                            seeds=cheap_genomes(space.alternatives, space.kinds) if model else ())
        stopped = ga.log.stopped_early
        clock.lap("genetic")
        best = ga.best
        if model is not None and space.limit is not None and space.budgeted is not None:
            choice = choose_within(space.budgeted.errors, model, space.limit)
            best, notes = choice.genome, choice.notes
            clock.lap("cost_check")
        replaced = sorted(liveness.coefficients(switched(best)))
        if replaced and options.simplex.restarts > 0 and stopped != "interrupted":
            per_eval = train.seconds / max(train.evaluations, 1)
            # the reserve: settling the coefficients, four validation scores, one compile
            left = clock.left(reserve=(len(replaced) + 6) * per_eval + clock.timings["compile"])
            if left is None or left > 0:
                report.stage("nelder-mead", options.simplex.restarts)
                taken = best
                sx = tune_coefficients(
                    len(replaced), lambda c: train(taken, dict(zip(replaced, c.tolist()))),
                    replace(options.simplex, budget_s=_capped(options.simplex.budget_s, left)),
                    on_restart=lambda d, t, best: report.update(d, t, best))
                stopped = stopped or sx.stopped_early
                coefficients = {i: _round(c) for i, c in zip(replaced, sx.coefficients)}
            else:
                stopped = stopped or "budget"
    except KeyboardInterrupt:
        stopped = "interrupted"
    if ga is None:  # interrupted before the search began: the all-replaced shader
        ga = GeneticResult((True,) * n, float("inf"), {}, SearchLog(stopped_early="interrupted"))
        best = ga.best if space.fits(ga.best) else (False,) * n
    return _Found(ga, best, sx, coefficients, stopped, notes)


def _settle(train: ChoiceObjective, genome: Genome, coefficients: dict[int, float], untuned: float
            ) -> tuple[dict[int, float], float]:
    """The rounded coefficients' own error, less every coefficient that does not help (a site
    whose footprint no longer matters under this genome leaves its dimension flat, where
    Nelder–Mead wanders); none at all unless they beat coefficient 1."""
    if not coefficients:
        return {}, untuned
    error = train(genome, coefficients)
    for i in sorted(coefficients):
        trial = {j: c for j, c in coefficients.items() if j != i}
        trial_error = train(genome, trial) if trial else untuned
        if trial_error <= error:
            coefficients, error = trial, trial_error
    return (coefficients, error) if error < untuned else ({}, untuned)


def _finish(program: Program, options: TuneOptions, search: Result, found: _Found,
            train: ChoiceObjective, validation: ChoiceObjective, base_errors: Errors,
            clock: _Clock, device: str, space: _Space) -> TuneResult:
    """Score the four candidates on both view sets and compile the specialized output."""
    n = len(search.sites)
    ga = found.ga
    # rendered errors only: under a bound the search's cache also holds the penalties
    train_errors = dict(space.budgeted.errors) if space.budgeted is not None else dict(ga.cache)

    def on_train(genome: Genome) -> float:
        if genome not in train_errors:
            train_errors[genome] = train(genome)
        return train_errors[genome]
    genome = found.best
    coefficients, tuned_error = _settle(train, genome, found.coefficients, on_train(genome))
    # The GA's tie tolerance may prefer a genome a hair worse than a baseline; the result is
    # never worse than both (those within the cost bound).
    for fallback in ((True,) * n, (False,) * n):
        if space.fits(fallback) and on_train(fallback) < tuned_error:
            genome, coefficients, tuned_error = fallback, {}, on_train(fallback)
    bounded = _within_bound(space, genome, coefficients)
    if bounded[:2] != (genome, coefficients):  # what is scored below is what is returned
        genome, coefficients, _ = bounded
        tuned_error = train(genome, coefficients) if coefficients else on_train(genome)
    candidates = {"none": ((False,) * n, {}), "all": ((True,) * n, {}),
                  "genetic": (ga.best, {}), "tuned": (genome, coefficients)}
    scored: dict[tuple[Genome, tuple[tuple[int, float], ...]], Errors] = {}
    errors: dict[str, Errors] = {}
    for name, (g, coefs) in candidates.items():
        key = (g, tuple(sorted(coefs.items())))
        if key not in scored:
            scored[key] = Errors(tuned_error if coefs else on_train(g), validation(g, coefs))
        errors[name] = scored[key]
    errors[f"{options.baseline_spp}spp"] = base_errors
    clock.lap("validation")
    # never worse than the original
    guard = guard_validation(validation.of(genome), switched(genome), coefficients)
    if guard.fall_back:
        genome, coefficients = (False,) * n, {}
    chosen = tuple(i for i in range(n) if genome[i])
    compiled = compile_program(program, CompileOptions(
        rewrite=genome_rewrite(options.rewrite, genome, space.alternatives), sites=chosen,
        coefficients=coefficients, target=options.target))
    clock.lap("specialize")
    notes = (*found.notes, *bounded[2])
    cost = _cost_summary(space, genome, coefficients, options, notes)
    clock.lap("cost_front")
    timings = dict(clock.timings)
    timings["total"] = time.monotonic() - clock.start
    return TuneResult(compiled.glsl, genome, coefficients, errors, compiled.sites,
                      search.liveness.tunable, ga, found.simplex,
                      train.evaluations, train.per_second, timings, device,
                      options.resolution, found.stopped, options, compiled,
                      guard.warnings + notes, cost)


def _within_bound(space: _Space, genome: Genome, coefficients: dict[int, float]
                  ) -> tuple[Genome, dict[int, float], tuple[str, ...]]:
    """The output's own real count checked against the bound: coefficients (a coefficient
    ≠ 1 costs its multiply and can keep helpers from fusing) dropped one at a time, then the
    original, where it does not fit."""
    model, limit = space.model, space.limit
    if model is None or limit is None or model.real(genome, coefficients) <= limit:
        return genome, coefficients, ()
    notes = [f"the tuned output counts {model.real(genome, coefficients)} ops > the bound "
             f"{limit:.0f}"]
    kept = dict(coefficients)
    for i in sorted(coefficients):
        del kept[i]
        if model.real(genome, kept) <= limit:
            notes.append(f"coefficients of sites {sorted(set(coefficients) - set(kept))} "
                         "dropped to fit it")
            return genome, kept, tuple(notes)
    notes.append(f"genome {genome_text(genome)} does not fit the bound: the original is returned")
    return (False,) * len(genome), {}, tuple(notes)


def _cost_summary(space: _Space, genome: Genome, coefficients: Mapping[int, float],
                  options: TuneOptions, notes: tuple[str, ...]) -> CostSummary | None:
    model = space.model
    if model is None:
        return None
    front = (pareto_front(space.budgeted.errors, model,
                          tolerance=options.genetic.tie_tolerance)
             if options.cost.pareto and space.budgeted is not None else ())
    return CostSummary(model.original, model.supersampled, space.limit,
                       model.real(genome, coefficients), model.estimate(genome), model.counted,
                       tuple(tuple(v or "exact" for v in a) for a in space.alternatives),
                       front, notes)
