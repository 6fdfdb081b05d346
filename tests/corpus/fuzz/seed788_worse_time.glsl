// fuzz regression: random_program(788), not reduced; failed with `worse`
// before the fix: worse L2 1.3933 vs 1 spp 0.0000 at iTime 1.3 (verified at iTime 0 only)
// found by scripts/fuzz_programs.py 2000 at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp, iTime 1.3)
uniform float iTime;
const float K1 = -0.92;
const float K2 = 10.0;
void f0(in vec2 q, out float r) {
    r = trunc(mix((iTime + K1), sign(K1), sin(q.x)));
}

vec3 shade(vec2 p) {
    float a3 = ceil((K1 * 0.75));
    if (iTime < sin(p.y)) {
        a3 = K2;
    } else {
        a3 = (a3 / (1.0 + abs((-K1))));
    }
    float r4;
    f0(abs((p * 0.5)), r4);
    a3 -= fract(r4);
    return vec3(a3);
}
