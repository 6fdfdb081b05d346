// checker_int_xor: an integer checkerboard: ivec2 cell from floor, (c.x ^ c.y) & 1.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    ivec2 c = ivec2(floor(p * 2.0));
    int k = (c.x ^ c.y) & 1;
    return k == 1 ? vec3(0.85, 0.8, 0.7) : vec3(0.15, 0.2, 0.25);
}
