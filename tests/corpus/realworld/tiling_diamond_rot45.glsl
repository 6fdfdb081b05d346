// tiling_diamond_rot45: a diamond grid: the plane rotated 45 degrees by a constant mat2, fract().
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
const mat2 R45 = mat2(0.7071068, 0.7071068, -0.7071068, 0.7071068);

vec3 shade(vec2 p) {
    vec2 q = R45 * p * 1.5;
    vec2 f = fract(q);
    float inside = step(0.1, f.x) - step(0.9, f.x);
    inside *= step(0.1, f.y) - step(0.9, f.y);
    return mix(vec3(0.1, 0.3, 0.2), vec3(0.8, 0.9, 0.7), inside);
}
