// noise1 — super-imposed noise (the paper's Table 2, 26 lines, 3 exprs): two layers of
// anisotropic Gabor noise (Lagae et al. 2009) at different scales and orientations, summed
// and mapped to a warm grey. Each layer is sparse convolution: two random impulses in each of
// the 2x2 cells around the point, every one a kernel exp(-alpha r^2) cos(k.d); each kernel is a
// `gabor` site whose Gaussian convolution is exact (2 layers x 4 cells x 2 impulses = 16).
vec3 hash3(vec2 c, float j) {
    vec3 h = vec3(dot(c, vec2(127.1, 311.7)), dot(c, vec2(269.5, 183.3)), dot(c, vec2(419.2, 371.9)));
    return fract(sin(h + j * 17.13) * 43758.5453);
}

float gabor(vec2 q, vec2 k) {
    vec2 base = floor(q - 0.5);
    float sum = 0.0;
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++) {
            vec2 cell = base + vec2(float(i), float(j));
            for (int m = 0; m < 2; m++) {
                vec3 h = hash3(cell, float(m));
                vec2 d = q - cell - h.xy;
                sum += (2.0 * h.z - 1.0) * exp(-16.0 * dot(d, d)) * cos(dot(k, d));
            }
        }
    }
    return sum;
}

vec3 shade(vec2 p) {
    float n = 0.6 * gabor(p * 1.5, vec2(6.0, 2.0)) + 0.4 * gabor(p * 4.1 + 11.0, vec2(-3.0, 5.5));
    float g = 0.5 + 0.45 * n;
    return vec3(g, 0.95 * g, 0.85 * g);
}
