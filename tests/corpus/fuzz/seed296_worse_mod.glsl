// fuzz regression: random_program(296), reduced; fails with `worse`
// reduced:  L2 compiled 1.7321, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 1.7321, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c1 = mod((p - p), 3.36).yxy;
    return c1;
}
