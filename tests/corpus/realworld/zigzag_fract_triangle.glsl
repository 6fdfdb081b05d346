// zigzag_fract_triangle: Book of Shaders style zig-zag: mirror x with fract, offset y, step.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec2 mirrorTile(vec2 st, float zoom) {
    st *= zoom;
    if (fract(st.y * 0.5) > 0.5) {
        st.x = st.x + 0.5;
        st.y = 1.0 - st.y;
    }
    return fract(st);
}

float fillY(vec2 st, float pct, float antia) {
    return smoothstep(pct - antia, pct, st.y);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st = mirrorTile(st * vec2(1.0, 2.0), 5.0);
    float x = st.x * 2.0;
    float a = floor(1.0 + sin(x * 3.14159));
    float b = floor(1.0 + sin((x + 1.0) * 3.14159));
    float f = fract(x);
    vec3 color = vec3(fillY(st, mix(a, b, f), 0.01));
    gl_FragColor = vec4(color, 1.0);
}
