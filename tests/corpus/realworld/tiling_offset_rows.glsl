// tiling_offset_rows: every other row shifted by half a tile: step(1.0, mod(y, 2.0)) * 0.5.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 st = p * 2.0;
    st.x += step(1.0, mod(st.y, 2.0)) * 0.5;
    vec2 f = fract(st) - 0.5;
    float d = length(f);
    float c = 1.0 - smoothstep(0.25, 0.26, d);
    return vec3(c * 0.9, c * 0.4 + 0.1, 0.3);
}
