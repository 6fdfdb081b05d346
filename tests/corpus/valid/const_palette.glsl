// const_palette: const arrays indexed by computed integers (dynamic indexing), a global
// const float array of weights and a vec3 palette.
const vec3 PALETTE[5] = vec3[5](
    vec3(0.95, 0.85, 0.55), vec3(0.85, 0.45, 0.25), vec3(0.55, 0.2, 0.3),
    vec3(0.25, 0.2, 0.4), vec3(0.1, 0.35, 0.45));
const float WEIGHT[3] = float[3](0.25, 0.5, 0.25);

vec3 shade(vec2 p) {
    int k = int(mod(floor(p.x) + 2.0 * floor(p.y), 5.0));
    int w = int(mod(floor(p.x * 3.0), 3.0));
    return PALETTE[k] * (0.5 + WEIGHT[w]);
}
