// es300_stripes_rotated: a WebGL2 (GLSL ES 3.00) fragment shader: #version 300 es, out vec4,
// rotated sawtooth stripes from fract() after a mat2 rotation.
// entry: plain main() writing a declared out vec4 (WebGL2 / glslCanvas ES 3.00)
// licence: MIT (bandlimit authors)
#version 300 es
precision highp float;

uniform vec2 u_resolution;
out vec4 outColor;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    float a = 0.6;
    st = mat2(cos(a), sin(a), -sin(a), cos(a)) * st;
    float s = fract(st.x * 12.0);
    outColor = vec4(vec3(s), 1.0);
}
