"""The evaluation protocol of DESIGN §4: error against ground truth and run time, per method.

`evaluate(original, candidate)` renders the original shader's ground truth
(`defaults.GROUND_TRUTH_SPP` Gaussian samples per pixel, two seeds for the noise floor,
cached), its baselines — 1 sample per pixel, 16 Gaussian samples, 16 stratified samples — and,
when given, the band-limited candidate at one sample per pixel; scores each over the chosen
views; and times one frame of each method on the first view, all in this process at one
resolution. `report.results` writes and reads the measurements as JSON.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import moderngl
import numpy as np
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

from bandlimit.defaults import (
    BASELINE_SEED,
    BASELINE_SPP,
    GROUND_TRUTH_SEED,
    GROUND_TRUTH_SPP,
    RESOLUTION,
    SIGMA,
    TIMING_FRAMES,
    TIMING_RESOLUTION,
)
from bandlimit.render.context import device_name, gl_context
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import noise_floor, score
from bandlimit.render.quad import UniformValue
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE, Scene, View, ViewSet
from bandlimit.render.timing import time_methods


@dataclass(frozen=True)
class MethodResult:
    l2: float
    psnr: float
    ms: float  # median frame time of one view
    per_view_l2: tuple[float, ...]
    per_view_psnr: tuple[float, ...]


@dataclass(frozen=True)
class EvalResult:
    device: str
    resolution: int
    gt_spp: int
    noise_floor: float
    views: ViewSet
    view_keys: tuple[str, ...]
    clock: str  # "wall" (llvmpipe) or "gpu" (timer queries)
    methods: Mapping[str, MethodResult]
    # median frame time of the same harness with a constant shader: the fixed cost of a frame
    # (rasterization, sample loop set-up, write-out) that every method pays alike
    harness_ms: float = 0.0
    timing_resolution: int = 0  # the frames were timed at this width and height
    # name -> one image per view, (height, width, 3), row 0 at the bottom; with keep_images
    images: Mapping[str, tuple[np.ndarray, ...]] = field(default_factory=dict, compare=False,
                                                         repr=False)
    geometry: str = "plane"  # the views' surface; on an object only covered pixels are scored
    shutter: float = 0.0  # > 0: truth and supersampled baselines sampled space × time

    def time_ratio(self, method: str, baseline: str) -> float:
        return self.methods[method].ms / self.methods[baseline].ms

    def shading_ratio(self, method: str, baseline: str) -> float:
        """The ratio of frame times less the harness's fixed cost (the shading work alone)."""
        net = [max(self.methods[m].ms - self.harness_ms, 1e-6) for m in (method, baseline)]
        return net[0] / net[1]


@contextmanager
def _progress(enabled: bool) -> Iterator[Progress | None]:
    if not enabled:
        yield None
        return
    columns = (TextColumn("{task.description:<16}"), BarColumn(), MofNCompleteColumn(),
               TimeRemainingColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as progress:
        yield progress


HARNESS = "harness"
HARNESS_SHADER = "vec3 shade(vec2 p) { return vec3(0.5); }\n"
CANDIDATE = "bandlimited"


@dataclass(frozen=True)
class _Setup:
    """What one evaluation draws: a renderer and a sampling per method, on one GL context."""

    ctx: moderngl.Context
    original: Renderer
    renderers: dict[str, Renderer]
    samplings: dict[str, Sampling]


def _setup(original: str, candidate: str | None, size: tuple[int, int], spp: int, seed: int,
           sigma: float, supersampling: Sequence[int], uniforms: Mapping[str, UniformValue] | None,
           textures: Mapping[str, np.ndarray] | None, shutter: float = 0.0) -> _Setup:
    ctx = gl_context()
    base = Renderer(original, size, uniforms=uniforms, textures=textures, ctx=ctx)
    renderers = {"1spp": base, f"{spp}spp": base, f"{spp}spp_stratified": base}
    # with a shutter the supersampled baselines sample space × time; 1 spp stays a still frame
    samplings = {"1spp": Sampling(), f"{spp}spp": Sampling("gaussian", spp, seed, sigma, shutter),
                 f"{spp}spp_stratified": Sampling("stratified", spp, seed, sigma, shutter)}
    for k in supersampling:
        if k > 1 and f"{k}spp" not in samplings:
            renderers[f"{k}spp"], samplings[f"{k}spp"] = base, Sampling("gaussian", k, seed, sigma,
                                                                        shutter)
    if candidate is not None:
        renderers[CANDIDATE] = Renderer(candidate, size, uniforms=uniforms, textures=textures,
                                        ctx=ctx)
        samplings[CANDIDATE] = Sampling()
    return _Setup(ctx, base, renderers, samplings)


def _timers(setup: _Setup, timing_size: int, resolution: int,
            uniforms: Mapping[str, UniformValue] | None,
            textures: Mapping[str, np.ndarray] | None) -> dict[str, Renderer]:
    """The renderers that time each method: the evaluation's own, or the same sources at
    `timing_size` when it differs from the evaluation resolution."""
    if timing_size == resolution:
        return setup.renderers
    sized: dict[int, Renderer] = {}
    timers = {}
    for name, renderer in setup.renderers.items():
        if id(renderer) not in sized:
            sized[id(renderer)] = Renderer(renderer.source, (timing_size, timing_size),
                                           uniforms=uniforms, textures=textures, ctx=setup.ctx)
        timers[name] = sized[id(renderer)]
    return timers


def evaluate(original: str, candidate: str | None = None, *, views: ViewSet = "train",
             resolution: int = RESOLUTION, gt_spp: int = GROUND_TRUTH_SPP, spp: int = BASELINE_SPP,
             seed: int = BASELINE_SEED, gt_seed: int = GROUND_TRUTH_SEED, sigma: float = SIGMA,
             uniforms: Mapping[str, UniformValue] | None = None,
             textures: Mapping[str, np.ndarray] | None = None, frames: int = TIMING_FRAMES,
             scene: Scene = SCENE, cache: GroundTruthCache | None = None,
             keep_images: bool = False, progress: bool = True,
             timing_resolution: int | None = TIMING_RESOLUTION,
             supersampling: Sequence[int] = (), shutter: float = 0.0) -> EvalResult:
    """Score and time the baselines (and `candidate`) against `original`'s ground truth.

    `original` is GLSL in shade form (`shade(vec2 p)`), `candidate` compiled output defining
    `shade_bl(vec2 p, vec2 dpdx, vec2 dpdy)`. Baselines use `seed`, the two ground truths
    `gt_seed` and `gt_seed + 1`, so no baseline shares samples with its reference.
    Run times are measured at `timing_resolution` (default `defaults.TIMING_RESOLUTION`,
    every method alike): at the evaluation resolution a software rasterizer's frame is
    dominated by per-draw fixed costs, which hides the per-pixel cost that the ratios are
    about. `None` times at the evaluation resolution.
    `supersampling` adds a method `{k}spp` (k Gaussian samples, `seed`) for each count k > 1,
    scored and timed with the others: the error-versus-time curve of the report.
    `shutter` T > 0: motion blur; the ground truths and the supersampled baselines sample the
    shader's time uniform over [t0 − T/2, t0 + T/2] too (`sampling.py`), 1 spp does not.
    """
    if seed in (gt_seed, gt_seed + 1):
        raise ValueError("the baselines' seed must differ from both ground-truth seeds")
    chosen = scene.views(views)
    cache = cache or GroundTruthCache()
    setup = _setup(original, candidate, (resolution, resolution), spp, seed, sigma, supersampling,
                   uniforms, textures, shutter)
    timing_size = timing_resolution or resolution
    with _progress(progress) as bars:
        step = _advancer(bars, "ground truth", 2 * len(chosen) * gt_spp)
        truth = [tuple(ground_truth(setup.original, v, gt_spp, s, sigma, cache, step, shutter)
                       for v in chosen)
                 for s in (gt_seed, gt_seed + 1)]
        step = _advancer(bars, "methods", len(setup.samplings) * len(chosen))
        images = {name: tuple(_render(setup.renderers[name], v, sampling, step) for v in chosen)
                  for name, sampling in setup.samplings.items()}
        timers = _timers(setup, timing_size, resolution, uniforms, textures)
        runs = {name: timers[name].frame(chosen[0], sampling).run
                for name, sampling in setup.samplings.items()}
        harness = Renderer(HARNESS_SHADER, (timing_size, timing_size), ctx=setup.ctx)
        runs[HARNESS] = harness.frame(chosen[0], Sampling()).run
        step = _advancer(bars, "timing", len(runs) * frames)
        timings = time_methods(runs, frames, ctx=setup.ctx, on_frame=step)
        harness_ms = timings.pop(HARNESS).median_ms

    methods = {}
    for name, imgs in images.items():
        s = score(imgs, truth[0])
        methods[name] = MethodResult(s.l2, s.psnr, timings[name].median_ms, s.per_view_l2,
                                     s.per_view_psnr)
    kept = {"ground_truth": truth[0], **images} if keep_images else {}
    return EvalResult(device_name(setup.ctx), resolution, gt_spp, noise_floor(truth[0], truth[1]),
                      views, tuple(v.key() for v in chosen), next(iter(timings.values())).clock,
                      methods, harness_ms, timing_size, kept, chosen[0].geometry, shutter)


def _advancer(bars: Progress | None, description: str, total: int) -> Callable[..., None]:
    if bars is None:
        return lambda n=1: None
    task = bars.add_task(description, total=total)
    return lambda n=1: bars.advance(task, n)


def _render(renderer: Renderer, view: View, sampling: Sampling,
            step: Callable[..., None]) -> np.ndarray:
    image = renderer.render(view, sampling)
    step()
    return image


def render_view(source: str, view: View, sampling: Sampling = Sampling(), *,
                resolution: int = RESOLUTION,
                uniforms: Mapping[str, UniformValue] | None = None,
                textures: Mapping[str, np.ndarray] | None = None,
                cache: GroundTruthCache | None = None, progress: bool = True) -> np.ndarray:
    """One image of `source` (shade or shade_bl form); Gaussian renders go through the
    ground-truth cache, so the ground truth's count and seed give the very image `evaluate`
    compares against."""
    renderer = Renderer(source, resolution, uniforms=uniforms, textures=textures)
    with _progress(progress and sampling.count > 1) as bars:
        task = bars.add_task("rendering", total=sampling.count) if bars else None

        def step(n: int) -> None:
            if bars is not None and task is not None:
                bars.advance(task, n)
        if sampling.kind == "gaussian":
            return ground_truth(renderer, view, sampling.count, sampling.seed, sampling.sigma,
                                cache, step, sampling.shutter)
        return renderer.render(view, sampling, step)
