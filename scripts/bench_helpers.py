"""Cost of every band-limited helper relative to the plain built-in, and the fract variants' accuracy.

Usage: .venv/bin/python scripts/bench_helpers.py [--size 128] [--calls 32] [--frames 21]
                                                 [--only NAME ...] [--accuracy]

Cost: for each rule with a helper, two full-screen draws of `size`² pixels, each pixel
evaluating `calls` times either the helper (float instantiation) or the rule's plain GLSL
pattern (the built-in, e.g. `floor(x)`, or the composite, e.g. `step(fract(x), c)`), on
arguments that change every call (so nothing is hoisted out of the loop) with x spread over
[-4, 4] and w log-spread over [1e-3, 1] down the image. Frames are timed round-robin
(`render.timing`: wall clock around `finish()` on llvmpipe), median of `frames`; the ratio
includes the loop's own work in both, so it is what a replacement costs in a shader that does
nothing else. Prints a markdown table (docs/builtins.md holds a copy).

`--accuracy` prints, instead, one table per paper variant of fract (fract1-3): its max and
mean |error| against the exact Gaussian fract per w, from the numpy references (the error
tables of docs/builtins.md).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from bandlimit.back.glsl.helper_library import helper_source  # noqa: E402
from bandlimit.render.context import device_name, gl_context  # noqa: E402
from bandlimit.render.quad import compile_quad, draw, float_target  # noqa: E402
from bandlimit.render.timing import time_methods  # noqa: E402
from bandlimit.rewrite import periodic_forms as pf  # noqa: E402
from bandlimit.rewrite.rules import RULES, Rule, rule  # noqa: E402


def _loop_shader(expr: str, params: dict[str, str], helpers: str, calls: int, size: int) -> str:
    """A fragment shader summing `expr` over `calls` argument sets; `params` binds its names."""
    body = re.sub(r"\b(" + "|".join(map(re.escape, params)) + r")\b", lambda m: params[m.group(1)], expr)
    return (f"#version 330\nout vec4 bl_out;\n{helpers}\n"
            "void main() {\n"
            f"    vec2 q = gl_FragCoord.xy / {float(size):.1f};\n"
            "    float x0 = 8.0 * q.x - 4.0;\n"
            "    float w0 = exp2(-10.0 + 10.0 * q.y);\n"
            "    float acc = 0.0;\n"
            f"    for (int i = 0; i < {calls}; ++i) {{\n"
            "        float fi = float(i);\n"
            "        float x = x0 + 0.173 * fi;\n"
            "        float w = w0 * (1.0 + 0.01 * fi);\n"
            f"        acc += {body};\n"
            "    }\n"
            "    bl_out = vec4(acc);\n}\n")


def _bindings(r: Rule) -> dict[str, str]:
    """GLSL for each parameter: the smooth one is `x`; the others take the rule's middle sample."""
    values = iter(r.samples[len(r.samples) // 2])
    return {p: ("x" if i == r.smooth_arg else f"{next(values):.4f}") for i, p in enumerate(r.params)}


def plain_expression(r: Rule) -> str:
    return r.pattern.split("; ")[0]


def helper_call(r: Rule) -> str:
    assert r.helper is not None
    return f"{r.helper}({', '.join(r.params)}, w)"


def bench(size: int, calls: int, frames: int, only: list[str]) -> list[tuple[Rule, float, float]]:
    ctx = gl_context()
    target = float_target(size, size, ctx)
    chosen = [r for r in RULES if r.helper and (not only or r.name in only)]
    runs = {}
    for r in chosen:
        binds = _bindings(r)
        for kind, expr, helpers in (("plain", plain_expression(r), ""),
                                    ("helper", helper_call(r), helper_source([r.helper]))):
            quad = compile_quad(_loop_shader(expr, binds | {"w": "w"}, helpers, calls, size), ctx)
            runs[(r.name, kind)] = (lambda q=quad: draw(q, target))
    named = {f"{k[0]}:{k[1]}": run for k, run in runs.items()}
    timings = time_methods(named, frames=frames, ctx=ctx)
    return [(r, timings[f"{r.name}:plain"].median_ms, timings[f"{r.name}:helper"].median_ms) for r in chosen]


def cost_table(rows: list[tuple[Rule, float, float]], size: int, calls: int, frames: int) -> str:
    lines = [f"Device: {device_name()}; {size}×{size} pixels, {calls} calls per pixel, "
             f"median of {frames} frames.", "",
             "| rule | plain GLSL | plain (ms) | helper (ms) | cost (helper / plain) |",
             "|---|---|---:|---:|---:|"]
    for r, plain, helper in rows:
        lines.append(f"| {r.name} | `{plain_expression(r)}` | {plain:.2f} | {helper:.2f} | {helper / plain:.1f} |")
    return "\n".join(lines)


ACCURACY_W = (1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0)
VARIANTS = ("fract_fourier", "fract_box", "fract_tent")


def accuracy_tables() -> str:
    """Per variant: max and mean |variant − exact Gaussian fract| over a period, per w."""
    x = (np.arange(100000) + 0.5) / 100000.0
    out = []
    for name in VARIANTS:
        fourier = name == "fract_fourier"
        lines = [f"**{name}**", "", "| w | max abs error | mean abs error |" + (" terms N |" if fourier else ""),
                 "|---:|---:|---:|" + ("---:|" if fourier else "")]
        for w in ACCURACY_W:
            err = np.abs(rule(name).reference(x, w) - pf.fract(x, w))
            terms = f" {int(pf.fourier_terms(w))} |" if fourier else ""
            lines.append(f"| {w:g} | {err.max():.1e} | {err.mean():.1e} |{terms}")
        out.append("\n".join(lines))
    return "\n\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--calls", type=int, default=32)
    ap.add_argument("--frames", type=int, default=21)
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--accuracy", action="store_true")
    args = ap.parse_args()
    if args.accuracy:
        print(accuracy_tables())
        return
    rows = bench(args.size, args.calls, args.frames, args.only)
    print(cost_table(rows, args.size, args.calls, args.frames))


if __name__ == "__main__":
    main()
