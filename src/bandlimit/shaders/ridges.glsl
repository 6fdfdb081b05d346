// ridges — a sawtooth ramp, fract(x).
vec3 shade(vec2 p) {
    return vec3(fract(p.x));
}
