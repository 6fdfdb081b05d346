// bos_circle: Book of Shaders style — #ifdef GL_ES precision preamble, u_resolution and
// u_time uniforms, void main() writing gl_FragColor; a pulsing disc.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    float pct = distance(st, vec2(0.5));
    float radius = 0.3 + 0.05 * sin(u_time * 2.0);
    vec3 color = vec3(step(pct, radius)) * vec3(st.x, st.y, 0.6);
    gl_FragColor = vec4(color, 1.0);
}
