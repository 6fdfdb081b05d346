vec3 shade(vec2 p) {
    float s = 0.0;
    for (int i = 0; i < int(p.x * 10.0); i++) {
        s += 0.1;
    }
    return vec3(s);
}
