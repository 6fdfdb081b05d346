// bl_pulsetrain_pair(x, a, b, w): bl_pulsetrain(x, a, w) - bl_pulsetrain(x, b, w), the
// periodic pulse step(a, fract(x)) - step(b, fract(x)) up to sign, from two fracts instead of
// four: (a - F(u) + F(u - a)) - (b - F(u) + F(u - b)), and F(u) = fract^(x) cancels.
// requires: bl_fract bl_fract_far bl_fract_near bl_maxc
T bl_pulsetrain_pair(T x, P a, P b, T w) {
    T ca = clamp(T(a), 0.0, 1.0);
    T cb = clamp(T(b), 0.0, 1.0);
    T u = fract(x);
    T va = fract(u - ca);
    T vb = fract(u - cb);
    if (bl_maxc(w) <= 0.18) {
        return ca - cb + bl_fract_near(va, w) - bl_fract_near(vb, w);
    }
    return ca - cb + bl_fract(va, w) - bl_fract(vb, w);  // vector
    return ca - cb + bl_fract_far(va, w) - bl_fract_far(vb, w);  // scalar
}
