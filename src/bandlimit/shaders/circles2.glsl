// circles2 — overlapping circles (the paper's Table 2, 71 lines, 74 exprs): every lattice
// cell holds one disc with a random centre, radius, colour and depth; a loop over the 3x3
// neighbouring cells keeps the top-most disc containing the point (`if`s on the distance and
// the depth: φ-merges, the `select` sites of the paper's §6). Nothing that feeds the cell hash
// is a site.
vec3 hash3(vec2 c) {
    vec3 h = vec3(dot(c, vec2(127.1, 311.7)), dot(c, vec2(269.5, 183.3)), dot(c, vec2(419.2, 371.9)));
    return fract(sin(h) * 43758.5453);
}

vec3 disc_color(float h) {
    vec3 a = vec3(0.9, 0.35, 0.2);
    vec3 b = vec3(0.2, 0.5, 0.85);
    vec3 c = vec3(0.95, 0.8, 0.25);
    return h < 0.5 ? mix(a, b, 2.0 * h) : mix(b, c, 2.0 * h - 1.0);
}

vec3 shade(vec2 p) {
    vec2 q = p * 1.5;
    vec2 home = floor(q);
    vec3 color = vec3(0.12, 0.12, 0.14);
    float top = -1.0;
    for (int i = -1; i <= 1; i++) {
        for (int j = -1; j <= 1; j++) {
            vec2 cell = home + vec2(float(i), float(j));
            vec3 h = hash3(cell);
            vec2 centre = cell + 0.2 + 0.6 * h.xy;
            float radius = 0.3 + 0.45 * fract(h.z * 7.13);
            float dist = length(q - centre);
            if (dist < radius && h.z > top) {
                top = h.z;
                color = disc_color(fract(h.x + h.y));
            }
        }
    }
    return color;
}
