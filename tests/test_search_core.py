"""The search algorithms on synthetic objectives (no rendering)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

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


def test_near_ties_go_to_fewer_replacements() -> None:
    errors: dict[tuple[bool, ...], float] = {(True, True): 1.0, (True, False): 1.0005,
                                             (False, True): 1.2, (False, False): 2.0}
    result = genetic_search(2, lambda g: errors[g], GeneticOptions(tie_tolerance=1e-3))
    assert result.best == (True, False) and result.error == 1.0005
    strict = genetic_search(2, lambda g: errors[g], GeneticOptions(tie_tolerance=0.0))
    assert strict.best == (True, True)


def test_progress_reports_the_plan_then_each_step() -> None:
    steps: list[tuple[int, int]] = []
    genetic_search(3, lambda g: float(sum(g)), GeneticOptions(), on_step=lambda d, t: steps.append((d, t)))
    assert steps == [(i, 8) for i in range(9)]
    steps.clear()
    fitness, _ = _hamming_to((True,) * 12)
    result = genetic_search(12, fitness, GeneticOptions(population=10, generations=4, restarts=2),
                            on_step=lambda d, t: steps.append((d, t)))
    assert steps == [(i, 8) for i in range(9)] and not result.log.exhaustive
    assert all(len(str(g["best_genome"])) == 12 for g in result.log.generations)


def test_a_time_budget_that_cannot_hold_every_genome_is_not_enumerated() -> None:
    import time

    def slow(g: tuple[bool, ...]) -> float:
        time.sleep(0.01)
        return float(sum(g))
    result = genetic_search(10, slow, GeneticOptions(population=8, generations=2, restarts=1,
                                                     budget_s=1.0), max_exhaustive=2**10)
    assert not result.log.exhaustive  # 1024 genomes x 10 ms do not fit one second
    assert result.best == (False,) * 10


def test_an_interrupt_inside_a_restart_keeps_its_best_point() -> None:
    seen: list[float] = []

    def error(c: np.ndarray) -> float:
        seen.append(float(c[0]))
        if len(seen) == 8:
            raise KeyboardInterrupt
        return float(np.log(c[0] / 3.0) ** 2)
    result = tune_coefficients(1, error, SimplexOptions(restarts=5, max_evaluations=100))
    assert result.stopped_early == "interrupted" and result.restarts_done == 0
    assert result.error < float(np.log(3.0) ** 2) / 10  # well on its way from c = 1 to c = 3
    assert result.error == min(float(np.log(c / 3.0) ** 2) for c in seen[:7])


def test_simplex_budget_stops_inside_a_restart() -> None:
    import time

    def slow(c: np.ndarray) -> float:
        time.sleep(0.01)
        return float(np.sum(np.log(c) ** 2))
    start = time.monotonic()
    result = tune_coefficients(2, slow, SimplexOptions(restarts=50, budget_s=0.3))
    assert time.monotonic() - start < 0.6
    assert result.stopped_early == "budget" and result.restarts_done < 50


def test_search_defaults_are_the_shared_ones() -> None:
    from bandlimit import defaults
    from bandlimit.search.tune import TuneOptions

    ga, sx, run = GeneticOptions(), SimplexOptions(), TuneOptions()
    assert (ga.population, ga.generations, ga.restarts) == (
        defaults.POPULATION, defaults.GENERATIONS, defaults.RESTARTS)
    assert (sx.restarts, sx.max_evaluations) == (defaults.SIMPLEX_RESTARTS,
                                                 defaults.SIMPLEX_EVALUATIONS)
    assert (run.genetic, run.simplex) == (ga, sx)  # composed, not copied
    assert (run.resolution, run.gt_spp, run.baseline_spp) == (
        defaults.RESOLUTION, defaults.GROUND_TRUTH_SPP, defaults.BASELINE_SPP)


@pytest.mark.parametrize("make", [
    lambda: GeneticOptions(population=0), lambda: GeneticOptions(generations=0),
    lambda: GeneticOptions(restarts=-1), lambda: GeneticOptions(budget_s=-1.0),
    lambda: SimplexOptions(restarts=-1), lambda: SimplexOptions(max_evaluations=0),
    lambda: SimplexOptions(budget_s=-1.0),
])
def test_bad_search_options_are_refused(make: Callable[[], object]) -> None:
    with pytest.raises(ValueError):
        make()
