// fuzz regression: random_program(14), reduced; fails with `worse`
// reduced:  L2 compiled 0.2119, 1 spp 0.0121, ratio 17.56, non-finite output pixels 0
// original: L2 compiled 0.0069, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a1 = exp(p.x);
    a1 = clamp(a1, 0.25, 0.75);
    return vec3(a1);
}
