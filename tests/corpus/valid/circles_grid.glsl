// circles_grid: a lattice of discs; fract cells, length, step and a ternary colour choice.
vec3 shade(vec2 p) {
    vec2 cell = fract(p) - 0.5;
    float r = length(cell);
    float inside = step(r, 0.35);
    vec3 ink = mod(floor(p.x) + floor(p.y), 2.0) < 0.5 ? vec3(0.9, 0.3, 0.2) : vec3(0.2, 0.4, 0.9);
    return mix(vec3(0.95), ink, inside);
}
