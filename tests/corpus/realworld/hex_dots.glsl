// hex_dots: dots on a hexagonal (triangular) lattice: odd rows shifted by half, row pitch sqrt(3)/2.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 8.0;
    st.y /= 0.8660254;
    float odd = mod(floor(st.y), 2.0);
    st.x += 0.5 * odd;
    vec2 f = fract(st) - 0.5;
    f.y *= 0.8660254;
    float d = length(f);
    float c = 1.0 - smoothstep(0.3, 0.32, d);
    gl_FragColor = vec4(vec3(c) * vec3(0.3, 0.9, 0.6), 1.0);
}
