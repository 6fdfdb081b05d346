vec3 shade(vec2 p) {
    if (p.x > 0.5) {
        return vec3(1.0);
    return vec3(0.0);
}
