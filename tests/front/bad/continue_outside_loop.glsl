vec3 shade(vec2 p) {
    if (p.x > 0.5) continue;
    return vec3(p, 0.0);
}
