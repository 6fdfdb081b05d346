"""The Pareto front of error against static cost (`tune --pareto`; Yang & Barnes 2018 §5).

A genome dominates another when it is no worse in both training error and cost and better in
one. The front is taken twice: first over every rendered genome by its estimated cost
(`budget.CostModel.estimate`), then its members (at most `MAX_COUNTED`, spread over the front)
are compiled and counted for real and the front is taken again over the real counts, which is
what the log reports (both numbers per point).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TypeVar

from bandlimit.search.budget import INFEASIBLE, CostModel
from bandlimit.search.genetic import Genome

MAX_COUNTED = 24  # real counts per front (a third of a second or more each)
K = TypeVar("K")


@dataclass(frozen=True)
class ParetoPoint:
    genome: Genome
    error: float  # mean L2 on the training views
    ops: int  # real heaviest-path count of its output
    estimate: float  # the additive estimate the search used


def non_dominated(points: Iterable[tuple[K, float, float]]) -> list[tuple[K, float, float]]:
    """The (key, error, cost) points no other point dominates, by increasing cost (equal
    points: the first in cost-then-error order stays)."""
    front: list[tuple[K, float, float]] = []
    for key, error, cost in sorted(points, key=lambda p: (p[2], p[1])):
        if not front or error < front[-1][1]:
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
                 counted: int = MAX_COUNTED) -> tuple[ParetoPoint, ...]:
    """The front of the rendered genomes, over real counts (see the module docstring)."""
    rendered = [(g, e, model.estimate(g)) for g, e in errors.items() if e < INFEASIBLE]
    estimated = _spread(non_dominated(rendered), counted)
    real = non_dominated((g, e, float(model.real(g))) for g, e, _ in estimated)
    return tuple(ParetoPoint(g, e, int(c), model.estimate(g)) for g, e, c in real)
