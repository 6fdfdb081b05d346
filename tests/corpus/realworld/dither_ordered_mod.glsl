// dither_ordered_mod: a 2x2 ordered dither without a matrix: the threshold from mod() of the
// cell index in x and y.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    vec2 cell = floor(st * 64.0);
    float mx = mod(cell.x, 2.0);
    float my = mod(cell.y, 2.0);
    float threshold = (mx * 2.0 + abs(mx - my) * 1.0 + 0.5) / 4.0;
    float tone = st.x;
    gl_FragColor = vec4(vec3(tone > threshold ? 1.0 : 0.0), 1.0);
}
