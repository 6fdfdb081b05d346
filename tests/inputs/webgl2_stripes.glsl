#version 300 es
// A raw WebGL2 fragment shader: its own version, precision, input and output.
precision highp float;
in vec2 uv;
out vec4 color;

void main() {
    float s = step(0.5, fract(uv.x * 5.0 + uv.y * 2.0));
    color = vec4(vec3(s), 1.0);
}
