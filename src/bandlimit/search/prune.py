"""Which replaced sites to keep: backward elimination, then forward selection if that fails
(the selection step of verified output, `search/verify.py`).

The sites are grouped into *units* (one site each, or runs of consecutive site indices when
there are more sites than `max_units`, so the number of renders stays bounded). `measure(units)`
scores the output with exactly those units replaced; a `Score` is acceptable only with no
non-finite pixel, and among acceptable scores a lower L2 is better.

1. *Backward* (start from everything the compiler chose): score the whole set and every
   leave-one-out set (1 + U renders); then try removing each unit whose leave-one-out score
   beat the whole set, best first, keeping a removal only when it improves the current set
   (at most U more renders). A unit that is harmless stays.
2. *Forward*, only when the backward result is not admissible (acceptable, `safe`, and an L2
   below `target`, the original's): start from nothing, score every single unit (U renders),
   then add the units that beat nothing, best first, keeping an addition only when it improves
   and stays `safe` (at most U more). This finds what backward cannot when no single removal
   cures a defect (two sites that together make NaN, or one view made worse).

The admissible one of the two results comes back, with, for each unit, the last comparison that
decided it (the L2 with and without it). At most 2 + 4U distinct sets are scored; `measure`
results are cached, so a set met twice costs one render.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

Unit = tuple[int, ...]  # the site indices switched together


@dataclass(frozen=True)
class Score:
    l2: float  # mean over views
    nonfinite: int  # pixels with a NaN or Inf channel in the raw render, summed over views
    per_view: tuple[float, ...] = ()

    @property
    def acceptable(self) -> bool:
        return self.nonfinite == 0 and math.isfinite(self.l2)


def better(a: Score, b: Score) -> bool:
    """a is strictly better than b: acceptable, and b is not or has a higher L2."""
    return a.acceptable and (not b.acceptable or a.l2 < b.l2)


@dataclass(frozen=True)
class Comparison:
    """The comparison that decided a unit: the scores of the set with and without it."""

    kept: bool
    with_unit: Score
    without_unit: Score
    phase: str  # "backward" or "forward"


@dataclass(frozen=True)
class Selection:
    kept: frozenset[Unit]
    score: Score
    decisions: dict[Unit, Comparison]
    sets_scored: int
    admissible: bool  # safe and below the target: the output may replace these units


def units_of(sites: Sequence[int], max_units: int) -> tuple[Unit, ...]:
    """`sites` (sorted) as at most `max_units` runs of consecutive indices, sizes differing by
    at most one (a site's neighbours in index order are its neighbours in the DAG's order)."""
    sites = sorted(sites)
    count = min(len(sites), max(1, max_units))
    if count == 0:
        return ()
    size, extra = divmod(len(sites), count)
    out, start = [], 0
    for k in range(count):
        end = start + size + (1 if k < extra else 0)
        out.append(tuple(sites[start:end]))
        start = end
    return tuple(out)


class _Cached:
    def __init__(self, measure: Callable[[frozenset[Unit]], Score]) -> None:
        self.measure = measure
        self.seen: dict[frozenset[Unit], Score] = {}

    def __call__(self, units: frozenset[Unit]) -> Score:
        if units not in self.seen:
            self.seen[units] = self.measure(units)
        return self.seen[units]


def _rank(candidates: dict[Unit, Score], reference: Score) -> list[Unit]:
    """The units whose trial score beats `reference`, best first (ties by index: deterministic)."""
    winners = [u for u, s in candidates.items() if better(s, reference)]
    return sorted(winners, key=lambda u: (candidates[u].l2, u))


def backward(units: Sequence[Unit], score: Callable[[frozenset[Unit]], Score]
             ) -> tuple[frozenset[Unit], Score, dict[Unit, Comparison]]:
    current = frozenset(units)
    now = score(current)
    trials = {u: score(current - {u}) for u in units}
    decisions = {u: Comparison(True, now, trials[u], "backward") for u in units}
    for u in _rank(trials, now):
        trial = score(current - {u})
        drop = better(trial, now)
        decisions[u] = Comparison(not drop, now, trial, "backward")
        if drop:
            current, now = current - {u}, trial
    return current, now, decisions


def forward(units: Sequence[Unit], score: Callable[[frozenset[Unit]], Score],
            safe: Callable[[Score], bool]) -> tuple[frozenset[Unit], Score, dict[Unit, Comparison]]:
    current: frozenset[Unit] = frozenset()
    now = score(current)
    trials = {u: score(frozenset({u})) for u in units}
    decisions = {u: Comparison(False, trials[u], now, "forward") for u in units}
    for u in _rank({u: t for u, t in trials.items() if safe(t)}, now):
        trial = score(current | {u})
        add = better(trial, now) and safe(trial)
        decisions[u] = Comparison(add, trial, now, "forward")
        if add:
            current, now = current | {u}, trial
    return current, now, decisions


def select(units: Sequence[Unit], measure: Callable[[frozenset[Unit]], Score],
           safe: Callable[[Score], bool], target: float) -> Selection:
    """Backward elimination from all `units`; forward selection (adding only while `safe`) as
    well when the backward result is not `safe` with an L2 below `target`; the admissible one
    of the two (backward when both are), else the better."""
    score = _Cached(measure)

    def admissible(s: Score) -> bool:
        return s.acceptable and s.l2 < target and safe(s)
    kept, best, decisions = backward(units, score)
    if not admissible(best):
        f_kept, f_best, f_decisions = forward(units, score, safe)
        if admissible(f_best) or better(f_best, best):
            kept, best, decisions = f_kept, f_best, f_decisions
    return Selection(kept, best, decisions, len(score.seen), admissible(best))
