"""The corpus bench's markdown table, summary and JSON document (`bench --suite corpus|DIR`).

The summary's rates are over the measured, non-trivial shaders: a shader whose aliased 1-spp
L2 is at or below the ground truth's noise floor (or below `corpus.TRIVIAL_L2`, 0.001, where
two ground truths agree exactly) has nothing to antialias (its ratios are noise
over noise) and is listed apart, and so is one whose original renders NaN or Inf itself (its
ground truth is undefined there). Failures (diagnostic, crash, render error) are counted and
named, never silently dropped; a non-finite output ranks as infinitely bad.
"""

from __future__ import annotations

import math
from dataclasses import asdict
from typing import Any

from bandlimit.bench.corpus import METHODS, CorpusResult, CorpusRow
from bandlimit.bench.table import json_finite


def _num(x: float | None) -> str:
    if x is None or math.isnan(x):
        return "—"
    return "inf" if math.isinf(x) else f"{x:.4f}"


def _ratio(x: float) -> str:
    return "NaN/Inf" if math.isinf(x) else f"{x:.2f}"


def _cost(r: CorpusRow) -> str:
    ratios = [cost_ratio(r, "verified", "1spp"), cost_ratio(r)]
    return " \\| ".join("—" if x is None else f"{x:.2f}" for x in ratios)


def _decisions(r: CorpusRow) -> str:
    if r.fell_back:
        return "fell back to original"
    if r.verify_note:
        return r.verify_note
    return f"dropped {', '.join(map(str, r.dropped))}" if r.dropped else "kept all"


def cost_ratio(r: CorpusRow, method: str = "verified", baseline: str = "16spp") -> float | None:
    """Static cost ratio (instructions on the heaviest path, `render.cost`)."""
    a, b = r.cost.get(method), r.cost.get(baseline)
    return a.ops / b.ops if a is not None and b is not None and b.ops else None


def row_cells(r: CorpusRow, methods: tuple[str, ...]) -> list[str]:
    if not r.measured:
        blank = ["—"] * (len(methods) + 5)
        return [r.name, r.status, *blank, r.error.replace("|", "\\|")]
    nonfinite = ", ".join(f"{m} {n}" for m, n in r.nonfinite.items() if n) or "0"
    l2 = [("NaN" if math.isnan(r.l2[m]) else _num(r.l2[m])) if m in r.l2 else "—"
          for m in methods]
    return [r.name, "ok", *l2, _num(r.noise_floor),
            _ratio(r.ratio()), _ratio(r.ratio("verified", "16spp")), _cost(r), nonfinite,
            f"{r.sites} sites; {_decisions(r)}"]


def table(result: CorpusResult) -> str:
    methods = tuple(m for m in METHODS if any(m in r.l2 for r in result.rows)) or METHODS[:4]
    columns = ["shader", "status", *(f"L2 {m}" for m in methods), "noise floor",
               "verified / 1spp", "verified / 16spp", "ops verified/orig \\| /16spp",
               "non-finite px", "verification"]
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(row_cells(r, methods)) + " |" for r in result.rows]
    return "\n".join(lines)


def summary(result: CorpusResult) -> dict[str, Any]:
    """The rates of issue 13 over the measured, non-trivial shaders."""
    rows, worse_by = result.rows, result.options.worse
    failed = [r for r in rows if not r.measured]
    trivial = [r for r in rows if r.trivial]
    undefined = [r for r in rows if r.undefined]
    counted = [r for r in rows if r.measured and not r.trivial and not r.undefined]
    worse = [r for r in counted if not r.ratio() <= worse_by]
    better16 = [r for r in counted if r.ratio("verified", "16spp") < 1.0]
    nonfinite = [r for r in rows if r.measured and not r.undefined
                 and any(r.nonfinite.get(m, 0) for m in METHODS[2:])]
    finite = sorted(r.ratio() for r in counted if math.isfinite(r.ratio()))
    worst = sorted(counted, key=lambda r: r.ratio(), reverse=True)[:10]
    return {
        "shaders": len(rows), "measured": len(rows) - len(failed), "counted": len(counted),
        "failed": {r.name: f"{r.status}: {r.error}" for r in failed},
        "trivial": [r.name for r in trivial],
        "original_nonfinite": {r.name: r.nonfinite["1spp"] for r in undefined},
        "worse_than_1spp": {"margin": worse_by, "count": len(worse),
                            "which": [r.name for r in worse]},
        "better_than_16spp": len(better16),
        "nonfinite_outputs": {r.name: {m: n for m, n in r.nonfinite.items() if n}
                              for r in nonfinite},
        "median_ratio_1spp": finite[len(finite) // 2] if finite else None,
        "worst": [(r.name, r.ratio()) for r in worst],
        "fell_back": sum(r.fell_back for r in counted),
        "dropped_sites": sum(len(r.dropped) for r in counted),
    }


def _listed(items: list[str]) -> str:
    return f" ({', '.join(items)})" if items else ""


def summary_markdown(s: dict[str, Any]) -> str:
    n, worse, median = s["counted"], s["worse_than_1spp"], s["median_ratio_1spp"]
    nonfinite = [f"{k}: " + ", ".join(f"{m} {c}" for m, c in v.items())
                 for k, v in s["nonfinite_outputs"].items()]
    undefined = [f"{k} {v} px" for k, v in s["original_nonfinite"].items()]
    worst = [f"{k} {_ratio(v)}" for k, v in s["worst"]]
    lines = [
        f"- shaders: {s['shaders']}; measured {s['measured']}; failed {len(s['failed'])}"
        + _listed([f"{k} — {v}" for k, v in s["failed"].items()]),
        f"- trivial (1-spp L2 ≤ max(noise floor, 0.001); not counted): {len(s['trivial'])}"
        + _listed(s["trivial"]),
        "- original itself non-finite (no ground truth there; not counted): "
        f"{len(undefined)}" + _listed(undefined),
        f"- verified worse than {worse['margin']} × 1 spp: **{worse['count']}** / {n}"
        + _listed(worse["which"]),
        f"- verified better than 16 spp: **{s['better_than_16spp']}** / {n}",
        "- outputs with non-finite pixels (verified, unverified or tuned; finite original): "
        f"{len(nonfinite)}" + (f" ({'; '.join(nonfinite)})" if nonfinite else ""),
        f"- median verified / 1 spp: {'—' if median is None else f'{median:.2f}'}",
        f"- verification: {s['fell_back']} fell back to the original, "
        f"{s['dropped_sites']} sites dropped",
        "- worst 10 (verified / 1 spp): " + (", ".join(worst) or "—"),
    ]
    return "\n".join(lines)


def markdown(result: CorpusResult) -> str:
    o = result.options
    tune = f"tune {o.tune_s:g} s" if o.tune_s is not None else "no tune"
    head = (f"Corpus bench `{result.suite}` on {result.device}: {o.resolution}² images, {o.views} "
            f"views, ground truth {o.gt_spp} spp; verification at {o.verify.resolution}², "
            f"{o.verify.gt_spp} spp; {tune}; total {result.seconds / 60:.1f} min.\n\n")
    return head + summary_markdown(summary(result)) + "\n\n" + table(result) + "\n"


def to_json(result: CorpusResult) -> dict[str, Any]:
    rows = [{**asdict(r), "trivial": r.trivial, "ratio_1spp": r.ratio(),
             "ratio_16spp": r.ratio("verified", "16spp"),
             "cost_ratio": {"original": cost_ratio(r, "verified", "1spp"), "16spp": cost_ratio(r)}}
            for r in result.rows]
    return json_finite({"suite": result.suite, "device": result.device, "seconds": result.seconds,
                    "options": asdict(result.options), "summary": summary(result), "shaders": rows})
