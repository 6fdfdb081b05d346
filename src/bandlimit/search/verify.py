"""Verified output: `bandlimit compile` never returns a shader worse than the original
(issue 13, "do no harm by default"; `docs/compiler.md`, "Verification").

The compiler replaces every candidate site it can. On shaders it was not written for, a
replacement can make the picture worse than no antialiasing at all (a `fract` of a piecewise
constant argument smoothed across a jump the argument never crosses), or produce NaN.
`verified_compile` checks the output against a small ground truth and switches off what hurts:

1. Compile the search variant once (every site's switch and coefficient a uniform,
   `search/objective.py`), so each candidate set of sites is a uniform upload and one render
   per view: no further GL compiles.
2. Ground truth of the original on `VerifyOptions.views` (128², footprints as at 256²) and
   `wide_views` (20², footprints 12.8× wider: a shader drawn small), cached on disk like every
   ground truth, and the plain original at 1 spp against it: the bar to clear. The wide views
   reuse the compiled programs at their size (`Renderer.resized`).
3. Backward elimination, then forward selection if needed (`search/prune.py`), over the chosen
   sites, with at most `max_units` units so the number of renders is bounded.
4. The output is the compiler's output with the kept sites; when even the best set is not
   better than the original by `margin`, it is the original itself (compiled with no sites:
   the same `shade_bl` interface) and a warning says so.

Non-finite pixels are counted in the raw float renders, before the metric's clamp; a candidate
with any is never chosen. Where no OpenGL context can be made (or the shader cannot be drawn),
the unverified output comes back with a warning: verification is a safety net, never a reason
for compile to fail. The Python API `compile_shader` stays unverified; this module is the
verified path (it renders, so it lives in the search layer, above `render`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace

import moderngl
import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, Result, analyses_of, compile_program
from bandlimit.diagnostics import BandlimitError
from bandlimit.inputs import TIME_UNIFORMS, role_of
from bandlimit.ir.program import Program
from bandlimit.render.context import device_name, gl_context
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import NoCoverage, nonfinite_pixels
from bandlimit.render.quad import ShaderCompileError, UniformValue
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import GeometryName, View, training_scene
from bandlimit.rewrite.analyses import Analyses
from bandlimit.rewrite.sites import past_hard_selects
from bandlimit.search.objective import Objective, view_error
from bandlimit.search.prune import Score, Unit, select, units_of
from bandlimit.search.residue import better_pass, sampled_options
from bandlimit.search.verdict import (
    Guard,
    SiteDecision,
    Verdict,
    site_decisions,
    verification_json,
    verification_report,
    warnings_of,
)
from bandlimit.shadertoy import INPUTS
from bandlimit.textures import generated_texture

ContextFactory = Callable[[], moderngl.Context]

BASE_RESOLUTION = 256  # the scene's resolution (DESIGN §4): view heights are given for it
# (yaw°, pitch°, height at 256²): the scene's tilt (magnified bottom to the horizon), a steep
# view that is magnified throughout, and a flatter, higher one that is mostly minified. The
# yaws (5°, 41°, 67° mod 90) are none of the training or validation yaws.
VERIFY_VIEWS: tuple[tuple[float, float, float], ...] = (
    (5.0, 21.14, 16.0), (131.0, 40.0, 4.0), (247.0, 25.0, 24.0))
# (yaw°, pitch°, height) at `wide_resolution` (20²), heights *not* scaled: footprints 12.8× those
# at 256² (a shader drawn small). There approximations break that 256²-footprint views never see:
# a log-normal mean of a clamped argument, a smoothed step whose input's width exceeds its range,
# a clamp or step of a curved argument whose linearised width spans its zero set where the
# pixel's real (perspective, one-sided) footprint does not. Which of those a view meets depends
# on where such curves fall in it: twelve yaws 30° apart (27° + 30°k, none of the scene's),
# pitches 18°–29° (below 20° the top rows show the plane at the horizon), heights log-spaced
# 2.5–19, shuffled (32–243 at 256²: the main views' 4–24 up to a 16² image's footprints).
WIDE_VIEWS: tuple[tuple[float, float, float], ...] = tuple(
    (27.0 + 30.0 * k, 18.0 + (5 * k) % 12, round(2.5 * (19.0 / 2.5) ** (((7 * k) % 12) / 11), 2))
    for k in range(12)) + tuple(
    # twelve more between them, 15° off, and farther: heights log-spaced 3.5-38 (45-486 at
    # 256²; a 16² image of the scene is 192-256): fuzz seeds 461 and 1379 hurt only there
    (12.0 + 30.0 * k, 18.0 + (5 * k + 3) % 12,
     round(3.5 * (38.0 / 3.5) ** (((7 * k) % 12) / 11), 2))
    for k in range(12))
# An animated shader is verified at many times, not only at 0 (what render and eval draw by
# default): a site can be harmless while `sin(iTime)` is 0 and hurt once it is not. Each view
# draws at one value of every time-like uniform the shader declares and the user did not set:
# main view i at TIMES[i], wide view k at WIDE_TIMES[k] (golden-ratio steps over [0, 10), so
# the cheap views cover the interval evenly; unround, so no phase is special).
TIMES: tuple[float, ...] = (0.0, 2.37, 7.61)
WIDE_TIMES: tuple[float, ...] = tuple(round(10.0 * ((k * 0.618034) % 1.0), 2)
                                      for k in range(len(WIDE_VIEWS)))


def verification_views(resolution: int, views: tuple[tuple[float, float, float], ...] = VERIFY_VIEWS
                       ) -> tuple[View, ...]:
    """The views at `resolution`, each with the footprints it has at 256²: the height scales
    with the resolution (a pixel's footprint in p is proportional to height / size)."""
    scale = resolution / BASE_RESOLUTION
    return tuple(View(yaw_deg=y, pitch_deg=pitch, height=h * scale) for y, pitch, h in views)


OBJECT_WIDE_RESOLUTION = 48  # the wide views' size on an object or a mesh


@dataclass(frozen=True)
class VerifyOptions:
    resolution: int = 128
    view_set: tuple[tuple[float, float, float], ...] = VERIFY_VIEWS
    gt_spp: int = 256
    gt_seed: int = 1
    wide_view_set: tuple[tuple[float, float, float], ...] = WIDE_VIEWS
    wide_resolution: int = 20
    max_units: int = 24  # at most 2 + 4 × 24 candidate sets are rendered
    times: tuple[float, ...] = TIMES
    wide_times: tuple[float, ...] = WIDE_TIMES
    margin: float = 1.0  # the output must have L2 < margin × the original's 1-spp L2 ...
    view_slack: float = 0.02  # ... and no view's L2 above the original's by 2% of that L2
    # an object or a mesh instead of the plane's views: the first validation views of its
    # `training_scene` at `resolution`, all ten at `wide_resolution` (never the views `eval`
    # and `bench` score on); `verification_geometry` picks the sphere for a lit normal,
    # `compile --geometry` any surface
    geometry: GeometryName = "plane"
    # a second pass with the sampled rule where the shader has a residue for it, kept where
    # clearly better (`search/residue.py`)
    sampled_pass: bool = True

    def __post_init__(self) -> None:
        if min(self.resolution, self.wide_resolution, self.gt_spp, self.max_units,
               len(self.view_set), len(self.times), len(self.wide_times)) < 1:
            raise ValueError("resolution, ground-truth spp, max_units, views and times must be "
                             "positive")
        if not self.margin > 0 or self.view_slack < 0:
            raise ValueError("the margin must be positive and the view slack not negative")

    @property
    def views(self) -> tuple[View, ...]:
        """The views at `resolution` (footprints as at 256²)."""
        if self.geometry != "plane":
            return training_scene(self.geometry).validation[:len(self.view_set)]
        return verification_views(self.resolution, self.view_set)

    @property
    def wide_views(self) -> tuple[View, ...]:
        """The views at `wide_resolution`, heights as given (footprints 256/size times wider)."""
        if self.geometry != "plane":
            return training_scene(self.geometry).views("all")
        return tuple(View(yaw_deg=y, pitch_deg=pitch, height=h)
                     for y, pitch, h in self.wide_view_set)

    @property
    def all_views(self) -> tuple[View, ...]:
        """Every view in scoring order (a `Score.per_view` index is an index here)."""
        return self.views + self.wide_views

    def view_times(self) -> tuple[float, ...]:
        """The time each of `all_views` is drawn at (cycling through `times` and `wide_times`)."""
        def cycle(times: tuple[float, ...], n: int) -> tuple[float, ...]:
            return tuple(times[i % len(times)] for i in range(n))
        return cycle(self.times, len(self.views)) + cycle(self.wide_times, len(self.wide_views))


@dataclass(frozen=True)
class VerifiedResult:
    """The output (`result`) and how verification chose it (`verdict`; None when it did not
    run, and then `result` is the unverified output)."""

    result: Result
    unverified: Result = field(repr=False)
    verdict: Verdict | None
    sites: tuple[SiteDecision, ...]
    warnings: tuple[str, ...]
    skipped: str | None  # why verification did not run ("--no-verify", a GL error)
    options: VerifyOptions
    timings: Mapping[str, float]
    # the output is the sampled pass's: `--sites` of `replaced` reproduce it with `--sampled`
    sampled_pass: bool = False

    @property
    def glsl(self) -> str:
        return self.result.glsl

    @property
    def verified(self) -> bool:
        return self.verdict is not None

    @property
    def report(self) -> str:
        if self.skipped == "--no-verify":
            return self.result.report  # what compile printed before verification existed
        return self.result.report + "\n" + verification_report(self)

    def to_json(self, **extra: object) -> dict[str, object]:
        """The machine-readable report (`compile --json`); `extra` fields come first."""
        return verification_json(self, extra)


def stand_in_textures(program: Program, given: Mapping[str, np.ndarray] | None
                      ) -> dict[str, np.ndarray]:
    """`given`, plus a generic random texture for every sampler the user gave none for (the
    ground truth and the candidates read the same one, so the comparison stays fair)."""
    textures = dict(given or {})
    for u in program.uniforms:
        if u.type.scalar == "sampler2D" and u.name not in textures:
            textures[u.name] = generated_texture("random64")
    return textures


def _score(images: tuple[np.ndarray, ...], references: tuple[np.ndarray, ...],
           masks: tuple[np.ndarray | None, ...] | None = None) -> Score:
    """Mean L2 over views (over each `masks` entry's pixels where given: an object's coverage)
    and the non-finite pixel count of the raw renders (before any clamp; the L2 of a render
    with non-finite pixels is computed with them at 0 or 1, for the report)."""
    bad, l2s = 0, []
    for image, reference, mask in zip(images, references, masks or (None,) * len(references),
                                      strict=True):
        rgb = image[..., :3]
        bad += nonfinite_pixels([rgb])
        l2s.append(view_error(np.nan_to_num(rgb, nan=0.0, posinf=1.0, neginf=0.0), reference,
                              mask))
    return Score(float(np.mean(l2s)), bad, tuple(l2s))


@dataclass(frozen=True)
class _Group:
    """The views at one resolution: the original's renderer and the search variant's objective."""

    original: Renderer
    objective: Objective


@dataclass
class _Bench:
    """The renderers and references of one verification (made once, reused by every set)."""

    groups: tuple[_Group, ...]
    coefficients: Mapping[int, float]
    n_sites: int
    device: str
    reference_nonfinite: int
    # the sites of a set that still reach the output (`rewrite.sites.past_hard_selects`)
    effective: Callable[[frozenset[int]], frozenset[int]]

    @property
    def references(self) -> tuple[np.ndarray, ...]:
        return tuple(r for g in self.groups for r in g.objective.references)

    @property
    def masks(self) -> tuple[np.ndarray | None, ...]:
        """Each view's covered pixels on an object (None on the plane: every pixel)."""
        return tuple(m for g in self.groups for m in g.objective.masks)

    def original_score(self) -> Score:
        images = tuple(g.original.render(v) for g in self.groups for v in g.objective.views)
        return _score(images, self.references, self.masks)

    def measure(self, units: frozenset[Unit]) -> Score:
        on = self.effective(frozenset(i for unit in units for i in unit))
        genome = tuple(i in on for i in range(self.n_sites))
        images = tuple(im for g in self.groups
                       for im in g.objective.images(genome, self.coefficients))
        return _score(images, self.references, self.masks)


def _renderers(program: Program, search: Result, size: int, first: View, ctx: moderngl.Context,
               uniforms: Mapping[str, UniformValue] | None, textures: Mapping[str, np.ndarray]
               ) -> tuple[Renderer, Renderer]:
    """The original and the search variant at `size`, both compiled now (errors surface here)."""
    original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), size,
                        uniforms=uniforms, textures=textures, ctx=ctx)
    variant = Renderer(search.glsl, size, uniforms=uniforms, textures=textures, ctx=ctx)
    original.render(first)
    variant.render(first)
    return original, variant


def _time_names(program: Program, uniforms: Mapping[str, UniformValue] | None) -> list[str]:
    """The float uniforms `program` declares under a time-like name that the user did not set."""
    return [u.name for u in program.uniforms if u.name in TIME_UNIFORMS
            and u.type.glsl == "float" and u.name not in (uniforms or {})]


def _at_time(renderer: Renderer, size: int, names: list[str], t: float) -> Renderer:
    """`renderer` at `size` (no GL compile) with its own uniforms, the time-like ones at `t`."""
    other = renderer.resized(size)
    other.uniforms = {**renderer.uniforms, **{name: t for name in names}}
    return other


def _view_runs(options: VerifyOptions, timed: bool) -> list[tuple[int, float, tuple[View, ...]]]:
    """`all_views` cut into runs of one resolution and one time, in scoring order; a shader
    that reads no time (`timed` false) draws every view at 0, so there is one run per size."""
    sizes = ([options.resolution] * len(options.views)
             + [options.wide_resolution] * len(options.wide_views))
    times = options.view_times() if timed else (0.0,) * len(sizes)
    runs: list[tuple[int, float, tuple[View, ...]]] = []
    for view, size, t in zip(options.all_views, sizes, times, strict=True):
        if runs and runs[-1][:2] == (size, t):
            runs[-1] = (size, t, (*runs[-1][2], view))
        else:
            runs.append((size, t, (view,)))
    return runs


def _bench(program: Program, compiled: Result, search: Result, options: VerifyOptions,
           sigma: float, context: ContextFactory, uniforms: Mapping[str, UniformValue] | None,
           textures: Mapping[str, np.ndarray], cache: GroundTruthCache | None,
           timings: dict[str, float], analyses: Analyses, shutter: float = 0.0) -> _Bench:
    start = time.perf_counter()
    ctx = context()
    original, variant = _renderers(program, search, options.resolution, options.views[0], ctx,
                                   uniforms, textures)
    timings["gl"] = time.perf_counter() - start
    start = time.perf_counter()
    # every run of views reuses the compiled programs at its size and time (one GL compile)
    names = _time_names(program, uniforms)
    groups, bad = [], 0
    for size, t, views in _view_runs(options, bool(names)):
        shade = _at_time(original, size, names, t)
        # with a shutter, the truth is motion-blurred (the output is measured against what
        # it claims to be); the bar to clear stays the original's still frame at 1 spp
        truth = [ground_truth(shade, v, options.gt_spp, options.gt_seed, sigma, cache,
                              shutter=shutter) for v in views]
        bad += nonfinite_pixels(truth)
        # a NaN in the reference would make every candidate's L2 NaN: those pixels count as 0
        truth = [np.nan_to_num(im, nan=0.0, posinf=1.0, neginf=0.0) for im in truth]
        groups.append(_Group(shade, Objective(_at_time(variant, size, names, t), views, truth)))
    timings["ground_truth"] = time.perf_counter() - start
    chosen = {s.index: s.coefficient for s in compiled.sites if s.chosen}
    table = analyses.table.sites
    return _Bench(tuple(groups), chosen, len(compiled.sites), device_name(ctx), bad,
                  lambda on: past_hard_selects(analyses.root, table, on))


def _output(program: Program, options: CompileOptions, compiled: Result, kept: frozenset[int],
            analyses: Analyses) -> Result:
    """The compiler's output with only `kept` replaced (the unverified result itself when
    nothing was dropped, so verified output that drops nothing is byte-identical to it)."""
    if kept == {s.index for s in compiled.sites if s.chosen}:
        return compiled
    return compile_program(program, replace(options, sites=tuple(sorted(kept))), analyses)


def _skipped(compiled: Result, options: VerifyOptions, reason: str, warning: str | None,
             timings: dict[str, float]) -> VerifiedResult:
    warnings = (warning,) if warning else ()
    return VerifiedResult(compiled, compiled, None, site_decisions(compiled, None, None), warnings,
                          reason, options, timings)


def verification_geometry(program: Program) -> GeometryName:
    """Where a program is verified: on the plane, or on the sphere when it is band-limited over
    a normal (constant on the plane, where no site could change anything)."""
    point = program.input
    return "sphere" if role_of(str(point.attr), point.type.glsl) == "normal" else "plane"


def verified_compile(program: Program, options: CompileOptions = CompileOptions(),
                     verify: VerifyOptions | None = VerifyOptions(), *,
                     uniforms: Mapping[str, UniformValue] | None = None,
                     textures: Mapping[str, np.ndarray] | None = None,
                     cache: GroundTruthCache | None = None,
                     context: ContextFactory = gl_context) -> VerifiedResult:
    """Compile `program` and verify the output (`verify=None`: compile only, as `--no-verify`).

    `context` makes the OpenGL context (an injectable factory: a test can make it fail); a
    failure to make it or to draw the shader gives the unverified output and a warning. Where
    the shader has a residue for the sampled rule, a second pass offers it and is kept where
    clearly better (`search/residue.py`)."""
    def once(opts: CompileOptions, analyses: Analyses) -> VerifiedResult:
        return _verified_once(program, opts, analyses, verify, uniforms=uniforms,
                              textures=textures, cache=cache, context=context)
    first = once(options, analyses_of(program, options.rewrite))
    offer = None if verify is None or not verify.sampled_pass else sampled_options(program, options)
    if offer is None:
        return first
    offered, analyses = offer
    return better_pass(program, offered, analyses, first, once(offered, analyses))


def _verified_once(program: Program, options: CompileOptions, analyses: Analyses,
                   verify: VerifyOptions | None, *, uniforms: Mapping[str, UniformValue] | None,
                   textures: Mapping[str, np.ndarray] | None, cache: GroundTruthCache | None,
                   context: ContextFactory) -> VerifiedResult:
    """One verification of the compile under `options` (`analyses` of it serve all three
    compiles: the output, the search variant and the kept sites')."""
    start = time.perf_counter()
    compiled = compile_program(program, options, analyses)
    timings = {"compile": time.perf_counter() - start}
    if verify is None:
        return _skipped(compiled, VerifyOptions(), "--no-verify", None, timings)
    if verify.geometry == "plane":
        verify = replace(verify, geometry=verification_geometry(program))
    if verify.geometry != "plane" and verify.wide_resolution < OBJECT_WIDE_RESOLUTION:
        # an object's wide views frame the whole object: at 20² a thin one (the torus knot's
        # tube) covers no pixel fully, and there is nothing to score
        verify = replace(verify, wide_resolution=OBJECT_WIDE_RESOLUTION)
    chosen = sorted(s.index for s in compiled.sites if s.chosen)
    if options.search_variant:
        return _skipped(compiled, verify, "search variant", None, timings)
    if not chosen:
        return _skipped(compiled, verify, "no site replaced", None, timings)
    started = time.perf_counter()
    search = compile_program(program, replace(options, search_variant=True, as_shade=True,
                                              target="glsl330"), analyses)
    timings["search_variant"] = time.perf_counter() - started
    try:
        bench = _bench(program, compiled, search, verify, options.rewrite.sigma, context, uniforms,
                       stand_in_textures(program, textures), cache, timings, analyses,
                       options.rewrite.shutter)
    except (BandlimitError, ShaderCompileError, moderngl.Error, NoCoverage) as exc:
        reason = _first_line(exc)
        return _skipped(compiled, verify, reason,
                        f"cannot verify the output ({reason}); wrote it unverified", timings)
    decided = _decide(program, options, compiled, verify, bench, chosen, timings, start, analyses)
    unset = _unset_uniforms(program, uniforms)
    if decided.verdict is not None and decided.verdict.fell_back and unset:
        # a scale or a colour left at 0 can make the original flat on every view, and then no
        # site can help: say which uniforms verification drew at 0
        names = ", ".join(f"'{n}'" for n in unset)
        return replace(decided, warnings=decided.warnings + (
            f"verified with uniform {names} at 0 (not given): give the values the host sets "
            "with --uniform NAME=V (the API: `uniforms=`)",))
    return decided


def _unset_uniforms(program: Program, uniforms: Mapping[str, UniformValue] | None) -> list[str]:
    """The numeric uniforms verification draws at 0: neither given, nor time-like (drawn at
    several times), nor Shadertoy's inputs (given still-frame values), nor samplers."""
    given = set(uniforms or ()) | set(TIME_UNIFORMS) | set(INPUTS)
    return [u.name for u in program.uniforms
            if u.name not in given and u.type.scalar in ("float", "int", "uint")]


def guard_validation(objective: Objective, genome: tuple[bool, ...],
                     coefficients: Mapping[int, float]) -> Guard:
    """Whether `tune` must fall back to the original: its result has a non-finite pixel or a
    higher L2 than the none-replaced genome on `objective`'s views (two renders per view; the
    non-finite pixels are counted in the raw images, which the objective's L2 would clamp)."""
    none = (False,) * len(genome)
    original = _score(objective.images(none), objective.references, objective.masks)
    if not any(genome):
        return Guard(original, original, False)
    tuned = _score(objective.images(genome, coefficients), objective.references,
                   objective.masks)
    return Guard(tuned, original, not tuned.acceptable or tuned.l2 > original.l2)


def _first_line(exc: Exception) -> str:
    if isinstance(exc, BandlimitError) and exc.diagnostics:
        return exc.diagnostics[0].message
    return (str(exc).strip().splitlines() or [type(exc).__name__])[0]


def _decide(program: Program, options: CompileOptions, compiled: Result, verify: VerifyOptions,
            bench: _Bench, chosen: list[int], timings: dict[str, float], start: float,
            analyses: Analyses) -> VerifiedResult:
    """Measure, select, and build the output and its verdict."""
    started = time.perf_counter()
    original = bench.original_score()
    units = units_of(chosen, verify.max_units)
    slack = verify.view_slack * original.l2

    def safe(s: Score) -> bool:  # no view worse than the original's by more than the slack
        return all(v - o <= slack for v, o in zip(s.per_view, original.per_view, strict=True))
    selection = select(units, bench.measure, safe, verify.margin * original.l2)
    full = bench.measure(frozenset(units))  # cached: backward scored it first
    kept = (bench.effective(frozenset(i for u in selection.kept for i in u))
            if selection.admissible else frozenset())
    timings["search"] = time.perf_counter() - started
    result = _output(program, options, compiled, kept, analyses)
    verdict = Verdict(original, full, selection.score if kept else original, not kept,
                      selection.sets_scored + 1, bench.device, bench.reference_nonfinite, units,
                      selection.decisions)
    timings["verify"] = time.perf_counter() - start - timings["compile"]
    timings["total"] = time.perf_counter() - start
    return VerifiedResult(result, compiled, verdict, site_decisions(compiled, verdict, kept),
                          warnings_of(verdict, verify), None, verify, timings)
