"""`bandlimit check` and `bandlimit compile`: a shader's summary, and its band-limited version.

Each command is an `add_*` function (its arguments, in one place) and a `run_*` function
(parse, call the library, print); adding an option to one command is an edit to its pair.
"""

from __future__ import annotations

import argparse

from rich.console import Console

from bandlimit.back.targets import TRANSLATED
from bandlimit.cli.arguments import (
    Subparsers,
    add_entry,
    add_geometry,
    add_render_inputs,
    add_shader,
    add_shutter,
    add_sigma,
    add_target,
    argument_error,
    print_warnings,
    render_inputs,
    resolve_shader_path,
)
from bandlimit.defaults import SAMPLES_DEFAULT, SAMPLES_MAX, SAMPLES_MIN
from bandlimit.stages import STAGES


def note_missing_glslang() -> None:
    """glslangValidator is optional: without it the front end's own checks run alone."""
    import shutil

    if shutil.which("glslangValidator") is None:
        print_warnings(["glslangValidator not found: the shader is checked by bandlimit's own "
                        "parser and type checker only (install the Debian package glslang-tools "
                        "for glslang's checks too)"])


def run_check(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.files import write_atomic
    from bandlimit.front.glsl import load_shader
    from bandlimit.summary import round_trip, summarize

    note_missing_glslang()
    path = resolve_shader_path(args.shader)
    program = load_shader(path, entry=args.entry)
    s = summarize(program)
    out.print(f"{path}: ok")
    out.print(f"  entry point   {s.entry}")
    out.print(f"  functions     {', '.join(s.functions) or '-'}")
    out.print(f"  uniforms      {', '.join(s.uniforms) or '-'}")
    out.print(f"  IR nodes      {s.ir_nodes}")
    out.print(f"  candidate sites {s.candidate_sites}")
    if args.emit:
        write_atomic(args.emit, round_trip(program, args.target), inputs=[path])
        out.print(f"  round trip    wrote {args.emit}")
    return 0


def add_check(sub: Subparsers) -> None:
    p = sub.add_parser("check",
                       help="parse and type-check a shader; report its entry point and sites",
                       description="Parse, validate and lower SHADER; print its entry point, "
                       "functions, IR size and candidate sites, or the diagnostics (exit 2).")
    add_shader(p)
    add_entry(p)
    p.add_argument("--emit", metavar="OUT", help="also write the shader re-emitted from the IR")
    add_target(p, "GLSL dialect of --emit")
    p.set_defaults(func=run_check)


def parse_sites(text: str) -> str | tuple[int, ...]:
    if text in ("all", "none"):
        return text
    try:
        return tuple(int(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError("--sites takes all, none or indices like "
                                         f"0,2,5; got {text!r}") from None


def run_compile(args: argparse.Namespace, out: Console) -> int:
    import json

    from bandlimit.back.targets import translate
    from bandlimit.compiler import CompileOptions, RewriteOptions, dump
    from bandlimit.files import check_output_path, write_atomic
    from bandlimit.front.glsl import load_shader
    from bandlimit.search.verify import VerifyOptions, verified_compile
    from bandlimit.summary import summarize

    note_missing_glslang()
    path = resolve_shader_path(args.shader)
    check_output_path(args.output, inputs=[path])
    program = load_shader(path, entry=args.entry)
    translated = args.target in TRANSLATED  # through SPIR-V from the `shade_bl` form
    if args.shutter and args.footprint != "jacobian":
        raise argument_error("--shutter needs --footprint jacobian: the time derivative is a "
                             "forward-mode derivative, which the paper's widths do not take")
    options = CompileOptions(
        rewrite=RewriteOptions(footprint=args.footprint, fract=args.fract, sigma=args.sigma,
                               sampled=args.sampled is not None,
                               samples=args.sampled or SAMPLES_DEFAULT, shutter=args.shutter,
                               shutter_steps=args.shutter_steps),
        sites=args.sites, target="glsl330" if translated else args.target, as_shade=translated)
    inputs = render_inputs(args, declared=frozenset(summarize(program).uniforms))
    verify = None if args.no_verify else VerifyOptions(geometry=args.geometry)
    result = verified_compile(program, options, verify, **inputs)  # type: ignore[arg-type]
    data = translate(result.glsl, args.target).data if translated else result.glsl
    write_atomic(args.output, data, inputs=[path])
    print_warnings(result.warnings)
    if args.dump:  # a pipeline stage (of the unverified pipeline) instead of the report
        out.file.write(dump(program, options, args.dump))
        return 0
    if args.json:
        from bandlimit.back.glsl import EmitOptions, emit_program
        from bandlimit.cli.costing import cost_field

        record = result.to_json(shader=str(path), output=str(args.output))
        record["cost"] = cost_field(emit_program(program, EmitOptions(as_kind="shade")),
                                    result.glsl)
        out.file.write(json.dumps(record) + "\n")
        return 0
    out.print(result.report, soft_wrap=True)
    out.print(f"wrote {args.output}")
    return 0


def add_compile(sub: Subparsers) -> None:
    p = sub.add_parser("compile", help="band-limit a shader: replace candidate sites (no search)",
                       description="Write the band-limited version of SHADER: "
                                   "`shade_bl(p, dpdx, dpdy)`, `shade_bl(p)` (or the Shadertoy "
                                   "/ main() entry point of the input).")
    add_shader(p)
    p.add_argument("-o", "--output", required=True, help="the band-limited GLSL file to write")
    add_entry(p)
    p.add_argument("--footprint", choices=["jacobian", "paper"], default="jacobian",
                   help="footprint model: forward-mode derivatives (default) or the paper's "
                        "axis-aligned widths")
    p.add_argument("--fract", choices=["fourier", "box", "tent"], default=None,
                   help="fract variant (default: the rule table's default)")
    p.add_argument("--sites", type=parse_sites, default="all",
                   help="which candidate sites to replace: all (default), none, or a "
                        "list like 0,2,5")
    add_sigma(p)
    add_shutter(p, "the time uniform averaged", steps=True)
    add_target(p, "output: a GLSL dialect, or SPIR-V, HLSL, MSL or WGSL (through SPIR-V; "
               "docs/targets in README)", TRANSLATED)
    p.add_argument("--no-verify", action="store_true",
                   help="skip verification (a quick render that switches off sites "
                        "that make it worse)")
    add_render_inputs(p)  # the values verification draws with (the host's)
    add_geometry(p, help_text="the surface verification draws the shader on (a material's mesh)")
    p.add_argument("--json", action="store_true", help="print the report as one JSON object")
    p.add_argument("--dump", choices=STAGES, default=None,
                   help="print a pipeline stage (candidate sites, their footprints, the input IR, "
                   "the band-limited IR) instead of the report")
    p.add_argument("--sampled", type=_sample_count, nargs="?", const=SAMPLES_DEFAULT,
                   default=None, metavar="K",
                   help="offer the sampled rule with every other site: a residue with no closed "
                   "form (a Voronoi min-distance loop, a per-cell hash value) averaged at K "
                   f"offsets ({SAMPLES_MIN}-{SAMPLES_MAX}, default {SAMPLES_DEFAULT}) inside its "
                   "footprint (without it, verification tries the rule in a second pass of its "
                   "own and keeps it where clearly better)")
    p.set_defaults(func=run_compile)


def _sample_count(text: str) -> int:
    k = int(text) if text.strip().lstrip("+-").isdigit() else None
    if k is None or not SAMPLES_MIN <= k <= SAMPLES_MAX:
        raise argparse.ArgumentTypeError(f"a sampled site takes {SAMPLES_MIN} to {SAMPLES_MAX} "
                                         f"samples, got {text!r}")
    return k
