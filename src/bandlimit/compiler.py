"""The compiler pipeline: GLSL in, band-limited GLSL out (`bandlimit compile`, `compile_shader`).

Named stages, each with a dump (`dump`, `bandlimit compile --dump STAGE`):

    front end → `ir` → analyses (one frozen bundle: dependence, ranges, noise statistics,
    `footprints`, `sites`, fract polynomials) → rewrite of the chosen sites → `bl-ir` →
    helpers → back end

The analyses run once per compile (`rewrite/analyses.py`) and the rewrite, the exactness
report and every dump read that one bundle. The same path emits the *search variant*, whose
site switches and coefficients are uniforms.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Literal

from bandlimit import __version__
from bandlimit.analysis.candidates import Site
from bandlimit.analysis.exactness import exact_nodes
from bandlimit.analysis.footprint import JacobianFootprint
from bandlimit.back.glsl import EmitOptions, Target
from bandlimit.back.glsl.bandlimited import emit_bandlimited
from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.ir import Node, sub
from bandlimit.ir.dump import dump_node
from bandlimit.ir.ops import Op
from bandlimit.ir.program import Program
from bandlimit.ir.verify import verify
from bandlimit.rewrite.analyses import Analyses, analyse
from bandlimit.rewrite.bandlimit import (
    RewriteOptions,
    Rewritten,
    Switches,
    UniformSwitches,
    band_limit,
)
from bandlimit.rewrite.liveness import SiteLiveness
from bandlimit.rewrite.normalize import normalize_program
from bandlimit.rewrite.rules import Matched, is_exact
from bandlimit.rewrite.sites import site_argument
from bandlimit.stages import STAGES, Stage

SiteSelection = Literal["all", "none"] | tuple[int, ...]


@dataclass(frozen=True)
class CompileOptions:
    rewrite: RewriteOptions = RewriteOptions()
    sites: SiteSelection = "all"
    coefficients: Mapping[int, float] = field(default_factory=dict)
    target: Target = "glsl330"
    search_variant: bool = False  # site switches and coefficients as uniforms
    as_shade: bool = False  # emit the `shade_bl` form whatever the input's entry point
    samples: Mapping[int, int] = field(default_factory=dict)  # sampled sites' k, if not default


@dataclass(frozen=True)
class SiteReport:
    index: int
    rule: str
    kind: str
    line: int | None
    chosen: bool
    exact: bool
    coefficient: float


@dataclass(frozen=True)
class Result:
    """The compiled shader and what happened to each site."""

    glsl: str
    program: Program
    rewritten: Rewritten
    sites: tuple[SiteReport, ...]
    exact: bool  # the whole output is exactly band-limited (for axis-aligned footprints)
    shutter: str | None = None  # with --shutter: which uniform is averaged over which interval

    @cached_property
    def liveness(self) -> SiteLiveness:
        """Per site its coefficient slot, and which switches and coefficients the output reads
        under a genome (the search variant's; `rewrite/liveness.py`)."""
        return SiteLiveness.of(self.rewritten.result, self.rewritten.sites)

    @property
    def report(self) -> str:
        lines = [f"{len(self.sites)} candidate sites, "
                 f"{sum(s.chosen for s in self.sites)} replaced; "
                 f"output {'exactly band-limited' if self.exact else 'approximately band-limited'}"]
        for s in self.sites:
            where = f"line {s.line}" if s.line else "-"
            mark = "replaced" if s.chosen else "kept"
            exact = "exact" if s.exact else "approximate"
            lines.append(f"  [{s.index}] {s.rule:<11} {where:<8} {mark:<8} {exact}")
        lines += [f"  input '{n.attr}' held constant: what varies only with it is left unchanged"
                  for n in self.program.held]  # one spatial input per program (docs/frontend.md)
        if self.shutter:
            lines.append(f"  {self.shutter}")
        return "\n".join(lines)


def site_lines(program: Program) -> dict[Node, int]:
    return {node: span.line for node, span in program.spans.items()}


def chosen_indices(selection: SiteSelection, sites: Sequence[Site]) -> tuple[int, ...]:
    if selection == "all":
        return tuple(range(len(sites)))
    if selection == "none":
        return ()
    bad = [i for i in selection if not 0 <= i < len(sites)]
    if bad:
        raise BandlimitError([Diagnostic(
            f"no candidate site {bad[0]}: the shader has {len(sites)} (0..{len(sites) - 1})",
            path="--sites",
            hint="`bandlimit check` lists the sites; use all, none or a list like 0,2,5")])
    return tuple(sorted(set(selection)))


def _header(program: Program, options: CompileOptions, chosen: Sequence[int], total: int) -> str:
    r = options.rewrite
    source = next(iter(program.spans.values())).file.path if program.spans else "<input>"
    return (f"// Band-limited by bandlimit {__version__} from {Path(source).name}\n"
            f"// footprint={r.footprint} fract={r.fract or 'default'} sigma={r.sigma:g} "
            f"sites={len(chosen)}/{total}"
            + (f" shutter={r.shutter:g} steps={r.shutter_steps}" if r.shutter else "") + "\n")


def analyses_of(program: Program, options: RewriteOptions) -> Analyses:
    """The analyses' bundle of a lowered program under rewrite `options` (of its normalised
    pattern spellings, `rewrite/normalize.py`)."""
    program = normalize_program(program, options)
    return analyse(program.result, program.input, options, program.calls)


def compile_program(program: Program, options: CompileOptions = CompileOptions(),
                    analyses: Analyses | None = None) -> Result:
    """Band-limit a lowered program (over `analyses` of it under `options.rewrite`, if given)."""
    program = normalize_program(program, options.rewrite)
    bundle = analyses if analyses is not None else analyses_of(program, options.rewrite)
    lines = site_lines(program)
    sites = bundle.sites
    chosen = chosen_indices(options.sites, sites)
    coefs = {i: float(options.coefficients.get(i, 1.0)) for i in range(len(sites))}
    switches = (UniformSwitches(len(sites), options.samples) if options.search_variant
                else Switches(chosen, coefs, options.samples))
    rewritten = band_limit(program.result, program.input, options.rewrite, switches, lines,
                           program.names, program.calls, analyses=bundle)
    verify(rewritten.result)
    helpers = helper_source(sorted(rewritten.helpers), options.target)
    emit = EmitOptions(target=options.target, as_kind="shade" if options.as_shade else None)
    glsl = emit_bandlimited(
        replace(program, names=rewritten.names), rewritten.result, rewritten.screen.dpdx,
        rewritten.screen.dpdy, options=emit, helpers=helpers, notes=rewritten.notes,
        extra_uniforms=rewritten.uniforms, header=_header(program, options, chosen, len(sites)))
    exact = site_exactness(program, rewritten, chosen, options.rewrite, bundle)
    picked = frozenset(chosen)
    reports = tuple(SiteReport(s.index, s.rule, s.kind, lines.get(s.node), s.index in picked,
                               exact[s.node], coefs[s.index]) for s in sites)
    # A held input's variation is not band-limited, so nothing reading one is exact; nor is a
    # motion blur, whose box in time the closed forms take as the Gaussian of its variance.
    return Result(glsl, program, rewritten, reports,
                  exact[program.result] and not program.held and not options.rewrite.shutter,
                  shutter=_shutter_line(bundle))


def _shutter_line(bundle: Analyses) -> str | None:
    clock = bundle.footprint.time if isinstance(bundle.footprint, JacobianFootprint) else None
    if clock is None:
        return None
    steps = bundle.options.shutter_steps
    shape = (f"one Gaussian of the box's std {clock.std:.4g}" if steps == 1 else
             f"{steps} Gaussians, one per {steps}th of it")
    return (f"time '{clock.uniform.attr}' averaged over a shutter of {clock.shutter:g} "
            f"({shape}); what varies with time alone is left unchanged")


def site_exactness(program: Program, rewritten: Rewritten, chosen: Sequence[int],
                   options: RewriteOptions, analyses: Analyses | None = None) -> dict[Node, bool]:
    """The exactness side table of the replaced sites, from the rules (or patterns) the rewrite
    actually applied and the original arguments they smoothed."""
    picked = frozenset(chosen)  # once: a set per site made this quadratic in the site count
    chosen_sites = {s.node: s for s in rewritten.sites if s.index in picked}
    applied = rewritten.applied

    forms = dict(options.site_fract)

    def exact_rule(site: Site) -> bool:
        form = forms.get(site.index, options.fract)
        return site.node in applied and is_exact(applied[site.node][0], form)

    def smoothed(site: Site) -> Node:
        return applied[site.node][1] if site.node in applied else site.node

    dependence = analyses.dependence if analyses is not None else None
    return exact_nodes(program.result, program.input, chosen_sites, exact_rule, smoothed,
                       dependence)


def compile_shader(source: str, path: str = "<input>", options: CompileOptions = CompileOptions(),
                   entry: str | None = None) -> Result:
    """GLSL text in, band-limited GLSL out (the Python API)."""
    from bandlimit.front.glsl import parse_shader

    return compile_program(parse_shader(source, path, entry), options)


def dump_footprints(program: Program, options: RewriteOptions = RewriteOptions(),
                    analyses: Analyses | None = None) -> str:
    """Each candidate site with the IR of its footprint `w` (golden tests compare these), from
    the footprint the rewrite uses (noise caps included)."""
    program = normalize_program(program, options)
    bundle = analyses if analyses is not None else analyses_of(program, options)
    lines = site_lines(program)
    out = [f"footprint {options.footprint}, sigma {options.sigma:g}\n"]
    for site in bundle.sites:
        smoothed = site_argument(site, bundle.table)
        out.append(f"\n# {site.describe(lines.get(site.node))}\n")
        if site.kind == "select":
            out.append("# w of each comparison's difference, in the condition\n")
            smoothed = _condition_difference(site.node.args[0])
        out.append(dump_node(bundle.footprint.width(smoothed)))
    return "".join(out)


def dump_sites(program: Program, analyses: Analyses) -> str:
    """One line per candidate site: index, kind, rule (and pattern), line, smoothed argument."""
    lines = site_lines(program)
    out = [f"{len(analyses.sites)} candidate sites\n"]
    for site in analyses.sites:
        where = f"line {lines[site.node]}" if site.node in lines else "-"
        matched = site.matched if isinstance(site.matched, Matched) else None
        pattern = f" pattern={matched.pattern.pattern.name}" if matched and matched.pattern else ""
        if site.kind in ("product",
                         "select"):  # no argument of their own: w is per factor/comparison
            smooths = ""
        else:
            arg = site_argument(site, analyses.table)
            smooths = f" smooths {arg.op}:{arg.type}"
        out.append(f"[{site.index}] {site.kind:<7} {site.rule:<11} "
                   f"{where:<8}{smooths}{pattern}".rstrip() + "\n")
    return "".join(out)


def dump(program: Program, options: CompileOptions, stage: Stage) -> str:
    """The named stage of compiling `program`, built from the bundle the rewrite uses: the
    candidate `sites`, their `footprints`, the input `ir`, or the band-limited IR (`bl-ir`)."""
    if stage == "ir":
        return dump_node(program.result, program.names)
    program = normalize_program(program, options.rewrite)
    bundle = analyses_of(program, options.rewrite)
    if stage == "sites":
        return dump_sites(program, bundle)
    if stage == "footprints":
        return dump_footprints(program, options.rewrite, bundle)
    if stage == "bl-ir":
        rewritten = compile_program(program, options, bundle).rewritten
        return dump_node(rewritten.result, rewritten.names, rewritten.notes)
    raise ValueError(f"unknown stage {stage!r}; known: {', '.join(STAGES)}")


def _condition_difference(cond: Node) -> Node:
    """hi − lo of the first comparison in a select's condition (what its blend step smooths)."""
    while cond.op in (Op.AND, Op.OR, Op.NOT):
        cond = cond.args[0]
    lo, hi = cond.args if cond.op in (Op.LT, Op.LE) else reversed(cond.args)
    return sub(hi, lo)
