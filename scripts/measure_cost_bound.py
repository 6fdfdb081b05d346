"""The error–cost search under `--max-cost-16spp 0.25` on the 19 shaders of issue 15's
acceptance (Suite A with checker1, Suite B): docs/search.md's measurement, one JSON line per
shader; a NAME that is no built-in is read as a GLSL file (the corpus: tests/corpus/...).
Usage: python scripts/measure_cost_bound.py [NAME | FILE ...] > out.jsonl"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.cost import shader_cost
from bandlimit.search.budget import CostBound
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, tune
from bandlimit.shaders import SUITE_A, SUITE_B, builtin_path
from bandlimit.textures import textures_for

names = sys.argv[1:] or [*SUITE_A, "checker1", *SUITE_B]
for name in names:
    start = time.monotonic()
    path = builtin_path(name) or Path(name)
    assert path.is_file(), name
    program = load_shader(path)
    r = tune(program, TuneOptions(
        GeneticOptions(population=20, generations=4, restarts=1), SimplexOptions(restarts=4),
        budget_s=30, resolution=64, gt_spp=256, cost=CostBound(max_cost_16spp=0.25)),
        textures=textures_for(name))
    cost = shader_cost(r.glsl)  # the written output, counted on its own
    supersampled = shader_cost(emit_program(program, EmitOptions(as_kind="shade")), 16).ops
    l2 = r.errors["tuned" if any(r.genome) else "none"].train  # the original where it fell back
    print(json.dumps({"shader": name, "genome": "".join(str(int(g)) for g in r.genome),
                      "l2": l2, "l2_16spp": r.errors["16spp"].train, "ops": cost.ops,
                      "bound": 0.25 * supersampled,
                      "seconds": round(time.monotonic() - start, 1)}), flush=True)
