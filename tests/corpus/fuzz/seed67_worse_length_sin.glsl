// fuzz regression: random_program(67), reduced; fails with `worse`
// reduced:  L2 compiled 0.6654, 1 spp 0.0102, ratio 64.99, non-finite output pixels 0
// original: L2 compiled 1.3202, 1 spp 0.0259, ratio 50.95, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c1 = p.xyx;
    vec3 c3 = c1;
    float a4 = length(sin(c3));
    return (c3 * a4);
}
