// fuzz regression: random_program(216), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.0131, ratio nan, non-finite output pixels 362
// original: L2 compiled nan, 1 spp 0.0247, ratio nan, non-finite output pixels 290
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c4 = p.yxy;
    float s5 = 0.0;
    for (int i6 = 0; i6 < 3; i6++) {
        s5 += p.x;
    }
    float a7 = asin(clamp(s5, -1.0, 1.0));
    return (c4 * a7);
}
