"""One source for every default the commands share (DESIGN §4, §5).

The CLI, `tune`, `eval`, `bench`, `report` and the renderer read these names instead of
restating the numbers; changing a default here changes it everywhere. This module imports
nothing from the package, so any layer may read it.
"""

from __future__ import annotations

from typing import Final

# --- the measurement protocol (DESIGN §4) ---------------------------------------------------
RESOLUTION: Final = 256  # image width and height in pixels
GROUND_TRUTH_SPP: Final = 2048  # Gaussian samples per pixel of a ground-truth image
BASELINE_SPP: Final = 16  # the supersampled baseline (the paper's "16x MSAA")
SIGMA: Final = 1.0  # the Gaussian pixel kernel's standard deviation, in pixels
TIMING_RESOLUTION: Final = 1024  # every method is timed at this size
TIMING_FRAMES: Final = 20  # timed frames after warm-up (median)
# Seeds: a baseline never shares samples with its references (the ground truth and, one seed
# up, the second ground truth whose distance to the first is the noise floor).
BASELINE_SEED: Final = 0
GROUND_TRUTH_SEED: Final = 1

# --- the search (DESIGN §5, the paper's defaults) -------------------------------------------
POPULATION: Final = 200
GENERATIONS: Final = 20
RESTARTS: Final = 10
SIMPLEX_RESTARTS: Final = 100
SIMPLEX_EVALUATIONS: Final = 200  # per Nelder–Mead restart
BENCH_TUNE_S: Final = 90.0  # `bench`: seconds per tune of a 16-site shader (scaled by sites)

# --- the sampled rule (rewrite/sampled.py; docs/builtins.md, "Sampled sites") ---------------
SAMPLES_MIN: Final = 2  # offsets a sampled site may average: the search's per-site choice
SAMPLES_MAX: Final = 8
SAMPLES_DEFAULT: Final = 8  # 0.83-1.5x 16 spp's L2 at about half its instructions
# --shutter: helpers per moving site, one per equal part of the shutter (analysis/time_kernel.py).
# 1 by default: K parts cost K helpers, and K = 3 made a rotating checker's static cost 2.5× that
# of 16-spp supersampling (docs/compiler.md, "Motion blur")
SHUTTER_STEPS: Final = 1
MAX_SHUTTER_STEPS: Final = 8
