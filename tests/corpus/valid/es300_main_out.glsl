#version 300 es
// es300_main_out: a complete GLSL ES 3.00 fragment shader writing a declared `out vec4`
// (no gl_FragColor), reading gl_FragCoord and a user resolution uniform.
precision highp float;

uniform vec2 u_resolution;
out vec4 outColor;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    vec2 grid = abs(fract(st * 8.0 - 0.5) - 0.5) / 0.05;
    float line = min(min(grid.x, grid.y), 1.0);
    outColor = vec4(vec3(1.0 - line) * vec3(0.2, 0.8, 0.4) + vec3(st, 0.2) * line, 1.0);
}
