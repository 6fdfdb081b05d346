"""Time the GLSL front end (+ lowering, + emit when the back end is present) on a ~300-line shader.

Usage: .venv/bin/python scripts/bench_frontend.py [SHADER] [--repeat N]
Without SHADER a deterministic 300-line procedural shader is generated (hashes, value noise,
fBm loops, SDF shapes with structs, a palette const array, rotations, branches). Prints the
median time of each stage; the target for the total is under 0.5 s.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from bandlimit.front.glsl import parse_shader  # noqa: E402
from bandlimit.ir import topological  # noqa: E402

HEADER = """#version 330
// generated benchmark shader: a layered procedural pattern
uniform float u_time;
const float PI = 3.14159265;
const vec3 PALETTE[4] = vec3[4](vec3(0.9, 0.8, 0.6), vec3(0.2, 0.4, 0.7), vec3(0.8, 0.3, 0.2),
                                vec3(0.1, 0.6, 0.3));
struct Shape { float d; vec3 color; };

float hash(vec2 p) {
    p = fract(p * vec2(123.34, 456.21));
    p += dot(p, p + 45.32);
    return fract(p.x * p.y);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

mat2 rot(float a) {
    float c = cos(a), s = sin(a);
    return mat2(c, s, -s, c);
}

Shape closer(Shape a, Shape b) {
    if (a.d < b.d) return a;
    return b;
}
"""

LAYER = """
float fbm{k}(vec2 p) {{
    float sum = 0.0;
    float amp = 0.5;
    for (int i = 0; i < {octaves}; i++) {{
        sum += amp * noise(p);
        p = rot(0.5 + float(i) * 0.1) * p * 2.03 + vec2({k}.0, 1.7);
        amp *= 0.5;
    }}
    return sum;
}}

Shape layer{k}(vec2 p) {{
    vec2 q = p * {scale};
    vec2 cell = floor(q);
    vec2 f = fract(q) - 0.5;
    float r = 0.2 + 0.2 * hash(cell + {k}.0);
    float d = length(f) - r;
    if (hash(cell) > 0.5) {{
        d = max(abs(f.x), abs(f.y)) - r;
    }} else {{
        d = min(d, abs(f.x + f.y) - 0.05);
    }}
    int idx = int(hash(cell * 1.3) * 3.99);
    vec3 col = PALETTE[idx] * (0.6 + 0.4 * fbm{k}(q));
    return Shape(d, col);
}}
"""

FOOTER = """
vec3 shade(vec2 p) {{
    Shape s = Shape(1e9, vec3(0.0));
{calls}
    float edge = smoothstep(0.0, 0.02, s.d);
    vec3 bg = vec3(0.05) + 0.1 * fbm0(p);
    vec3 col = mix(s.color, bg, edge);
    col *= 0.8 + 0.2 * sin(PI * p.x + u_time);
    return clamp(col, 0.0, 1.0);
}}
"""


def generated_shader(layers: int = 9) -> str:
    parts = [HEADER]
    for k in range(layers):
        parts.append(LAYER.format(k=k, octaves=3 + k % 3, scale=f"{2.0 + k:.1f}"))
    calls = "\n".join(f"    s = closer(s, layer{k}(p + vec2({k}.0 * 0.37)));" for k in range(layers))
    parts.append(FOOTER.format(calls=calls))
    return "".join(parts)


def _median(fn: object, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()  # type: ignore[operator]
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("shader", nargs="?", help="a GLSL file (default: the generated shader)")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    text = Path(args.shader).read_text() if args.shader else generated_shader()
    lines = text.count("\n") + 1
    parse_time, program = _median(lambda: parse_shader(text, args.shader or "bench.glsl"), args.repeat)
    nodes = len(topological(program.result))  # type: ignore[attr-defined]
    print(f"shader: {lines} lines, IR: {nodes} nodes")
    print(f"front end + lowering (incl. glslang validation): {parse_time * 1000:.1f} ms")
    total = parse_time
    try:
        from bandlimit.back.glsl import emit_program
    except ImportError:
        print("emit: back end not available")
    else:
        emit_time, out = _median(lambda: emit_program(program), args.repeat)
        print(f"emit: {emit_time * 1000:.1f} ms ({str(out).count(chr(10))} lines)")
        total += emit_time
    print(f"total: {total * 1000:.1f} ms (target < 500 ms): {'ok' if total < 0.5 else 'TOO SLOW'}")
    return 0 if total < 0.5 else 1


if __name__ == "__main__":
    sys.exit(main())
