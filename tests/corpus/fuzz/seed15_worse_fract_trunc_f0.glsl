// fuzz regression: random_program(15), reduced; fails with `worse`
// reduced:  L2 compiled 0.8660, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.7399, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
void f0(in vec2 q, out float r) {
    r = fract(trunc(q.y));
}

vec3 shade(vec2 p) {
    vec3 c3 = vec3(1.0);
    float r4;
    f0(p, r4);
    return (c3 * r4);
}
