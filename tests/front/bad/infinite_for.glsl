vec3 shade(vec2 p) {
    float t = 0.0;
    for (;;) {
        t += length(p);
        if (t > 1.0) break;
    }
    return vec3(t);
}
