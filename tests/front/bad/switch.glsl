vec3 shade(vec2 p) {
    int k = int(p.x);
    switch (k) {
        case 0: return vec3(1.0);
        default: return vec3(0.0);
    }
}
