// bl_pulsetrain_dx(x, c, w): d/dx of bl_pulsetrain: comb(x) - comb(x - c), one branch as
// bl_pulsetrain.
// requires: bl_comb bl_comb_far bl_comb_near bl_maxc
T bl_pulsetrain_dx(T x, P c, T w) {
    T cc = clamp(T(c), 0.0, 1.0);
    T u = fract(x);
    T v = fract(u - cc);
    if (bl_maxc(w) <= 0.18) {
        return bl_comb_near(u, w) - bl_comb_near(v, w);
    }
    return bl_comb(u, w) - bl_comb(v, w);  // vector
    return bl_comb_far(u, w) - bl_comb_far(v, w);  // scalar
}
