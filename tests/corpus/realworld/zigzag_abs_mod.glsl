// zigzag_abs_mod: a zig-zag band: y compared with a triangle wave abs(mod(x, 2.0) - 1.0).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float tri = abs(mod(p.x * 2.0, 2.0) - 1.0);
    float y = fract(p.y * 0.8) * 2.0;
    float band = step(tri, y) - step(tri + 0.5, y);
    return mix(vec3(0.95, 0.9, 0.8), vec3(0.8, 0.2, 0.2), band);
}
