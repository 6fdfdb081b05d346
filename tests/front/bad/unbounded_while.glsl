vec3 shade(vec2 p) {
    float d = length(p);
    while (d > 0.01) {
        d *= 0.5;
    }
    return vec3(d);
}
