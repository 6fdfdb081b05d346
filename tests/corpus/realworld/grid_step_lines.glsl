// grid_step_lines: grid lines with step(0.9, fract(p)), combined with max of the two axes.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 g = step(0.9, fract(p * 2.0));
    float line = max(g.x, g.y);
    return mix(vec3(0.1, 0.1, 0.3), vec3(0.7, 0.8, 1.0), line);
}
