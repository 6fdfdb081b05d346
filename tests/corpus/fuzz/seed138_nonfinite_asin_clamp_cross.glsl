// fuzz regression: random_program(138), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.0063, ratio nan, non-finite output pixels 304
// original: L2 compiled nan, 1 spp 0.0408, ratio nan, non-finite output pixels 677
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = p.y;
    float s5 = 0.0;
    for (int i6 = 0; i6 < 4; i6++) {
        s5 += asin(clamp(a4, -1.0, 1.0));
    }
    vec3 c7 = cross(vec3(s5), vec3(0.0, 0.0, 1.0));
    return (c7 * s5);
}
