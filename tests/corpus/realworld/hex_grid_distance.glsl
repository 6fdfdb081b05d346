// hex_grid_distance: a hexagonal grid: two offset rectangular lattices, nearest centre wins,
// edge distance from the hexagon's max(dot(|q|, n), |q.x|).
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
const vec2 S = vec2(1.0, 1.7320508);

float hexDist(vec2 q) {
    q = abs(q);
    return max(dot(q, S * 0.5), q.x);
}

vec3 shade(vec2 p) {
    vec2 uv = p * 1.5;
    vec2 a = mod(uv, S) - S * 0.5;
    vec2 b = mod(uv - S * 0.5, S) - S * 0.5;
    vec2 g = dot(a, a) < dot(b, b) ? a : b;
    float d = 0.5 - hexDist(g);
    float edge = smoothstep(0.0, 0.05, d);
    return mix(vec3(0.1, 0.1, 0.1), vec3(0.9, 0.75, 0.3), edge);
}
