"""What verification decided and how it is told: the verdict, one decision per site, the
warnings, the text report and the `compile --json` document (`search/verify.py` measures)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from bandlimit.compiler import Result
from bandlimit.search.prune import Comparison, Score, Unit

if TYPE_CHECKING:
    from bandlimit.search.verify import VerifiedResult, VerifyOptions


@dataclass(frozen=True)
class Verdict:
    """What verification measured (L2s against the verification ground truth)."""

    original: Score  # the plain original, 1 spp
    compiled: Score  # every chosen site replaced (the unverified output)
    output: Score  # what was written
    fell_back: bool  # the output is the original: no site replaced
    renders: int  # sets of views rendered, the original's included
    device: str
    reference_nonfinite: int  # ground-truth pixels that were NaN or Inf (counted as 0)
    units: tuple[Unit, ...]
    decisions: Mapping[Unit, Comparison]


@dataclass(frozen=True)
class SiteDecision:
    """One candidate site: whether the output replaces it and the comparison that decided."""

    index: int
    rule: str
    line: int | None
    chosen: bool  # by the compile options (`--sites`)
    kept: bool  # replaced in the output
    reason: str
    with_site: Score | None = None  # the set the decision compared, with this site's unit
    without_site: Score | None = None  # ... and without it
    unit: Unit = ()
    phase: str | None = None


def nonfinite_text(n: int) -> str:
    return f"{n} non-finite pixel" + ("" if n == 1 else "s")


@dataclass(frozen=True)
class Guard:
    """The tuned candidate against the original on a set of views (tune's validation views)."""

    tuned: Score
    original: Score
    fall_back: bool

    @property
    def warnings(self) -> tuple[str, ...]:
        if not self.fall_back:
            return ()
        what = (nonfinite_text(self.tuned.nonfinite) if self.tuned.nonfinite else
                f"L2 {self.tuned.l2:.4f} against {self.original.l2:.4f}")
        return ((f"the tuned shader is worse than the original on the validation views ({what}): "
                 f"wrote the original (no site replaced)"),)


def warnings_of(verdict: Verdict, verify: VerifyOptions) -> tuple[str, ...]:
    if not verdict.fell_back:
        return ()
    o, c = verdict.original, verdict.compiled
    if c.nonfinite:
        what = nonfinite_text(c.nonfinite)
    elif c.l2 >= o.l2:
        what = f"L2 {c.l2:.4f} against {o.l2:.4f} for the original at 1 spp"
    else:  # better on average, but one view (a scale regime) much worse
        k = int(np.argmax(np.subtract(c.per_view, o.per_view)))
        v = verify.all_views[k]
        size = verify.resolution if k < len(verify.views) else verify.wide_resolution
        what = (f"L2 {c.l2:.4f} against {o.l2:.4f} on average, but {c.per_view[k]:.4f} against "
                f"{o.per_view[k]:.4f} on the view at pitch {v.pitch_deg:g}°, height {v.height:g} "
                f"({size}²)")
    return ((f"band-limiting did not improve this shader on the verification views ({what}), nor "
             f"did any subset of its sites on every view: wrote the original (no site replaced)"),)


def _reason(d: Comparison | None, kept: bool, fell_back: bool) -> str:
    if d is None:
        return "not verified"
    if not kept and d.kept and fell_back:
        return "dropped: the output is the original"
    if not kept and d.kept:  # its unit stayed, but the site sits under a select left hard
        return "dropped: it reaches the output only through the condition of a dropped select"
    w = d.with_unit
    if kept:
        return "kept: lower error with it" if d.phase == "forward" else "kept: no better without it"
    if not w.acceptable:
        return f"dropped: {nonfinite_text(w.nonfinite)} with it"
    if d.phase == "forward":
        return "dropped: no better with it"
    return "dropped: worse with it"


def site_decisions(compiled: Result, verdict: Verdict | None, kept: frozenset[int] | None
                   ) -> tuple[SiteDecision, ...]:
    """One decision per candidate site of the unverified output."""
    unit_of = {i: u for u in (verdict.units if verdict else ()) for i in u}
    out = []
    for s in compiled.sites:
        if not s.chosen:
            out.append(SiteDecision(s.index, s.rule, s.line, False, False, "not selected"))
            continue
        if verdict is None or kept is None:
            out.append(SiteDecision(s.index, s.rule, s.line, True, True, "not verified"))
            continue
        unit = unit_of[s.index]
        d = verdict.decisions.get(unit)
        on = s.index in kept
        out.append(SiteDecision(s.index, s.rule, s.line, True, on,
                                _reason(d, on, verdict.fell_back),
                                d.with_unit if d else None, d.without_unit if d else None, unit,
                                d.phase if d else None))
    return tuple(out)


def _l2(score: Score | None) -> str:
    if score is None:
        return "-"
    return f"{score.l2:.4f}" + (f" ({nonfinite_text(score.nonfinite)})" if score.nonfinite else "")


def verification_report(v: VerifiedResult) -> str:
    """The text report's verification part (after the compiler's own report)."""
    if v.verdict is None:
        return f"not verified ({v.skipped})"
    d, o = v.verdict, v.options
    where = "" if o.geometry == "plane" else f" of the {Path(o.geometry).name}"
    lines = [(f"verified on {len(o.views)} views{where} at {o.resolution}² and "
              f"{len(o.wide_views)} at "
              f"{o.wide_resolution}², {o.gt_spp}-spp ground truth "
              f"({d.device}): {d.renders} renders, {v.timings.get('verify', 0.0):.2f} s"),
             (f"  L2 original 1 spp {_l2(d.original)}, every chosen site {_l2(d.compiled)}, "
              f"output {_l2(d.output)}")]
    for s in v.sites:
        if s.chosen and (not s.kept or len(s.unit) > 1):
            where = f"line {s.line}" if s.line else "-"
            group = f" (group {s.unit[0]}..{s.unit[-1]})" if len(s.unit) > 1 else ""
            lines.append(f"  [{s.index}] {s.rule:<11} {where:<8} {s.reason}{group}; L2 with "
                         f"{_l2(s.with_site)}, without {_l2(s.without_site)}")
    return "\n".join(lines)


def _score_json(score: Score | None) -> dict[str, object] | None:
    if score is None:
        return None
    return {"l2": score.l2 if math.isfinite(score.l2) else None, "nonfinite": score.nonfinite}


def verification_json(v: VerifiedResult, extra: Mapping[str, object]) -> dict[str, object]:
    d, o = v.verdict, v.options
    sites = [{"index": s.index, "rule": s.rule, "line": s.line, "chosen": s.chosen,
              "kept": s.kept, "reason": s.reason, "with": _score_json(s.with_site),
              "without": _score_json(s.without_site), "unit": list(s.unit), "phase": s.phase}
             for s in v.sites]
    return {
        **extra, "verified": d is not None, "skipped": v.skipped,
        "fell_back": d.fell_back if d else False, "warnings": list(v.warnings),
        "replaced": [s.index for s in v.sites if s.kept], "sampled_pass": v.sampled_pass,
        "sites": sites,
        "l2": None if d is None else {"original_1spp": _score_json(d.original),
                                      "compiled": _score_json(d.compiled),
                                      "output": _score_json(d.output)},
        "ground_truth_nonfinite": d.reference_nonfinite if d else None,
        "renders": d.renders if d else 0, "device": d.device if d else None,
        "settings": {"resolution": o.resolution, "views": [vw.key() for vw in o.views],
                     "wide_resolution": o.wide_resolution,
                     "wide_views": [vw.key() for vw in o.wide_views],
                     "gt_spp": o.gt_spp, "gt_seed": o.gt_seed, "max_units": o.max_units,
                     "margin": o.margin, "times": list(o.view_times())},
        "timings_s": dict(v.timings),
    }
