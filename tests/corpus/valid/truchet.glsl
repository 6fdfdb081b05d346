// truchet: quarter-circle Truchet tiles; a per-tile hash chooses a mirror via a ternary,
// swizzle-assigned flip, and arcs from abs(length - r).
float tileHash(vec2 c) {
    return fract(sin(dot(c, vec2(3.71, 1.13))) * 97.31);
}

vec3 shade(vec2 p) {
    vec2 id = floor(p);
    vec2 f = fract(p);
    f.x = tileHash(id) > 0.5 ? 1.0 - f.x : f.x;
    float d1 = abs(length(f) - 0.5);
    float d2 = abs(length(f - 1.0) - 0.5);
    float d = min(d1, d2);
    float line = 1.0 - smoothstep(0.08, 0.12, d);
    return mix(vec3(0.12, 0.1, 0.2), vec3(0.95, 0.75, 0.3), line);
}
