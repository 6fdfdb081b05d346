// truchet_diagonal: diagonal Truchet (10 PRINT style), a line along x = y or x = 1 - y per cell.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

float random(vec2 st) {
    return fract(sin(dot(st.xy, vec2(12.9898, 78.233))) * 43758.5453123);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 10.0;
    vec2 ipos = floor(st);
    vec2 fpos = fract(st);
    float r = random(ipos);
    if (r > 0.5) {
        fpos.x = 1.0 - fpos.x;
    }
    float d = abs(fpos.x - fpos.y);
    float line = smoothstep(0.15, 0.1, d);
    gl_FragColor = vec4(vec3(line), 1.0);
}
