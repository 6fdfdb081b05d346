// fuzz regression: random_program(143), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.0055, ratio nan, non-finite output pixels 2
// original: L2 compiled nan, 1 spp 0.0259, ratio nan, non-finite output pixels 2
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = p.x;
    a4 += 1.0;
    return vec3(0.0, asin(clamp(a4, -1.0, 1.0)), a4);
}
