// fuzz regression: random_program(231), reduced; fails with `worse`
// reduced:  L2 compiled 0.0535, 1 spp 0.0032, ratio 16.99, non-finite output pixels 0
// original: L2 compiled 0.3060, 1 spp 0.2447, ratio 1.25, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float s2 = 0.0;
    for (int i3 = 0; i3 < 3; i3++) {
        s2 += (p * exp2(float(i3))).y;
    }
    return vec3(s2, 0.0, ((s2 < 1.0) ? 1.0 : s2));
}
