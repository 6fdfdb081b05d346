// noise2 — colour-mapped noise (the paper's Table 2, 66 lines, 28 exprs): two octaves of
// isotropic Gabor noise (every impulse with its own random orientation) mapped through a
// four-colour palette with `if` bands and smoothstep blends, like a geological map. The
// kernels are `gabor` sites (exact); the bands are φ-merges (`select` sites) and the blends
// `smoothstep` sites, band-limited by the footprint of the noise value.
const float TAU = 6.2831853;

vec3 hash3(vec2 c, float j) {
    vec3 h = vec3(dot(c, vec2(127.1, 311.7)), dot(c, vec2(269.5, 183.3)), dot(c, vec2(419.2, 371.9)));
    return fract(sin(h + j * 17.13) * 43758.5453);
}

float hash1(vec2 c, float j) {
    return fract(sin(dot(c, vec2(63.7, 157.1)) + j * 7.31) * 43758.5453);
}

// isotropic Gabor noise: kernel frequency `f` in a random direction per impulse
float gabor(vec2 q, float f) {
    vec2 base = floor(q - 0.5);
    float sum = 0.0;
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++) {
            vec2 cell = base + vec2(float(i), float(j));
            for (int m = 0; m < 2; m++) {
                vec3 h = hash3(cell, float(m));
                float angle = TAU * hash1(cell, float(m));
                vec2 k = f * vec2(cos(angle), sin(angle));
                vec2 d = q - cell - h.xy;
                sum += (2.0 * h.z - 1.0) * exp(-14.0 * dot(d, d)) * cos(dot(k, d));
            }
        }
    }
    return sum;
}

vec3 palette(float t) {
    vec3 deep = vec3(0.05, 0.12, 0.35);
    vec3 shallow = vec3(0.15, 0.45, 0.7);
    vec3 land = vec3(0.3, 0.55, 0.2);
    vec3 rock = vec3(0.55, 0.45, 0.35);
    vec3 snow = vec3(0.95, 0.95, 0.97);
    vec3 color;
    if (t < 0.42) {
        color = mix(deep, shallow, smoothstep(0.2, 0.42, t));
    } else if (t < 0.62) {
        color = mix(land, rock, smoothstep(0.45, 0.62, t));
    } else {
        color = mix(rock, snow, smoothstep(0.66, 0.8, t));
    }
    return color;
}

vec3 shade(vec2 p) {
    float n = 0.65 * gabor(p * 1.2, 5.0) + 0.35 * gabor(p * 3.3 + 7.0, 5.0);
    float t = 0.5 + 0.4 * n;
    vec3 color = palette(t);
    // a darker rim along the coast
    float coast = 1.0 - 0.35 * smoothstep(0.02, 0.0, abs(t - 0.42));
    return color * coast;
}
