"""`bandlimit cost`: the static cost model's counts, and the `cost` field of other commands.

`cost SHADER [COMPILED]` prints the SPIR-V instruction counts (`render.cost`) of the original
at one sample, of its 16-sample supersampling loop and of the band-limited output: COMPILED
if given, else SHADER compiled as `compile --no-verify` would (no rendering at all).
`compile --json` and `eval --json` carry the same object as their `cost` field
(`cost_field`).
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

from rich.console import Console

from bandlimit.cli.arguments import Subparsers, add_entry, add_shader, resolve_shader_path

if TYPE_CHECKING:
    from bandlimit.render.cost import CostReport


def cost_field(original: str, ours: str | None) -> dict[str, Any]:
    """The `cost` object of a JSON report; `{"error": ...}` where the model cannot run (its
    tools missing), so a measurement never fails for want of its cost."""
    from bandlimit.diagnostics import BandlimitError
    from bandlimit.render.cost import cost_report

    try:
        return cost_report(original, ours).to_json()
    except BandlimitError as exc:
        return {"error": str(exc)}


def _ratio(x: float | None) -> str:
    return "—" if x is None else f"{x:.2f}"


def print_cost(out: Console, report: CostReport, title: str) -> None:
    from rich.table import Table

    table = Table(title=title, caption="ops: on the heaviest path; transc.: exp, log, sin, sqrt, "
                  "... on any path; size: every instruction once")
    for column in ("program", "ops", "transc.", "size", "/ original", f"/ {report.samples} spp"):
        table.add_column(column, justify="left" if column == "program" else "right")
    rows = [("original", report.original), (f"{report.samples} spp", report.supersampled)]
    if report.ours is not None:
        rows.append(("ours", report.ours))
    base, loop = report.original.ops, report.supersampled.ops
    for name, c in rows:
        bound = "≥ " if c.unbounded_loops else ""  # a loop counted once: a lower bound
        table.add_row(name, f"{bound}{c.ops}", str(c.transcendentals), str(c.total),
                      _ratio(c.ops / base if base else None),
                      _ratio(c.ops / loop if loop else None))
    out.print(table)


def run_cost(args: argparse.Namespace, out: Console) -> int:
    import json
    from dataclasses import asdict

    from bandlimit.compiler import CompileOptions, RewriteOptions, compile_program
    from bandlimit.front.glsl import load_shader
    from bandlimit.render.cost import cost_report, dynamic_cost
    from bandlimit.sources import compiled_source, shade_source

    path = resolve_shader_path(args.shader)
    original = shade_source(path, args.entry)
    if args.compiled:
        ours = compiled_source(resolve_shader_path(args.compiled))
    else:
        options = CompileOptions(rewrite=RewriteOptions(fract=args.fract), as_shade=True)
        ours = compile_program(load_shader(path, entry=args.entry), options).glsl
    report = cost_report(original, ours)
    far = dynamic_cost(ours) if args.far else None
    if args.json:
        extra = {"ours_far": asdict(far)} if far is not None else {}
        out.file.write(json.dumps({"shader": str(path), "compiled": args.compiled,
                                   **report.to_json(), **extra}) + "\n")
        return 0
    print_cost(out, report, f"{path.name}: SPIR-V instructions")
    if far is not None:
        out.print(f"ours at the far views (mean path over {far.pixels} pixels, {far.paths} "
                  f"distinct): {far.ops:.1f} ops, {far.transcendentals:.1f} transcendentals")
    return 0


def add_cost(sub: Subparsers) -> None:
    p = sub.add_parser("cost", help="static cost: SPIR-V instruction counts of the original, "
                                    "16 spp and the band-limited output",
                       description="Count the instructions of SHADER at 1 sample, of its "
                                   "16-sample supersampling loop and of its band-limited "
                                   "version (COMPILED, or SHADER compiled unverified) after "
                                   "glslangValidator -V and spirv-opt -O with loops unrolled, "
                                   "on the heaviest path; also transcendental instructions. "
                                   "docs/measurement.md defines the counts.")
    add_shader(p)
    p.add_argument("compiled", nargs="?",
                   help="its band-limited version (a `compile` or `tune` output)")
    add_entry(p)
    p.add_argument("--fract", choices=["fourier", "box", "tent"], default=None,
                   help="fract variant when compiling SHADER (default: the rule table's)")
    p.add_argument("--far", action="store_true",
                   help="also the mean ops of the path each pixel of the far views takes "
                        "(branches resolved at its footprint; docs/measurement.md)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.set_defaults(func=run_cost)
