// fuzz regression: random_program(133), reduced; fails with `worse`
// reduced:  L2 compiled 0.3273, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.4060, 1 spp 0.0071, ratio 57.42, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a3 = length(p);
    a3 = sign(a3);
    return vec3(a3, 0.0, smoothstep(0.25, 1.25, a3));
}
