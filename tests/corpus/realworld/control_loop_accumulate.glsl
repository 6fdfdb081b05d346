// control_loop_accumulate: overlapping circles accumulated in a constant-bound loop with
// float(i) positions, a glow from 1 / d clamped.
// entry: plain main() with u_resolution, u_time, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = fract(gl_FragCoord.xy / u_resolution.xy * 2.0);
    float v = 0.0;
    for (int i = 0; i < 6; i++) {
        float a = float(i) * 1.0472 + u_time * 0.1;
        vec2 c = vec2(0.5) + 0.25 * vec2(cos(a), sin(a));
        float d = length(st - c);
        v += step(d, 0.12);
    }
    vec3 color = vec3(mod(v, 2.0));
    gl_FragColor = vec4(color, 1.0);
}
