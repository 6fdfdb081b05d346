vec3 shade(vec2 p) {
    float été = p.x;
    return vec3(1.0);
}
