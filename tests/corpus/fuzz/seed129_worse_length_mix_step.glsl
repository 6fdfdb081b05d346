// fuzz regression: random_program(129), reduced; fails with `worse`
// reduced:  L2 compiled 1.0097, 1 spp 0.0078, ratio 129.24, non-finite output pixels 0
// original: L2 compiled 1.4938, 1 spp 0.0367, ratio 40.74, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c4 = vec3(p, 0.0);
    float a5 = length(c4);
    vec3 c6 = mix(vec3(1.0), c4, step(a5, a5));
    return (c6 * a5);
}
