// sdf_union_min: the union of two shapes as min() of their distances, hard edge with step.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    vec2 q = mod(p, 3.0) - 1.5;
    float circle = length(q - vec2(0.4, 0.2)) - 0.6;
    vec2 b = abs(q + vec2(0.5, 0.3)) - vec2(0.5, 0.35);
    float box = max(b.x, b.y);
    float d = min(circle, box);
    float inside = step(d, 0.0);
    return vec3(0.1, 0.1, 0.15) + inside * vec3(0.8, 0.3, 0.4);
}
