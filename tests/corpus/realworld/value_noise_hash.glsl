// value_noise_hash: 2D value noise: sin-dot hash at the four cell corners, cubic Hermite fade,
// mix() of mix().
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float random(vec2 st) {
    return fract(sin(dot(st, vec2(12.9898, 78.233))) * 43758.5453123);
}

float noise(vec2 st) {
    vec2 i = floor(st);
    vec2 f = fract(st);
    float a = random(i);
    float b = random(i + vec2(1.0, 0.0));
    float c = random(i + vec2(0.0, 1.0));
    float d = random(i + vec2(1.0, 1.0));
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

vec3 shade(vec2 p) {
    return vec3(noise(p * 3.0));
}
