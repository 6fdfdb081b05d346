// checker_scalar_floor: the checkerboard in scalar form: mod(floor(x) + floor(y), 2.0).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 8.0;
    float k = mod(floor(st.x) + floor(st.y), 2.0);
    gl_FragColor = vec4(mix(vec3(0.1), vec3(0.9), k), 1.0);
}
