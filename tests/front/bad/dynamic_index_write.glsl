vec3 shade(vec2 p) {
    float bins[4] = float[4](0.0, 0.0, 0.0, 0.0);
    bins[int(p.x * 4.0)] = 1.0;
    return vec3(bins[0], bins[1], bins[2]);
}
