// voronoi: cellular noise; nested constant-bound loops over the 3x3 neighbourhood, a vec2
// hash, and `if (d < best)` updates of two variables (becomes selects).
vec2 hash2(vec2 c) {
    vec2 q = vec2(dot(c, vec2(1.27, 3.11)), dot(c, vec2(2.69, 1.83)));
    return fract(sin(q) * 43.7585);
}

vec3 shade(vec2 p) {
    vec2 cell = floor(p);
    vec2 f = fract(p);
    float best = 8.0;
    vec2 bestId = vec2(0.0);
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            vec2 g = vec2(float(i), float(j));
            vec2 o = hash2(cell + g);
            vec2 r = g + o - f;
            float d = dot(r, r);
            if (d < best) {
                best = d;
                bestId = cell + g;
            }
        }
    }
    vec3 tint = 0.5 + 0.5 * cos(vec3(0.0, 2.0, 4.0) + dot(bestId, vec2(1.3, 0.7)));
    return tint * (1.0 - 0.6 * sqrt(best));
}
