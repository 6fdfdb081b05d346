// grid_abs_fract: lines from abs(fract(st) - 0.5) near 0.5, written per component.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 8.0;
    float gx = abs(fract(st.x) - 0.5);
    float gy = abs(fract(st.y) - 0.5);
    float line = step(0.45, max(gx, gy));
    gl_FragColor = vec4(vec3(1.0 - line * 0.8), 1.0);
}
