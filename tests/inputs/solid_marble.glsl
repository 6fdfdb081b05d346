// Solid marble: value-noise fBm over the 3D point, bands of sin along x (fine scale).
float hash(vec3 c) {
    return fract(sin(dot(c, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
}
float vnoise(vec3 x) {
    vec3 i = floor(x);
    vec3 f = fract(x);
    vec3 u = f * f * (3.0 - 2.0 * f);
    float a = mix(mix(hash(i), hash(i + vec3(1.0, 0.0, 0.0)), u.x),
                  mix(hash(i + vec3(0.0, 1.0, 0.0)), hash(i + vec3(1.0, 1.0, 0.0)), u.x), u.y);
    float b = mix(mix(hash(i + vec3(0.0, 0.0, 1.0)), hash(i + vec3(1.0, 0.0, 1.0)), u.x),
                  mix(hash(i + vec3(0.0, 1.0, 1.0)), hash(i + vec3(1.0, 1.0, 1.0)), u.x), u.y);
    return mix(a, b, u.z);
}
vec3 shade(vec3 p) {
    vec3 q = p * 6.0;
    float v = 0.0;
    float amp = 0.5;
    for (int k = 0; k < 4; k++) {
        v += amp * vnoise(q);
        q *= 2.0;
        amp *= 0.5;
    }
    float band = 0.5 + 0.5 * sin(60.0 * p.x + 10.0 * v);
    return mix(vec3(0.25, 0.2, 0.2), vec3(0.95, 0.92, 0.88), band);
}
