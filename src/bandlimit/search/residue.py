"""The sampled rule as verification's second pass: the residue sampled where it pays.

The sampled rule (`rewrite/sampled.py`, issue 14 item 5) averages a sub-expression with no
closed form — a Voronoi reduction, a per-cell value — at k offsets of its footprint. Offered to
every compile it costs: verification keeps ties at k times the instructions, and on a few
shaders it settles on another subset of the other sites, slightly worse (docs/builtins.md,
"Sampled sites"). So `verified_compile` runs without it first and, where the shader has such a
residue, verifies a second compile with it and keeps that one only where it is clearly better:

- its own verification passed it: it replaces a sampled site, and no view is worse than the
  original's;
- its verified L2 on the same main views and ground truth is below `GAIN` × the first pass's
  output and by more than 0.001 (a tie, a few percent, or an invisible gain on an image
  already right is not worth k copies of a sub-expression), and lower over
  all the views. The main views (128², footprints as at 256²) decide: the 24 small wide views'
  large footprints are where k samples beat closed forms most, so their mean alone kept the
  sampled pass on shaders it made worse at 256² (Book of Shaders ikeda-simple-grid, 0.025 →
  0.059 on the bench's views);
- its static cost (`render/cost.py`) is at most the original's under 16-sample supersampling:
  the output is never dearer than the baseline it replaces (DESIGN §9). Where the cost tools
  cannot run, the first pass stands.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, Result, analyses_of, compile_program
from bandlimit.defaults import BASELINE_SPP
from bandlimit.diagnostics import BandlimitError
from bandlimit.ir.program import Program
from bandlimit.render.cost import shader_cost
from bandlimit.rewrite.analyses import Analyses

if TYPE_CHECKING:
    from bandlimit.search.verify import VerifiedResult

GAIN = 0.9  # the second pass must lower the verified L2 by more than 10 % ...
MIN_GAIN = 1e-3  # ... and by more than this: an L2 below it is what the bench calls trivial
SAMPLED = "sampled"  # a sampled site's kind (`rewrite/sites.py`)


def sampled_options(program: Program, options: CompileOptions
                    ) -> tuple[CompileOptions, Analyses] | None:
    """`options` with the sampled rule offered and the analyses under them, where that makes a
    sampled site (no rewrite, no render); None where it makes none or the caller chose the
    sites or the rule itself."""
    if options.rewrite.sampled or options.search_variant or options.sites != "all":
        return None
    offered = replace(options, rewrite=replace(options.rewrite, sampled=True))
    analyses = analyses_of(program, offered.rewrite)
    return (offered, analyses) if any(s.kind == SAMPLED for s in analyses.sites) else None


def _within_baseline(program: Program, options: CompileOptions, analyses: Analyses,
                     output: Result, kept: tuple[int, ...]) -> bool:
    """`output` (the compile with `kept` sites), counted as `bandlimit cost` counts it, costs at
    most the original at 16 samples per pixel (False where the cost tools cannot run). It is
    compiled again in the shade form only where the caller asked for another (the CLI's
    drop-in entry point, another target)."""
    ours = output if options.as_shade and options.target == "glsl330" else compile_program(
        program, replace(options, sites=kept, as_shade=True, target="glsl330"), analyses)
    try:
        baseline = shader_cost(emit_program(program, EmitOptions(as_kind="shade")),
                               BASELINE_SPP).ops
        return shader_cost(ours.glsl).ops <= baseline
    except BandlimitError:
        return False


def better_pass(program: Program, offered: CompileOptions, analyses: Analyses,
                first: VerifiedResult, second: VerifiedResult) -> VerifiedResult:
    """The second pass's result where it is clearly better than the first (module docstring),
    with a warning that says so; else the first."""
    if second.verdict is None or second.verdict.fell_back:
        return first
    if first.verdict is None and first.skipped != "no site replaced":
        return first  # the first pass could not verify (a GL error): neither can the second
    kept = tuple(s.index for s in second.sites if s.kept)
    if not any(s.kept and s.rule == SAMPLED for s in second.sites):
        return first
    before = first.verdict.output if first.verdict else second.verdict.original
    after = second.verdict.output
    main = len(second.options.views)  # per_view lists the main views first, then the wide
    was, now = np.mean(before.per_view[:main]), np.mean(after.per_view[:main])
    gained = now < GAIN * was and was - now > MIN_GAIN and after.l2 < before.l2
    if not gained or not _within_baseline(program, offered, analyses, second.result, kept):
        return first
    note = (f"sampled the residue with no closed form (the sampled rule, "
            f"k = {offered.rewrite.samples}): verified L2 {after.l2:.4f} against {before.l2:.4f} "
            f"without it")
    timings = {**second.timings, "first_pass": first.timings.get("total", 0.0)}
    return replace(second, warnings=second.warnings + (note,), timings=timings,
                   sampled_pass=True)
