vec3 shade(vec2 p) {
    float x = p.x +;
    return vec3(x);
}
