#version 330
out vec4 color;
out vec4 extra;

void main() {
    color = vec4(1.0);
    extra = vec4(0.0);
}
