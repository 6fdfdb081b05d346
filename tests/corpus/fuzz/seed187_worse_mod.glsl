// fuzz regression: random_program(187), reduced; fails with `worse`
// reduced:  L2 compiled 1.5699, 1 spp 0.0058, ratio 269.83, non-finite output pixels 0
// original: L2 compiled 0.0924, 1 spp 0.0692, ratio 1.34, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    float a4 = mod(p.y, 0.0);
    return vec3(a4);
}
