// fuzz regression: random_program(141), reduced; fails with `worse`
// reduced:  L2 compiled 0.0953, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.3289, 1 spp 0.2915, ratio 1.13, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a2 = p.x;
    float s3 = 0.0;
    for (int i4 = 0; i4 < 3; i4++) {
        s3 += min(0.0, a2);
    }
    return vec3(0.0, s3, trunc(s3));
}
