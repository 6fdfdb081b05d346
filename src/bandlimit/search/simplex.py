"""Nelder–Mead over the log of the spacing coefficients of the replaced sites (the paper's §4.2).

Each restart starts from log-coefficients drawn around 0 (coefficient 1); the first restart
starts exactly at 0, so the result is never worse than the untuned shader. Seeded.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize


@dataclass(frozen=True)
class SimplexOptions:
    restarts: int = 100
    spread: float = 1.0  # std. dev. of the random starting log-coefficients
    max_evaluations: int = 200  # per restart
    seed: int = 0
    budget_s: float | None = None


@dataclass(frozen=True)
class SimplexResult:
    coefficients: tuple[float, ...]
    error: float
    evaluations: int
    restarts_done: int
    stopped_early: str | None = None
    history: list[float] = field(default_factory=list)


def tune_coefficients(n: int, error: Callable[[np.ndarray], float],
                      options: SimplexOptions = SimplexOptions()) -> SimplexResult:
    """Minimize `error(coefficients)` over positive coefficients via their logarithms."""
    if n == 0:
        return SimplexResult((), float(error(np.zeros(0))), 1, 0)
    start = time.monotonic()
    rng = np.random.default_rng(options.seed)
    best_x, best_e = np.zeros(n), float(error(np.ones(n)))
    evaluations, history, stopped, done = 1, [best_e], None, 0

    def objective(logc: np.ndarray) -> float:
        nonlocal evaluations
        evaluations += 1
        return float(error(np.exp(np.clip(logc, -12.0, 12.0))))

    try:
        for restart in range(options.restarts):
            if options.budget_s is not None and time.monotonic() - start > options.budget_s:
                stopped = "budget"
                break
            x0 = np.zeros(n) if restart == 0 else rng.normal(0.0, options.spread, size=n)
            res = minimize(objective, x0, method="Nelder-Mead",
                           options={"maxfev": options.max_evaluations, "xatol": 1e-3, "fatol": 1e-6})
            done += 1
            if res.fun < best_e:
                best_x, best_e = np.asarray(res.x), float(res.fun)
            history.append(best_e)
    except KeyboardInterrupt:
        stopped = "interrupted"
    coefs = tuple(float(c) for c in np.exp(np.clip(best_x, -12.0, 12.0)))
    return SimplexResult(coefs, best_e, evaluations, done, stopped, history)
