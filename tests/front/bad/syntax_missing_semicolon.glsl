vec3 shade(vec2 p) {
    float x = p.x * 2.0
    return vec3(x);
}
