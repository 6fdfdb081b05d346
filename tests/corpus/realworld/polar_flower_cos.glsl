// polar_flower_cos: a flower from atan() and cos(a * petals) compared with the radius.
// entry: plain main() with u_resolution, u_time, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    vec2 pos = fract(st * 2.0) - vec2(0.5);
    float r = length(pos) * 2.0;
    float a = atan(pos.y, pos.x);
    float f = abs(cos(a * 3.0 + u_time * 0.1)) * 0.5 + 0.3;
    vec3 color = vec3(1.0 - smoothstep(f, f + 0.02, r));
    gl_FragColor = vec4(color * vec3(0.9, 0.4, 0.6), 1.0);
}
