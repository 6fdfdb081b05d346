// bool_vectors: bvec results of lessThan/greaterThanEqual, any()/all()/not(), mix() with a
// bvec selector, boolean && || ^^ and !.
vec3 shade(vec2 p) {
    vec2 f = fract(p);
    bvec2 low = lessThan(f, vec2(0.5));
    bvec2 high = greaterThanEqual(f, vec2(0.8));
    bool corner = all(low) || all(high);
    bool edge = any(high) ^^ !any(low);
    vec2 pick = mix(vec2(0.2), vec2(0.9), not(low));
    vec3 col = vec3(pick, corner ? 1.0 : 0.0);
    if (edge && !corner) {
        col *= 0.5;
    }
    return col;
}
