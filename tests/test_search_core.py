"""The search algorithms on synthetic objectives (no rendering)."""

from __future__ import annotations

import numpy as np

from bandlimit.search.genetic import GeneticOptions, genetic_search
from bandlimit.search.simplex import SimplexOptions, tune_coefficients


def _hamming_to(target: tuple[bool, ...]):
    calls: list[tuple[bool, ...]] = []

    def fitness(g: tuple[bool, ...]) -> float:
        calls.append(g)
        return float(sum(a != b for a, b in zip(g, target)))

    return fitness, calls


def test_small_spaces_are_enumerated_and_never_reevaluated() -> None:
    target = (True, False, True, True, False)
    fitness, calls = _hamming_to(target)
    result = genetic_search(5, fitness, GeneticOptions(population=4, generations=2, restarts=4))
    assert result.log.exhaustive
    assert result.best == target and result.error == 0.0
    assert len(calls) == len(set(calls)) == 32


def test_genetic_search_finds_a_planted_genome_and_is_deterministic() -> None:
    rng = np.random.default_rng(7)
    target = tuple(bool(b) for b in rng.integers(0, 2, size=40))
    fitness, _ = _hamming_to(target)
    opts = GeneticOptions(population=60, generations=25, restarts=2, seed=3)
    a = genetic_search(40, fitness, opts)
    b = genetic_search(40, _hamming_to(target)[0], opts)
    assert not a.log.exhaustive
    assert a.error <= 2.0
    assert a.best == b.best and a.log.generations == b.log.generations
    # the all-replaced and none-replaced genomes are always evaluated
    assert (True,) * 40 in a.cache and (False,) * 40 in a.cache


def test_budget_stops_with_the_best_so_far() -> None:
    fitness, calls = _hamming_to((True,) * 30)
    result = genetic_search(30, fitness, GeneticOptions(budget_s=0.0))
    assert result.log.stopped_early == "budget"
    assert result.best == (True,) * 30  # the all-replaced genome was evaluated first


def test_nelder_mead_tunes_log_coefficients() -> None:
    want = np.array([0.5, 2.0, 1.0])
    result = tune_coefficients(3, lambda c: float(np.sum(np.log(c / want) ** 2)),
                               SimplexOptions(restarts=3, seed=1))
    assert np.allclose(result.coefficients, want, rtol=1e-2)
    assert result.error < 1e-4
    untuned = float(np.sum(np.log(1.0 / want) ** 2))
    assert result.error <= untuned
