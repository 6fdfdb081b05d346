// plaid_gingham: gingham: two square waves (mod(x, 2.0) < 1.0) multiplied into three tones.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 10.0;
    float a = mod(st.x, 2.0) < 1.0 ? 1.0 : 0.0;
    float b = mod(st.y, 2.0) < 1.0 ? 1.0 : 0.0;
    float tone = 1.0 - 0.4 * (a + b);
    gl_FragColor = vec4(mix(vec3(0.8, 0.1, 0.2), vec3(1.0), tone), 1.0);
}
