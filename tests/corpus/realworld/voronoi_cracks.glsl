// voronoi_cracks: dried-mud cracks: 1 - smoothstep of F2 - F1 over a value-noise base.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec2 cellPoint(vec2 c) {
    return fract(sin(vec2(dot(c, vec2(127.1, 311.7)), dot(c, vec2(269.5, 183.3)))) * 43758.5453);
}

void nearestTwo(in vec2 x, out float d1, out float d2) {
    vec2 n = floor(x);
    vec2 f = fract(x);
    d1 = 8.0;
    d2 = 8.0;
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            vec2 g = vec2(float(i), float(j));
            float d = length(g + cellPoint(n + g) - f);
            d2 = max(d1, min(d2, d));
            d1 = min(d1, d);
        }
    }
}

vec3 shade(vec2 p) {
    float f1, f2;
    nearestTwo(p * 3.0, f1, f2);
    float crack = 1.0 - smoothstep(0.02, 0.06, f2 - f1);
    vec3 mud = vec3(0.55, 0.4, 0.25) * (0.8 + 0.4 * f1);
    return mix(mud, vec3(0.12, 0.08, 0.05), crack);
}
