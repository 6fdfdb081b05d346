vec3 shade(vec2 p) {
    float s = 0.0;
    for (int j = 0; j < 64; j++) {
        for (int i = 0; i < 65; i++) {
            s += sin(p.x * float(i + j));
        }
    }
    return vec3(s);
}
