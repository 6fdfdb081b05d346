// step — a black and white plane: one edge.
vec3 shade(vec2 p) {
    return vec3(step(0.0, p.x));
}
