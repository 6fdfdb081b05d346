// bl_pulsetrain(x, c, w): the composite step(fract(x), c) band-limited: 1 on [k, k + c) of
// each period. It equals floor(x) - floor(x - c) = c - fract(x) + fract(x - c) for c in
// [0, 1] (c is clamped there; outside, the pattern is constant), so it is exact with two
// band-limited fracts of the reduced arguments u = fract(x), v = fract(u - c), both in one
// regime of bl_fract (one branch). step(c, fract(x)) is 1 - this.
// requires: bl_fract bl_fract_far bl_fract_near bl_maxc
T bl_pulsetrain(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    T v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return cc - bl_fract_near(u, w) + bl_fract_near(v, w);
    }
    return cc - bl_fract(u, w) + bl_fract(v, w);  // vector
    return cc - bl_fract_far(u, w) + bl_fract_far(v, w);  // scalar
}
