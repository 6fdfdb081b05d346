vec3 shade(vec2 p) {
    mat2 m = outerProduct(p, p);
    return vec3(m[0], 1.0);
}
