"""Compare compiler configurations on the compile issue's shaders with the eval protocol.

    .venv/bin/python scripts/compare_compile.py [--res 256] [--gt-spp 2048] [--views train]

For each shader: L2 of 1 spp, 16 Gaussian spp, and the `compile` output under each footprint
model and `fract` variant (plus ablations of the composition improvements), and run-time ratios
against 16 spp measured in the same run. Prints a markdown table (docs/compiler.md holds one).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace

from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.render.context import device_name
from bandlimit.render.evaluate import evaluate
from bandlimit.sources import shade_source
from bandlimit.rewrite.bandlimit import RewriteOptions
from bandlimit.shaders import builtin_path

SHADERS = ["step", "ridges", "pulse", "checker1", "checker2", "circles1"]
BASE = RewriteOptions()
CONFIGS: dict[str, RewriteOptions] = {
    "jacobian": BASE,
    "paper": replace(BASE, footprint="paper"),
    "fourier": replace(BASE, fract="fourier"),
    "box": replace(BASE, fract="box"),
    "tent": replace(BASE, fract="tent"),
    "no covariance": replace(BASE, covariance=False),
    "no patterns": replace(BASE, patterns=False),
    "no moments": replace(BASE, moments=False),
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--res", type=int, default=256)
    parser.add_argument("--gt-spp", type=int, default=2048)
    parser.add_argument("--views", default="train")
    parser.add_argument("--shaders", default=",".join(SHADERS))
    args = parser.parse_args()
    names = args.shaders.split(",")
    l2_rows, time_rows = [], []
    for name in names:
        path = builtin_path(name)
        program = load_shader(path)
        original = shade_source(path)
        l2 = {}
        times = {}
        base = None
        for label, options in CONFIGS.items():
            compiled = compile_program(program, CompileOptions(rewrite=options, as_shade=True)).glsl
            result = evaluate(original, compiled, views=args.views, resolution=args.res,
                              gt_spp=args.gt_spp, progress=False)
            base = base or result
            l2[label] = result.methods["bandlimited"].l2
            times[label] = result.shading_ratio("bandlimited", "16spp")
            print(f"{name:9} {label:14} L2 {l2[label]:.4f}  ratio {l2[label] / result.methods['16spp'].l2:.3f}"
                  f"  net time/16spp {times[label]:.3f}  raw {result.time_ratio('bandlimited', '16spp'):.3f}",
                  file=sys.stderr, flush=True)
        m = base.methods
        l2_rows.append(f"| {name} | {m['1spp'].l2:.4f} | {m['16spp'].l2:.4f} | "
                       + " | ".join(f"{l2[c]:.4f} ({l2[c] / m['16spp'].l2:.2f})" for c in CONFIGS) + " |")
        time_rows.append(f"| {name} | " + " | ".join(f"{times[c]:.2f}" for c in CONFIGS) + " |")
    head = " | ".join(CONFIGS)
    print(f"Device: {device_name()}; {args.res}², {args.views} views, {args.gt_spp}-spp ground truth.\n")
    print(f"L2 (ratio to 16 spp)\n\n| shader | 1 spp | 16 spp | {head} |")
    print("|" + "---|" * (3 + len(CONFIGS)))
    print("\n".join(l2_rows))
    print(f"\nShading time / 16 spp (frame time less the harness's, 1024²)\n\n| shader | {head} |")
    print("|" + "---|" * (1 + len(CONFIGS)))
    print("\n".join(time_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
