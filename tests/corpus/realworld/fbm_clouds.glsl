// fbm_clouds: clouds: value-noise fBm through smoothstep into a sky/white mix.
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453123);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), f.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), f.x), f.y);
}

float fbm(vec2 p) {
    float v = 0.0;
    float a = 0.5;
    for (int i = 0; i < 4; ++i) {
        v += a * noise(p);
        p = p * 2.0 + 100.0;
        a *= 0.5;
    }
    return v;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    float c = fbm(uv * 5.0 + vec2(iTime * 0.02, 0.0));
    float cover = smoothstep(0.45, 0.7, c);
    vec3 sky = mix(vec3(0.3, 0.5, 0.9), vec3(0.6, 0.8, 1.0), uv.y);
    fragColor = vec4(mix(sky, vec3(1.0), cover), 1.0);
}
