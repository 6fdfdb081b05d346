// bos_shapes: Book of Shaders polygon — atan-based regular polygon distance field with a
// PI define, repeated in a grid, written to gl_FragColor.
#ifdef GL_ES
precision mediump float;
#endif

#define PI 3.14159265359
#define TWO_PI 6.28318530718

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st = fract(st * 3.0) * 2.0 - 1.0;
    int N = 5;
    float a = atan(st.x, st.y + 0.0001) + PI;
    float r = TWO_PI / float(N);
    float d = cos(floor(0.5 + a / r) * r - a) * length(st);
    vec3 color = vec3(1.0 - smoothstep(0.4, 0.41, d));
    gl_FragColor = vec4(color, 1.0);
}
