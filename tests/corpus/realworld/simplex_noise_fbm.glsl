// simplex_noise_fbm: four octaves of a 2D simplex noise (mod289/permute hash) summed as fBm.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 mod289(vec3 x) { return x - floor(x / 289.0) * 289.0; }
vec3 permute(vec3 x) { return mod289((x * 34.0 + 1.0) * x); }

float simplex(vec2 v) {
    const float K1 = 0.366025404;
    const float K2 = 0.211324865;
    vec2 i = floor(v + dot(v, vec2(K1)));
    vec2 a = v - i + dot(i, vec2(K2));
    vec2 o = step(a.yx, a.xy);
    vec2 b = a - o + K2;
    vec2 c = a - 1.0 + 2.0 * K2;
    vec3 ii = mod289(vec3(i, 0.0));
    vec3 h = permute(permute(ii.y + vec3(0.0, o.y, 1.0)) + ii.x + vec3(0.0, o.x, 1.0));
    vec3 gx = 2.0 * fract(h / 41.0) - 1.0;
    vec3 gy = abs(gx) - 0.5;
    gx = gx - floor(gx + 0.5);
    vec3 w = max(0.5 - vec3(dot(a, a), dot(b, b), dot(c, c)), 0.0);
    w = w * w * w * w;
    vec3 d = vec3(gx.x * a.x + gy.x * a.y, gx.y * b.x + gy.y * b.y, gx.z * c.x + gy.z * c.y);
    return 130.0 * dot(w, d);
}

vec3 shade(vec2 p) {
    float f = 0.0;
    float amp = 0.5;
    vec2 q = p * 1.5;
    for (int i = 0; i < 4; i++) {
        f += amp * simplex(q);
        q *= 2.03;
        amp *= 0.5;
    }
    return mix(vec3(0.1, 0.2, 0.4), vec3(0.9, 0.9, 1.0), 0.5 + 0.5 * f);
}
