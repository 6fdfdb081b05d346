// fuzz regression: random_program(292), reduced; fails with `nonfinite`
// reduced:  L2 compiled nan, 1 spp 0.0141, ratio nan, non-finite output pixels 755
// original: L2 compiled nan, 1 spp 0.1147, ratio nan, non-finite output pixels 768
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    return vec3(0.0, sin(asin(clamp(p.y, -1.0, 1.0))), 0.0);
}
