// fuzz regression: random_program(23), reduced; fails with `worse`
// reduced:  L2 compiled 0.0127, 1 spp 0.0107, ratio 1.18, non-finite output pixels 0
// original: L2 compiled 0.0127, 1 spp 0.0107, ratio 1.18, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = 0.0;
    return vec3(a4, 0.0, clamp(p.x, 0.0, 1.0));
}
