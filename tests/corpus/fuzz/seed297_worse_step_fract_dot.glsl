// fuzz regression: random_program(297), reduced; fails with `worse`
// reduced:  L2 compiled 0.4368, 1 spp 0.0966, ratio 4.52, non-finite output pixels 0
// original: L2 compiled 1.1385, 1 spp 0.8222, ratio 1.38, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec3 c2 = vec3(1.0);
    float a5 = step(fract((dot(p, vec2(12.9898, 78.233)) * 43758.5453)), 0.25);
    a5 -= mod(a5, 0.5);
    return (c2 * a5);
}
