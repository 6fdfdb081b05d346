// fuzz regression: random_program(278), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.0317, ratio nan, non-finite output pixels 1
// original: L2 compiled nan, 1 spp 0.0692, ratio nan, non-finite output pixels 1
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c3 = vec3(0.0);
    float s4 = 0.0;
    for (int i5 = 0; i5 < 4; i5++) {
        s4 += exp(clamp(p.x, -3.0, 3.0));
    }
    c3 = vec3(vec2(0.0), s4);
    return (c3 * s4);
}
