"""The compiler pipeline: GLSL in, band-limited GLSL out (`bandlimit compile`, `compile_shader`).

front end → candidate sites → rewrite (chosen sites, coefficients) → helpers → back end.
The same path emits the *search variant*, whose site switches and coefficients are uniforms.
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
from bandlimit.back.glsl import EmitOptions, Target
from bandlimit.back.glsl.bandlimited import emit_bandlimited
from bandlimit.back.glsl.helper_library import helper_source
from bandlimit.diagnostics import BandlimitError, Diagnostic
from bandlimit.ir import Node
from bandlimit.ir.program import Program
from bandlimit.ir.verify import verify
from bandlimit.rewrite.liveness import SiteLiveness
from bandlimit.rewrite.table import is_exact
from bandlimit.rewrite.bandlimit import (
    RewriteOptions, Rewritten, Switches, UniformSwitches, band_limit, find_sites,
)

SiteSelection = Literal["all", "none"] | tuple[int, ...]


@dataclass(frozen=True)
class CompileOptions:
    rewrite: RewriteOptions = RewriteOptions()
    sites: SiteSelection = "all"
    coefficients: Mapping[int, float] = field(default_factory=dict)
    target: Target = "glsl330"
    search_variant: bool = False  # site switches and coefficients as uniforms
    as_shade: bool = False  # emit the `shade_bl` form whatever the input's entry point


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

    @cached_property
    def liveness(self) -> SiteLiveness:
        """Per site its coefficient slot, and which switches and coefficients the output reads
        under a genome (the search variant's; `rewrite/liveness.py`)."""
        return SiteLiveness.of(self.rewritten.result, self.rewritten.sites)

    @property
    def report(self) -> str:
        lines = [f"{len(self.sites)} candidate sites, {sum(s.chosen for s in self.sites)} replaced; "
                 f"output {'exactly band-limited' if self.exact else 'approximately band-limited'}"]
        for s in self.sites:
            where = f"line {s.line}" if s.line else "-"
            mark = "replaced" if s.chosen else "kept"
            exact = "exact" if s.exact else "approximate"
            lines.append(f"  [{s.index}] {s.rule:<11} {where:<8} {mark:<8} {exact}")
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
            path="--sites", hint="`bandlimit check` lists the sites; use all, none or a list like 0,2,5")])
    return tuple(sorted(set(selection)))


def _header(program: Program, options: CompileOptions, chosen: Sequence[int], total: int) -> str:
    r = options.rewrite
    source = next(iter(program.spans.values())).file.path if program.spans else "<input>"
    return (f"// Band-limited by bandlimit {__version__} from {Path(source).name}\n"
            f"// footprint={r.footprint} fract={r.fract or 'default'} sigma={r.sigma:g} "
            f"sites={len(chosen)}/{total}\n")


def compile_program(program: Program, options: CompileOptions = CompileOptions()) -> Result:
    """Band-limit a lowered program."""
    lines = site_lines(program)
    sites = find_sites(program.result, program.input, options.rewrite, program.calls)
    chosen = chosen_indices(options.sites, sites)
    coefs = {i: float(options.coefficients.get(i, 1.0)) for i in range(len(sites))}
    switches = (UniformSwitches(len(sites)) if options.search_variant
                else Switches(chosen, coefs))
    rewritten = band_limit(program.result, program.input, options.rewrite, switches, lines,
                           program.names, program.calls)
    verify(rewritten.result)
    helpers = helper_source(sorted(rewritten.helpers), options.target)
    emit = EmitOptions(target=options.target, as_kind="shade" if options.as_shade else None)
    glsl = emit_bandlimited(
        replace(program, names=rewritten.names), rewritten.result, rewritten.screen.dpdx, rewritten.screen.dpdy, options=emit,
        helpers=helpers, notes=rewritten.notes, extra_uniforms=rewritten.uniforms,
        header=_header(program, options, chosen, len(sites)))
    exact = site_exactness(program, rewritten, chosen, options.rewrite)
    reports = tuple(SiteReport(s.index, s.rule, s.kind, lines.get(s.node), s.index in chosen,
                               exact[s.node], coefs[s.index]) for s in sites)
    return Result(glsl, program, rewritten, reports, exact[program.result])


def site_exactness(program: Program, rewritten: Rewritten, chosen: Sequence[int],
                   options: RewriteOptions) -> dict[Node, bool]:
    """The exactness side table of the replaced sites, from the rules (or patterns) the rewrite
    actually applied and the original arguments they smoothed."""
    chosen_sites = {s.node: s for s in rewritten.sites if s.index in set(chosen)}
    applied = rewritten.applied

    def exact_rule(site: Site) -> bool:
        return site.node in applied and is_exact(applied[site.node][0], options.fract)

    def smoothed(site: Site) -> Node:
        return applied[site.node][1] if site.node in applied else site.node

    return exact_nodes(program.result, program.input, chosen_sites, exact_rule, smoothed)


def compile_shader(source: str, path: str = "<input>", options: CompileOptions = CompileOptions(),
                   entry: str | None = None) -> Result:
    """GLSL text in, band-limited GLSL out (the Python API)."""
    from bandlimit.front.glsl import parse_shader

    return compile_program(parse_shader(source, path, entry), options)


def dump_footprints(program: Program, options: RewriteOptions = RewriteOptions()) -> str:
    """Each candidate site with the IR of its footprint `w` (golden tests compare these)."""
    from bandlimit.analysis.footprint import ScreenInputs, make_footprint
    from bandlimit.ir.dump import dump_node

    screen = ScreenInputs.for_input(program.input)
    from bandlimit.analysis.lattice import cell_indices

    cells = cell_indices(program.result) if options.hashes else frozenset()
    footprint = make_footprint(options.footprint, screen, options.sigma, cells)
    lines = site_lines(program)
    out = [f"footprint {options.footprint}, sigma {options.sigma:g}\n"]
    from bandlimit.rewrite.sites import site_argument, site_table

    table = site_table(program.result, program.input, options, program.calls)
    for site in table.sites:
        smoothed = site_argument(site, table, options)
        line = lines.get(site.node)
        out.append(f"\n# site {site.index}: {site.rule}" + (f" (line {line})" if line else "") + "\n")
        if site.kind == "select":
            out.append("# w of each comparison's difference, in the condition\n")
            smoothed = _condition_difference(site.node.args[0])
        out.append(dump_node(footprint.width(smoothed)))
    return "".join(out)


def _condition_difference(cond: Node) -> Node:
    """hi − lo of the first comparison in a select's condition (what its blend step smooths)."""
    from bandlimit.ir import sub

    while cond.op in ("and", "or", "not"):
        cond = cond.args[0]
    lo, hi = cond.args if cond.op in ("lt", "le") else reversed(cond.args)
    return sub(hi, lo)
