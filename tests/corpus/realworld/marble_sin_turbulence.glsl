// marble_sin_turbulence: marble: sin(x + k * turbulence), veins from 1 - |sin|.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

float turbulence(vec2 p) {
    float t = 0.0;
    float s = 1.0;
    for (int i = 0; i < 4; i++) {
        t += abs(noise(p * s) - 0.5) / s;
        s *= 2.0;
    }
    return t;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 5.0;
    float v = sin(uv.x * 2.0 + 6.0 * turbulence(uv));
    float vein = pow(1.0 - abs(v), 8.0);
    vec3 col = mix(vec3(0.92, 0.92, 0.95), vec3(0.25, 0.28, 0.35), vein);
    fragColor = vec4(col, 1.0);
}
