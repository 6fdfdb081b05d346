// palette_const_array: a const vec3 array indexed by a computed int (cell index mod 4).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
const vec3 COLORS[4] = vec3[4](vec3(0.9, 0.3, 0.2), vec3(0.2, 0.7, 0.3),
                                 vec3(0.2, 0.4, 0.9), vec3(0.95, 0.85, 0.3));

vec3 shade(vec2 p) {
    vec2 c = floor(p * 1.5);
    int k = int(mod(c.x + 2.0 * c.y, 4.0));
    return COLORS[k];
}
