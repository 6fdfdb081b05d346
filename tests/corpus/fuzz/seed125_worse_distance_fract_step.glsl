// fuzz regression: random_program(125), reduced; fails with `worse`
// reduced:  L2 compiled 0.5000, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.5033, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a2 = 0.0;
    a2 = distance(vec2(1.0), p);
    return vec3(a2, fract(step(0.0, a2)), 0.0);
}
