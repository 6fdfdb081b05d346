"""The `bandlimit` command: parse arguments, call one library function, print with rich.

Every command turns a `BandlimitError` into its rendered diagnostics on stderr and exit code 2;
no user error ends in a traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from rich.console import Console

from bandlimit import __version__
from bandlimit.diagnostics import BandlimitError, Diagnostic

Command = Callable[[argparse.Namespace, Console], int]


def resolve_shader_path(name: str) -> Path:
    """A file path, or the name of a built-in shader (`checker2`)."""
    path = Path(name)
    if path.exists() or "/" in name or name.endswith(".glsl"):
        return path
    from bandlimit.shaders import builtin_path

    return builtin_path(name) or path


def _cmd_check(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.analysis.candidates import count_table1_sites
    from bandlimit.front.glsl import load_shader
    from bandlimit.ir import topological

    path = resolve_shader_path(args.shader)
    program = load_shader(path, entry=args.entry)
    e = program.entry
    out.print(f"[bold]{path}[/bold]: ok")
    out.print(f"  entry point   {e.kind} {e.name} -> {e.result_type}")
    out.print(f"  functions     {', '.join(program.functions) or '-'}")
    out.print(f"  uniforms      {', '.join(u.name for u in program.uniforms) or '-'}")
    out.print(f"  IR nodes      {len(topological(program.result))}")
    out.print(f"  candidate sites {count_table1_sites(program.result, program.input)}")
    if args.emit:
        from bandlimit.back.glsl import EmitOptions, emit_program
        from bandlimit.files import write_atomic

        text = emit_program(program, EmitOptions(target=args.target))
        write_atomic(args.emit, text, inputs=[path])
        out.print(f"  round trip    wrote {args.emit}")
    return 0


def _add_shader(p: argparse.ArgumentParser, example: str = "checker2") -> None:
    p.add_argument("shader", help=f"a GLSL file, or the name of a built-in shader (e.g. {example})")


def _add_entry(p: argparse.ArgumentParser, whose: str = "the ") -> None:
    p.add_argument("--entry", help=f"{whose}entry-point function (default: shade, mainImage or main)")


def _add_check(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("check", help="parse and type-check a shader; report its entry point and sites",
                       description="Parse, validate and lower SHADER; print its entry point, "
                       "functions, IR size and candidate sites, or the diagnostics (exit 2).")
    _add_shader(p)
    _add_entry(p)
    p.add_argument("--emit", metavar="OUT", help="also write the shader re-emitted from the IR")
    p.add_argument("--target", choices=["glsl330", "es300"], default="glsl330",
                   help="GLSL dialect of --emit (default glsl330)")
    p.set_defaults(func=_cmd_check)


def _parse_sites(text: str) -> str | tuple[int, ...]:
    if text in ("all", "none"):
        return text
    try:
        return tuple(int(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"--sites takes all, none or indices like 0,2,5; got {text!r}")


def _cmd_compile(args: argparse.Namespace, out: Console) -> int:
    import json

    from bandlimit.compiler import CompileOptions
    from bandlimit.files import check_output_path, write_atomic
    from bandlimit.front.glsl import load_shader
    from bandlimit.rewrite.bandlimit import RewriteOptions
    from bandlimit.search.verify import VerifyOptions, verified_compile

    path = resolve_shader_path(args.shader)
    check_output_path(args.output, inputs=[path])
    program = load_shader(path, entry=args.entry)
    options = CompileOptions(
        rewrite=RewriteOptions(footprint=args.footprint, fract=args.fract, sigma=args.sigma),
        sites=args.sites, target=args.target)
    result = verified_compile(program, options, None if args.no_verify else VerifyOptions())
    write_atomic(args.output, result.glsl, inputs=[path])
    for warning in result.warnings:
        Console(stderr=True, highlight=False).print(f"warning: {warning}", markup=False, soft_wrap=True)
    if args.json:
        out.file.write(json.dumps(result.to_json(shader=str(path), output=str(args.output))) + "\n")
        return 0
    out.print(result.report, markup=False, soft_wrap=True)
    out.print(f"wrote {args.output}")
    return 0


def _add_compile(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("compile", help="band-limit a shader: replace candidate sites (no search)",
                       description="Write the band-limited version of SHADER: `shade_bl(p, dpdx, dpdy)`, "
                       "`shade_bl(p)` (or the Shadertoy / main() entry point of the input).")
    _add_shader(p)
    p.add_argument("-o", "--output", required=True, help="the band-limited GLSL file to write")
    _add_entry(p)
    p.add_argument("--footprint", choices=["jacobian", "paper"], default="jacobian",
                   help="footprint model: forward-mode derivatives (default) or the paper's axis-aligned widths")
    p.add_argument("--fract", choices=["fourier", "box", "tent"], default=None,
                   help="fract variant (default: the rule table's default)")
    p.add_argument("--sites", type=_parse_sites, default="all",
                   help="which candidate sites to replace: all (default), none, or a list like 0,2,5")
    p.add_argument("--sigma", type=float, default=1.0, help="pixel filter std. dev. in pixels (default 1)")
    p.add_argument("--target", choices=["glsl330", "es300"], default="glsl330", help="GLSL dialect")
    p.add_argument("--no-verify", action="store_true",
                   help="skip verification (a quick render that switches off sites that make it worse)")
    p.add_argument("--json", action="store_true", help="print the report as one JSON object")
    p.set_defaults(func=_cmd_compile)


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _assignment(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.isidentifier() or not value:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, value


def _uniform_value(text: str) -> int | float | tuple[float, ...]:
    """`3` an int, `0.5` a float, `1,0.5,0` a vector (GLSL int uniforms need int values)."""
    try:
        parts = [float(x) for x in text.split(",")]
    except ValueError:
        raise BandlimitError([Diagnostic(f"a --uniform value is numbers separated by commas, not "
                                         f"{text!r}", path="<arguments>")]) from None
    if len(parts) > 1:
        return tuple(parts)
    return int(text) if text.strip().lstrip("+-").isdigit() else parts[0]


def _render_inputs(args: argparse.Namespace) -> dict[str, object]:
    """--uniform and --texture as the renderer's `uniforms` and `textures` arguments."""
    from bandlimit.render.images import read_image

    uniforms = {name: _uniform_value(value) for name, value in args.uniform}
    textures = {name: read_image(value) for name, value in args.texture}
    return {"uniforms": uniforms, "textures": textures}


def _add_render_inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("--uniform", type=_assignment, action="append", default=[], metavar="NAME=V[,V..]",
                   help="a uniform's value (repeatable; Shadertoy inputs default to a still frame)")
    p.add_argument("--texture", type=_assignment, action="append", default=[], metavar="NAME=IMAGE",
                   help="an image file for a sampler2D (repeatable; mipmapped, trilinear, repeating)")


def _cmd_render(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.files import check_output_path
    from bandlimit.render.evaluate import render_view
    from bandlimit.render.images import write_png
    from bandlimit.render.sampling import Sampling
    from bandlimit.render.scene import SCENE
    from bandlimit.render.source import render_source

    path = resolve_shader_path(args.shader)
    check_output_path(args.output, inputs=[path])
    views = SCENE.views("all")
    if not 0 <= args.view < len(views):
        raise BandlimitError([Diagnostic(f"--view must be 0..{len(views) - 1} (0-4 train, 5-9 "
                                         f"validation), not {args.view}", path="<arguments>")])
    kind = "center" if args.spp == 1 else ("stratified" if args.stratified else "gaussian")
    try:
        sampling = Sampling(kind, args.spp, args.seed, args.sigma)
    except ValueError as exc:
        raise BandlimitError([Diagnostic(str(exc), path="<arguments>")]) from exc
    image = render_view(render_source(path, args.entry), views[args.view], sampling,
                        resolution=args.res, **_render_inputs(args))  # type: ignore[arg-type]
    write_png(args.output, image, inputs=[path])
    out.print(f"wrote {args.output} ({args.res}x{args.res}, view {args.view}, {args.spp} spp)")
    return 0


def _add_render(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("render", help="render a shader on the evaluation plane (reference or baseline image)",
                       description="Render SHADER (any entry point, or a compiled shade_bl file) on one "
                       "view of the evaluation scene and write a PNG. Gaussian renders are cached.")
    _add_shader(p)
    p.add_argument("-o", "--output", required=True, help="the PNG to write")
    p.add_argument("--spp", type=_positive, default=1,
                   help="samples per pixel: 1 = the pixel centre, N = N Gaussian samples (default 1)")
    p.add_argument("--stratified", action="store_true",
                   help="stratified Gaussian samples (a square --spp) instead of independent ones")
    p.add_argument("--view", type=int, default=0, help="view 0-4 (training) or 5-9 (validation); default 0")
    p.add_argument("--res", type=_positive, default=256, help="image width and height (default 256)")
    p.add_argument("--seed", type=int, default=1, help="sample seed (default 1, the ground truth's)")
    p.add_argument("--sigma", type=float, default=1.0, help="pixel filter std. dev. in pixels (default 1)")
    _add_entry(p)
    _add_render_inputs(p)
    p.set_defaults(func=_cmd_render)


def _cmd_eval(args: argparse.Namespace, out: Console) -> int:
    import json

    from rich.table import Table

    from bandlimit.render.evaluate import evaluate
    from bandlimit.render.images import write_method_images
    from bandlimit.render.source import compiled_source, shade_source

    original = resolve_shader_path(args.original)
    inputs = [original]
    candidate = None
    if args.candidate:
        inputs.append(resolve_shader_path(args.candidate))
        candidate = compiled_source(inputs[-1])
    shade = shade_source(original, args.entry)
    if args.results:
        from bandlimit.report.results import write_results

        result = write_results(shade, candidate, args.results, name=original.stem,
                               views=args.views, resolution=args.res, gt_spp=args.gt_spp,
                               frames=args.frames, inputs=inputs,
                               **_render_inputs(args))  # type: ignore[arg-type]
    else:
        result = evaluate(shade, candidate, views=args.views, resolution=args.res,
                          gt_spp=args.gt_spp, frames=args.frames, keep_images=bool(args.images),
                          **_render_inputs(args))  # type: ignore[arg-type]
    if args.images:
        write_method_images(args.images, result.images, inputs=inputs)
    if args.json:
        out.file.write(json.dumps(result.to_json()) + "\n")
        return 0
    table = Table(title=f"{original.name}: {args.views} views, {args.res}², ground truth "
                  f"{args.gt_spp} spp; {result.device}")
    for column in ("method", "L2", "PSNR (dB)", "ms", "time / 1spp"):
        table.add_column(column, justify="left" if column == "method" else "right")
    for name, m in result.methods.items():
        table.add_row(name, f"{m.l2:.4f}", f"{m.psnr:.2f}", f"{m.ms:.2f}",
                      f"{result.time_ratio(name, '1spp'):.2f}")
    out.print(table)
    out.print(f"noise floor (L2 between two ground truths): {result.noise_floor:.4f}")
    if args.images:
        out.print(f"images in {args.images}")
    if args.results:
        out.print(f"results in {args.results} (`bandlimit report {args.results} -o report.html`)")
    return 0


def _add_eval(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("eval", help="L2 error and run time of the baselines (and a compiled shader) vs ground truth",
                       description="Render ORIGINAL's ground truth and baselines (1 spp, 16 Gaussian spp, "
                       "16 stratified spp) and, if given, CANDIDATE (a `bandlimit compile` output) on "
                       "the evaluation scene; print L2 error, PSNR and run time per method.")
    p.add_argument("original", help="the original shader: a GLSL file or a built-in name")
    p.add_argument("candidate", nargs="?", help="its band-limited version (defines shade_bl(p, dpdx, dpdy))")
    p.add_argument("--views", choices=["train", "validation", "all"], default="train",
                   help="which views to score (default train)")
    p.add_argument("--res", type=_positive, default=256, help="image width and height (default 256)")
    p.add_argument("--gt-spp", type=_positive, default=2048, help="ground-truth samples per pixel (default 2048)")
    p.add_argument("--frames", type=_positive, default=20, help="timed frames per method (default 20)")
    p.add_argument("--images", metavar="DIR", help="also write each method's images and error heat maps")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--results", metavar="DIR", help="also measure supersampling at 1-64 spp and write "
                   "a result directory (results.json, images) for `bandlimit report`")
    _add_entry(p, whose="the original's ")
    _add_render_inputs(p)
    p.set_defaults(func=_cmd_eval)


def _cmd_report(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.report.html import write_report

    path = write_report(args.results, args.output, title=args.title, views=args.views)
    out.print(f"wrote {path}")
    return 0


def _add_report(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("report", help="write a self-contained HTML report of a result directory",
                       description="Write one HTML file (images inline, no network) from RESULT_DIR: "
                       "a result directory (results.json, written by `eval --results`, `tune`, "
                       "`bench`) or a directory of them, one per shader.")
    p.add_argument("results", metavar="RESULT_DIR", help="a result directory, or a directory of them")
    p.add_argument("-o", "--output", required=True, help="the HTML file to write")
    p.add_argument("--title", help="the page title (default: the shader names)")
    p.add_argument("--views", type=_positive, default=1, help="how many views to show per shader (default 1)")
    p.set_defaults(func=_cmd_report)


def _cmd_view(args: argparse.Namespace, out: Console) -> int:
    import webbrowser

    from bandlimit.report.viewer import ViewerOptions, write_viewer

    path = resolve_shader_path(args.shader)
    output = Path(args.output or f"{path.stem}_view.html")
    options = ViewerOptions(spp=args.spp, resolution=args.res, view=args.view,
                            **_render_inputs(args))  # type: ignore[arg-type]
    write_viewer(path, output, args.tuned, entry=args.entry, options=options)
    out.print(f"wrote {output}")
    if args.open and not webbrowser.open(output.resolve().as_uri()):
        out.print("no browser could be started; open the file yourself")
    return 0


def _add_view(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("view", help="write a live WebGL2 page: original, ours and supersampling side by side",
                       description="Write one self-contained WebGL2 page (no network) that draws SHADER at "
                       "1 spp, its band-limited version and N-spp supersampling on the evaluation "
                       "plane, with one shared camera (drag, wheel, play) and frame times.")
    _add_shader(p)
    p.add_argument("--tuned", metavar="OUT.glsl",
                   help="draw this band-limited file (a `compile` or `tune` output) as ours, "
                   "instead of compiling SHADER with every site replaced")
    p.add_argument("-o", "--output", help="the HTML file to write (default: SHADER_view.html)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.add_argument("--spp", type=_positive, default=16,
                   help="the supersampled pane's initial samples per pixel: 2, 4, ..., 64 (default 16)")
    p.add_argument("--res", type=_positive, default=256, help="each pane's width and height (default 256)")
    p.add_argument("--view", type=int, default=0, help="the initial view, 0-4 training or 5-9 validation")
    _add_entry(p)
    _add_render_inputs(p)
    p.set_defaults(func=_cmd_view)


def _nonnegative(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, got {text!r}")
    return value


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


def _cmd_tune(args: argparse.Namespace, out: Console) -> int:
    from rich.table import Table

    from bandlimit.files import check_output_path, write_atomic
    from bandlimit.front.glsl import load_shader
    from bandlimit.search.log import write_log
    from bandlimit.search.progress import RichProgress
    from bandlimit.search.tune import TuneOptions, tune

    path = resolve_shader_path(args.shader)
    log_path = Path(args.log) if args.log else Path(args.output).with_suffix(".tune.json")
    check_output_path(args.output, inputs=[path])
    check_output_path(log_path, inputs=[path])
    if log_path.resolve() == Path(args.output).resolve():
        raise BandlimitError([Diagnostic("the log would overwrite the output", path=str(log_path),
                                         hint="give --log another name, e.g. out.tune.json")])
    try:
        options = TuneOptions(population=args.population, generations=args.generations,
                              restarts=args.restarts, simplex_restarts=args.simplex_restarts,
                              seed=args.seed, budget_s=args.budget, resolution=args.res,
                              gt_spp=args.gt_spp, target=args.target)
    except ValueError as exc:
        raise BandlimitError([Diagnostic(str(exc), path="<arguments>")]) from exc
    program = load_shader(path, entry=args.entry)
    with RichProgress() as bars:
        result = tune(program, options, progress=bars, **_render_inputs(args))  # type: ignore[arg-type]
    write_atomic(args.output, result.glsl, inputs=[path])
    write_log(log_path, result, str(path), inputs=(path,))
    out.print(f"{path.name}: L2 vs the {args.gt_spp}-spp ground truth at {args.res}²")
    table = Table()
    for column in ("candidate", "train", "validation"):
        table.add_column(column, justify="left" if column == "candidate" else "right")
    for name, e in result.errors.items():
        table.add_row(name, f"{e.train:.4f}", f"{e.validation:.4f}")
    out.print(table)
    coefs = ", ".join(f"{i}: {c:g}" for i, c in sorted(result.coefficients.items())) or "all 1"
    replaced = [i for i, on in enumerate(result.genome) if on]
    out.print(f"replaced sites {replaced or 'none'} of {len(result.genome)}; coefficients {coefs}")
    out.print(f"{result.evaluations} candidates, {result.evaluations_per_second:.1f}/s, "
              f"{result.timings['total']:.1f} s on {result.device}")
    out.print(f"wrote {args.output} and {log_path}")
    for warning in result.warnings:
        Console(stderr=True, highlight=False).print(f"warning: {warning}", markup=False, soft_wrap=True)
    if result.stopped_early == "interrupted":
        out.print("interrupted: wrote the best result found so far")
        return 130
    return 0


def _add_tune(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("tune", help="search which sites to replace and their footprint coefficients",
                       description="Genetic search over the sites to replace, then Nelder-Mead over "
                       "their footprint coefficients, against SHADER's ground truth on the training "
                       "views; scored on the validation views. Writes the specialized band-limited "
                       "shader and a JSON log. Ctrl-C stops and writes the best result so far.")
    _add_shader(p, example="circles1")
    p.add_argument("-o", "--output", required=True, help="the band-limited GLSL file to write")
    p.add_argument("--log", metavar="FILE.json", help="the JSON log (default: OUTPUT with .tune.json)")
    p.add_argument("--budget", type=_seconds, metavar="SECONDS", help="wall-clock limit for the whole run")
    p.add_argument("--seed", type=int, default=0, help="search seed (default 0)")
    p.add_argument("--population", type=_positive, default=200, help="genomes per generation (default 200)")
    p.add_argument("--generations", type=_positive, default=20, help="generations per restart (default 20)")
    p.add_argument("--restarts", type=_nonnegative, default=10, help="genetic restarts (default 10)")
    p.add_argument("--simplex-restarts", type=_nonnegative, default=100,
                   help="Nelder-Mead restarts (default 100; 0 keeps every coefficient 1)")
    p.add_argument("--res", type=_positive, default=256, help="image width and height (default 256)")
    p.add_argument("--gt-spp", type=_positive, default=2048, help="ground-truth samples per pixel (default 2048)")
    p.add_argument("--target", choices=["glsl330", "es300"], default="glsl330", help="GLSL dialect of the output")
    _add_entry(p)
    _add_render_inputs(p)
    p.set_defaults(func=_cmd_tune)


def _cmd_bench(args: argparse.Namespace, out: Console) -> int:
    import json

    from bandlimit.bench import BenchOptions, run_bench
    from bandlimit.bench.table import markdown, to_json
    from bandlimit.files import write_atomic
    from bandlimit.shaders import suite

    names = tuple(n.strip() for n in args.shaders.split(",") if n.strip()) if args.shaders else ()
    known = suite(args.suite)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise BandlimitError([Diagnostic(f"no shader {unknown[0]!r} in suite {args.suite}",
                                         path="--shaders", hint=f"suite {args.suite}: {', '.join(known)}")])
    options = BenchOptions.quick(args.suite, names) if args.quick else BenchOptions(suite=args.suite, shaders=names)
    if args.tune_s is not None:
        from dataclasses import replace

        options = replace(options, tune_s=args.tune_s, max_tune_s=max(args.tune_s, options.max_tune_s))
    err = Console(stderr=True, highlight=False)
    out_dir = Path(args.out) if args.out else None
    result = run_bench(options, out_dir=out_dir, events=lambda line: err.print(line, markup=False))
    table = markdown(result)
    document = json.dumps(to_json(result), indent=1) + "\n"
    if out_dir is not None:
        write_atomic(out_dir / "table.md", table)
        write_atomic(out_dir / "bench.json", document)
    if args.json:
        write_atomic(args.json, document)
    out.print(table, markup=False, highlight=False, soft_wrap=True)
    return 0


def _add_bench(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("bench", help="the paper's Table 2 on the built-in suite: every method, L2 and run time",
                       description="For each shader of the suite: L2 error and frame time of 1 spp, 16 "
                       "Gaussian spp, 16 stratified spp, supersampling at equal time, adhoc, dorn2015 "
                       "(tuned), ours compiled and ours tuned; a markdown table, JSON and figures.")
    p.add_argument("--suite", choices=["a", "b", "all"], default="a",
                   help="a: the paper's Table 2 (default); b: Yang & Barnes 2018; all: both")
    p.add_argument("--shaders", metavar="A,B", help="only these shaders of the suite")
    p.add_argument("--quick", action="store_true",
                   help="64² images, 256-spp ground truth, 3-second tunes (a smoke run, minutes)")
    p.add_argument("--tune-s", type=float, default=None, metavar="SECONDS",
                   help="tune budget of a 16-site shader (scaled by site count; default 90)")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--out", metavar="DIR", help="write table.md, bench.json and one figure per shader")
    p.set_defaults(func=_cmd_bench)


PARSERS: list[Callable[[argparse._SubParsersAction], None]] = [  # type: ignore[type-arg]
    _add_check, _add_compile, _add_render, _add_eval, _add_tune, _add_report, _add_view, _add_bench]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bandlimit", description="Antialias procedural GLSL shaders by band-limiting them.")
    parser.add_argument("--version", action="version", version=f"bandlimit {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in PARSERS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    out, err = Console(highlight=False), Console(stderr=True, highlight=False)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args, out))
    except BandlimitError as exc:
        for diag in exc.diagnostics:
            err.print(diag.render(), markup=False, highlight=False, soft_wrap=True)
        return 2
    except KeyboardInterrupt:
        err.print("interrupted")
        return 130
    except (OSError, MemoryError) as exc:
        err.print(Diagnostic(str(exc), path=getattr(exc, "filename", None)).render(), markup=False)
        return 2


if __name__ == "__main__":
    sys.exit(main())
