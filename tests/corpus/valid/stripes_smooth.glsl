// stripes_smooth: soft diagonal stripes; float return, #define constants, smoothstep,
// abs/fract triangle wave.
#define STRIPE_FREQ 1.5
#define EDGE 0.08

float shade(vec2 p) {
    float t = (p.x + p.y) * STRIPE_FREQ;
    float tri = abs(fract(t) - 0.5) * 2.0;
    return smoothstep(0.5 - EDGE, 0.5 + EDGE, tri);
}
