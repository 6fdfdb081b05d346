// stripes_varying_width: stripes whose duty cycle varies across the picture:
// step(edge, fract(x)) with edge from st.y, and `step(a, x) - step(b, x)` bands.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    float x = fract(st.x * 8.0);
    float duty = 0.1 + 0.8 * fract(st.y * 2.0);
    float s = step(duty, x);
    float band = step(0.4, fract(st.y * 4.0)) - step(0.45, fract(st.y * 4.0));
    gl_FragColor = vec4(vec3(s) * (1.0 - band) + vec3(0.9, 0.2, 0.2) * band, 1.0);
}
