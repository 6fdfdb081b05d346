// value_noise_smoothstep: value noise with smoothstep(0, 1, f) as the fade and the bilinear
// form a + (b - a) u.x + (c - a) u.y (1 - u.x) + (d - b) u.x u.y.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

float rand(vec2 n) {
    return fract(sin(dot(n, vec2(12.9898, 4.1414))) * 43758.5453);
}

float vnoise(vec2 st) {
    vec2 i = floor(st);
    vec2 f = fract(st);
    float a = rand(i);
    float b = rand(i + vec2(1.0, 0.0));
    float c = rand(i + vec2(0.0, 1.0));
    float d = rand(i + vec2(1.0, 1.0));
    vec2 u = smoothstep(0.0, 1.0, f);
    return a + (b - a) * u.x + (c - a) * u.y * (1.0 - u.x) + (d - b) * u.x * u.y;
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 8.0;
    float n = vnoise(st);
    gl_FragColor = vec4(vec3(0.2, 0.5, 0.3) + vec3(0.6, 0.4, 0.2) * n, 1.0);
}
