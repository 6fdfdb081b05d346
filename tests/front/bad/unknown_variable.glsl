vec3 shade(vec2 p) {
    float r = length(p - center);
    return vec3(r);
}
