// tiling_mirror_abs: a mirrored tile, abs(fract(st) * 2 - 1), with a diagonal line pattern.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 4.0;
    vec2 m = abs(fract(st) * 2.0 - 1.0);
    float d = abs(m.x + m.y - 1.0);
    float line = 1.0 - smoothstep(0.05, 0.07, d);
    vec3 color = mix(vec3(0.15, 0.2, 0.25), vec3(0.9, 0.8, 0.6), line);
    gl_FragColor = vec4(color, 1.0);
}
