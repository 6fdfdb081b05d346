"""`bandlimit tune` and `bandlimit bench`: the search, and the paper's Table 2 on the suite.

Each command is an `add_*` function (its arguments) and a `run_*` function (parse, call the
library, print). The search's defaults are `bandlimit.defaults`'s, as `TuneOptions` reads them.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

from bandlimit import defaults
from bandlimit.cli.arguments import (
    Subparsers,
    add_batch,
    add_cost_bound,
    add_entry,
    add_geometry,
    add_ground_truth_spp,
    add_render_inputs,
    add_resolution,
    add_shutter,
    add_target,
    argument_error,
    nonnegative,
    plain_console,
    positive,
    print_warnings,
    render_inputs,
    resolve_shader_path,
    seconds,
    seed,
)
from bandlimit.diagnostics import BandlimitError, Diagnostic

if TYPE_CHECKING:
    from bandlimit.bench import BenchOptions
    from bandlimit.render.scene import GeometryName
    from bandlimit.search.tune import TuneOptions, TuneResult


def tune_options(args: argparse.Namespace) -> TuneOptions:
    from bandlimit.compiler import RewriteOptions
    from bandlimit.search.budget import CostBound
    from bandlimit.search.genetic import GeneticOptions
    from bandlimit.search.simplex import SimplexOptions
    from bandlimit.search.tune import TuneOptions

    try:
        options = TuneOptions(
            GeneticOptions(population=args.population, generations=args.generations,
                           restarts=args.restarts, seed=args.seed),
            SimplexOptions(restarts=args.simplex_restarts, seed=args.seed),
            budget_s=args.budget, resolution=args.res, gt_spp=args.gt_spp, target=args.target,
            cost=CostBound(args.max_cost, args.max_cost_16spp, args.pareto),
            rewrite=RewriteOptions(shutter=getattr(args, "shutter", 0.0),
                                   shutter_steps=getattr(args, "shutter_steps",
                                                         defaults.SHUTTER_STEPS)))
    except ValueError as exc:
        raise argument_error(str(exc)) from exc
    return options


def run_tune(args: argparse.Namespace, out: Console) -> int:
    from bandlimit.files import STDOUT, check_output_path, write_atomic
    from bandlimit.front.glsl import load_shader
    from bandlimit.render.scene import training_scene
    from bandlimit.search.log import write_log
    from bandlimit.search.progress import RichProgress
    from bandlimit.search.tune import tune
    from bandlimit.summary import summarize

    if Path(args.shader).is_dir():
        if args.geometry != "plane":
            raise argument_error("a directory is tuned on the plane",
                                 "tune its shaders one by one for --geometry")
        if args.shutter:
            raise argument_error("--shutter tunes one animated shader, not a directory",
                                 "tune the animated shaders one by one with --shutter")
        return run_tune_directory(args, out)
    if args.jobs != 1 or args.ray:
        raise argument_error("--jobs and --ray tune a directory of shaders",
                             "give a directory, or drop them for one shader")
    path = resolve_shader_path(args.shader)
    if args.output == STDOUT and not args.log:
        raise argument_error("-o - writes the shader to standard output; name the log with --log")
    log_path = Path(args.log) if args.log else Path(args.output).with_suffix(".tune.json")
    check_output_path(args.output, inputs=[path])
    check_output_path(log_path, inputs=[path])
    if log_path.resolve() == Path(args.output).resolve():
        raise BandlimitError([Diagnostic("the log would overwrite the output", path=str(log_path),
                                         hint="give --log another name, e.g. out.tune.json")])
    options = tune_options(args)
    program = load_shader(path, entry=args.entry)
    uniforms = frozenset(summarize(program).uniforms)
    with RichProgress(plain_console(stderr=True)) as bars:
        result = tune(program, options, progress=bars, scene=training_scene(args.geometry),
                      **render_inputs(args, declared=uniforms))  # type: ignore[arg-type]
    write_atomic(args.output, result.glsl, inputs=[path])
    write_log(log_path, result, str(path), inputs=(path,))
    print_tune(args, out, result, path)
    out.print(f"wrote {args.output} and {log_path}")
    print_warnings(result.warnings)
    if result.stopped_early == "interrupted":
        out.print("interrupted: wrote the best result found so far")
        return 130
    return 0


def run_tune_directory(args: argparse.Namespace, out: Console) -> int:
    """`tune DIR -o OUTDIR`: every shader file under DIR (bench/batch.py)."""
    from bandlimit.bench.batch import tune_directory
    from bandlimit.bench.pool import Placement

    if args.log or args.uniform or args.texture:
        raise argument_error("--log, --uniform and --texture apply to one shader",
                             "a directory's logs go beside its outputs in OUTDIR")
    err = plain_console(stderr=True)
    result = tune_directory(Path(args.shader), Path(args.output), tune_options(args),
                            placement=Placement(args.jobs, args.ray), entry=args.entry,
                            events=lambda line: err.print(line))
    out.print(f"{len(result.tuned)} tuned, {len(result.skipped)} up to date, "
              f"{len(result.failed)} failed of {result.total} in {result.seconds:.1f} s; "
              f"outputs in {args.output}")
    for name, error in result.failed.items():
        out.print(f"failed: {name}: {error}")
    return 2 if result.failed else 0


def print_tune(args: argparse.Namespace, out: Console, result: TuneResult, path: Path) -> None:
    from rich.table import Table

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
    if result.cost is not None:
        print_cost_search(out, result)


def print_cost_search(out: Console, result: TuneResult) -> None:
    """The error–cost search's counts, and the Pareto front where one was asked for."""
    from rich.table import Table

    from bandlimit.search.genetic import genome_text

    c = result.cost
    assert c is not None
    bound = "no bound" if c.limit is None else f"bound {c.limit:.0f}"
    out.print(f"static cost {c.ops} ops ({c.ops / c.supersampled:.2f} × 16 spp, "
              f"{c.ops / c.original:.2f} × original; {bound}); genome "
              f"{genome_text(result.genome)}; {c.counted} outputs counted")
    if c.pareto:
        table = Table(title="Pareto front: training L2 against static cost")
        for column in ("genome", "L2", "ops", "/ 16 spp"):
            table.add_column(column, justify="left" if column == "genome" else "right")
        for p in c.pareto:
            table.add_row(genome_text(p.genome), f"{p.error:.4f}", str(p.ops),
                          f"{p.ops / c.supersampled:.2f}")
        out.print(table)


def add_tune(sub: Subparsers) -> None:
    p = sub.add_parser("tune",
                       help="search which sites to replace and their footprint coefficients",
                       description="Genetic search over the sites to replace, then Nelder-Mead "
                       "over their footprint coefficients, against SHADER's ground truth on the "
                       "training views; scored on the validation views. Writes the specialized "
                       "band-limited shader and a JSON log. Ctrl-C stops and writes the best "
                       "result so far.")
    p.add_argument("shader", help="a GLSL file, the name of a built-in shader (e.g. circles1), "
                   "or a directory: every shader file under it (docs/scale.md)")
    p.add_argument("-o", "--output", required=True,
                   help="the band-limited GLSL file to write (a directory's: the output "
                   "directory, mirroring it)")
    p.add_argument("--log", metavar="FILE.json",
                   help="the JSON log (default: OUTPUT with .tune.json)")
    p.add_argument("--budget", type=seconds, metavar="SECONDS",
                   help="wall-clock limit for the whole run")
    p.add_argument("--seed", type=seed, default=0, help="search seed (default 0)")
    p.add_argument("--population", type=positive, default=defaults.POPULATION,
                   help=f"genomes per generation (default {defaults.POPULATION})")
    p.add_argument("--generations", type=positive, default=defaults.GENERATIONS,
                   help=f"generations per restart (default {defaults.GENERATIONS})")
    p.add_argument("--restarts", type=nonnegative, default=defaults.RESTARTS,
                   help=f"genetic restarts (default {defaults.RESTARTS})")
    p.add_argument("--simplex-restarts", type=nonnegative, default=defaults.SIMPLEX_RESTARTS,
                   help=f"Nelder-Mead restarts (default {defaults.SIMPLEX_RESTARTS}; "
                   "0 keeps every coefficient 1)")
    add_geometry(p)
    add_shutter(p, "the time uniform averaged (ground truth and baseline sample time)",
                steps=True)
    add_resolution(p)
    add_ground_truth_spp(p)
    add_target(p, "GLSL dialect of the output")
    add_entry(p)
    add_render_inputs(p)
    add_cost_bound(p)
    add_batch(p, "a directory")
    p.set_defaults(func=run_tune)


def run_bench(args: argparse.Namespace, out: Console) -> int:
    import json

    from bandlimit.bench import run_bench
    from bandlimit.bench.table import markdown, to_json
    from bandlimit.shaders import suite

    names = tuple(n.strip() for n in args.shaders.split(",") if n.strip()) if args.shaders else ()
    if args.suite not in ("a", "b", "all"):
        if args.geometry != "plane":
            raise argument_error("--geometry applies to --suite a, b or all",
                                 "the corpus bench runs on the plane")
        return run_corpus_bench(args, out, names)
    if args.no_tune or args.jobs != 1 or args.ray:
        raise argument_error("--no-tune, --jobs and --ray apply to --suite corpus or a "
                             "directory")
    from bandlimit.render.scene import GEOMETRIES

    geometries = GEOMETRIES if args.geometry == "all" else (args.geometry,)
    known = suite(args.suite)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise BandlimitError([Diagnostic(f"no shader {unknown[0]!r} in suite {args.suite}",
                                         path="--shaders",
                                         hint=f"suite {args.suite}: {', '.join(known)}")])
    tables, documents = [], []
    for geometry in geometries:
        result = run_bench(_bench_options(args, names, geometry),
                           out_dir=_bench_dir(args, geometry, len(geometries) > 1),
                           events=lambda line: plain_console(stderr=True).print(line))
        head = "" if geometry == "plane" and len(geometries) == 1 else (
            f"Geometry: {geometry}" + ("" if geometry == "plane" else " (covered pixels)")
            + ".\n\n")
        tables.append(head + markdown(result))
        documents.append(to_json(result))  # its options name the geometry
    table = "\n".join(tables)
    document = json.dumps(documents[0] if len(documents) == 1 else documents, indent=1) + "\n"
    return _write_bench(args, table, document, out)


def _bench_options(args: argparse.Namespace, names: tuple[str, ...], geometry: GeometryName
                   ) -> BenchOptions:
    from dataclasses import replace

    from bandlimit.bench import BenchOptions

    options = (BenchOptions.quick(args.suite, names) if args.quick
               else BenchOptions(suite=args.suite, shaders=names))
    options = replace(options, geometry=geometry, max_cost=args.max_cost,
                      max_cost_16spp=args.max_cost_16spp)
    if args.tune_s is not None:
        options = replace(options, tune_s=args.tune_s,
                          max_tune_s=max(args.tune_s, options.max_tune_s))
    return options


def _bench_dir(args: argparse.Namespace, geometry: str, several: bool) -> Path | None:
    """Where one geometry's figures go: --out, or its subdirectory when there are several."""
    if not args.out:
        return None
    return Path(args.out) / geometry if several else Path(args.out)


def run_corpus_bench(args: argparse.Namespace, out: Console, names: tuple[str, ...]) -> int:
    """`--suite corpus` or `--suite DIR`: every shader file, verified compile against 1 spp."""
    import json
    from dataclasses import replace

    from bandlimit.bench.corpus import CorpusOptions, run_corpus
    from bandlimit.bench.corpus_table import markdown, to_json
    from bandlimit.bench.pool import Placement

    options = CorpusOptions.quick() if args.quick else CorpusOptions()
    if args.tune_s is not None or args.no_tune:
        options = replace(options, tune_s=None if args.no_tune else args.tune_s)
    err = plain_console(stderr=True)
    result = run_corpus(args.suite, options, only=names, events=lambda line: err.print(line),
                        placement=Placement(args.jobs, args.ray))
    table = markdown(result)
    document = json.dumps(to_json(result), indent=1) + "\n"
    return _write_bench(args, table, document, out)


def add_bench(sub: Subparsers) -> None:
    p = sub.add_parser("bench",
                       help="the paper's Table 2 on the built-in suite: every method, "
                            "L2 and run time",
                       description="For each shader of the suite: L2 error and frame "
                                   "time of 1 spp, 16 "
                       "Gaussian spp, 16 stratified spp, supersampling at equal time, "
                       "adhoc, dorn2015 "
                       "(tuned), ours compiled and ours tuned; a markdown table, JSON and figures.")
    p.add_argument("--suite", default="a", metavar="a|b|all|corpus|DIR",
                   help="a: the paper's Table 2 (default); b: Yang & Barnes 2018; all: both; "
                   "corpus: the real-world corpus (tests/corpus/realworld); DIR: every shader "
                   "file under DIR (verified and unverified compile, tune, against 1 and 16 spp)")
    p.add_argument("--shaders", metavar="A,B", help="only these shaders of the suite")
    add_geometry(p, every=True)
    p.add_argument("--quick", action="store_true",
                   help="64² images, 256-spp ground truth, 3-second tunes (a smoke run, minutes); "
                   "corpus/DIR: 32² images, 64-spp ground truth and verification, no tune")
    p.add_argument("--tune-s", type=seconds, default=None, metavar="SECONDS",
                   help="tune budget of a 16-site shader (scaled by site count; "
                   f"default {defaults.BENCH_TUNE_S:g}); corpus/DIR: each shader's budget "
                   "(default 5)")
    p.add_argument("--no-tune", action="store_true", help="corpus/DIR: skip the tune")
    add_cost_bound(p, pareto=False)
    add_batch(p, "corpus/DIR")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--out", metavar="DIR",
                   help="write table.md, bench.json and one figure per shader")
    p.set_defaults(func=run_bench)


def _write_bench(args: argparse.Namespace, table: str, document: str, out: Console) -> int:
    """A bench's table and JSON to --out and --json, and the table to the console."""
    from bandlimit.files import write_atomic

    if args.out:
        write_atomic(Path(args.out) / "table.md", table)
        write_atomic(Path(args.out) / "bench.json", document)
    if args.json:
        write_atomic(args.json, document)
    out.print(table, markup=False, highlight=False, soft_wrap=True)
    return 0
