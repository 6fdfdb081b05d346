"""Time `compile`'s verification and measure what it changes (docs/compiler.md, "Verification").

    PYTHONPATH=src .venv/bin/python scripts/verify_times.py [--unseen-spp 512] [SHADER ...]

For each shader (default: every built-in and a few corpus shaders): the candidate sites, how
many verification kept, the sets rendered, the verification time with an empty ground-truth
cache (what a first compile pays) and with a warm one, and the L2 of the original at 1 spp,
the unverified output and the verified output — on the verification views, and on views
verification never renders (the scene's validation views at 256² and three other tilts and
heights, against a `--unseen-spp` ground truth). Prints a markdown table.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, compile_program
from bandlimit.front.glsl import load_shader
from bandlimit.ir.program import Program
from bandlimit.render.context import device_name
from bandlimit.render.groundtruth import GroundTruthCache, ground_truth
from bandlimit.render.sampling import Renderer
from bandlimit.render.scene import SCENE, View
from bandlimit.search.objective import clamped, view_error
from bandlimit.search.verify import VerifiedResult, stand_in_textures, verified_compile
from bandlimit.shaders import builtin_names, builtin_path
from bandlimit.textures import textures_for

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ["bos_noise", "bos_shapes", "hex_grid", "polar_flower", "truchet", "voronoi",
          "value_noise_fbm"]
UNSEEN = SCENE.views("validation") + (View(yaw_deg=63.0, height=6.0, pitch_deg=35.0),
                                      View(yaw_deg=100.0, height=2.5, pitch_deg=55.0),
                                      View(yaw_deg=200.0, height=30.0, pitch_deg=22.5))


def _path(name: str) -> Path:
    found = builtin_path(name)
    return found if found is not None else ROOT / "tests" / "corpus" / "valid" / f"{name}.glsl"


def _unseen(program: Program, textures: dict[str, np.ndarray], sites: dict[str, tuple[int, ...]],
            spp: int) -> dict[str, float]:
    """Mean L2 over the unseen views: the original at 1 spp and the output with each site set."""
    original = Renderer(emit_program(program, EmitOptions(as_kind="shade")), 256, textures=textures)
    truth = [clamped(np.nan_to_num(ground_truth(original, v, spp))) for v in UNSEEN]
    renderers = {"1spp": original}
    for name, chosen in sites.items():
        glsl = compile_program(program, CompileOptions(sites=chosen, as_shade=True)).glsl
        renderers[name] = Renderer(glsl, 256, textures=textures)
    return {name: float(np.mean([view_error(np.nan_to_num(r.render(v)), t)
                                 for v, t in zip(UNSEEN, truth, strict=True)]))
            for name, r in renderers.items()}


def _row(name: str, cold: VerifiedResult, warm_s: float, unseen: dict[str, float] | None) -> str:
    d = cold.verdict
    if d is None:
        return f"| {name} | {len(cold.sites)} | - | - | - | - | {cold.skipped} | | | |"
    kept = sum(s.kept for s in cold.sites)
    cells = [name, str(len(cold.sites)), str(kept), str(d.renders),
             f"{cold.timings['verify']:.2f}", f"{warm_s:.2f}",
             f"{d.original.l2:.4f} / {d.compiled.l2:.4f} / {d.output.l2:.4f}"]
    if unseen is not None:
        cells.append(f"{unseen['1spp']:.4f} / {unseen['compiled']:.4f} / {unseen['verified']:.4f}")
        cells.append(f"{unseen['verified'] / max(unseen['1spp'], 1e-9):.3f}")
    cells.append("original" if d.fell_back else "")
    return "| " + " | ".join(cells) + " |"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("shaders", nargs="*",
                        help="built-in or corpus names (default: every built-in, a few corpus shaders)")
    parser.add_argument("--unseen-spp", type=int, default=512, help="0 skips the unseen views")
    args = parser.parse_args()
    names = args.shaders or [n for n in builtin_names() if n != "checker"] + CORPUS
    print(f"{device_name()}; load average {os.getloadavg()[0]:.1f} at the start\n")
    head = ["shader", "sites", "kept", "renders", "verify s (cold)", "verify s (warm)",
            "L2 verification views: 1 spp / compiled / verified"]
    if args.unseen_spp:
        head += ["L2 unseen views: 1 spp / compiled / verified", "verified / 1 spp"]
    print("| " + " | ".join(head + ["output"]) + " |")
    print("|" + "---|" * (len(head) + 1))
    for name in names:
        program = load_shader(_path(name))
        textures = stand_in_textures(program, textures_for(name))
        with tempfile.TemporaryDirectory() as empty:
            cache = GroundTruthCache(empty)
            cold = verified_compile(program, textures=textures, cache=cache)
            warm = verified_compile(program, textures=textures, cache=cache).timings.get("verify", 0.0)
        unseen = None
        if args.unseen_spp and cold.verdict is not None:
            sites = {"compiled": tuple(s.index for s in cold.sites if s.chosen),
                     "verified": tuple(s.index for s in cold.sites if s.kept)}
            unseen = _unseen(program, textures, sites, args.unseen_spp)
        print(_row(name, cold, warm, unseen), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
