// wood_rings_noise: wood: rings of fract(length * k + noise), a sharpened pow() grain.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

vec3 shade(vec2 p) {
    vec2 q = p * vec2(0.3, 1.0);
    float r = length(q - vec2(0.0, -3.0)) * 4.0 + noise(p * 1.5) * 1.5;
    float ring = fract(r);
    float grain = pow(ring, 3.0);
    vec3 light = vec3(0.85, 0.6, 0.35);
    vec3 dark = vec3(0.45, 0.25, 0.1);
    return mix(light, dark, grain);
}
