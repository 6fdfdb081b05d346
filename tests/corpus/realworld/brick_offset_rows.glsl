// brick_offset_rows: a brick wall: every other row shifted by half a brick (mod(y, 2.0) > 1.0),
// mortar from step() on the fractional position.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

vec2 brickTile(vec2 st, float zoom) {
    st *= zoom;
    st.x += step(1.0, mod(st.y, 2.0)) * 0.5;
    return fract(st);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st.y *= 2.0;
    vec2 b = brickTile(st, 5.0);
    vec2 m = step(vec2(0.05, 0.1), b) * step(b, vec2(0.95, 0.9));
    float brick = m.x * m.y;
    gl_FragColor = vec4(mix(vec3(0.8, 0.8, 0.75), vec3(0.6, 0.2, 0.1), brick), 1.0);
}
