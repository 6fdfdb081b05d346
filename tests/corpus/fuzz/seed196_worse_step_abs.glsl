// fuzz regression: random_program(196), reduced; fails with `worse`
// reduced:  L2 compiled 0.9486, 1 spp 0.0415, ratio 22.87, non-finite output pixels 0
// original: L2 compiled 1.7321, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a1 = step(5.0, p.x);
    float s3 = 0.0;
    for (int i4 = 0; i4 < 3; i4++) {
        s3 += abs(a1);
    }
    return vec3(s3);
}
