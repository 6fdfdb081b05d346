"""The bench's outputs: a markdown table (Table 2's columns first) and a JSON document.

Columns: shader, lines, exprs (our candidate sites), L2 of ours (tuned) and of 16 Gaussian spp
on the training views, their frame times — Table 2's — then the L2 ratio ours / 16 spp beside
the paper's, the other methods' L2, supersampling at equal time (its sample count), ours on the
validation views, the frame-time ratio ours / 16 spp raw and net of the harness's fixed cost
(`shading`), the static cost ratios ours / original and ours / 16 spp (SPIR-V instructions on
the heaviest path, `render.cost`), the cheapest method within 10% of the best error (by that
static cost, among every method the model counted), the two tune times and the ground truth's
noise floor.
`PAPER` is the paper's Table 2 (`paper/table2.json`, NVIDIA GPU, its own shaders and scene):
compare ratios.
"""

from __future__ import annotations

import math
from dataclasses import asdict
from typing import Any

from bandlimit.bench.measure import BenchResult, ShaderResult

# the paper's Table 2: lines, exprs, L2 ours, L2 16x MSAA, ms ours, ms 16x MSAA
PAPER: dict[str, tuple[int, int, float, float, float, float]] = {
    "step": (1, 1, 0.000, 0.001, 0.6, 17), "ridges": (1, 1, 0.011, 0.056, 1.3, 17),
    "pulse": (2, 2, 0.021, 0.089, 2.2, 18), "noise1": (26, 3, 0.042, 0.044, 39, 241),
    "checker": (3, 4, 0.072, 0.125, 4.1, 18), "circles1": (3, 5, 0.268, 0.308, 0.9, 18),
    "wood": (51, 18, 0.141, 0.049, 268, 1337), "brick": (40, 26, 0.048, 0.118, 116, 683),
    "noise2": (66, 28, 0.222, 0.218, 55, 319), "circles2": (71, 74, 0.157, 0.066, 58, 1180),
    "perlin": (79, 244, 0.146, 0.068, 4.0, 71),
}
# the acceptance bound on L2(ours tuned) / L2(16 spp): the paper's ratio, rounded as the issue
PAPER_RATIO: dict[str, float] = {
    "step": 0.1, "ridges": 0.20, "pulse": 0.24, "noise1": 0.95, "checker": 0.58,
    "circles1": 0.87, "wood": 2.9, "brick": 0.41, "noise2": 1.02, "circles2": 2.4, "perlin": 2.1,
}
COLUMNS = ("shader", "lines", "exprs", "L2 ours", "L2 16spp", "ms ours", "ms 16spp",
           "ours/16spp (paper)", "L2 1spp", "L2 16 strat", "L2 adhoc", "L2 dorn2015",
           "L2 ours compile", "L2 equal time (spp)", "L2 ours val", "time ours/16spp raw | shading",
           "ops ours/orig | ours/16spp", "cheapest within 10% of best L2", "tune s ours | dorn",
           "noise floor")
NEAR_BEST = 1.10  # "within 10% of the best error"


def cheapest_near_best(r: ShaderResult, within: float = NEAR_BEST) -> tuple[str, float] | None:
    """The method of least static cost (heaviest-path ops) whose training L2 is within
    `within` × the best L2 of any costed method, with its cost over 16 spp's; ties go to the
    lower error. None where nothing was costed."""
    costed = [m for m in r.methods if m in r.cost]
    if not costed:
        return None
    best = min(r.methods[m].train for m in costed)
    near = [m for m in costed if r.methods[m].train <= best * within]
    pick = min(near, key=lambda m: (r.cost[m].ops, r.methods[m].train, m))
    base = r.cost.get("16spp")
    return pick, (r.cost[pick].ops / base.ops if base is not None and base.ops else math.nan)


def _ratio_text(r: ShaderResult) -> str:
    paper = PAPER_RATIO.get(r.name)
    ratio = r.l2_ratio("ours_tune")
    return f"{ratio:.2f}" + (f" ({paper:g})" if paper is not None else "")


def _cost_text(ratio: float | None) -> str:
    return "—" if ratio is None else f"{ratio:.2f}"


def _cheapest_text(r: ShaderResult) -> str:
    found = cheapest_near_best(r)
    return "—" if found is None else f"{found[0]} ({_cost_text(found[1])})"


def row(r: ShaderResult) -> list[str]:
    m = r.methods
    return [
        r.name, str(r.lines), str(r.sites["ours"]), f"{m['ours_tune'].train:.4f}",
        f"{m['16spp'].train:.4f}", f"{m['ours_tune'].ms:.1f}", f"{m['16spp'].ms:.1f}",
        _ratio_text(r), f"{m['1spp'].train:.4f}", f"{m['16spp_stratified'].train:.4f}",
        f"{m['adhoc'].train:.4f}", f"{m['dorn2015'].train:.4f}", f"{m['ours_compile'].train:.4f}",
        f"{m['equal_time'].train:.4f} ({r.equal_time_spp})", f"{m['ours_tune'].validation:.4f}",
        f"{r.time_ratio('ours_tune'):.2f} \\| {r.shading_ratio('ours_tune'):.2f}",
        f"{_cost_text(r.cost_ratio('ours_tune', '1spp'))} \\| {_cost_text(r.cost_ratio())}",
        _cheapest_text(r),
        f"{r.tunes['ours_tune'].seconds:.0f} \\| {r.tunes['dorn2015'].seconds:.0f}",
        f"{r.noise_floor:.4f}",
    ]


def markdown(result: BenchResult) -> str:
    """The table, with a line naming the device, resolution and ground truth."""
    o = result.options
    head = (f"Device: {result.device} ({result.clock} clock); {o.resolution}² images, 5 training + "
            f"5 validation views, ground truth {o.gt_spp} spp; frame times at "
            f"{o.timing_resolution}², median of {o.frames}; total "
            f"{result.seconds / 60:.1f} min.\n\n")
    header = [c.replace(" | ", " \\| ") for c in COLUMNS]  # one column holds two values
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in COLUMNS) + "|"]
    lines += ["| " + " | ".join(row(r)) + " |" for r in result.shaders]
    return head + "\n".join(lines) + "\n"


def json_finite(x: Any) -> Any:
    """`x` with every non-finite float as None (JSON has no NaN), containers walked."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {str(k): json_finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_finite(v) for v in x]
    return x


def shader_json(r: ShaderResult) -> dict[str, Any]:
    paper = PAPER.get(r.name)
    return json_finite({
        "name": r.name, "lines": r.lines, "sites": dict(r.sites),
        "methods": {k: asdict(v) for k, v in r.methods.items()},
        "l2_ratio_16spp": {"train": r.l2_ratio("ours_tune"),
                           "validation": r.l2_ratio("ours_tune", views="validation")},
        "paper_ratio": PAPER_RATIO.get(r.name),
        "time_ratio_16spp": {"raw": r.time_ratio("ours_tune"),
                             "shading": r.shading_ratio("ours_tune")},
        "cost": {k: asdict(v) for k, v in r.cost.items()},
        "cost_ratio": {"original": r.cost_ratio("ours_tune", "1spp"), "16spp": r.cost_ratio()},
        "cheapest_near_best": _cheapest_json(r),
        "harness_ms": r.harness_ms, "noise_floor": r.noise_floor,
        "equal_time_spp": r.equal_time_spp,
        "tunes": {k: {**asdict(v), "coefficients": {str(i): c for i, c in v.coefficients.items()}}
                  for k, v in r.tunes.items()},
        "paper": dict(zip(("lines", "exprs", "l2_ours", "l2_msaa16", "ms_ours", "ms_msaa16"),
                          paper))
        if paper else None,
        "seconds": r.seconds, "figure": r.figure,
    })


def _cheapest_json(r: ShaderResult) -> dict[str, Any] | None:
    found = cheapest_near_best(r)
    return None if found is None else {"method": found[0], "cost_over_16spp": found[1],
                                       "within": NEAR_BEST}


def to_json(result: BenchResult) -> dict[str, Any]:
    options = asdict(result.options)
    return {"device": result.device, "clock": result.clock, "seconds": result.seconds,
            "options": json_finite(options), "shaders": [shader_json(r) for r in result.shaders],
            "acceptance": acceptance(result)}


def acceptance(result: BenchResult) -> dict[str, Any]:
    """The issue's acceptance checks over the Suite A shaders of this run (train views)."""
    rows = [r for r in result.shaders if r.name in PAPER_RATIO]
    def count(pred) -> int:  # type: ignore[no-untyped-def]
        return sum(1 for r in rows if pred(r))
    m = lambda r, k: r.methods[k].train  # noqa: E731
    return {
        "shaders": len(rows),
        "beats_1spp": count(lambda r: m(r, "ours_tune") < m(r, "1spp")),
        "beats_16spp": count(lambda r: m(r, "ours_tune") < m(r, "16spp")),
        "within_paper_ratio": count(lambda r: r.l2_ratio("ours_tune") <= PAPER_RATIO[r.name]),
        "beats_dorn2015": count(lambda r: m(r, "ours_tune") < m(r, "dorn2015")),
        "beats_adhoc": count(lambda r: m(r, "ours_tune") < m(r, "adhoc")),
        "time_quarter_raw": count(lambda r: r.time_ratio("ours_tune") <= 0.25),
        "time_quarter_shading": count(lambda r: r.shading_ratio("ours_tune") <= 0.25),
        **_bound_checks(result),
    }


def _bound_checks(result: BenchResult) -> dict[str, Any]:
    """Under a cost bound, over every shader of the run: how many met it (static cost of
    ours' output) and how many kept L2 below 16 spp's."""
    o = result.options
    if o.max_cost is None and o.max_cost_16spp is None:
        return {}

    def holds(r: ShaderResult) -> bool:
        checks = [(o.max_cost, r.cost_ratio("ours_tune", "1spp")),
                  (o.max_cost_16spp, r.cost_ratio())]
        return all(ratio is not None and ratio <= bound for bound, ratio in checks
                   if bound is not None)
    return {"cost_bound": {"shaders": len(result.shaders),
                           "holds": sum(holds(r) for r in result.shaders),
                           "beats_16spp": sum(r.methods["ours_tune"].train
                                              < r.methods["16spp"].train
                                              for r in result.shaders)}}
