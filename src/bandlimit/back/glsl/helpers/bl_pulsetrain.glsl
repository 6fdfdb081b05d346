// bl_pulsetrain(x, c, w): the composite step(fract(x), c) band-limited: 1 on [k, k + c) of
// each period. It equals floor(x) - floor(x - c) = c - fract(x) + fract(x - c) for c in
// [0, 1] (c is clamped there; outside, the pattern is constant), so it is exact with two
// band-limited fracts of the reduced argument. step(c, fract(x)) is 1 - this.
// requires: bl_fract
T bl_pulsetrain(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    return cc - bl_fract(u, w) + bl_fract(u - cc, w);
}
