// warp_fbm_nested: domain warping f(p + 4 q), q = (fbm(p), fbm(p + k)), coloured by q and f.
// entry: plain main() with u_resolution, u_time, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

float random(vec2 st) {
    return fract(sin(dot(st, vec2(12.9898, 78.233))) * 43758.5453123);
}

float noise(vec2 st) {
    vec2 i = floor(st);
    vec2 f = fract(st);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(random(i), random(i + vec2(1.0, 0.0)), u.x),
               mix(random(i + vec2(0.0, 1.0)), random(i + vec2(1.0, 1.0)), u.x), u.y);
}

float fbm(vec2 st) {
    float v = 0.0;
    float a = 0.5;
    for (int i = 0; i < 4; i++) {
        v += a * noise(st);
        st = st * 2.0 + vec2(3.1, 1.7);
        a *= 0.5;
    }
    return v;
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 3.0;
    vec2 q = vec2(fbm(st), fbm(st + vec2(5.2, 1.3)));
    vec2 r = vec2(fbm(st + 4.0 * q + vec2(1.7, 9.2) + 0.1 * u_time),
                  fbm(st + 4.0 * q + vec2(8.3, 2.8)));
    float f = fbm(st + 4.0 * r);
    vec3 color = mix(vec3(0.1, 0.6, 0.67), vec3(0.67, 0.67, 0.5), clamp(f * f * 4.0, 0.0, 1.0));
    color = mix(color, vec3(0.0, 0.0, 0.16), clamp(length(q), 0.0, 1.0));
    color = mix(color, vec3(0.67, 1.0, 1.0), clamp(length(r.x), 0.0, 1.0));
    gl_FragColor = vec4((f * f * f + 0.6 * f * f + 0.5 * f) * color, 1.0);
}
