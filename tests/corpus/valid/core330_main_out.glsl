#version 330 core
// core330_main_out: a desktop 3.30 core fragment shader with a layout-qualified output,
// uniforms u_time and u_resolution, and a polar pattern.
uniform float u_time;
uniform vec2 u_resolution;
layout(location = 0) out vec4 frag;

void main() {
    vec2 q = (gl_FragCoord.xy - 0.5 * u_resolution) / u_resolution.y;
    float a = atan(q.y, q.x + 0.001);
    float r = length(q);
    float spiral = fract(a / 6.2831853 * 3.0 + r * 6.0 - u_time * 0.2);
    frag = vec4(vec3(smoothstep(0.45, 0.55, spiral)) * vec3(1.0, 0.7, 0.3), 1.0);
}
