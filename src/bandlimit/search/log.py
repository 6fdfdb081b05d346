"""The JSON log of a tune (`bandlimit tune --log FILE.json`); `docs/search.md` describes it.

One object: what was tuned and how (`shader`, `device`, `options`), each candidate site,
the genetic search (every generation's best, the best genomes), Nelder–Mead (best error
after each restart), the result (genome, coefficients), the errors of the none-replaced,
all-replaced, genetic-best and tuned candidates and of the 16-spp baseline on the training
and validation views, evaluations per second and the time of each stage, and — for the error–cost
search (`--max-cost`, `--max-cost-16spp`, `--pareto`) — `cost`: the static counts of the
original, its 16-spp loop and the output, the bound, the estimate, each site's alternatives,
what the bound check rejected and, with `--pareto`, every non-dominated genome's error and
cost (`pareto`). JSON has no infinity: a candidate that was never scored has error null.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict
from typing import Any

from bandlimit import __version__
from bandlimit.files import write_atomic
from bandlimit.search.budget import INFEASIBLE
from bandlimit.search.genetic import genome_text
from bandlimit.search.tune import CostSummary, TuneResult

LOG_FORMAT = 3  # 2: `options` nests the genetic and simplex options; 3: `cost`
BEST_GENOMES = 10  # how many of the best evaluated genomes the log lists


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def cost_log(cost: CostSummary | None) -> dict[str, Any] | None:
    """The log's `cost` object (None for the plain search)."""
    if cost is None:
        return None
    return {
        "original_ops": cost.original, "16spp_ops": cost.supersampled, "limit_ops": cost.limit,
        "ops": cost.ops, "estimate": cost.estimate, "within_limit":
            None if cost.limit is None else cost.ops <= cost.limit,
        "ours_over_original": cost.ops / cost.original if cost.original else None,
        "ours_over_16spp": cost.ops / cost.supersampled if cost.supersampled else None,
        "counted": cost.counted,
        "alternatives": {str(i): list(a) for i, a in enumerate(cost.alternatives) if a},
        "notes": list(cost.notes),
        "pareto": [{"genome": genome_text(p.genome), "error": _finite(p.error), "ops": p.ops,
                    "estimate": p.estimate,
                    "over_16spp": p.ops / cost.supersampled if cost.supersampled else None}
                   for p in cost.pareto],
    }


def tune_log(result: TuneResult, shader: str = "") -> dict[str, Any]:
    """The log object of `result`; `shader` names the input."""
    ga, sx = result.genetic, result.simplex
    rendered = [(g, e) for g, e in ga.cache.items() if e < INFEASIBLE]  # not the bound's penalty
    ranked = sorted(rendered, key=lambda item: (item[1], sum(map(bool, item[0])), item[0]))
    options = asdict(result.options)
    return {
        "format": LOG_FORMAT,
        "bandlimit": __version__,
        "shader": shader,
        "device": result.device,
        "resolution": result.resolution,
        "options": options,
        "sites": [{"index": s.index, "rule": s.rule, "kind": s.kind, "line": s.line,
                   "exact": s.exact, "tunable": s.index in result.tunable,
                   "replaced": s.chosen, "coefficient": s.coefficient} for s in result.sites],
        "genetic": {
            "exhaustive": ga.log.exhaustive,
            "evaluations": ga.log.evaluations,
            "seconds": ga.log.seconds,
            "stopped_early": ga.log.stopped_early,
            "generations": ga.log.generations,
            "best_genomes": [{"genome": genome_text(g), "error": _finite(e)}
                             for g, e in ranked[:BEST_GENOMES]],
        },
        "simplex": None if sx is None else {
            "restarts_done": sx.restarts_done,
            "evaluations": sx.evaluations,
            "seconds": sx.seconds,
            "stopped_early": sx.stopped_early,
            "best_after_restart": sx.history,
        },
        "result": {
            "genome": genome_text(result.genome),
            "replaced": [i for i, on in enumerate(result.genome) if on],
            "coefficients": {str(i): c for i, c in sorted(result.coefficients.items())},
        },
        "errors": {name: {"train": _finite(e.train), "validation": _finite(e.validation)}
                   for name, e in result.errors.items()},
        "evaluations": result.evaluations,
        "evaluations_per_second": result.evaluations_per_second,
        "timings": dict(result.timings),
        "stopped_early": result.stopped_early,
        "cost": cost_log(result.cost),
    }


def write_log(path: str | os.PathLike[str], result: TuneResult, shader: str = "",
              inputs: tuple[str | os.PathLike[str], ...] = ()) -> None:
    """Write the log atomically (never over one of `inputs`)."""
    write_atomic(path, json.dumps(tune_log(result, shader), indent=1) + "\n", inputs=inputs)
