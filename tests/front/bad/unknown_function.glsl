vec3 shade(vec2 p) {
    float n = snoise(p);
    return vec3(n);
}
