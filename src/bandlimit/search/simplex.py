"""Nelder–Mead over the log of the spacing coefficients of the replaced sites (the paper's §4.2).

Each restart starts from log-coefficients drawn around 0 (coefficient 1); the first restart
starts exactly at 0, so the result is never worse than the untuned shader. The initial simplex
spans `step` in log space along each axis (scipy's default, 0.00025 around a zero start, is
far too small to see the error change). The best point of *every* evaluation is kept, so a
time budget or a KeyboardInterrupt in the middle of a restart loses nothing. Seeded.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from bandlimit.defaults import SIMPLEX_EVALUATIONS, SIMPLEX_RESTARTS

LOG_LIMIT = 12.0  # coefficients stay within e^±12: beyond, a footprint is 0 or infinite anyway


@dataclass(frozen=True)
class SimplexOptions:
    restarts: int = SIMPLEX_RESTARTS
    spread: float = 1.0  # std. dev. of the random starting log-coefficients
    step: float = 0.5  # edge of the initial simplex, in log-coefficient units
    max_evaluations: int = SIMPLEX_EVALUATIONS  # per restart
    xatol: float = 1e-2  # convergence in log units: 1% in a coefficient
    fatol: float = 1e-5  # and in error (the L2 noise floor of a ground truth is ~1e-2)
    seed: int = 0
    budget_s: float | None = None

    def __post_init__(self) -> None:
        if self.restarts < 0 or self.max_evaluations < 1:
            raise ValueError("restart counts cannot be negative, evaluations must be positive")
        if self.budget_s is not None and self.budget_s < 0:
            raise ValueError("the budget cannot be negative")


@dataclass(frozen=True)
class SimplexResult:
    coefficients: tuple[float, ...]
    error: float
    evaluations: int
    restarts_done: int
    stopped_early: str | None = None
    history: list[float] = field(default_factory=list)  # best error after each restart
    seconds: float = 0.0


class _Stop(Exception):
    pass


RestartHook = Callable[[int, int, float], None]  # (restarts done, restarts, best error)


def tune_coefficients(n: int, error: Callable[[np.ndarray], float],
                      options: SimplexOptions = SimplexOptions(),
                      on_restart: RestartHook | None = None) -> SimplexResult:
    """Minimize `error(coefficients)` over positive coefficients via their logarithms."""
    start = time.monotonic()
    if n == 0:
        return SimplexResult((), float(error(np.zeros(0))), 1, 0, seconds=time.monotonic() - start)
    deadline = start + options.budget_s if options.budget_s is not None else None
    rng = np.random.default_rng(options.seed)
    seen: dict[bytes, float] = {}  # restart 0 begins where the untuned error was measured
    best_x, best_e = np.zeros(n), float("inf")
    history: list[float] = []
    stopped, done = None, 0

    def measure(x: np.ndarray) -> float:
        nonlocal best_x, best_e
        key = x.tobytes()
        if key not in seen:
            value = float(error(np.exp(x)))
            seen[key] = value if np.isfinite(value) else float("inf")
            if seen[key] < best_e:
                best_x, best_e = x.copy(), seen[key]
        return seen[key]

    def objective(logc: np.ndarray) -> float:
        x = np.clip(np.asarray(logc, dtype=np.float64), -LOG_LIMIT, LOG_LIMIT)
        if x.tobytes() not in seen and deadline is not None and time.monotonic() > deadline:
            raise _Stop
        return measure(x)

    try:
        measure(np.zeros(n))
        for restart in range(options.restarts):
            x0 = np.zeros(n) if restart == 0 else rng.normal(0.0, options.spread, size=n)
            simplex = x0 + options.step * np.vstack([np.zeros(n), np.eye(n)])
            minimize(objective, x0, method="Nelder-Mead",
                     options={"maxfev": options.max_evaluations, "xatol": options.xatol,
                              "fatol": options.fatol, "initial_simplex": simplex})
            done += 1
            history.append(best_e)
            if on_restart is not None:
                on_restart(done, options.restarts, best_e)
    except _Stop:
        stopped = "budget"
    except KeyboardInterrupt:
        stopped = "interrupted"
    coefs = tuple(float(c) for c in np.exp(best_x))
    return SimplexResult(coefs, best_e, len(seen), done, stopped, history,
                         time.monotonic() - start)
