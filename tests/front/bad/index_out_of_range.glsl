const float W[3] = float[3](0.25, 0.5, 0.25);

vec3 shade(vec2 p) {
    return vec3(W[3] * p.x);
}
