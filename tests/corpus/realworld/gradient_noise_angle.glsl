// gradient_noise_angle: gradient noise whose corner gradient is a unit vector at a hashed angle.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(41.3, 289.1))) * 7919.123);
}

float corner(vec2 i, vec2 f, vec2 o) {
    float a = 6.2831853 * hash(i + o);
    return dot(vec2(cos(a), sin(a)), f - o);
}

float pnoise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float x0 = mix(corner(i, f, vec2(0.0, 0.0)), corner(i, f, vec2(1.0, 0.0)), u.x);
    float x1 = mix(corner(i, f, vec2(0.0, 1.0)), corner(i, f, vec2(1.0, 1.0)), u.x);
    return mix(x0, x1, u.y);
}

vec3 shade(vec2 p) {
    float n = pnoise(p * 2.5);
    return vec3(0.5 + 0.7 * n, 0.4 + 0.5 * n, 0.3);
}
