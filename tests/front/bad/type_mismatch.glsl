vec3 shade(vec2 p) {
    vec3 c = p;
    return c;
}
