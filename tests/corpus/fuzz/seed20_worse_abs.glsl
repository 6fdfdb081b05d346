// fuzz regression: random_program(20), reduced; fails with `worse`
// reduced:  L2 compiled 0.0334, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.0234, 1 spp 0.0209, ratio 1.12, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    return vec3(abs((p.y / abs(p.y))), 0.0, 0.0);
}
