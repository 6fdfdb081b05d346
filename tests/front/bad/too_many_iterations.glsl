vec3 shade(vec2 p) {
    float s = 0.0;
    for (int i = 0; i < 5000; i++) {
        s += sin(p.x * float(i));
    }
    return vec3(s);
}
