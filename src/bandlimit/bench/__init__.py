"""`bandlimit bench`: the paper's Table 2 on the built-in suites (DESIGN §6).

For each shader of a suite: lines and candidate sites; L2 error (training and validation
views) and frame time of 1 spp, 16 Gaussian spp, 16 stratified spp, supersampling at equal
time to ours, and four band-limited shaders — `adhoc` (the hand-written smoothstep/fwidth
idiom), `dorn2015` (the paper's method: Table 1 rules, its footprint and fract, tuned by
GA + Nelder–Mead), ours compiled (every site replaced) and ours tuned; tune times, the ground
truth's noise floor and the device. Written as a markdown table (Table 2's columns first),
JSON, and one figure per shader like the paper's Figure 6.

- `configs.py`: the three compiler configurations and the run's budgets (`BenchOptions`).
- `measure.py`: one shader, every method (`measure_shader`), and the suite (`run_bench`).
- `table.py`: the markdown table and the JSON document.
- `figure.py`: the per-shader figure (ground truth, 1 spp, 16 spp, ours, with error maps).
- `corpus.py`, `corpus_table.py`: `--suite corpus|DIR`, the compiler on shaders it was not
  written for (verified and unverified compile, tune, against 1 and 16 spp; docs/bench.md).
"""

from bandlimit.bench.configs import CONFIGS, BenchOptions
from bandlimit.bench.measure import BenchResult, ShaderResult, measure_shader, run_bench

__all__ = ["CONFIGS", "BenchOptions", "BenchResult", "ShaderResult", "measure_shader", "run_bench"]
