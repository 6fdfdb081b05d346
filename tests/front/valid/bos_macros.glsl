// bos_macros: Book of Shaders style with object- and function-like macros and GL_ES preamble
#ifdef GL_ES
precision mediump float;
#endif

#define PI 3.14159265359
#define TWO_PI (2.0 * PI)
#define PLOT(st, pct) (smoothstep((pct) - 0.02, (pct), (st).y) - smoothstep((pct), (pct) + 0.02, (st).y))

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    float y = 0.5 + 0.4 * sin(st.x * TWO_PI + u_time);
    vec3 color = vec3(y);
    float pct = PLOT(st, y);
    color = (1.0 - pct) * color + pct * vec3(0.0, 1.0, 0.0);
    gl_FragColor = vec4(color, 1.0);
}
