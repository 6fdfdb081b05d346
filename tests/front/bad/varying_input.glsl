in mat3 vTBN;
out vec4 color;

void main() {
    color = vec4(vTBN[0], 1.0);
}
