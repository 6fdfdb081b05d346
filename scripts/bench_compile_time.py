"""Compile time against shader size: an N-term sum and an N-octave value-noise fBm.

Usage: .venv/bin/python scripts/bench_compile_time.py [--sum 250,500,...] [--fbm 64,128,...]
                                                      [--repeat 3] [--profile SHADER:N]

Each shader is compiled with `compile_shader` defaults (front end, analyses, rewrite, emit).
Start-up (imports, the first tree-sitter parse, the first glslang run, helper files) is paid
once by a warm-up compile of a tiny shader, so the table reports the compile call alone: the
minimum over `--repeat` runs (the machine is shared; the minimum is the least disturbed run),
that time divided by N, and the least CPU time of this process (less sensitive to other load;
the glslang validation runs in a child process and is not in it). `--profile sum:4000` prints
a cProfile of one compile instead.
Compile time should grow linearly; docs/compiler.md ("Compile time") holds a copy of the table.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from bandlimit.compiler import compile_shader  # noqa: E402

TINY = "vec3 shade(vec2 p) { return vec3(fract(p.x * 3.0)); }\n"


def sum_shader(n: int) -> str:
    """`float s = fract(p.x*k_0) + fract(p.y*k_1) + ...`: N `fract` sites, each factor different."""
    terms = [f"fract(p.{'xy'[i % 2]} * {1.0 + 0.01 * i:.2f})" for i in range(n)]
    body = "\n        + ".join(terms)
    tail = f"    return vec3(s / {float(n):.1f});\n}}\n"
    return f"vec3 shade(vec2 p) {{\n    float s = {body};\n{tail}"


def accumulate_shader(n: int) -> str:
    """The same N terms as `sum_shader`, added one statement at a time (`s += fract(...)`): N SSA
    values share the name `s`, which the back end's Namer must tell apart (`s`, `s_1`, ...)."""
    lines = [f"    s += fract(p.{'xy'[i % 2]} * {1.0 + 0.01 * i:.2f});" for i in range(n)]
    body = "\n".join(lines)
    tail = f"    return vec3(s / {float(n):.1f});\n}}\n"
    return f"vec3 shade(vec2 p) {{\n    float s = 0.0;\n{body}\n{tail}"


def fbm_shader(octaves: int) -> str:
    """Value noise summed over `octaves` octaves in a loop with a constant bound (unrolled by the
    front end). The per-octave scale is 1.01 rather than 2: 512 octaves stay in float range."""
    return f"""float hash(vec2 c) {{
    return fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453);
}}

float vnoise(vec2 q) {{
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}}

vec3 shade(vec2 p) {{
    float sum = 0.0;
    float amp = 0.5;
    for (int i = 0; i < {octaves}; i++) {{
        sum += amp * vnoise(p);
        p = mat2(0.8, 0.6, -0.6, 0.8) * p * 1.01 + vec2(1.7, 9.2);
        amp *= 0.99;
    }}
    return vec3(sum);
}}
"""


SHADERS = {"sum": sum_shader, "accumulate": accumulate_shader, "fbm": fbm_shader}


def time_compile(source: str, repeat: int) -> tuple[float, float]:
    """The least wall-clock and the least CPU time (this process: glslang's run not counted)
    of `repeat` compiles."""
    wall = cpu = float("inf")
    for _ in range(repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        compile_shader(source, "bench.glsl")
        wall = min(wall, time.perf_counter() - start)
        cpu = min(cpu, time.process_time() - start_cpu)
    return wall, cpu


def profile(spec: str) -> None:
    name, n = spec.split(":")
    source = SHADERS[name](int(n))
    prof = cProfile.Profile(builtins=False)
    prof.runcall(compile_shader, source, "bench.glsl")
    pstats.Stats(prof).sort_stats("cumulative").print_stats(45)
    pstats.Stats(prof).sort_stats("tottime").print_stats(25)


def _sizes(text: str) -> list[int]:
    return [int(s) for s in text.split(",") if s]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sum", default="250,500,1000,2000,4000", help="term counts of the sum shader")
    ap.add_argument("--accumulate", default="250,500,1000,2000,4000",
                    help="statement counts of the `s += ...` shader")
    ap.add_argument("--fbm", default="64,128,256,512", help="octave counts of the fBm shader")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--profile", metavar="SHADER:N", help="cProfile one compile (e.g. fbm:512)")
    args = ap.parse_args()
    start = time.perf_counter()
    compile_shader(TINY, "tiny.glsl")
    startup = time.perf_counter() - start
    if args.profile:
        profile(args.profile)
        return 0
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"start-up (first compile of a tiny shader): {startup:.2f} s; load average {load}")
    print("| shader | N | seconds | ms per term | CPU seconds |")
    print("|---|---:|---:|---:|---:|")
    for name, sizes in (("sum", _sizes(args.sum)), ("accumulate", _sizes(args.accumulate)),
                        ("fbm", _sizes(args.fbm))):
        for n in sizes:
            wall, cpu = time_compile(SHADERS[name](n), args.repeat)
            print(f"| {name} | {n} | {wall:.2f} | {1000 * wall / n:.2f} | {cpu:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
