float bump(float x) {
    if (x > 0.5) return;
    return x;
}

vec3 shade(vec2 p) {
    return vec3(bump(p.x));
}
