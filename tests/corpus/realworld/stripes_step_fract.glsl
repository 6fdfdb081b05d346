// stripes_step_fract: hard stripes, step(0.5, fract(x * n)), Book of Shaders form.
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    float s = step(0.5, fract(st.x * 10.0));
    gl_FragColor = vec4(vec3(s), 1.0);
}
