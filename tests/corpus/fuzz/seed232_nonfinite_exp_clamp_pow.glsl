// fuzz regression: random_program(232), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.1020, ratio nan, non-finite output pixels 1
// original: L2 compiled nan, 1 spp 0.0782, ratio nan, non-finite output pixels 160
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a2 = exp(clamp(p.y, -3.0, 3.0));
    vec3 c3 = vec3(a2);
    float a5 = pow(a2, 4.0);
    return (c3 * a5);
}
