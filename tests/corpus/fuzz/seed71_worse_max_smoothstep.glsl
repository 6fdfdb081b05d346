// fuzz regression: random_program(71), reduced; fails with `worse`
// reduced:  L2 compiled 0.0358, 1 spp 0.0160, ratio 2.24, non-finite output pixels 0
// original: L2 compiled 0.0047, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a6 = max(smoothstep(0.5, 1.5, p.y), 0.5);
    return vec3(a6);
}
