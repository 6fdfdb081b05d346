// sdf_ring_abs: a ring as abs(length(st - c) - r) < w, Book of Shaders style step().
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st *= 4.0;
    st = fract(st);
    float d = abs(length(st - vec2(0.5)) - 0.3);
    float ring = 1.0 - step(0.05, d);
    vec3 color = vec3(ring) * vec3(0.2, 0.7, 0.9);
    gl_FragColor = vec4(color, 1.0);
}
