// pulse — black and white stripes: a pulse train of period 1 and duty cycle 1/2.
vec3 shade(vec2 p) {
    float x = fract(p.x);
    return vec3(step(0.25, x) - step(0.75, x));
}
