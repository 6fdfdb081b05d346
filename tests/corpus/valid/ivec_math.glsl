// ivec_math: integer vectors — ivec2 cells, component-wise int ops, abs() and clamp() on
// ints, ivec2 equality, and conversions back to float.
vec3 shade(vec2 p) {
    ivec2 cell = ivec2(floor(p));
    ivec2 wrapped = cell - 3 * (cell / 3);
    int manhattan = abs(cell.x - 4) + abs(cell.y - 4);
    int level = clamp(manhattan, 0, 5);
    bool home = cell == ivec2(4, 4);
    vec2 w = vec2(wrapped) / 2.0;
    return home ? vec3(1.0, 1.0, 0.0) : vec3(abs(w), float(level) / 5.0);
}
