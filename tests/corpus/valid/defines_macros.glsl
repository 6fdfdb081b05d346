// defines_macros: object-like #defines for constants, an expression macro, a macro used as
// a loop bound, and #ifdef/#else selection.
#define PI 3.14159265
#define TAU (2.0 * PI)
#define PETALS 5
#define SOFT
#define RINGS 3

float shade(vec2 p) {
    vec2 c = fract(p * 0.25) - 0.5;
    float a = atan(c.y, c.x + 1e-4);
    float r = length(c);
    float petal = 0.25 + 0.1 * cos(a * float(PETALS));
    float v = 0.0;
    for (int i = 0; i < RINGS; i++) {
        v += 0.2 * sin(r * TAU * float(i + 1));
    }
#ifdef SOFT
    return smoothstep(petal + 0.02, petal - 0.02, r) + v;
#else
    return step(r, petal) + v;
#endif
}
