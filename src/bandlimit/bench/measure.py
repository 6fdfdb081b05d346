"""One shader through every method of the bench, and the suite (`run_bench`).

Per shader, in this order (each step reuses the renderers and the ground-truth cache):

1. the original (re-emitted in shade form) and its generated textures; lines, sites;
2. ground truths: training and validation views (seed 1), training views again with seed 2
   for the noise floor — before any tune, so each tune finds them in the cache and its whole
   budget goes to the search;
3. `adhoc` and ours compiled (every site); `dorn2015` and ours tuned (`search.tune`);
4. every method scored on both view sets against the seed-1 ground truth;
5. frame times of every method on the first training view at the timing resolution, in one
   round-robin run with the harness's fixed cost (`EvalResult.shading_ratio`'s convention);
6. supersampling at equal time to ours (tuned): the Gaussian sample count whose frame time
   matches, from the 1- and 16-spp times (frame time is affine in the count), scored and
   timed again beside ours;
7. the figure (ground truth, 1 spp, 16 spp, ours, with error maps) of the first view.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import moderngl
import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.bench.configs import CONFIGS, BenchOptions
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.defaults import BASELINE_SEED, BASELINE_SPP, GROUND_TRUTH_SEED, SIGMA
from bandlimit.front.glsl import load_shader
from bandlimit.ir import Program
from bandlimit.render.context import device_name, gl_context, is_software
from bandlimit.render.cost import ShaderCost, method_costs
from bandlimit.render.evaluate import HARNESS_SHADER
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import noise_floor, score
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import View, scene_for, training_scene
from bandlimit.render.timing import time_methods
from bandlimit.search.budget import CostBound
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, TuneResult, tune
from bandlimit.shaders import builtin_path, suite
from bandlimit.textures import textures_for

GT_SEED = GROUND_TRUTH_SEED
FLOOR_SEED = GT_SEED + 1  # the second ground truth, for the noise floor
SPP = BASELINE_SPP  # the paper's "16x MSAA" baseline
BASELINES = ("1spp", "16spp", "16spp_stratified")
CANDIDATES = ("adhoc", "dorn2015", "ours_compile", "ours_tune")
MAX_EQUAL_TIME_SPP = 256
Events = Callable[[str], None]


@dataclass(frozen=True)
class MethodScore:
    train: float  # L2, training views
    validation: float  # L2, validation views
    psnr_train: float
    ms: float  # median frame time, first training view, timing resolution


@dataclass(frozen=True)
class TuneSummary:
    seconds: float
    evaluations: int
    genome: tuple[int, ...]  # bools, or 0/1/2… where sites chose among forms (cost bound)
    coefficients: Mapping[int, float]
    train: float
    validation: float
    stopped_early: str | None


@dataclass(frozen=True)
class ShaderResult:
    name: str
    lines: int  # non-comment, non-blank lines
    sites: Mapping[str, int]  # candidate sites per configuration
    methods: Mapping[str, MethodScore]
    harness_ms: float
    noise_floor: float
    equal_time_spp: int
    tunes: Mapping[str, TuneSummary]
    seconds: float
    figure: str | None = None
    cost: Mapping[str, ShaderCost] = field(default_factory=dict)  # method -> static cost

    def l2_ratio(self, method: str, baseline: str = "16spp", views: str = "train") -> float:
        a, b = (getattr(self.methods[m], views) for m in (method, baseline))
        return a / b if b > 0 else math.inf

    def time_ratio(self, method: str, baseline: str = "16spp") -> float:
        return self.methods[method].ms / self.methods[baseline].ms

    def shading_ratio(self, method: str, baseline: str = "16spp") -> float:
        """Frame-time ratio less the harness's fixed per-frame cost."""
        net = [max(self.methods[m].ms - self.harness_ms, 1e-6) for m in (method, baseline)]
        return net[0] / net[1]

    def cost_ratio(self, method: str = "ours_tune", baseline: str = "16spp") -> float | None:
        """Static cost ratio (instructions on the heaviest path, `render.cost`)."""
        a, b = self.cost.get(method), self.cost.get(baseline)
        return a.ops / b.ops if a is not None and b is not None and b.ops else None


@dataclass(frozen=True)
class BenchResult:
    device: str
    clock: str
    options: BenchOptions
    shaders: tuple[ShaderResult, ...]
    seconds: float
    extra: Mapping[str, Any] = field(default_factory=dict)


def source_lines(text: str, entry: str = "shade") -> int:
    """Non-comment, non-blank lines (Table 2's "lines"; block comments count as comments),
    less the entry point's own signature and closing brace: Table 2 gives `step`, a one-line
    body, 1 line and Listing 2's checker 3."""
    count, in_block = 0, False
    code_lines: list[str] = []
    for line in text.splitlines():
        code, rest = "", line
        while rest:
            if in_block:
                end = rest.find("*/")
                if end < 0:
                    rest = ""
                    continue
                in_block, rest = False, rest[end + 2:]
            else:
                start_block, start_line = rest.find("/*"), rest.find("//")
                starts = [s for s in (start_block, start_line) if s >= 0]
                if not starts:
                    code, rest = code + rest, ""
                elif start_line >= 0 and (start_block < 0 or start_line < start_block):
                    code, rest = code + rest[:start_line], ""
                else:
                    code, rest, in_block = code + rest[:start_block], rest[start_block + 2:], True
        if code.strip():
            count += 1
            code_lines.append(code.strip())
    signature = any(line.startswith(("vec3 " + entry, "vec4 " + entry, "float " + entry))
                    for line in code_lines)
    return max(count - 2, 1) if signature else count


def _equal_time_spp(ms: Mapping[str, float], target: float) -> int:
    """The Gaussian sample count whose frame time matches `target`, by the affine model
    t(k) = t(1) + (k − 1)·(t(16) − t(1))/15."""
    per_sample = (ms["16spp"] - ms["1spp"]) / (SPP - 1)
    if per_sample <= 0:
        return 1
    k = 1 + (target - ms["1spp"]) / per_sample
    return int(min(max(round(k), 1), MAX_EQUAL_TIME_SPP))


def _tune(program: Program, config: str, options: BenchOptions, budget: float,
          textures: Mapping[str, np.ndarray], cache: GroundTruthCache) -> TuneResult:
    return tune(program, TuneOptions(
        GeneticOptions(population=options.population, generations=options.generations,
                       restarts=options.restarts, seed=options.seed),
        SimplexOptions(restarts=options.simplex_restarts, seed=options.seed), budget_s=budget,
        resolution=options.resolution, gt_spp=options.gt_spp, gt_seed=GT_SEED,
        baseline_spp=SPP, rewrite=CONFIGS[config],
        cost=CostBound(options.max_cost, options.max_cost_16spp) if config == "ours"
        else CostBound()), textures=textures, cache=cache,
        scene=training_scene(options.geometry))


def _summary(result: TuneResult) -> TuneSummary:
    tuned = result.errors["tuned"]
    return TuneSummary(result.timings.get("total", 0.0), result.evaluations, tuple(result.genome),
                       dict(result.coefficients), tuned.train, tuned.validation,
                       result.stopped_early)


def _scores(images: Mapping[str, Mapping[str, list[np.ndarray]]],
            truth: Mapping[str, list[np.ndarray]],
            ms: Mapping[str, float]) -> dict[str, MethodScore]:
    """Each method's L2 on both view sets, its training PSNR and its frame time."""
    methods = {}
    for method, imgs in images.items():
        train, validation = (score(imgs[k], truth[k]) for k in ("train", "validation"))
        methods[method] = MethodScore(train.l2, validation.l2, train.psnr, ms[method])
    return methods


def measure_shader(name: str, options: BenchOptions, *, ctx: moderngl.Context | None = None,
                   cache: GroundTruthCache | None = None, events: Events = lambda s: None,
                   figure_dir: Path | None = None) -> ShaderResult:
    """Every method of the bench on built-in shader `name`."""
    from bandlimit.bench.figure import write_figure

    start = time.monotonic()
    ctx = ctx or gl_context()
    cache = cache or GroundTruthCache()
    path = builtin_path(name)
    if path is None:
        raise KeyError(f"no built-in shader {name!r}")
    program = load_shader(path)
    textures = textures_for(name)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    size = (options.resolution, options.resolution)
    base = Renderer(original, size, textures=textures, ctx=ctx)
    scene = scene_for(options.geometry)
    views = {"train": scene.views("train"), "validation": scene.views("validation")}

    events(f"{name}: ground truth")
    truth = {k: [ground_truth(base, v, options.gt_spp, GT_SEED, SIGMA, cache) for v in vs]
             for k, vs in views.items()}
    floor_truth = [ground_truth(base, v, options.gt_spp, FLOOR_SEED, SIGMA, cache)
                   for v in views["train"]]
    sites, tunes, sources = _candidates(name, program, options, textures, cache, events)

    events(f"{name}: scoring")
    samplings = {"1spp": Sampling(), "16spp": Sampling("gaussian", SPP, BASELINE_SEED),
                 "16spp_stratified": Sampling("stratified", SPP, BASELINE_SEED)}
    renderers = {m: Renderer(src, size, textures=textures, ctx=ctx) for m, src in sources.items()}
    images: dict[str, dict[str, list[np.ndarray]]] = {}
    for method in (*BASELINES, *CANDIDATES):
        renderer = renderers.get(method, base)
        sampling = samplings.get(method, Sampling())
        images[method] = {k: [renderer.render(v, sampling) for v in vs] for k, vs in views.items()}

    events(f"{name}: timing")
    ms, harness_ms, _ = _timings(original, sources, textures, options, views["train"][0],
                                     samplings, ctx)
    equal_spp = _equal_time_spp(ms, ms["ours_tune"])
    equal = Sampling("gaussian", equal_spp, BASELINE_SEED) if equal_spp > 1 else Sampling()
    images["equal_time"] = {k: [base.render(v, equal) for v in vs] for k, vs in views.items()}
    ms["equal_time"] = _equal_time_ms(original, sources["ours_tune"], textures, options,
                                      views["train"][0], equal, ms["ours_tune"], ctx)

    methods = _scores(images, truth, ms)
    cost = method_costs(original, sources, {"1spp": 1, "16spp": SPP, "16spp_stratified": SPP})
    figure = None
    if figure_dir is not None and options.figures:
        figure = str(write_figure(figure_dir / f"{name}.png", name, truth["train"][0],
                                  {m: images[m]["train"][0]
                                   for m in ("1spp", "16spp", "ours_tune")}))
    del images
    return ShaderResult(
        name=name, lines=source_lines(path.read_text(encoding="utf-8")), sites=sites,
        methods=methods, harness_ms=harness_ms,
        noise_floor=noise_floor(truth["train"], floor_truth), equal_time_spp=equal_spp,
        tunes={m: _summary(t) for m, t in tunes.items()}, seconds=time.monotonic() - start,
        figure=figure, cost=cost)


def _candidates(name: str, program: Program, options: BenchOptions,
                textures: Mapping[str, np.ndarray], cache: GroundTruthCache,
                events: Events) -> tuple[dict[str, int], dict[str, TuneResult], dict[str, str]]:
    """Each configuration's site count, the two tunes, and every candidate method's GLSL."""
    compiled = {c: compile_program(program, CompileOptions(rewrite=CONFIGS[c], as_shade=True))
                for c in ("ours", "dorn2015", "adhoc")}
    sites = {c: len(r.sites) for c, r in compiled.items()}
    tunes: dict[str, TuneResult] = {}
    for config, method in (("dorn2015", "dorn2015"), ("ours", "ours_tune")):
        budget = options.tune_budget(sites[config])
        events(f"{name}: tune {config} ({sites[config]} sites, {budget:.0f} s)")
        tunes[method] = _tune(program, config, options, budget, textures, cache)
    sources = {"adhoc": compiled["adhoc"].glsl, "dorn2015": tunes["dorn2015"].glsl,
               "ours_compile": compiled["ours"].glsl, "ours_tune": tunes["ours_tune"].glsl}
    return sites, tunes, sources


def _timing_renderers(original: str, sources: Mapping[str, str],
                      textures: Mapping[str, np.ndarray], options: BenchOptions,
                      ctx: moderngl.Context) -> tuple[Renderer, dict[str, Renderer]]:
    size = (options.timing_resolution, options.timing_resolution)
    return (Renderer(original, size, textures=textures, ctx=ctx),
            {m: Renderer(src, size, textures=textures, ctx=ctx) for m, src in sources.items()})


def _timings(original: str, sources: Mapping[str, str], textures: Mapping[str, np.ndarray],
             options: BenchOptions, view: View, samplings: Mapping[str, Sampling],
             ctx: moderngl.Context) -> tuple[dict[str, float], float, str]:
    base, candidates = _timing_renderers(original, sources, textures, options, ctx)
    size = (options.timing_resolution, options.timing_resolution)
    harness = Renderer(HARNESS_SHADER, size, ctx=ctx)
    runs = {m: base.frame(view, s).run for m, s in samplings.items()}
    runs.update({m: r.frame(view, Sampling()).run for m, r in candidates.items()})
    runs["harness"] = harness.frame(view, Sampling()).run
    timings = time_methods(runs, options.frames, ctx=ctx)
    harness_ms = timings.pop("harness").median_ms
    return ({m: t.median_ms for m, t in timings.items()}, harness_ms,
            next(iter(timings.values())).clock)


def _equal_time_ms(original: str, ours: str, textures: Mapping[str, np.ndarray],
                   options: BenchOptions, view: View, sampling: Sampling, ours_ms: float,
                   ctx: moderngl.Context) -> float:
    """The equal-time sampling's frame time, scaled to this shader's first timing run by the
    ratio to ours measured beside it (the machine's load differs between the two runs)."""
    base, candidates = _timing_renderers(original, {"ours": ours}, textures, options, ctx)
    runs = {"equal_time": base.frame(view, sampling).run,
            "ours": candidates["ours"].frame(view, Sampling()).run}
    t = time_methods(runs, max(3, options.frames // 2), ctx=ctx)
    return ours_ms * t["equal_time"].median_ms / t["ours"].median_ms


def run_bench(options: BenchOptions, *, out_dir: Path | None = None,
              events: Events = lambda s: None,
              cache: GroundTruthCache | None = None) -> BenchResult:
    """The bench over the options' suite (or its `shaders` subset), in suite order."""
    names = options.shaders or suite(options.suite)
    start = time.monotonic()
    ctx = gl_context()
    results = []
    for name in names:
        results.append(measure_shader(name, options, ctx=ctx, cache=cache, events=events,
                                      figure_dir=out_dir))
        r = results[-1]
        events(f"{name}: done in {r.seconds:.0f} s — L2 ours {r.methods['ours_tune'].train:.4f}, "
               f"16spp {r.methods['16spp'].train:.4f}")
    clock = "wall" if is_software(ctx) else "gpu"
    return BenchResult(device_name(ctx), clock, options, tuple(results), time.monotonic() - start)
