// polar_spiral_log: a logarithmic spiral, fract(log(r) * k + a / 2pi), with a mod() tile.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
const float TAU = 6.2831853;

vec3 shade(vec2 p) {
    vec2 q = mod(p, 6.0) - 3.0;
    float r = length(q) + 1e-4;
    float a = atan(q.y, q.x);
    float s = fract(log(r) * 2.0 - a / TAU * 3.0);
    float arm = smoothstep(0.45, 0.5, s) - smoothstep(0.95, 1.0, s);
    return mix(vec3(0.05, 0.05, 0.2), vec3(0.4, 0.9, 0.8), arm);
}
