// sdf_rect_step_edges: a rectangle as a product of step()s on each border, `1.0 - step` form.
// (the Book of Shaders names these `bl`/`tr`; a local `bl` used twice hangs the back end today,
// see tests/test_realworld_corpus.py::test_known_hang_repeated_bl_local)
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

float rect(vec2 st, vec2 lo, vec2 hi) {
    vec2 bottomLeft = step(lo, st);
    vec2 topRight = 1.0 - step(hi, st);
    return bottomLeft.x * bottomLeft.y * topRight.x * topRight.y;
}

void main() {
    vec2 st = fract(gl_FragCoord.xy / u_resolution.xy * 3.0);
    float r = rect(st, vec2(0.1), vec2(0.9));
    float inner = rect(st, vec2(0.3, 0.2), vec2(0.6, 0.7));
    vec3 color = vec3(0.9, 0.1, 0.1) * r - vec3(0.7) * inner;
    gl_FragColor = vec4(color, 1.0);
}
