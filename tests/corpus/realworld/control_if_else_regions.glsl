// control_if_else_regions: if / else if / else on varying conditions picks a pattern per region.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec3 col;
    float band = fract(p.x * 0.25);
    if (band < 0.33) {
        col = vec3(step(0.5, fract(p.y * 2.0)));
    } else if (band < 0.66) {
        col = vec3(0.5 + 0.5 * sin(p.y * 5.0), 0.3, 0.2);
    } else {
        float d = length(fract(p) - 0.5);
        col = d < 0.3 ? vec3(0.2, 0.4, 0.9) : vec3(0.9);
    }
    return col;
}
