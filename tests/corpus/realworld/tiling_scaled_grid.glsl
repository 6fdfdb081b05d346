// tiling_scaled_grid: a scale (mat2 diagonal) then fract(), circles of one radius per tile.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
mat2 scale(vec2 s) {
    return mat2(s.x, 0.0, 0.0, s.y);
}

vec3 shade(vec2 p) {
    vec2 q = scale(vec2(1.5, 0.75)) * p;
    vec2 f = fract(q) - 0.5;
    float d = length(f);
    float disc = smoothstep(0.32, 0.3, d);
    return mix(vec3(0.95, 0.95, 0.9), vec3(0.2, 0.2, 0.25), disc);
}
