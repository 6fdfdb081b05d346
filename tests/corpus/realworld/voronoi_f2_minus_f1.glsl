// voronoi_f2_minus_f1: cell borders from F2 - F1 (two nearest distances tracked in the loop).
// entry: Shadertoy mainImage
// licence: MIT (bandlimit authors)
vec2 hash2(vec2 p) {
    return fract(sin(vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)))) * 43758.5453);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.y * 6.0;
    vec2 n = floor(uv);
    vec2 f = fract(uv);
    float f1 = 8.0;
    float f2 = 8.0;
    for (int j = -1; j <= 1; j++)
    for (int i = -1; i <= 1; i++) {
        vec2 g = vec2(float(i), float(j));
        vec2 r = g + hash2(n + g) - f;
        float d = dot(r, r);
        if (d < f1) {
            f2 = f1;
            f1 = d;
        } else if (d < f2) {
            f2 = d;
        }
    }
    float edge = sqrt(f2) - sqrt(f1);
    vec3 col = vec3(smoothstep(0.0, 0.1, edge));
    fragColor = vec4(col, 1.0);
}
