// fuzz regression: random_program(128), reduced; fails with `worse`
// reduced:  L2 compiled 0.0567, 1 spp 0.0116, ratio 4.90, non-finite output pixels 0
// original: L2 compiled 0.0790, 1 spp 0.0477, ratio 1.66, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c4 = vec3(p.x);
    float a5 = max(p.x, 2.22);
    return (c4 * a5);
}
