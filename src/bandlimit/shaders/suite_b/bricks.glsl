// bricks — Yang & Barnes 2018 §4 (RGB): 20x5 bricks with 0.5 mortar in running bond, their
// colour a lerp between two reds by Gabor noise (here the suite's own sparse-convolution Gabor
// noise, 2x2 cells of two impulses, in place of their 64-impulse one), the mortar picked by
// selects on |x mod 20| and |y mod 5| (their hard `row == 1` kept), with the diffuse term and a
// gated specular lobe (exponent 25). Reference: Dorn et al. 2015; shadertoy Mll3z4.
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

vec3 lerp_colors(float t) {
    return vec3(0.49, 0.02, 0.11) * t + vec3(0.7, 0.02, 0.05) * (1.0 - t);
}

vec3 shade(vec2 p) {
    vec2 X = p * 20.0;
    vec3 L = normalize(vec3(0.3, 0.8, 1.0));
    float LN = L.z;
    vec3 R = 2.0 * LN * vec3(0.0, 0.0, 1.0) - L;
    vec3 V = normalize(vec3(-X, 50.0));
    float spec = pow(max(dot(R, V), 0.0), 25.0);
    float xm = mod(X.x, 20.0);
    float ym = mod(X.y, 5.0);
    float x_abs = xm * sign(xm);
    float y_abs = ym * sign(ym);
    float row = 0.5 - 0.5 * sign(5.0 - mod(X.y, 10.0));
    float x_stag = mod(x_abs + 10.0, 20.0);
    float noise = 0.5 + 0.5 * gabor(X / 20.0, vec2(6.3, 0.0));
    vec3 col = lerp_colors(noise);
    col = 0.5 >= y_abs ? vec3(0.7) : col;
    float v = row == 1.0 ? x_abs : x_stag;
    col = 0.5 >= v ? vec3(0.7) : col;
    return col * LN + step(0.0, LN) * spec;
}
