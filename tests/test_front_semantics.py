"""The lowered IR computes what the GPU computes: each snippet is rendered unmodified on
llvmpipe (through `wrap_user_source`) and its IR is evaluated at the same coordinates
(`tests/front/ir_eval.py`, which folds ops with the IR's own folding rules)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent / "front"))
from ir_eval import evaluate, gpu_image  # noqa: E402

from bandlimit.front.glsl import parse_shader  # noqa: E402
from bandlimit.ir import verify  # noqa: E402

N = 4  # a 4x4 image: p = (i + 0.5) / 4

CASES: dict[str, str] = {
    "arith_conversions": """
float shade(vec2 p) { int i = 3; uint u = 2u; return p.x * float(i) + 2 * 1.5 - float(u) + p.y / 2; }""",
    "swizzle_writes": """
vec3 shade(vec2 p) { vec3 q = vec3(p, 0.5); q.xz = q.zx; q.y += 1.0; q.yx *= 2.0; q.b = -q.r; return q; }""",
    "increments": """
vec3 shade(vec2 p) { float a = p.x; float b = a++; float c = ++a; c -= 0.5; c /= 2.0; a--; return vec3(a, b, c); }""",
    "int_bits": """
float shade(vec2 p) { int i = int(p.x * 16.0); int j = (i & 5) | (i << 2) ^ (i >> 1);
  return float(j % 7) + float(~i) * 0.1 + float(-i / 3); }""",
    "uint_hash": """
float shade(vec2 p) { uint u = uint(p.x * 100.0) + 7u * uint(p.y * 100.0); u = u * 1664525u + 1013904223u;
  u ^= u >> 16u; return float(u & 65535u) / 65535.0; }""",
    "ternary_effects": """
vec3 shade(vec2 p) { float a = 0.0, b = 0.0; float r = p.x > 0.5 ? (a = 1.0) : (b = 2.0); return vec3(a, b, r); }""",
    "if_else_return": """
float shade(vec2 p) {
  float v = 0.1;
  if (p.x < 0.3) { v = 1.0; if (p.y < 0.5) return 5.0; v += 1.0; }
  else if (p.x < 0.6) v = 2.0;
  else { if (p.y > 0.6) { return -1.0; } else v = 3.0; }
  return v + p.y; }""",
    "dynamic_break": """
float shade(vec2 p) { float s = 0.0; for (int i = 0; i < 10; i++) { s += p.x; if (s > 2.0) break; } return s; }""",
    "continue": """
float shade(vec2 p) { float s = 0.0;
  for (int i = 0; i < 8; i++) { if (i == 3) continue; if (float(i) > p.x * 8.0) continue; s += float(i); }
  return s; }""",
    "return_in_loop": """
float shade(vec2 p) { for (int i = 0; i < 10; i++) { if (float(i) * 0.1 > p.x) return float(i); } return -1.0; }""",
    "while_do": """
vec2 f(vec2 p) { return p; }
float shade(vec2 p) { int i = 0; float s = 0.0; while (i < 5) { s += p.y; i++; }
  int j = 0; do { s += 1.0; j += 1; } while (j < 3); return s + float(i + j); }""",
    "dynamic_condition": """
float shade(vec2 p) { float s = 0.0; for (int i = 0; i < 20 && s < p.x * 5.0; i++) s += 0.3; return s; }""",
    "params_overloads": """
void f(inout float x, out float y) { x *= 2.0; y = x + 1.0; }
float f(float x) { return x * 3.0; }
float f(vec2 v) { return v.x - v.y; }
vec3 shade(vec2 p) { float a = p.x, b; f(a, b); return vec3(a, b, f(p.y) + f(p)); }""",
    "structs": """
struct Hit { float d; vec3 col; };
struct Pair { Hit a; Hit b; };
Hit closer(Hit x, Hit y) { return x.d < y.d ? x : y; }
void tint(inout Hit h) { h.col.g += 0.25; }
vec3 shade(vec2 p) {
  Hit h1 = Hit(p.x, vec3(1.0, 0.0, 0.0)); Hit h2 = Hit(p.y, vec3(0.0, 0.0, 1.0));
  Pair pr = Pair(h1, h2); pr.b.d *= 0.5;
  Hit h = closer(pr.a, pr.b); tint(h);
  Hit arr[2] = Hit[2](h1, h2); int k = int(p.x * 1.99);
  return h.col * h.d + arr[k].col * 0.1 + float(h1 == pr.a); }""",
    "arrays": """
const float W[4] = float[4](0.1, 0.2, 0.3, 0.4);
float shade(vec2 p) { float a[4]; for (int i = 0; i < 4; i++) a[i] = float(i) * p.x + W[3 - i];
  int k = int(p.y * 3.99); vec3 v = vec3(1.0, 2.0, 3.0); v[1] = 5.0;
  return a[k] + W[k] + v[int(p.x * 2.99)] + float(a.length()); }""",
    "matrices": """
vec4 shade(vec2 p) { float t = p.x * 3.0; mat2 m = mat2(cos(t), sin(t), -sin(t), cos(t));
  vec2 q = m * p; m[1][0] = 2.0; q += m[1]; q = q * m;
  mat3 r = mat3(1.0); r[2] = vec3(p, 1.0); vec3 z = r * vec3(1.0, 2.0, 1.0);
  mat2x3 n = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0); vec3 w = n * p;
  return vec4(q, z.x + z.y + (m * m)[0][1], w.z + transpose(n)[1].y); }""",
    "globals": """
float seed = 0.0;
const float K = 43.0;
float rnd() { seed += 1.0; return fract(seed * 0.37 + K * 0.01); }
float shade(vec2 p) { seed = p.x; float a = rnd(); float b = rnd(); if (p.y > 0.5) rnd(); return a + b * 0.5 + seed; }""",
    "macros": """
#define SQ(x) ((x) * (x))
#define N 3
#ifdef GL_ES
#define SCALE 100.0
#else
#define SCALE 2.0
#endif
#if defined(N) && N > 2
float shade(vec2 p) { float s = 0.0; for (int i = 0; i < N; i++) s += SQ(p.x + float(i)); return s * SCALE; }
#endif""",
    "vector_relational": """
float shade(vec2 p) { bvec2 b = lessThan(p, vec2(0.5)); bvec2 c = equal(b, bvec2(true, false));
  return any(b) ? (all(c) ? 1.0 : 0.75) : (all(not(b)) ? 0.5 : 0.0); }""",
    "builtins": """
vec3 shade(vec2 p) { float a = smoothstep(0.2, 0.8, p.x) + clamp(p.y * 3.0, 0, 1) + pow(p.x, 2.0);
  float b = mix(p.x, p.y, 0.25) + step(0.5, p.y) + mod(p.x * 7.0, 2.0) + length(p) + distance(p, vec2(1.0));
  vec2 n = normalize(p + 0.1); float c = dot(n, vec2(0.3, 0.7)) + max(p.x, 0.4) + min(p, vec2(0.3)).y;
  float whole; float fr = modf(p.x * 9.0, whole);
  return vec3(a, b, c) + fract(p.x * 5.0) + abs(p.y - 0.5) + floor(p.x * 3.0) + atan(p.y, p.x) + fr + whole; }""",
    "uniforms": """
uniform float k;
uniform vec2 offs;
float shade(vec2 p) { return p.x * k + offs.y; }""",
    "nested_loops": """
float shade(vec2 p) { float s = 0.0;
  for (int i = 0; i < 6; i++) { for (int j = 0; j < 6; j++) { if (j > i) break; s += p.x * float(j); }
    if (s > 3.0 * p.y + 1.0) break; }
  return s; }""",
    "shadowing": """
float x = 2.0;
float shade(vec2 p) { float r = x; { float x = p.x; r += x; { float x = 5.0; r += x; } r += x; } return r + x; }""",
    "void_return": """
float g = 0.0;
void setg(float v) { if (v > 0.5) { g = 1.0; return; } g = v; }
float shade(vec2 p) { setg(p.x); return g; }""",
    "comma_and_logic": """
float shade(vec2 p) { float a = 0.0; float b = (a = 1.0, a + 2.0);
  bool t = p.x > 0.3 && p.y < 0.7 || !(p.x < 0.9) ^^ (p.y > 0.1); return b + (t ? 1.0 : 0.0); }""",
    "loop_struct_state": """
struct S { vec2 v; float n; };
float shade(vec2 p) { S s = S(p, 0.0); for (int i = 0; i < 5; i++) { s.v = s.v * 1.5 + 0.1; s.n += 1.0;
  if (s.v.x > 1.0) break; } return s.v.x + s.n * 0.1; }""",
    "whole_arrays": """
float[2] two(float x) { return float[2](x, 2.0 * x); }
vec3 shade(vec2 p) { float a[2] = float[2](p.x, p.y); float b[2] = two(p.y); b = p.x > 0.5 ? a : b;
  int c[2] = int[2](1, 2); c = int[2](3, 4); return vec3(b[0], b[1], float(c[0] + c[1])); }""",
    "chained_and_ordered_effects": """
vec3 shade(vec2 p) { vec3 c = vec3(1.0); c.xy = c.yx = p; float x = 1.0; x = (x += p.x) * 2.0;
  int i = 0; int j = i++ * 10 + i++; return c + vec3(x, float(i), float(j)); }""",
    "float_induction": """
float shade(vec2 p) { float s = 0.0; for (float x = 0.0; x < 1.0; x += 0.25) s += x * p.x; return s; }""",
    "out_to_field_and_element": """
struct S { float a; vec2 b; };
void f(out float x, inout vec2 y) { x = 2.0; y = y.yx * x; }
vec3 shade(vec2 p) { S s = S(0.0, p); float arr[2]; arr[1] = 0.5; f(arr[0], s.b); f(s.a, s.b);
  return vec3(s.a + arr[0] + arr[1], s.b); }""",
    "nonsquare_matrices": """
vec3 shade(vec2 p) { mat3x2 m = mat3x2(p.x, 2, 3, 4, 5, p.y); vec2 v = m * vec3(1.0, p);
  vec3 w = vec2(1.0, p.x) * m; mat2 q = m * transpose(m); return vec3(v, w.x + w.z + q[1][1] + q[0][1]); }""",
    "switch": """
float shade(vec2 p) { int k = int(p.x * 4.0); float v = 0.0;
  switch (k) { case 0: v = 1.0; break; case 1: v = 2.0; case 2: v += 3.0; break; default: v = -1.0; }
  for (int i = 0; i < 3; i++) { switch (i) { case 1: continue; default: v += 0.5; } v += 0.25; }
  switch (int(p.y * 2.0)) { default: v *= 2.0; case 5: v += 10.0; }
  return v; }""",
    "outer_counters_dynamic_break": """
float shade(vec2 p) { int i; float t = 0.0;
  for (i = 0; i < 16; i++) { float d = length(p) - 0.5 + t; if (d < 0.01) break; t += d * 0.5; }
  int j = 0; while (j < 8) { if (t > p.y) break; t += 0.1; j++; }
  int k = 0; do { k += 2; if (float(k) > p.x * 10.0) break; } while (k < 9);
  return float(i) / 16.0 + t + float(j) + float(k) * 0.01; }""",
}


def _render(src: str, entry: object, uniforms: dict) -> np.ndarray:
    return gpu_image(src, entry, N, f"gl_FragCoord.xy / {N:.1f}", uniforms)


def _coords() -> list[tuple[int, int, tuple[float, float]]]:
    return [(j, i, ((i + 0.5) / N, (j + 0.5) / N)) for j in range(N) for i in range(N)]


@pytest.mark.parametrize("name", sorted(CASES))
def test_ir_matches_gpu(name: str) -> None:
    src = CASES[name]
    prog = parse_shader(src, f"{name}.glsl")
    verify(prog)
    uniforms = {"k": 1.75, "offs": (0.25, -0.5)}
    img = _render(src, prog.entry, uniforms)
    width = prog.result.type.components
    for row, col, p in _coords():
        env = {"p": p, "k": 1.75, "offs": (0.25, -0.5)}
        got = evaluate(prog.result, env)
        want = img[row, col, :width] if width > 1 else img[row, col, :1]
        assert np.allclose(got, want, rtol=1e-4, atol=1e-4), (name, p, got, want)


def test_main_and_main_image_match_gpu() -> None:
    main = """#ifdef GL_ES
precision mediump float;
#endif
uniform vec2 u_resolution;
void main() { vec2 st = gl_FragCoord.xy / u_resolution; float c = step(0.5, fract(st.x * 3.0));
  gl_FragColor = vec4(st, c, 1.0); }"""
    image = """void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy; if (uv.x > 0.5) { fragColor = vec4(1.0, uv, 1.0); return; }
  fragColor = vec4(uv, 0.0, 1.0); }"""
    for src, key in ((main, "gl_FragCoord"), (image, "fragCoord")):
        prog = parse_shader(src)
        verify(prog)
        uniforms = {"u_resolution": (2.0, 2.0), "iResolution": (2.0, 2.0, 1.0)}
        img = _render(src, prog.entry, uniforms)
        for row, col, p in _coords():
            coord = p + (0.5, 1.0) if key == "gl_FragCoord" else p
            got = evaluate(prog.result, {key: coord, **uniforms})
            assert np.allclose(got, img[row, col], atol=1e-5), (src, p, got, img[row, col])
