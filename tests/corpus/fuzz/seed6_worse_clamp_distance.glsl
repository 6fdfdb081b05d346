// fuzz regression: random_program(6), reduced; fails with `worse`
// reduced:  L2 compiled 0.0208, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// original: L2 compiled 0.0208, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = fragCoord;
    vec2 q1 = vec2(0.5);
    fragColor = vec4(vec3(clamp(distance(p, q1), 0.0, 1.0)), 1.0);
}
