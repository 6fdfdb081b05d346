// value_noise_quintic: value noise with a multiplicative hash (no sin) and the quintic fade
// 6f^5 - 15f^4 + 10f^3; noise thresholded into islands.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    p = fract(p * vec2(0.1031, 0.1030));
    p += dot(p, p.yx + 33.33);
    return fract((p.x + p.y) * p.x);
}

float noise(in vec2 x) {
    vec2 i = floor(x);
    vec2 f = fract(x);
    vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    float n = noise(uv);
    vec3 col = n > 0.55 ? vec3(0.4, 0.7, 0.3) : vec3(0.1, 0.3, 0.7);
    col *= 0.8 + 0.2 * n;
    fragColor = vec4(col, 1.0);
}
