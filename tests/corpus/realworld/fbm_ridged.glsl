// fbm_ridged: ridged multifractal: 1 - |noise|, squared, weighted by the previous octave.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec2 grad(vec2 p) {
    p = vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)));
    return -1.0 + 2.0 * fract(sin(p) * 43758.5453123);
}

float noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = dot(grad(i), f);
    float b = dot(grad(i + vec2(1.0, 0.0)), f - vec2(1.0, 0.0));
    float c = dot(grad(i + vec2(0.0, 1.0)), f - vec2(0.0, 1.0));
    float d = dot(grad(i + vec2(1.0, 1.0)), f - vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

float ridge(float h, float offset) {
    h = offset - abs(h);
    return h * h;
}

float ridgedMF(vec2 p) {
    float sum = 0.0;
    float freq = 1.0;
    float amp = 0.5;
    float prev = 1.0;
    for (int i = 0; i < 5; i++) {
        float n = ridge(noise(p * freq), 0.9);
        sum += n * amp * prev;
        prev = n;
        freq *= 2.0;
        amp *= 0.5;
    }
    return sum;
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 4.0;
    float r = ridgedMF(st);
    gl_FragColor = vec4(vec3(r) * vec3(0.8, 0.9, 1.0), 1.0);
}
