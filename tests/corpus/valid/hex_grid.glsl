// hex_grid: hexagonal tiling from two offset rectangular lattices, choosing the nearer
// centre, with a hexagon edge distance from dot/abs/max; returns vec4.
const vec2 S = vec2(1.0, 1.7320508);

float hexDist(vec2 q) {
    q = abs(q);
    return max(dot(q, S * 0.5), q.x);
}

vec4 shade(vec2 p) {
    vec4 c = floor(vec4(p, p - vec2(0.5, 1.0)) / S.xyxy) + 0.5;
    vec4 h = vec4(p - c.xy * S, p - (c.zw + 0.5) * S);
    vec4 cell = dot(h.xy, h.xy) < dot(h.zw, h.zw) ? vec4(h.xy, c.xy) : vec4(h.zw, c.zw + 0.5);
    float edge = smoothstep(0.42, 0.46, hexDist(cell.xy));
    vec3 fill = 0.5 + 0.4 * cos(vec3(0.0, 1.0, 2.0) + cell.z * 1.7 + cell.w * 2.3);
    return vec4(mix(fill, vec3(0.05), edge), 1.0);
}
