// stripes_sin: soft stripes, 0.5 + 0.5 sin(k x), along a diagonal direction.
// entry: vec3 shade(vec2 p)
// licence: MIT (bandlimit authors)
vec3 shade(vec2 p) {
    float s = 0.5 + 0.5 * sin((p.x + p.y) * 6.0);
    return mix(vec3(0.1, 0.2, 0.5), vec3(1.0, 0.9, 0.7), s);
}
