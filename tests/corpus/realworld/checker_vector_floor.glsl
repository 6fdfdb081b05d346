// checker_vector_floor: the checkerboard in vector form: vec2 c = floor(p * 3.0);
// mod(c.x + c.y, 2.0).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 c = floor(p * 3.0);
    float k = mod(c.x + c.y, 2.0);
    return vec3(k);
}
