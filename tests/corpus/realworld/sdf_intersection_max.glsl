// sdf_intersection_max: intersection and subtraction with max(a, b) and max(a, -b).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 3.0;
    vec2 q = fract(st) - 0.5;
    float a = length(q + vec2(0.1, 0.0)) - 0.35;
    float b = length(q - vec2(0.15, 0.0)) - 0.3;
    float lens = max(a, b);
    float moon = max(a, -b);
    vec3 color = vec3(0.05);
    color = mix(color, vec3(0.9, 0.9, 0.5), smoothstep(0.01, 0.0, moon));
    color = mix(color, vec3(0.3, 0.5, 0.9), smoothstep(0.01, 0.0, lens));
    gl_FragColor = vec4(color, 1.0);
}
