// plaid_tartan_bands: tartan: bands in x and y from step() - step() on fract(), averaged threads.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float bands(float t) {
    float f = fract(t);
    float a = step(0.0, f) - step(0.2, f);
    float b = step(0.35, f) - step(0.4, f);
    float c = step(0.6, f) - step(0.8, f);
    return a * 1.0 + b * 0.5 + c * 0.8;
}

vec3 shade(vec2 p) {
    float bx = bands(p.x * 0.5);
    float by = bands(p.y * 0.5);
    vec3 warp = mix(vec3(0.1, 0.3, 0.15), vec3(0.7, 0.1, 0.1), bx);
    vec3 weft = mix(vec3(0.1, 0.3, 0.15), vec3(0.7, 0.1, 0.1), by);
    float twill = step(0.5, fract((p.x + p.y) * 8.0));
    return mix(warp, weft, twill);
}
