// fuzz regression: random_program(50), reduced; fails with `worse`
// reduced:  L2 compiled 0.4511, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.3647, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = 0.0;
    float s5 = 0.0;
    for (int i6 = 0; i6 < 3; i6++) {
        s5 += step(p.y, p.y);
    }
    float a7 = 0.0;
    return vec3(a4, clamp(s5, 0.0, 1.0), a7);
}
