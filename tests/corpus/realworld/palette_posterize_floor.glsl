// palette_posterize_floor: a gradient posterized to eight levels with floor(t * n) / n.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    float t = fract(st.x * 2.0 + st.y * 0.5);
    float q = floor(t * 8.0) / 8.0;
    vec3 color = vec3(q, q * q, 1.0 - q);
    gl_FragColor = vec4(color, 1.0);
}
