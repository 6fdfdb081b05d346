"""Measure motion blur (`compile --shutter T`) against time-supersampled ground truth
(docs/compiler.md, "Motion blur").

    PYTHONPATH=src .venv/bin/python scripts/measure_shutter.py [--res 96] [--gt-spp 1024]

For each moving shader and shutter T: the ground truth samples space × time (Gaussian pixel
kernel × box over [t0 − T/2, t0 + T/2], t0 = 1.3), 1 spp is a still frame at t0, 16 spp are 16
space × time samples (i.i.d. Gaussian in space, stratified in time; and 4×4 stratified in
space), `shutter` is `compile --shutter T` (verified, as the CLI does) and `still` is plain
`compile` (no shutter: band-limited in space only) — both at 1 spp. L2 over the scene's five
training views (or one `--view`). Prints a markdown table; `--steps 1,2,3,4` prints instead the
L2 of the unverified output at each `--shutter-steps K`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bandlimit.back.glsl import EmitOptions, emit_program
from bandlimit.compiler import CompileOptions, RewriteOptions, compile_program
from bandlimit.front.glsl import parse_shader
from bandlimit.render.evaluate import evaluate
from bandlimit.render.sampling import time_uniform
from bandlimit.render.scene import SCENE, Scene, View
from bandlimit.search.verify import verified_compile

ROOT = Path(__file__).resolve().parents[1]
T0 = 1.3  # not 0: no phase of the motion is special

SCROLL = """// stripes of period 4 scrolling at 4 units (one period) per second
vec3 shade(vec2 p) {
    return vec3(step(0.5, fract(p.x * 0.25 + iTime)));
}
"""
ROTATE = """// a checker of 2-unit cells rotating about the origin at 0.5 rad/s
vec3 shade(vec2 p) {
    float a = iTime * 0.5;
    vec2 q = mat2(cos(a), sin(a), -sin(a), cos(a)) * p * 0.5;
    return vec3(mod(floor(q.x) + floor(q.y), 2.0));
}
"""
RIPPLE = """// rings of period 2π moving outwards at 6 rad/s
uniform float u_time;
vec3 shade(vec2 p) {
    float d = length(p - vec2(4.0, 4.0));
    return vec3(0.5 + 0.5 * sin(d - u_time * 6.0));
}
"""
SHADERS: dict[str, str] = {
    "scroll": SCROLL, "rotate": ROTATE, "ripple": RIPPLE,
    "polar_rays_atan": (ROOT / "tests/corpus/realworld/polar_rays_atan.glsl").read_text(),
    "shadertoy_plasma": (ROOT / "tests/corpus/valid/shadertoy_plasma.glsl").read_text(),
}
CASES: tuple[tuple[str, float], ...] = (
    ("scroll", 0.1), ("scroll", 0.3), ("rotate", 0.25), ("ripple", 0.25),
    ("polar_rays_atan", 0.5), ("shadertoy_plasma", 1.0))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--res", type=int, default=128)
    parser.add_argument("--gt-spp", type=int, default=1024)
    parser.add_argument("--view", metavar="YAW,HEIGHT,PITCH",
                        help="one view instead of the scene's five training views")
    parser.add_argument("--steps", metavar="K,K,...",
                        help="instead: L2 of the unverified `--shutter-steps K` output for each K")
    parser.add_argument("cases", nargs="*", help="NAME:T pairs (default: all)")
    args = parser.parse_args()
    scene = SCENE
    if args.view:
        yaw, height, pitch = (float(x) for x in args.view.split(","))
        view = View(yaw_deg=yaw, height=height, pitch_deg=pitch)
        scene = Scene(train=(view,), validation=(view,))
    cases = ([(c.split(":")[0], float(c.split(":")[1])) for c in args.cases]
             if args.cases else list(CASES))
    if args.steps:
        return sweep(cases, [int(k) for k in args.steps.split(",")], args.res, args.gt_spp, scene)
    print("| shader | T | 1 spp (still) | 16 spp | 16 strat | compile (no shutter) "
          "| compile --shutter | noise floor |")
    print("|---|---|---|---|---|---|---|---|")
    for name, shutter in cases:
        program = parse_shader(SHADERS[name], f"{name}.glsl")
        shade = emit_program(program, EmitOptions(as_kind="shade"))
        clock = time_uniform(shade)
        assert clock is not None, name
        still = verified_compile(program, CompileOptions()).glsl
        blurred = verified_compile(
            program, CompileOptions(rewrite=RewriteOptions(shutter=shutter))).glsl
        row = {}
        for label, candidate in (("still", still), ("shutter", blurred)):
            result = evaluate(shade, candidate, views="train", resolution=args.res,
                              gt_spp=args.gt_spp, uniforms={clock: T0}, shutter=shutter,
                              frames=3, timing_resolution=args.res, progress=False,
                              scene=scene)
            row[label] = result
        m = row["shutter"].methods
        print(f"| {name} | {shutter:g} | {m['1spp'].l2:.4f} | {m['16spp'].l2:.4f} "
              f"| {m['16spp_stratified'].l2:.4f} | {row['still'].methods['bandlimited'].l2:.4f} "
              f"| {m['bandlimited'].l2:.4f} | {row['shutter'].noise_floor:.4f} |", flush=True)
    print(f"\n{args.res}², {args.gt_spp}-spp space×time ground truth, t0 = {T0}, "
          f"device: {row['shutter'].device}", file=sys.stderr)
    return 0


def sweep(cases: list[tuple[str, float]], steps: list[int], res: int, gt_spp: int,
          scene: Scene) -> int:
    """One row per case: 16 spp and the unverified output at each `--shutter-steps K`."""
    print("| shader | T | 16 spp | " + " | ".join(f"K = {k}" for k in steps) + " | noise floor |")
    print("|---|---|---|" + "---|" * len(steps) + "---|")
    for name, shutter in cases:
        program = parse_shader(SHADERS[name], f"{name}.glsl")
        shade = emit_program(program, EmitOptions(as_kind="shade"))
        clock = time_uniform(shade)
        assert clock is not None, name
        l2s, result = [], None
        for k in steps:
            glsl = compile_program(program, CompileOptions(
                rewrite=RewriteOptions(shutter=shutter, shutter_steps=k))).glsl
            result = evaluate(shade, glsl, views="train", resolution=res, gt_spp=gt_spp,
                              uniforms={clock: T0}, shutter=shutter, frames=1,
                              timing_resolution=res, progress=False, scene=scene)
            l2s.append(result.methods["bandlimited"].l2)
        assert result is not None
        print(f"| {name} | {shutter:g} | {result.methods['16spp'].l2:.4f} | "
              + " | ".join(f"{x:.4f}" for x in l2s) + f" | {result.noise_floor:.4f} |",
              flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
