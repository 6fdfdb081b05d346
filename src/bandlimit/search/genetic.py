"""Genetic search over replacement bit-vectors (the paper's §4.1).

A genome has one bit per candidate site (1 = replace with the band-limited form). Fitness is
an error to minimize, cached by genome, so a genome is never rendered twice. The all-replaced
and none-replaced genomes are always evaluated first; when 2^N genomes fit the evaluation
budget (population × generations × restarts, or `max_exhaustive`) and, under a time budget, the
time the first evaluations took says they fit it too, the space is enumerated exhaustively
instead. Each restart is a fresh random population (the first also holds the two baselines)
evolved by tournament selection, uniform crossover, per-bit mutation 1/N and elitism.
Deterministic for a given seed (unless the time budget cuts a run short). A KeyboardInterrupt
or the budget ends the search with the best genome evaluated so far.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from bandlimit.defaults import GENERATIONS, POPULATION, RESTARTS

Genome = tuple[bool, ...]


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
                 always: frozenset[Genome] = frozenset(), tie_tolerance: float = 0.0):
        self.fitness, self.deadline, self.log, self.always = fitness, deadline, log, always
        self.tie_tolerance = tie_tolerance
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
        # Ties go to the genome with fewer replacements, then the lower error, then the
        # lexicographically smaller genome.
        lowest = min(self.cache.values())
        limit = lowest + abs(lowest) * self.tie_tolerance
        genome = min((g for g, e in self.cache.items() if e <= limit),
                     key=lambda g: (sum(g), self.cache[g], g))
        return genome, self.cache[genome]


def genome_text(genome: Genome) -> str:
    """`10110`: site 0 first, 1 = replaced."""
    return "".join("1" if b else "0" for b in genome)


StepHook = Callable[[int, int], None]  # (steps done, total steps): genomes or generations


def _tournament(rng: np.random.Generator, pop: list[Genome], errors: list[float], k: int) -> Genome:
    picks = rng.integers(0, len(pop), size=k)
    return pop[min(picks, key=lambda i: errors[i])]


def _evolve(n: int, fit: CachedFitness, opts: GeneticOptions, rng: np.random.Generator,
            log: SearchLog, restart: int, step: Callable[[], None]) -> None:
    pop: list[Genome] = [tuple(bool(b) for b in rng.integers(0, 2, size=n))
                         for _ in range(opts.population)]
    if restart == 0:
        pop[0], pop[-1] = (True,) * n, (False,) * n
    mutation = 1.0 / n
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
            flips = rng.random(n) < mutation
            children.append(tuple(bool(x) for x in np.logical_xor(child, flips)))
        pop = children
    for g in pop:
        fit(g)


def _exhaustive_fits(n: int, limit: int, fit: CachedFitness, start: float) -> bool:
    if n > 20 or 2**n > limit:
        return False
    if fit.deadline is None or not fit.cache:
        return True
    # the baselines' evaluations measured the rate: enumerate only if the rest fits the budget
    per_genome = (time.monotonic() - start) / len(fit.cache)
    return time.monotonic() + per_genome * (2**n - len(fit.cache)) <= fit.deadline


def genetic_search(n_sites: int, fitness: Callable[[Genome], float],
                   options: GeneticOptions = GeneticOptions(),
                   max_exhaustive: int | None = None,
                   on_step: StepHook | None = None) -> GeneticResult:
    """Minimize `fitness` over genomes of `n_sites` bits. `on_step(done, total)` reports
    progress: once with done = 0 when the plan (exhaustive or not) is known, then per genome
    enumerated or generation evolved."""
    start = time.monotonic()
    log = SearchLog()
    deadline = start + options.budget_s if options.budget_s is not None else None
    baselines = ((False,) * n_sites, (True,) * n_sites)
    fit = CachedFitness(fitness, deadline, log, frozenset(baselines), options.tie_tolerance)
    budget_evals = options.population * options.generations * options.restarts
    limit = budget_evals if max_exhaustive is None else max_exhaustive
    report = on_step or (lambda done, total: None)
    try:
        for genome in baselines:
            fit(genome)
        if _exhaustive_fits(n_sites, limit, fit, start):
            log.exhaustive = True
            report(0, 2**n_sites)
            for code in range(2**n_sites):
                fit(tuple(bool(code >> (n_sites - 1 - i) & 1) for i in range(n_sites)))
                report(code + 1, 2**n_sites)
        else:
            total, done = options.restarts * options.generations, 0
            report(0, total)

            def step() -> None:
                nonlocal done
                done += 1
                report(done, total)
            for restart in range(options.restarts):
                rng = np.random.default_rng([options.seed, restart])
                _evolve(n_sites, fit, options, rng, log, restart, step)
    except BudgetExceeded:
        log.stopped_early = "budget"
    except KeyboardInterrupt:
        log.stopped_early = "interrupted"
    log.seconds = time.monotonic() - start
    if not fit.cache:  # interrupted before the first evaluation finished
        return GeneticResult((True,) * n_sites, float("inf"), {}, log)
    best, error = fit.best()
    return GeneticResult(best, error, dict(fit.cache), log)
