// tiling_rotate_mat2: a mat2 rotation of the coordinates before a square tiling.
// entry: plain main() with u_resolution, u_time, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

mat2 rotate2d(float angle) {
    return mat2(cos(angle), -sin(angle), sin(angle), cos(angle));
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st = rotate2d(0.5 + u_time * 0.0) * st;
    st *= 5.0;
    vec2 f = fract(st);
    float sq = step(0.2, f.x) * step(0.2, f.y);
    gl_FragColor = vec4(vec3(sq) * vec3(0.3, 0.6, 0.9), 1.0);
}
