"""The compiler configurations the bench compares, and the budgets of a run.

- `ours`: the default rewrite (jacobian footprint, covariance, composite patterns, texture,
  Gabor and lattice-noise sites, hash-aware sites).
- `dorn2015`: the paper's method on our compiler — Table 1 rules only (plus the paper's own
  texture and Gabor-noise nodes, §5), the `paper` footprint (axis-aligned widths, static
  dataflow spacing), its `fract3` (tent) variant, φ-merges as sites, no covariance, no
  composite patterns, no lattice-noise attenuation, nothing hash-aware; tuned by GA +
  Nelder–Mead like ours.
- `adhoc`: only `step` replaced, by `smoothstep(−f, f, x − e)` with `f = fwidth(x − e)`, the
  hand-written idiom the paper cites; untuned.

Budgets. The full run (`bandlimit.defaults`: 256², 2048-spp ground truths, 20 timed frames
at 1024²) gives each tune `tune_s` seconds scaled by the shader's site count (`tune_budget`):
exhaustive genomes finish early, so small shaders cost seconds and the budget goes to the
large ones. The sum is planned to fit in 90 minutes on a 2-core llvmpipe machine
(docs/bench.md has the measured split). `--quick` renders 64², 256-spp ground truths, 5
frames at 128², 3-second tunes. `max_cost` / `max_cost_16spp` bound ours' tune by static cost
(the error–cost search, docs/search.md); dorn2015's tune is never bounded.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from bandlimit import defaults
from bandlimit.render.scene import GeometryName
from bandlimit.rewrite.options import RewriteOptions

CONFIGS: Mapping[str, RewriteOptions] = MappingProxyType({
    "ours": RewriteOptions(),
    "dorn2015": RewriteOptions(footprint="paper", table1_only=True, covariance=False,
                               patterns=False, fract="tent", noise=False, hashes=False),
    "adhoc": RewriteOptions(adhoc=True),
})


@dataclass(frozen=True)
class BenchOptions:
    suite: str = "a"
    shaders: tuple[str, ...] = ()  # a subset of the suite (empty: all of it)
    resolution: int = defaults.RESOLUTION
    gt_spp: int = defaults.GROUND_TRUTH_SPP
    frames: int = defaults.TIMING_FRAMES
    timing_resolution: int = defaults.TIMING_RESOLUTION
    tune_s: float = defaults.BENCH_TUNE_S  # per tune of a shader with `reference_sites` sites
    reference_sites: int = 16
    max_tune_s: float = 200.0
    simplex_restarts: int = defaults.SIMPLEX_RESTARTS
    population: int = defaults.POPULATION
    generations: int = defaults.GENERATIONS
    restarts: int = defaults.RESTARTS
    seed: int = 0
    figures: bool = True
    geometry: GeometryName = "plane"  # the scene's surface (`render.scene.scene_for`)
    # the error–cost search's bound on ours' tune (`--max-cost`, `--max-cost-16spp`; None: off)
    max_cost: float | None = None
    max_cost_16spp: float | None = None

    @staticmethod
    def quick(suite: str = "a", shaders: tuple[str, ...] = (),
              geometry: GeometryName = "plane") -> BenchOptions:
        return BenchOptions(suite=suite, shaders=shaders, resolution=64, gt_spp=256, frames=5,
                            timing_resolution=128, tune_s=3.0, max_tune_s=3.0,
                            simplex_restarts=4, population=20, generations=4, restarts=1,
                            geometry=geometry)

    def tune_budget(self, sites: int) -> float:
        """Seconds for one tune of a shader with `sites` candidate sites."""
        scaled = self.tune_s * max(sites, 1) / self.reference_sites
        return float(min(max(scaled, min(self.tune_s, 10.0)), self.max_tune_s))
