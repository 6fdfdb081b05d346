// warp_noise_stripes: stripes whose phase is displaced by value noise (a wavy-line pattern).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
float hash(vec2 p) {
    return fract(sin(dot(p, vec2(269.5, 183.3))) * 43758.5453);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 4.0;
    float n = noise(uv * 1.5);
    float v = sin((uv.x + n * 2.0) * 6.2831853 * 2.0);
    float s = smoothstep(-0.2, 0.2, v);
    fragColor = vec4(mix(vec3(0.05, 0.1, 0.2), vec3(0.9, 0.7, 0.3), s), 1.0);
}
