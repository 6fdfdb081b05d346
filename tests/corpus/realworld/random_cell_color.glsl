// random_cell_color: a random grey per cell, fract(sin(dot(floor(p), k)) * 43758.5453).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float r = fract(sin(dot(floor(p * 2.0), vec2(12.9898, 78.233))) * 43758.5453);
    return vec3(r);
}
