// fuzz regression: random_program(1786), not reduced; failed with `worse`
// before the fix: worse L2 0.4696 vs 1 spp 0.0033 at iTime 1.3 (verified at iTime 0 only)
// found by scripts/fuzz_programs.py 2000 at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp, iTime 1.3)
uniform float iTime;
const float K1 = 1.5;
void f0(in vec2 q, out float r, out vec3 c) {
    r = mod(trunc((K1 * K1)), -1.95);
    c = floor(vec3(K1));
}

vec3 shade(vec2 p) {
    float a2 = (round(((K1 < K1) ? K1 : K1)) / (1.0 + abs(K1)));
    a2 = (((max((p.x + K1), 0.25) <= 10.0) && (p.y < 2.0)) ? mix(iTime, a2, a2) : smoothstep(0.5, 1.0, iTime));
    if (abs(smoothstep(0.5, 1.0, mix(p.y, p.y, a2))) < a2) {
        a2 = (p.x * 3.0);
    }
    return vec3(clamp(a2, 0.0, 1.0));
}
