// dots_dot_product: dots from the squared distance dot(pos, pos), pos = vec2(0.5) - fract(st).
// entry: plain main() with u_resolution, gl_FragCoord, gl_FragColor
// licence: MIT (bandlimit authors)
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy * 6.0;
    vec2 pos = vec2(0.5) - fract(st);
    float d2 = dot(pos, pos) * 4.0;
    float dots = 1.0 - smoothstep(0.35, 0.37, d2);
    gl_FragColor = vec4(vec3(dots) * vec3(0.2, 0.6, 1.0), 1.0);
}
