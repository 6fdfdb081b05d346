"""Genetic search over replacement vectors (the paper's §4.1).

A genome has one gene per candidate site: 0 = keep the original, 1 = replace with the
band-limited form, and, where the error–cost search offers a site alternatives (`choices`),
k ≥ 2 = its (k − 1)-th cheaper approximation (`budget.py`). Without `choices` every gene is a
bit and genomes are tuples of bools, as before. Fitness is an error to minimize, cached by
genome, so a genome is never rendered twice. The all-replaced and none-replaced genomes are
always evaluated first; when every genome fits the evaluation budget (population × generations
× restarts, or `max_exhaustive`) and, under a time budget, the time the first evaluations took
says they fit it too, the space is enumerated exhaustively instead. Each restart is a fresh
random population (the first also holds the two baselines) evolved by tournament selection,
uniform crossover, per-gene mutation 1/N (a mutated gene takes another of its values) and
elitism. Ties within `tie_tolerance` go to the cheaper genome: `cost` where the search has a
cost model, else the one with fewer replacements. Deterministic for a given seed (unless the
time budget cuts a run short). A KeyboardInterrupt or the budget ends the search with the best
genome evaluated so far.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np

from bandlimit.defaults import GENERATIONS, POPULATION, RESTARTS

# per site: 0 original, 1 band-limited, k ≥ 2 the site's (k − 1)-th alternative (bools: bits)
Genome = tuple[int, ...]
CostFn = Callable[[Genome], float]


def switched(genome: Sequence[int]) -> tuple[bool, ...]:
    """Which sites a genome replaces, whatever form each takes (the search variant's bits)."""
    return tuple(bool(g) for g in genome)


@dataclass(frozen=True)
class GeneticOptions:
    population: int = POPULATION
    generations: int = GENERATIONS
    restarts: int = RESTARTS
    tournament: int = 3
    crossover_rate: float = 0.9
    elite: int = 2
    seed: int = 0
    budget_s: float | None = None  # wall-clock limit for the whole search
    # Genomes within this relative error of the best count as ties, won by the one with fewer
    # replacements (cheaper to run, fewer coefficients to tune): differences of 0.1% are far
    # below the ground truth's own noise floor.
    tie_tolerance: float = 1e-3

    def __post_init__(self) -> None:
        if min(self.population, self.generations) < 1 or self.restarts < 0:
            raise ValueError("population and generations must be positive, restarts not negative")
        if self.budget_s is not None and self.budget_s < 0:
            raise ValueError("the budget cannot be negative")


@dataclass
class SearchLog:
    """What happened: best error after every generation, evaluations, timing."""

    generations: list[dict[str, float | int | str]] = field(default_factory=list)
    evaluations: int = 0
    exhaustive: bool = False
    stopped_early: str | None = None
    seconds: float = 0.0


@dataclass(frozen=True)
class GeneticResult:
    best: Genome
    error: float
    cache: dict[Genome, float]
    log: SearchLog


class BudgetExceeded(Exception):
    pass


class CachedFitness:
    """Memoizes fitness by genome and enforces the time budget between evaluations."""

    def __init__(self, fitness: Callable[[Genome], float], deadline: float | None, log: SearchLog,
                 always: frozenset[Genome] = frozenset(), tie_tolerance: float = 0.0,
                 cost: CostFn | None = None):
        self.fitness, self.deadline, self.log, self.always = fitness, deadline, log, always
        self.tie_tolerance = tie_tolerance
        self.cost = cost
        self.cache: dict[Genome, float] = {}

    def __call__(self, genome: Genome) -> float:
        if genome not in self.cache:
            late = self.deadline is not None and time.monotonic() > self.deadline
            if late and genome not in self.always:
                raise BudgetExceeded
            value = float(self.fitness(genome))
            self.cache[genome] = value if np.isfinite(value) else float("inf")
            self.log.evaluations += 1
        return self.cache[genome]

    def best(self) -> tuple[Genome, float]:
        # Ties go to the cheaper genome (fewer replacements without a cost model), then the
        # lower error, then the lexicographically smaller genome.
        lowest = min(self.cache.values())
        limit = lowest + abs(lowest) * self.tie_tolerance
        cost = self.cost or (lambda g: float(sum(map(bool, g))))
        genome = min((g for g, e in self.cache.items() if e <= limit),
                     key=lambda g: (cost(g), sum(map(bool, g)), self.cache[g], g))
        return genome, self.cache[genome]


_DIGITS = "0123456789abcdefghijklmnopqrstuvwxyz"


def genome_text(genome: Sequence[int]) -> str:
    """`10210`: site 0 first, 0 = original, 1 = replaced, 2… = the site's alternatives."""
    return "".join(_DIGITS[int(g)] for g in genome)


def _genome(values: Sequence[int], choices: Sequence[int]) -> Genome:
    """Bools where every gene is a bit (the plain search's genomes), ints otherwise."""
    if all(c == 2 for c in choices):
        return tuple(bool(v) for v in values)
    return tuple(int(v) for v in values)


def space_size(choices: Sequence[int]) -> int:
    size = 1
    for c in choices:
        size *= c
    return size


def enumerate_genomes(choices: Sequence[int]) -> Iterator[Genome]:
    """Every genome, site 0 the most significant (for bits: 0…0, 0…01, …, 1…1)."""
    for values in itertools.product(*(range(c) for c in choices)):
        yield _genome(values, choices)


StepHook = Callable[[int, int], None]  # (steps done, total steps): genomes or generations


def _tournament(rng: np.random.Generator, pop: list[Genome], errors: list[float], k: int) -> Genome:
    picks = rng.integers(0, len(pop), size=k)
    return pop[min(picks, key=lambda i: errors[i])]


def _random(rng: np.random.Generator, choices: Sequence[int]) -> Genome:
    if all(c == 2 for c in choices):  # the plain search's stream, unchanged
        return tuple(bool(b) for b in rng.integers(0, 2, size=len(choices)))
    return tuple(int(v) for v in rng.integers(0, np.asarray(choices)))


def _mutate(rng: np.random.Generator, child: np.ndarray, choices: Sequence[int]) -> Genome:
    """Each gene mutates with probability 1/N to another of its values (a bit flips)."""
    n = len(choices)
    flips = rng.random(n) < 1.0 / n
    if all(c == 2 for c in choices):
        return tuple(bool(x) for x in np.logical_xor(child, flips))
    width = np.asarray(choices)
    shift = rng.integers(1, width)  # 1 … c − 1: never the same value
    return tuple(int(v) for v in np.where(flips, (child + shift) % width, child))


def _evolve(choices: Sequence[int], fit: CachedFitness, opts: GeneticOptions,
            rng: np.random.Generator, log: SearchLog, restart: int,
            step: Callable[[], None]) -> None:
    n = len(choices)
    pop: list[Genome] = [_random(rng, choices) for _ in range(opts.population)]
    if restart == 0:
        pop[0], pop[-1] = _genome((1,) * n, choices), _genome((0,) * n, choices)
    for gen in range(opts.generations):
        errors = [fit(g) for g in pop]
        order = np.argsort(errors, kind="stable")
        log.generations.append({"restart": restart, "generation": gen,
                                "best": float(errors[order[0]]),
                                "best_genome": genome_text(pop[order[0]]),
                                "evaluations": log.evaluations})
        step()
        children: list[Genome] = [pop[i] for i in order[: opts.elite]]
        while len(children) < opts.population:
            a = np.array(_tournament(rng, pop, errors, opts.tournament))
            b = np.array(_tournament(rng, pop, errors, opts.tournament))
            child = np.where(rng.random(n) < 0.5, a, b) if rng.random() < opts.crossover_rate else a
            children.append(_mutate(rng, child, choices))
        pop = children
    for g in pop:
        fit(g)


def _exhaustive_fits(choices: Sequence[int], limit: int, fit: CachedFitness,
                     start: float) -> bool:
    size = space_size(choices)
    if len(choices) > 20 or size > limit:
        return False
    if fit.deadline is None or not fit.cache:
        return True
    # the baselines' evaluations measured the rate: enumerate only if the rest fits the budget
    per_genome = (time.monotonic() - start) / len(fit.cache)
    return time.monotonic() + per_genome * (size - len(fit.cache)) <= fit.deadline


def genetic_search(n_sites: int, fitness: Callable[[Genome], float],
                   options: GeneticOptions = GeneticOptions(),
                   max_exhaustive: int | None = None,
                   on_step: StepHook | None = None, *,
                   choices: Sequence[int] | None = None,
                   cost: CostFn | None = None,
                   seeds: Sequence[Genome] = ()) -> GeneticResult:
    """Minimize `fitness` over genomes of `n_sites` genes, gene i taking `choices[i]` values
    (default 2: bits); `cost` breaks ties; `seeds` are evaluated first, beside the none- and
    all-replaced genomes. `on_step(done, total)` reports progress: once with done = 0 when the
    plan (exhaustive or not) is known, then per genome enumerated or generation evolved."""
    start = time.monotonic()
    log = SearchLog()
    deadline = start + options.budget_s if options.budget_s is not None else None
    values = tuple(choices) if choices is not None else (2,) * n_sites
    if len(values) != n_sites or min(values, default=2) < 2:
        raise ValueError("one choice count of at least 2 per site")
    baselines = (_genome((0,) * n_sites, values), _genome((1,) * n_sites, values))
    fit = CachedFitness(fitness, deadline, log, frozenset(baselines), options.tie_tolerance, cost)
    budget_evals = options.population * options.generations * options.restarts
    limit = budget_evals if max_exhaustive is None else max_exhaustive
    report = on_step or (lambda done, total: None)
    try:
        for genome in (*baselines, *(_genome(g, values) for g in seeds)):
            fit(genome)
        if _exhaustive_fits(values, limit, fit, start):
            log.exhaustive = True
            size = space_size(values)
            report(0, size)
            for k, genome in enumerate(enumerate_genomes(values)):
                fit(genome)
                report(k + 1, size)
        else:
            total, done = options.restarts * options.generations, 0
            report(0, total)

            def step() -> None:
                nonlocal done
                done += 1
                report(done, total)
            for restart in range(options.restarts):
                rng = np.random.default_rng([options.seed, restart])
                _evolve(values, fit, options, rng, log, restart, step)
    except BudgetExceeded:
        log.stopped_early = "budget"
    except KeyboardInterrupt:
        log.stopped_early = "interrupted"
    log.seconds = time.monotonic() - start
    if not fit.cache:  # interrupted before the first evaluation finished
        return GeneticResult(baselines[1], float("inf"), {}, log)
    best, error = fit.best()
    return GeneticResult(best, error, dict(fit.cache), log)
