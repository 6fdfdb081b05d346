float ring(vec2 p, float r) { return abs(length(p) - r); }

vec3 shade(vec2 p) {
    return vec3(ring(p));
}
