// fuzz regression: random_program(13), reduced; fails with `worse`
// reduced:  L2 compiled 0.3679, 1 spp 0.0183, ratio 20.06, non-finite output pixels 0
// original: L2 compiled 0.5046, 1 spp 0.0000, ratio inf, non-finite output pixels 0
// found by scripts/fuzz_programs.py at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp)
vec3 shade(vec2 p) {
    vec2 q3 = p;
    float a4 = trunc(smoothstep(0.0, 0.5, q3.x));
    return vec3(a4, 0.0, 0.0);
}
