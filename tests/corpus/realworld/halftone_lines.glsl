// halftone_lines: a line screen: stripe width follows the tone, step(tone, |fract(y) - 0.5| * 2).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    float tone = st.x;
    float y = abs(fract(st.y * 30.0) - 0.5) * 2.0;
    float ink = step(y, tone);
    gl_FragColor = vec4(vec3(1.0 - ink), 1.0);
}
