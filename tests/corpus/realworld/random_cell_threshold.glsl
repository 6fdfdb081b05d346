// random_cell_threshold: cells on or off by step(0.5, hash), rows offset per row hash (scalar
// floor spelling, floor(p.x) and floor(p.y) apart).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
float hash(float n) {
    return fract(sin(n) * 43758.5453);
}

vec3 shade(vec2 p) {
    float row = floor(p.y * 3.0);
    float x = p.x * 3.0 + hash(row) * 4.0;
    float on = step(0.5, hash(floor(x) + row * 57.0));
    return vec3(0.15, 0.1, 0.1) + on * vec3(0.8, 0.6, 0.2);
}
