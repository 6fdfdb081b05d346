void main() {
    float x = gl_FragCoord.x;
}
