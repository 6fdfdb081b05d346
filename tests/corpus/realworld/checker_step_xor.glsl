// checker_step_xor: a checkerboard as |a - b| of two step() square waves.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 6.0;
    vec2 sq = step(0.5, fract(st * 0.5));
    float k = abs(sq.x - sq.y);
    gl_FragColor = vec4(vec3(0.15) + vec3(0.7, 0.6, 0.5) * k, 1.0);
}
