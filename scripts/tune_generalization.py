"""Does a tune generalize? (issue 14, item 6; docs/search.md, "Tuning that generalizes").

For each shader, two tunes of the same budget: one fitted on the bench's own views (`SCENE`:
five yaws at one height and pitch, what `tune` fitted on before `training_scene`), one on
`training_scene()` (tilt and height varied). Both, the untuned `compile` and 16 spp are then
scored on views neither tune ever saw (`HELD_OUT`: other yaws, tilts, heights, a wider field of
view and another origin), and the fitted tune also on the bench's views, which it never saw.

    .venv/bin/python scripts/tune_generalization.py [--tune-s 15] [--resolution 64] [NAME ...]

Prints one row per shader and a summary: how often each tune is worse than the untuned compile
on the held-out views, and the worst ratio.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.defaults import BASELINE_SEED, BASELINE_SPP, GROUND_TRUTH_SEED, SIGMA
from bandlimit.front.glsl import load_shader
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.metrics import score
from bandlimit.render.sampling import Renderer, Sampling
from bandlimit.render.scene import SCENE, View
from bandlimit.search.genetic import GeneticOptions
from bandlimit.search.simplex import SimplexOptions
from bandlimit.search.tune import TuneOptions, tune
from bandlimit.shaders import SUITE_A, SUITE_B, builtin_path
from bandlimit.textures import textures_for

# Used by neither tune: yaws 28 + 72k, its own tilts and heights, fov 50°, another origin.
HELD_OUT = tuple(View(yaw_deg=28.0 + 72.0 * k, height=h, pitch_deg=e, fov_deg=50.0,
                      origin=(1.1, -0.7))
                 for k, (h, e) in enumerate(((10.0, 28.0), (18.0, 35.0), (6.0, 55.0),
                                             (30.0, 27.0), (14.0, 44.0))))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("names", nargs="*")
    ap.add_argument("--tune-s", type=float, default=15.0)
    ap.add_argument("--resolution", type=int, default=64)
    ap.add_argument("--gt-spp", type=int, default=256)
    ap.add_argument("--json", help="write the rows here")
    args = ap.parse_args()
    names = args.names or [*SUITE_A, "checker1", *SUITE_B]
    cache = GroundTruthCache()
    size = (args.resolution, args.resolution)
    rows = []
    print("shader  compile  tuned_on_SCENE  tuned_varied  16spp   (held-out L2)  varied on SCENE")
    for name in names:
        path = builtin_path(name)
        assert path is not None, name
        program = load_shader(path)
        textures = dict(textures_for(name))
        original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), size,
                            textures=textures)
        truth = [ground_truth(original, v, args.gt_spp, GROUND_TRUTH_SEED, SIGMA, cache)
                 for v in HELD_OUT]
        bench_views = SCENE.views("all")
        bench_truth = [ground_truth(original, v, args.gt_spp, GROUND_TRUTH_SEED, SIGMA, cache)
                       for v in bench_views]

        def held_out(text: str, views: tuple[View, ...] = HELD_OUT,
                     refs: list[np.ndarray] = truth,
                     textures: dict[str, np.ndarray] = textures) -> float:
            r = Renderer(text, size, textures=textures)
            return score([r.render(v) for v in views], refs).l2

        options = TuneOptions(GeneticOptions(population=20, generations=4, restarts=1),
                              SimplexOptions(restarts=4), budget_s=args.tune_s,
                              resolution=args.resolution, gt_spp=args.gt_spp)
        compiled = compile_program(program, CompileOptions(as_shade=True)).glsl
        on_scene = tune(program, options, textures=textures, cache=cache, scene=SCENE).glsl
        varied = tune(program, options, textures=textures, cache=cache).glsl
        baseline = Sampling("gaussian", BASELINE_SPP, BASELINE_SEED)
        ss = score([original.render(v, baseline) for v in HELD_OUT], truth).l2
        row = {"shader": name, "compile": held_out(compiled), "tuned_on_scene": held_out(on_scene),
               "tuned_varied": held_out(varied), "16spp": ss,
               "varied_on_bench_views": held_out(varied, bench_views, bench_truth),
               "compile_on_bench_views": held_out(compiled, bench_views, bench_truth)}
        rows.append(row)
        print(f"{name:14s} {row['compile']:.4f}  {row['tuned_on_scene']:.4f}  "
              f"{row['tuned_varied']:.4f}  {ss:.4f}   {row['varied_on_bench_views']:.4f} "
              f"(compile {row['compile_on_bench_views']:.4f})", flush=True)
    for key in ("tuned_on_scene", "tuned_varied"):
        worse = [r for r in rows if r[key] > 1.02 * r["compile"]]
        worst = max(rows, key=lambda r: r[key] / max(r["compile"], 1e-9))
        below = sum(r[key] < r["16spp"] for r in rows)
        print(f"{key}: worse than compile (>2%) on {len(worse)}/{len(rows)} "
              f"({', '.join(r['shader'] for r in worse)}); worst {worst['shader']} "
              f"{worst[key] / worst['compile']:.2f} x compile; below 16 spp {below}/{len(rows)}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
