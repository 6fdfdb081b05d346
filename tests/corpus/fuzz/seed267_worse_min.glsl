// fuzz regression: random_program(267), reduced; fails with `worse`
// reduced:  L2 compiled 0.0379, 1 spp 0.0131, ratio 2.90, non-finite output pixels 0
// original: L2 compiled 0.0276, 1 spp 0.0198, ratio 1.40, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = fragCoord;
    float a2 = 0.5;
    float a3 = 1.0;
    fragColor = vec4(vec3(a2, a3, min(p.x, 1.5)), 1.0);
}
