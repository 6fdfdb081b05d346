// voronoi_arrays: nested neighbour loops, a local array written at unrolled indices, argmin
#version 330
vec2 cellPoint(vec2 cell) {
    return 0.5 + 0.4 * sin(vec2(dot(cell, vec2(1.7, 9.2)), dot(cell, vec2(8.3, 2.8))));
}

vec3 shade(vec2 p) {
    vec2 cell = floor(p);
    vec2 f = fract(p);
    float dists[9];
    int k = 0;
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            vec2 o = vec2(float(i), float(j));
            dists[k] = length(o + cellPoint(cell + o) - f);
            k++;
        }
    }
    float best = 10.0;
    int arg = 0;
    for (int n = 0; n < 9; n++) {
        if (dists[n] < best) { best = dists[n]; arg = n; }
    }
    return vec3(best, float(arg) / 8.0, dists[4]);
}
