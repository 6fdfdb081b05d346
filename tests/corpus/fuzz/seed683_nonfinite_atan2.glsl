// fuzz regression: random_program(683), not reduced; failed with `nonfinite`
// before the fix: 23 non-finite output pixels: the derivative of atan(y, x) at y = x = 0 was 0/0
// found by scripts/fuzz_programs.py 2000 at the FuzzSettings defaults (16x16, 3 views, 1024 gt spp, iTime 1.3)
const float K1 = 0.75;
const float K2 = 0.75;
void f0(in vec2 q, out float r, out vec3 c) {
    r = mix(exp(clamp((K1 * 1.0), -3.0, 3.0)), abs(smoothstep(-1.0, -0.5, K1)), mod(K2, 0.63));
    c = cross((0.5 + (0.5 * cos((6.28318 * ((-K2) + vec3(0.0, 0.33, 0.67)))))), vec3(0.0, 0.0, 1.0));
}

vec3 shade(vec2 p) {
    float a3 = (-((K1 + K2) * 3.05));
    a3 *= min(trunc((K1 / (1.0 + abs(K1)))), 3.98);
    if (K1 < ((p.y + p.y) * ((K2 <= K1) ? K1 : p.x))) {
        a3 = atan(abs(a3), trunc(p.x));
    } else {
        a3 = distance(normalize((p + vec2(0.37, 0.71))), (p * (p * 6.0)));
    }
    const float k4 = 2.0;
    return vec3(clamp(a3, 0.0, 1.0), exp(clamp(mod(p.y, 2.16), -3.0, 3.0)), (0.5 + (0.5 * sin(a3))));
}
