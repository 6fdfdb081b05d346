"""`bandlimit render`, `eval`, `report` and `view`: images, measurements, pages.

Each command is an `add_*` function (its arguments) and a `run_*` function (parse, call the
library, print).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

from bandlimit import defaults
from bandlimit.cli.arguments import (
    Subparsers,
    add_entry,
    add_geometry,
    add_ground_truth_spp,
    add_render_inputs,
    add_resolution,
    add_shader,
    add_shutter,
    add_sigma,
    add_view,
    argument_error,
    frames,
    positive,
    render_inputs,
    resolve_shader_path,
    samples,
    seed,
)

if TYPE_CHECKING:
    from bandlimit.render.evaluate import EvalResult
    from bandlimit.render.sampling import SamplingKind


def run_render(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.files import check_output_path
    from bandlimit.render.evaluate import render_view
    from bandlimit.render.images import write_png
    from bandlimit.render.sampling import Sampling
    from bandlimit.render.scene import scene_for
    from bandlimit.sources import render_source

    path = resolve_shader_path(args.shader)
    check_output_path(args.output, inputs=[path])
    views = scene_for(args.geometry).views("all")
    if not 0 <= args.view < len(views):
        raise argument_error(f"--view must be 0..{len(views) - 1} (0-4 train, 5-9 validation), "
                             f"not {args.view}")
    kind: SamplingKind = ("center" if args.spp == 1
                          else "stratified" if args.stratified else "gaussian")
    try:
        if args.shutter and kind == "center":
            raise argument_error("--shutter samples time: it needs --spp of 2 or more (1 spp "
                                 "is a still frame)")
        sampling = Sampling(kind, args.spp, args.seed, args.sigma, args.shutter)
    except ValueError as exc:
        raise argument_error(str(exc)) from exc
    source = render_source(path, args.entry)
    image = render_view(source, views[args.view], sampling, resolution=args.res,
                        **render_inputs(args, [source]))  # type: ignore[arg-type]
    write_png(args.output, image, inputs=[path])
    on = "" if args.geometry == "plane" else f" on the {args.geometry}"
    out.print(f"wrote {args.output} ({args.res}x{args.res}, view {args.view}{on}, {args.spp} spp)")
    return 0


def add_render(sub: Subparsers) -> None:
    p = sub.add_parser("render",
                       help="render a shader on the evaluation plane (reference or baseline image)",
                       description="Render SHADER (any entry point, or a compiled shade_bl "
                                   "file) on one view of the evaluation scene and write a PNG. "
                                   "Gaussian renders are cached.")
    add_shader(p)
    p.add_argument("-o", "--output", required=True, help="the PNG to write")
    p.add_argument("--spp", type=samples, default=1,
                   help="samples per pixel: 1 = the pixel centre, N = N Gaussian "
                        "samples (default 1)")
    p.add_argument("--stratified", action="store_true",
                   help="stratified Gaussian samples (a square --spp) instead of independent ones")
    add_view(p, "the view")
    add_geometry(p)
    add_resolution(p)
    p.add_argument("--seed", type=seed, default=defaults.GROUND_TRUTH_SEED,
                   help=f"sample seed (default {defaults.GROUND_TRUTH_SEED}, the ground truth's)")
    add_sigma(p)
    add_shutter(p, "each sample at its own time")
    add_entry(p)
    add_render_inputs(p)
    p.set_defaults(func=run_render)


def run_eval(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.render.evaluate import evaluate
    from bandlimit.render.images import write_method_images
    from bandlimit.render.scene import scene_for
    from bandlimit.report.results import write_results
    from bandlimit.sources import compiled_source, shade_source

    original = resolve_shader_path(args.original)
    inputs = [original]
    candidate = None
    if args.candidate:
        inputs.append(resolve_shader_path(args.candidate))
        candidate = compiled_source(inputs[-1])
    shade = shade_source(original, args.entry)
    measure = {"views": args.views, "resolution": args.res, "gt_spp": args.gt_spp,
               "frames": args.frames, "scene": scene_for(args.geometry),
               **({"shutter": args.shutter} if args.shutter else {}),
               **render_inputs(args, [shade] + ([candidate] if candidate else []))}
    if args.results:
        result = write_results(shade, candidate, args.results, name=original.stem, inputs=inputs,
                               **measure)
    else:
        result = evaluate(shade, candidate, keep_images=bool(args.images),
                          **measure)
    if args.images:
        write_method_images(args.images, result.images, inputs=inputs)
    from bandlimit.cli.costing import cost_field

    cost = cost_field(shade, candidate) if args.json else None
    return print_evaluation(args, out, result, original, cost)


def print_evaluation(args: argparse.Namespace, out: Console, result: EvalResult,
                     original: Path, cost: dict[str, object] | None = None) -> int:
    import json

    from rich.table import Table

    from bandlimit.report.results import measurement_record

    if args.json:
        out.file.write(json.dumps({**measurement_record(result, original.stem),
                                   "cost": cost}) + "\n")
        return 0
    on = "" if args.geometry == "plane" else f" on the {args.geometry} (covered pixels)"
    blur = f" over a shutter of {args.shutter:g}" if getattr(args, "shutter", 0.0) else ""
    table = Table(title=f"{original.name}: {args.views} views{on}, {args.res}², ground truth "
                  f"{args.gt_spp} spp{blur}; {result.device}")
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


def add_eval(sub: Subparsers) -> None:
    spp = defaults.BASELINE_SPP
    p = sub.add_parser("eval",
                       help="L2 error and run time of the baselines (and a compiled shader) "
                            "vs ground truth",
                       description=f"Render ORIGINAL's ground truth and baselines (1 spp, {spp} "
                                   f"Gaussian spp, {spp} stratified spp) and, if given, "
                                   "CANDIDATE (a `bandlimit compile` output) on the evaluation "
                                   "scene; print L2 error, PSNR and run time per method.")
    p.add_argument("original", help="the original shader: a GLSL file or a built-in name")
    p.add_argument("candidate", nargs="?",
                   help="its band-limited version (defines shade_bl(p, dpdx, dpdy))")
    p.add_argument("--views", choices=["train", "validation", "all"], default="train",
                   help="which views to score (default train)")
    add_geometry(p)
    add_resolution(p)
    add_ground_truth_spp(p)
    p.add_argument("--frames", type=frames, default=defaults.TIMING_FRAMES,
                   help=f"timed frames per method (default {defaults.TIMING_FRAMES})")
    p.add_argument("--images", metavar="DIR",
                   help="also write each method's images and error heat maps")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--results", metavar="DIR",
                   help="also measure supersampling at 1-64 spp and write "
                   "a result directory (results.json, images) for `bandlimit report`")
    add_shutter(p, "the ground truth and the supersampled baselines sample time")
    add_entry(p, whose="the original's ")
    add_render_inputs(p)
    p.set_defaults(func=run_eval)


def run_report(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.report.html import write_report

    path = write_report(args.results, args.output, title=args.title, views=args.views)
    out.print(f"wrote {path}")
    return 0


def add_report(sub: Subparsers) -> None:
    p = sub.add_parser("report", help="write a self-contained HTML report of a result directory",
                       description="Write one HTML file (images inline, no network) from "
                                   "RESULT_DIR: a result directory (results.json, written by "
                                   "`eval --results`, `tune`, `bench`) or a directory of them, "
                                   "one per shader.")
    p.add_argument("results", metavar="RESULT_DIR",
                   help="a result directory, or a directory of them")
    p.add_argument("-o", "--output", required=True, help="the HTML file to write")
    p.add_argument("--title", help="the page title (default: the shader names)")
    p.add_argument("--views", type=positive, default=1,
                   help="how many views to show per shader (default 1)")
    p.set_defaults(func=run_report)


def run_view(args: argparse.Namespace, out: Console) -> int:
    import webbrowser

    from bandlimit.report.viewer import ViewerOptions, write_viewer
    from bandlimit.sources import shade_source

    path = resolve_shader_path(args.shader)
    output = Path(args.output or f"{path.stem}_view.html")
    # the shader's uniforms, for checking the names of --uniform and --texture
    sources = [shade_source(path, args.entry)] if args.uniform or args.texture else []
    inputs = render_inputs(args, sources)
    options = ViewerOptions(spp=args.spp, resolution=args.res, view=args.view,
                            geometry=args.geometry, **inputs)  # type: ignore[arg-type]
    write_viewer(path, output, args.tuned, entry=args.entry, options=options)
    out.print(f"wrote {output}")
    if args.open and not webbrowser.open(output.resolve().as_uri()):
        out.print("no browser could be started; open the file yourself")
    return 0


def add_view_command(sub: Subparsers) -> None:
    p = sub.add_parser("view",
                       help="write a live WebGL2 page: original, ours and "
                            "supersampling side by side",
                       description="Write one self-contained WebGL2 page (no network) that "
                                   "draws SHADER at 1 spp, its band-limited version and N-spp "
                                   "supersampling on the evaluation plane, with one shared "
                                   "camera (drag, wheel, play) and frame times.")
    add_shader(p)
    p.add_argument("--tuned", metavar="OUT.glsl",
                   help="draw this band-limited file (a `compile` or `tune` output) as ours, "
                   "instead of compiling SHADER with every site replaced")
    p.add_argument("-o", "--output", help="the HTML file to write (default: SHADER_view.html)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.add_argument("--spp", type=samples, default=defaults.BASELINE_SPP,
                   help="the supersampled pane's initial samples per pixel: 2, 4, ..., 64 "
                   f"(default {defaults.BASELINE_SPP})")
    add_resolution(p, "each pane's width and height")
    add_view(p, "the initial view")
    add_geometry(p)
    add_entry(p)
    add_render_inputs(p)
    p.set_defaults(func=run_view)
