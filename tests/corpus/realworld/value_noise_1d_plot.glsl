// value_noise_1d_plot: 1D value noise plotted as a curve: smoothstep band around y = noise(x).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float rand(float x) {
    return fract(sin(x) * 100000.0);
}

float noise1(float x) {
    float i = floor(x);
    float f = fract(x);
    return mix(rand(i), rand(i + 1.0), smoothstep(0.0, 1.0, f));
}

vec3 shade(vec2 p) {
    float y = fract(p.y * 0.5);
    float n = noise1(p.x * 2.0);
    float curve = smoothstep(n - 0.03, n, y) - smoothstep(n, n + 0.03, y);
    return mix(vec3(0.1), vec3(0.2, 1.0, 0.4), curve);
}
