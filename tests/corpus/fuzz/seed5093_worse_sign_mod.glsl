// fuzz regression: random_program(5093), reduced; fails with `worse`
// reduced:  L2 compiled 1.0000, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.4801, 1 spp 0.2656, ratio 1.81, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = sign(mod(0.0, 5.0));
    float a6 = 0.0;
    float s7 = 0.0;
    return vec3(a4, a6, s7);
}
