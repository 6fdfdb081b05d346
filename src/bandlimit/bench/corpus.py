"""`bandlimit bench --suite corpus|DIR`: the compiler on shaders it was not written for.

Per shader file (found recursively), in this process, one after another:

1. load it (a diagnostic or a compiler exception is a row with that status, never an abort);
2. the original in shade form, the generic stand-in texture for each sampler it reads, its
   ground truth on the chosen views (two seeds: the second gives the noise floor);
3. the methods: the original at 1 spp and 16 Gaussian spp; the verified compile (what
   `bandlimit compile` writes), the unverified compile (`--no-verify`), and, unless
   `tune_s` is None, a tune with that budget;
4. L2 of each against the ground truth, and each method's non-finite pixels counted in the raw
   float renders before the metric clamps them (an L2 over clamped NaNs would hide them);
5. the verification's decisions: sites dropped, whether the output fell back to the original.

Screen-space shaders (`main()` / `mainImage` reading `u_resolution` / `iResolution`) are drawn
with the renderer's screen mapping: one screen is one unit square of the plane
(docs/measurement.md). `corpus_table` writes the rows and the summary's rates.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import moderngl
import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.bench.pool import SERIAL, Placement, run_jobs
from bandlimit.compiler import CompileOptions
from bandlimit.defaults import BASELINE_SEED, BASELINE_SPP, GROUND_TRUTH_SEED, SIGMA
from bandlimit.diagnostics import BandlimitError
from bandlimit.front.glsl import load_shader
from bandlimit.ir import Program
from bandlimit.render.context import device_name, gl_context
from bandlimit.render.cost import ShaderCost, method_costs
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import noise_floor, nonfinite_pixels, score
from bandlimit.render.quad import ShaderCompileError
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE, ViewSet
from bandlimit.rewrite.options import RewriteOptions
from bandlimit.search.tune import TuneOptions, tune
from bandlimit.search.verify import (
    VerifiedResult,
    VerifyOptions,
    stand_in_textures,
    verified_compile,
)

# The repository's corpus; `--suite corpus` reads it from a source checkout.
CORPUS_DIR = Path(__file__).resolve().parents[3] / "tests" / "corpus" / "realworld"
SHADER_SUFFIXES = (".glsl", ".frag", ".fs", ".fsh")
METHODS = ("1spp", "16spp", "verified", "unverified", "tuned")
# Below this 1-spp L2 (a quarter of an 8-bit grey level per pixel on average) an image has
# nothing visible to antialias, even where the two ground truths agree exactly (floor 0).
TRIVIAL_L2 = 1e-3
Status = Literal["ok", "diagnostic", "crash", "render error"]
Events = Callable[[str], None]


@dataclass(frozen=True)
class CorpusOptions:
    resolution: int = 64
    gt_spp: int = 256
    views: ViewSet = "train"
    tune_s: float | None = 5.0  # None: no tune
    verify: VerifyOptions = field(default_factory=VerifyOptions)
    worse: float = 1.02  # issue 13's margin: verified L2 <= worse x the 1-spp L2

    @staticmethod
    def quick(tune_s: float | None = None) -> CorpusOptions:
        """The CI form: 32² images, 64-spp ground truths, a 32² verification, no tune."""
        return CorpusOptions(resolution=32, gt_spp=64, tune_s=tune_s,
                             verify=VerifyOptions(resolution=32, gt_spp=64))


@dataclass(frozen=True)
class CorpusRow:
    name: str
    status: Status
    error: str = ""  # the first line of the diagnostic or exception
    l2: Mapping[str, float] = field(default_factory=dict)  # method -> L2 (train views)
    nonfinite: Mapping[str, int] = field(default_factory=dict)  # method -> NaN/Inf pixels
    noise_floor: float = math.nan
    sites: int = 0  # candidate sites the compiler replaced (unverified)
    dropped: tuple[int, ...] = ()  # sites the verification switched off
    fell_back: bool = False  # the verified output is the original
    verify_note: str = ""  # why verification did not run, if it did not
    seconds: float = 0.0
    cost: Mapping[str, ShaderCost] = field(default_factory=dict)  # method -> static cost

    @property
    def measured(self) -> bool:
        return self.status == "ok"

    @property
    def trivial(self) -> bool:
        """Nothing to antialias: the aliased original is within the ground truth's own noise,
        or its L2 is below `TRIVIAL_L2` (a flat image: both are 0)."""
        return self.measured and self.l2["1spp"] <= max(self.noise_floor, TRIVIAL_L2)

    @property
    def undefined(self) -> bool:
        """The original itself renders NaN or Inf somewhere (e.g. `pow` of a negative base once
        the screen extends past [0, 1]): no ground truth to compare against there."""
        return self.measured and self.nonfinite.get("1spp", 0) > 0

    def ratio(self, method: str = "verified", baseline: str = "1spp") -> float:
        """L2 ratio; a failure or a non-finite output ranks as infinitely bad."""
        if not self.measured or method not in self.l2 or self.nonfinite.get(method, 0):
            return math.inf
        return self.l2[method] / max(self.l2[baseline], 1e-12)


@dataclass(frozen=True)
class CorpusResult:
    suite: str  # "corpus" or the directory given
    device: str
    options: CorpusOptions
    rows: tuple[CorpusRow, ...]
    seconds: float


def shader_files(directory: Path) -> list[Path]:
    """Every shader file under `directory`, recursively, in path order."""
    return sorted(p for p in directory.rglob("*") if p.is_file() and p.suffix in SHADER_SUFFIXES)


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def _sources(program: Program, options: CorpusOptions, textures: Mapping[str, np.ndarray],
             cache: GroundTruthCache) -> tuple[dict[str, str], VerifiedResult]:
    """Every candidate method's GLSL (shade_bl form) and the verification's result."""
    verified = verified_compile(program, CompileOptions(as_shade=True), options.verify,
                                textures=textures, cache=cache)
    sources = {"verified": verified.result.glsl, "unverified": verified.unverified.glsl}
    if options.tune_s is not None:
        # the tune searches the rules the verified compile chose from: with the sampled rule
        # where verification's second pass kept it (search/residue.py)
        tuned = tune(program, TuneOptions(budget_s=options.tune_s, resolution=options.resolution,
                                          gt_spp=options.gt_spp, gt_seed=GROUND_TRUTH_SEED,
                                          rewrite=RewriteOptions(sampled=verified.sampled_pass)),
                     textures=textures, cache=cache)
        sources["tuned"] = tuned.glsl
    return sources, verified


def _measure(program: Program, options: CorpusOptions, ctx: moderngl.Context,
             cache: GroundTruthCache) -> dict[str, object]:
    """The row's measured fields for a shader that loaded."""
    textures = stand_in_textures(program, None)
    original = emit_program(program, EmitOptions(as_kind="shade"))
    size = (options.resolution, options.resolution)
    base = Renderer(original, size, textures=textures, ctx=ctx)
    views = SCENE.views(options.views)
    truth, other = ([ground_truth(base, v, options.gt_spp, seed, SIGMA, cache) for v in views]
                    for seed in (GROUND_TRUTH_SEED, GROUND_TRUTH_SEED + 1))
    sources, verified = _sources(program, options, textures, cache)
    sixteen = Sampling("gaussian", BASELINE_SPP, BASELINE_SEED)
    images = {"1spp": [base.render(v, Sampling()) for v in views],
              "16spp": [base.render(v, sixteen) for v in views]}
    for method, glsl in sources.items():
        renderer = Renderer(glsl, size, textures=textures, ctx=ctx)
        images[method] = [renderer.render(v, Sampling()) for v in views]
    replaced = [s for s in verified.sites if s.chosen]
    return {
        "l2": {m: score(imgs, truth).l2 for m, imgs in images.items()},
        "nonfinite": {m: nonfinite_pixels(imgs) for m, imgs in images.items()},
        "noise_floor": noise_floor(truth, other), "sites": len(replaced),
        "dropped": tuple(s.index for s in replaced if not s.kept),
        "fell_back": bool(verified.verdict and verified.verdict.fell_back),
        "verify_note": verified.skipped or "",
        "cost": method_costs(original, sources, {"1spp": 1, "16spp": BASELINE_SPP}),
    }


def measure_file(path: Path, name: str, options: CorpusOptions, *, ctx: moderngl.Context,
                 cache: GroundTruthCache) -> CorpusRow:
    """One shader file as a row: measured, or the status and first line of what stopped it."""
    start = time.monotonic()
    try:
        program = load_shader(path)
    except BandlimitError as exc:
        return CorpusRow(name, "diagnostic", _first_line(exc), seconds=time.monotonic() - start)
    except Exception as exc:  # noqa: BLE001 -- a front-end bug is a measurement: record it, go on
        return CorpusRow(name, "crash", f"{type(exc).__name__}: {_first_line(exc)}",
                         seconds=time.monotonic() - start)
    try:
        fields = _measure(program, options, ctx, cache)
    except (BandlimitError, ShaderCompileError) as exc:
        return CorpusRow(name, "render error", _first_line(exc), seconds=time.monotonic() - start)
    except Exception as exc:  # noqa: BLE001 -- a compiler or renderer bug: a row, not an abort
        return CorpusRow(name, "crash", f"{type(exc).__name__}: {_first_line(exc)}",
                         seconds=time.monotonic() - start)
    seconds = time.monotonic() - start
    return CorpusRow(name, "ok", seconds=seconds, **fields)  # type: ignore[arg-type]


def resolve_suite(suite: str) -> Path:
    """`corpus` → the repository's real-world corpus; anything else is a directory."""
    directory = CORPUS_DIR if suite == "corpus" else Path(suite)
    if not directory.is_dir():
        from bandlimit.diagnostics import Diagnostic

        hint = ("--suite corpus reads tests/corpus/realworld from a source checkout"
                if suite == "corpus" else "give a, b, all, corpus or a directory of shaders")
        raise BandlimitError([Diagnostic(f"no directory {directory}", path="--suite", hint=hint)])
    return directory


def _measure_job(job: tuple[Path, str, CorpusOptions]) -> CorpusRow:
    """`measure_file` in a worker process (`pool.run_jobs`): its own GL context and cache."""
    path, name, options = job
    return measure_file(path, name, options, ctx=gl_context(), cache=GroundTruthCache())


def run_corpus(suite: str, options: CorpusOptions = CorpusOptions(), *,
               only: tuple[str, ...] = (), events: Events = lambda s: None,
               cache: GroundTruthCache | None = None, placement: Placement = SERIAL
               ) -> CorpusResult:
    """Every shader file of the suite (or those whose name or stem is in `only`), in this
    process or where `placement` says (rows in path order either way)."""
    directory = resolve_suite(suite)
    start = time.monotonic()
    ctx = gl_context()
    cache = cache or GroundTruthCache()
    jobs = []
    for path in shader_files(directory):
        name = path.relative_to(directory).with_suffix("").as_posix()
        if not only or name in only or path.stem in only:
            jobs.append((path, name, options))
    rows: list[CorpusRow | None] = [None] * len(jobs)
    results = (((i, measure_file(*job, ctx=ctx, cache=cache)) for i, job in enumerate(jobs))
               if placement == SERIAL else run_jobs(_measure_job, jobs, placement))
    for done, (index, outcome) in enumerate(results, 1):
        name = jobs[index][1]
        r = (outcome if isinstance(outcome, CorpusRow)
             else CorpusRow(name, "crash", _first_line(outcome)))
        rows[index] = r
        detail = (" ".join(f"{m} {v:.4f}" for m, v in r.l2.items()) if r.measured
                  else f"{r.status}: {r.error}")
        prefix = f"[{done}/{len(jobs)}] " if placement != SERIAL else ""
        events(f"{prefix}{name}: {detail} ({r.seconds:.1f} s)")
    return CorpusResult(suite, device_name(ctx), options, tuple(r for r in rows if r),
                        time.monotonic() - start)
