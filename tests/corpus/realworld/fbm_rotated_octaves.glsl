// fbm_rotated_octaves: fBm of gradient noise with a constant mat2 rotation and shift per octave
// (the usual trick against axis-aligned artefacts).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
const mat2 m2 = mat2(0.8, -0.6, 0.6, 0.8);

vec2 hash(vec2 p) {
    p = vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)));
    return -1.0 + 2.0 * fract(sin(p) * 43758.5453123);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(dot(hash(i), f), dot(hash(i + vec2(1.0, 0.0)), f - vec2(1.0, 0.0)), u.x),
               mix(dot(hash(i + vec2(0.0, 1.0)), f - vec2(0.0, 1.0)),
                   dot(hash(i + vec2(1.0, 1.0)), f - vec2(1.0, 1.0)), u.x), u.y);
}

float fbm(vec2 p) {
    float f = 0.0;
    float a = 0.5;
    for (int i = 0; i < 6; i++) {
        f += a * noise(p);
        p = m2 * p * 2.02 + vec2(1.7, 9.2);
        a *= 0.5;
    }
    return f;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 3.0;
    float f = 0.5 + 0.5 * fbm(uv);
    fragColor = vec4(vec3(f * f, f, sqrt(f)), 1.0);
}
